// eigenhand quality, run as the real binary: table, CSV and JSON, the pruned
// pool, and bad input (FILE:LINE, exit 2, nothing written).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "lib/pool/pool.hpp"
#include "lib/quality/quality_report.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;

namespace {

class QualityCli : public ::testing::Test {
 protected:
  test::TempDir dir;
  std::string design = test::data("designs/gripper2f");
  std::string pool = test::data("pools/household-2f.yaml");

  void expect_nothing_written() {
    for (const auto& e : std::filesystem::directory_iterator(dir.path()))
      if (e.path().filename() != "pool.yaml") ADD_FAILURE() << "written: " << e.path();
  }
};

}  // namespace

TEST_F(QualityCli, TableCsvJsonAreCompleteAndReproducible) {
  const std::string csv = dir.file("q.csv"), json = dir.file("q.json");
  const auto r = test::run("quality --design " + design + " --pool " + pool + " --csv " + csv + " --json " + json);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("summary: ok 70 not_form_closed 0 degenerate 0 error 0; epsilon >= 0.05: "), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("soda-can-01"), std::string::npos);
  const std::string csv_text = test::read_text(csv), json_text = test::read_text(json);
  EXPECT_EQ(std::count(csv_text.begin(), csv_text.end(), '\n'), 71);
  EXPECT_EQ(csv_text.rfind("id,object,epsilon,volume,facets,status,rho,message\n", 0), 0u);
  const auto j = nlohmann::json::parse(json_text);
  EXPECT_EQ(j["format"], "eigenhand-quality/1");
  ASSERT_EQ(j["grasps"].size(), 70u);
  // The summary counts the grasps whose own epsilon reaches the threshold,
  // and the table says the same.
  int at_least = 0;
  for (const auto& g : j["grasps"]) {
    EXPECT_EQ(g["status"], "ok") << g["id"];
    at_least += g["epsilon"].get<double>() >= 0.05;
  }
  EXPECT_GT(at_least, 0);
  EXPECT_LT(at_least, 70);
  EXPECT_EQ(j["summary"]["at_least_threshold"], at_least);
  EXPECT_NE(r.output.find("epsilon >= 0.05: " + std::to_string(at_least) + " of 70"), std::string::npos) << r.output;
  // Same input, same bytes.
  const std::string csv2 = dir.file("q2.csv"), json2 = dir.file("q2.json");
  ASSERT_EQ(test::run("quality --pool " + pool + " -q --csv " + csv2 + " --json " + json2).code, 0);
  EXPECT_EQ(test::read_text(csv2), csv_text);
  EXPECT_EQ(test::read_text(json2), json_text);
}

TEST_F(QualityCli, MinEpsilonWritesThePrunedPool) {
  const std::string out = dir.file("pruned.yaml");
  const auto r = test::run("quality --pool " + pool + " --min-epsilon 0.05 -o " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("wrote " + out + " (35 of 70 grasps)"), std::string::npos) << r.output;
  const auto& m = test::gripper2f();
  const pool::Pool pruned = pool::load_pool(out, m);
  ASSERT_EQ(pruned.grasps.size(), 35u);
  for (const auto& e : quality::pool_quality(m, pruned)) EXPECT_GE(e.epsilon, 0.05);
  // The kept grasps are the original ones, in order.
  const pool::Pool full = pool::load_pool(pool, m);
  std::size_t at = 0;
  for (const auto& g : pruned.grasps) {
    while (at < full.grasps.size() && full.grasps[at].id != g.id) ++at;
    ASSERT_LT(at, full.grasps.size()) << g.id;
    EXPECT_EQ(full.grasps[at].q, g.q) << g.id;
  }
}

TEST_F(QualityCli, BadInputIsFileLineExit2AndNothingWritten) {
  std::string text = test::read_text(pool);
  text = test::replace_once(text, "    object: pencil\n", "    object: pencil\n    colour: red\n");
  const std::string bad = dir.write("pool.yaml", text);
  const int line = test::line_of(text, "colour: red");
  const std::string outs = " --csv " + dir.file("q.csv") + " --json " + dir.file("q.json");
  auto r = test::run("quality --pool " + bad + outs + " --min-epsilon 0.05 -o " + dir.file("p.yaml"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(bad + ":" + std::to_string(line) + ": "), std::string::npos) << r.output;
  expect_nothing_written();

  r = test::run("quality --pool " + pool + outs + " --min-epsilon 0.05");  // -o missing
  EXPECT_EQ(r.code, 2) << r.output;
  expect_nothing_written();
  r = test::run("quality --pool " + pool + outs + " -o " + dir.file("p.yaml"));  // --min-epsilon missing
  EXPECT_EQ(r.code, 2) << r.output;
  expect_nothing_written();
  r = test::run("quality --pool " + pool + outs + " --min-epsilon 10 -o " + dir.file("p.yaml"));  // nothing left
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("nothing written"), std::string::npos) << r.output;
  expect_nothing_written();
  r = test::run("quality --pool " + dir.file("missing.yaml") + outs);
  EXPECT_EQ(r.code, 2) << r.output;
  expect_nothing_written();
}
