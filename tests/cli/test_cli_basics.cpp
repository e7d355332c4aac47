// What every command shares: --version and --progress.
#include <gtest/gtest.h>

#include <string>

#include "tests/support/run_command.hpp"

using eigenhand::test::run;

namespace {

const std::string kPool = std::string(EIGENHAND_DATA_DIR) + "/pools/gripper2f-basics.yaml";

TEST(CliBasics, VersionNamesTheBuildAndItsLibraries) {
  const auto r = run("--version");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.rfind("eigenhand 0.", 0), 0u) << r.output;
  for (const char* part : {" build)", "Eigen 3.", "Ipopt 3.", "NLopt 2.", "Qhull ", "MuJoCo "})
    EXPECT_NE(r.output.find(part), std::string::npos) << part << " in: " << r.output;
}

// In a pipe the default (auto) draws no bar; --progress bar forces it, with
// the count of items and the ETA; none is silent; the flag may follow the command.
TEST(CliBasics, ProgressModes) {
  const auto plain = run("analyze --pool " + kPool + " --threads 1");
  ASSERT_EQ(plain.code, 0) << plain.output;
  EXPECT_EQ(plain.output.find("[analyze]"), std::string::npos) << "a short run in a pipe prints no progress";
  const auto bar = run("--progress bar analyze --pool " + kPool + " --threads 1");
  ASSERT_EQ(bar.code, 0) << bar.output;
  EXPECT_NE(bar.output.find("\r[analyze] 15/15 (100%)"), std::string::npos) << bar.output;
  EXPECT_NE(bar.output.find("ETA"), std::string::npos);
  const auto after = run("analyze --pool " + kPool + " --threads 1 --progress bar");
  EXPECT_NE(after.output.find("[analyze] 15/15"), std::string::npos) << after.output;
  const auto none = run("analyze --pool " + kPool + " --progress none");
  EXPECT_EQ(none.output.find("[analyze]"), std::string::npos);
  const auto bad = run("--progress sometimes analyze --pool " + kPool);
  EXPECT_EQ(bad.code, 2) << bad.output;
}

}  // namespace
