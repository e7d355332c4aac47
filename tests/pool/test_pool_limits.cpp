// Pools beyond the documented bounds (lib/io/input_limits.hpp): a key given
// twice, aliases repeating too much, nesting too deep, too many contacts or
// grasps, a file too large, numbers outside their physical range. Each
// through the CLI: exit 2, `FILE:LINE: reason` naming the bound, nothing
// written. The expected lines and counts are worked out from the texts.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "lib/io/input_limits.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/pool/pool.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/temp_files.hpp"

namespace {

using eigenhand::test::CommandRun;
using eigenhand::test::run;
namespace limits = eigenhand::io::limits;

const char* kHeader = "format: eigenhand-pool/1\ndesign: gripper2f\nfriction_edges: 8\ngrasps:\n";

// One grasp (5 lines, `contacts:` the last) with `contacts` as given (a flow list or an alias).
std::string grasp(const std::string& id, const std::string& contacts) {
  return "  - id: " + id +
         "\n"
         "    object: cylinder\n"
         "    joints: {left_1: 0.3, left_2: 0.2, left_3: 0.1, right_1: 0.3, right_2: 0.2, right_3: 0.1}\n"
         "    object_origin: [0.0, 0.09, 0.0]\n"
         "    contacts: " +
         contacts + "\n";
}

const char* kLeft = "{link: left_3, position: [0.006, 0.02, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}";
const char* kRight = "{link: right_3, position: [-0.006, 0.02, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: pcwf}";

std::string valid_pool() { return kHeader + grasp("pinch", std::string("[") + kLeft + ", " + kRight + "]"); }

class PoolLimits : public ::testing::Test {
 protected:
  eigenhand::test::TempDir dir;
  std::string design = std::string(EIGENHAND_DATA_DIR) + "/designs/gripper2f";

  // Analyzes the pool file `pool`; exit 2, the output holds `POOL:LINE: ` and
  // `needle`, and neither output file nor a temporary was written.
  void expect_rejected_file(const std::string& pool, int line, const std::string& needle) {
    const std::string json = dir.file("out.json"), csv = dir.file("out.csv");
    const CommandRun r = run("analyze --design " + design + " --pool " + pool + " --json " + json + " --csv " + csv + " -q");
    EXPECT_EQ(r.code, 2) << r.output;
    const std::string prefix = line > 0 ? pool + ":" + std::to_string(line) + ": " : pool + ": ";
    EXPECT_NE(r.output.find(prefix + (line > 0 ? "" : needle)), std::string::npos) << "expected '" << prefix << "' in: " << r.output;
    EXPECT_NE(r.output.find(needle), std::string::npos) << "expected '" << needle << "' in: " << r.output;
    EXPECT_FALSE(std::filesystem::exists(json));
    EXPECT_FALSE(std::filesystem::exists(csv));
    for (const auto& e : std::filesystem::directory_iterator(dir.path()))
      EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "left behind: " << e.path();
  }
  void expect_rejected(const std::string& text, int line, const std::string& needle) {
    expect_rejected_file(dir.write("pool.yaml", text), line, needle);
  }
  static int line(const std::string& text, const std::string& needle) { return eigenhand::test::line_of(text, needle); }
};

TEST_F(PoolLimits, ValidPoolIsAccepted) {
  const std::string pool = dir.write("pool.yaml", valid_pool());
  const CommandRun r = run("analyze --design " + design + " --pool " + pool + " --json " + dir.file("o.json") + " -q");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir.file("o.json")));
}

TEST_F(PoolLimits, DuplicateKeys) {
  // A contact's friction given twice (yaml-cpp kept the first, 0.8).
  const std::string t = eigenhand::test::replace_once(valid_pool(), "friction: 0.8, model: pcwf", "friction: 0.8, model: pcwf, friction: 0.1");
  expect_rejected(t, 9, "duplicate key 'friction' (first at line 9)");
  // A second top-level `grasps:` after the first list.
  const std::string t2 = valid_pool() + "grasps:\n" + grasp("other", std::string("[") + kLeft + "]");
  expect_rejected(t2, 10, "duplicate key 'grasps' (first at line 4)");
  // A grasp's joints with one joint twice.
  const std::string t3 = eigenhand::test::replace_once(valid_pool(), "right_3: 0.1}", "right_3: 0.1, left_1: 0.2}");
  expect_rejected(t3, 7, "duplicate key 'left_1' (first at line 7)");
}

// The first grasp's contacts are anchored `&cs`: the anchored pcwf contact
// `&c` (a map, its 5 keys, and the values link, position (a list and 3
// numbers), normal (the same), friction, model: 1 + 5 + 1 + 4 + 4 + 1 + 1 = 17
// nodes) and 999 aliases to it, 999 * 17 = 16,983 repeated nodes; the list stands for
// 1 + 1000 * 17 = 17,001 nodes. Each later grasp's `contacts: *cs` repeats
// 17,001 more: the 58th takes the total to 16,983 + 58 * 17,001 = 1,003,041,
// past 1,000,000, while 57 make 986,040.
TEST_F(PoolLimits, AliasBombIsRefusedAtTheAliasThatPassesTheLimit) {
  ASSERT_EQ(limits::kMaxAliasNodes, 1000000u);
  std::string contacts = std::string("&cs [&c ") + kRight;
  for (int i = 0; i < 999; ++i) contacts += ", *c";
  contacts += "]";
  std::string text = kHeader + grasp("g0", contacts);
  for (int g = 1; g <= 100; ++g) text += grasp("g" + std::to_string(g), "*cs");
  // The grasp g58's `contacts:` line: the header's 4 lines, then 5 lines a grasp.
  expect_rejected(text, 4 + 58 * 5 + 5, "alias '*cs': aliases would repeat more than 1000000 nodes (the limit");
  EXPECT_EQ(line(text, "  - id: g58\n") + 4, 4 + 58 * 5 + 5);
}

TEST_F(PoolLimits, NestingTooDeep) {
  const std::string deep = std::string(100, '[') + "0.0" + std::string(100, ']');
  const std::string t = eigenhand::test::replace_once(valid_pool(), "object_origin: [0.0, 0.09, 0.0]", "object_origin: " + deep);
  expect_rejected(t, 8, "maps and lists nest deeper than 64 levels (the limit)");
}

TEST_F(PoolLimits, TooManyContactsInAGrasp) {
  ASSERT_EQ(limits::kMaxContactsPerGrasp, 1000u);
  std::string list = "\n";
  for (int i = 0; i < 1001; ++i) list += std::string("      - ") + kRight + "\n";
  list.pop_back();
  const std::string t = kHeader + grasp("many", list);
  expect_rejected(t, 10, "the grasp has 1001 contacts; at most 1000 (the limit) per grasp");
}

TEST_F(PoolLimits, TooManyGraspsInAPool) {
  // The cap lowered to 3 (the documented 1,000,000 would need a 150 MB file); a fourth grasp is refused at its line.
  std::string text = kHeader;
  for (int g = 0; g < 4; ++g) text += grasp("g" + std::to_string(g), std::string("[") + kLeft + ", " + kRight + "]");
  const std::string pool = dir.write("pool.yaml", text);
  const auto m = eigenhand::model::load_design(design);
  eigenhand::pool::PoolCaps caps;
  caps.grasps = 3;
  EXPECT_EQ(eigenhand::pool::load_pool(pool, m).grasps.size(), 4u);
  try {
    eigenhand::pool::load_pool(pool, m, caps);
    FAIL() << "accepted";
  } catch (const eigenhand::io::InputError& e) {
    EXPECT_EQ(std::string(e.what()), pool + ":" + std::to_string(line(text, "- id: g3")) + ": grasps[3]: the pool holds more than 3 grasps (the limit; split it)");
  }
  EXPECT_EQ(limits::kMaxGraspsPerPool, 1000000u);
}

TEST_F(PoolLimits, FileLargerThanTheCap) {
  const std::string pool = dir.write("pool.yaml", valid_pool());
  std::filesystem::resize_file(pool, limits::kMaxYamlFileBytes + 1);  // sparse: nothing written
  expect_rejected_file(pool, 0, "the file holds 268435457 bytes; at most 268435456 (256 MiB, the limit) are read");
}

TEST_F(PoolLimits, NumbersOutsideTheirPhysicalRange) {
  auto edit = [](const std::string& from, const std::string& to) { return eigenhand::test::replace_once(valid_pool(), from, to); };
  expect_rejected(edit("friction: 0.8, model: pcwf", "friction: 10.5, model: pcwf"), 9,
                  "friction: friction coefficient 10.5 is above the bound (the coefficient must lie in [0, 10]");
  expect_rejected(edit("friction: 0.8, model: pcwf", "friction: -0.01, model: pcwf"), 9,
                  "friction: negative friction coefficient -0.01 (the coefficient must lie in [0, 10])");
  expect_rejected(edit("torsion: 0.002", "torsion: 1.5"), 9, "torsion: torsion 1.5 m is above the bound (e_z must lie in [0, 1] m)");
  expect_rejected(edit("torsion: 0.002", "torsion: -1e-3"), 9, "torsion: negative torsion -1e-3 (e_z must lie in [0, 1] m)");
  expect_rejected(edit("position: [0.006, 0.02, 0.0]", "position: [0.006, 12, 0.0]"), 9,
                  "position[1]: coordinate 12 m is beyond the position bound: each must lie in [-10, 10] m");
  expect_rejected(edit("object_origin: [0.0, 0.09, 0.0]", "object_origin: [-1e3, 0.09, 0.0]"), 8,
                  "object_origin[0]: coordinate -1e3 m is beyond the position bound: each must lie in [-10, 10] m");
  expect_rejected(edit("object_origin: [0.0, 0.09, 0.0]", "object_origin: [0.0, .nan, 0.0]"), 8,
                  "object_origin[1]: expected a number, got '.nan'");
  expect_rejected(edit("    contacts:", "    object_radius: 50\n    contacts:"), 9,
                  "object_radius: object_radius must be positive and at most 10 m, got 50");
  expect_rejected(edit("    contacts:", "    object_mass: 0\n    contacts:"), 9,
                  "object_mass: object_mass must be positive and at most 1000 kg, got 0");
  expect_rejected(edit("    contacts:", "    object_mass: 2e3\n    contacts:"), 9,
                  "object_mass: object_mass must be positive and at most 1000 kg, got 2e3");
  expect_rejected(edit("left_2: 0.2,", "left_2: .inf,"), 7, "expected a number, got '.inf'");
}

}  // namespace
