// Input files that are well-formed but do not describe what they claim:
// object meshes that are open or inside out, URDFs whose links do not form
// one tree. Each is refused with FILE[:LINE]: what is wrong (the fix), exit
// code 2, nothing written; --allow-open-mesh turns the mesh refusals into
// warnings that say what still holds.
#include <gtest/gtest.h>

#include <filesystem>
#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "support/run_command.hpp"
#include "support/temp_files.hpp"

namespace {

using eigenhand::test::CommandRun;
using eigenhand::test::read_text;
using eigenhand::test::run;
namespace fs = std::filesystem;

const std::string data = EIGENHAND_DATA_DIR;

// The shipped box with its first face left out (an open mesh: the face's 3
// edges are boundary edges) or with every face reversed (inside out).
std::string box_variant(const eigenhand::test::TempDir& dir, const std::string& name, bool drop_first_face, bool reverse) {
  std::istringstream in(read_text(data + "/pools/objects/box.obj"));
  std::string out, line;
  bool dropped = false;
  while (std::getline(in, line)) {
    if (line.rfind("f ", 0) == 0) {
      if (drop_first_face && !dropped) {
        dropped = true;
        continue;
      }
      if (reverse) {
        std::istringstream f(line.substr(2));
        std::string a, b, c;
        f >> a >> b >> c;
        line = "f " + c + " " + b + " " + a;
      }
    }
    out += line + "\n";
  }
  return dir.write(name, out);
}

void expect_refused(const eigenhand::test::TempDir& dir, const std::string& args, const std::string& message) {
  const CommandRun r = run(args + " --json " + dir.file("out.json"));
  EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << "expected '" << message << "' in: " << r.output;
  EXPECT_FALSE(fs::exists(dir.file("out.json"))) << args;
}

}  // namespace

TEST(ObjectMeshes, OpenAndInsideOutMeshesAreRefusedUnlessAllowed) {
  const eigenhand::test::TempDir dir;
  const std::string open = box_variant(dir, "open.obj", true, false);
  const std::string inside = box_variant(dir, "inside.obj", false, true);
  const std::string fix = ": it does not bound a solid the right way round (close and orient it, or pass --allow-open-mesh to use it as it is)";
  expect_refused(dir, "simulate -q --candidate 0 -n 1 --object " + open, open + ": object mesh: 3 boundary edges (the mesh is open)" + fix);
  expect_refused(dir, "simulate -q --candidate 0 -n 1 --object " + inside,
                 inside + ": object mesh: signed volume -0.00048 m^3 <= 0 (the mesh is wound inside out: its normals point inward)" + fix);
  // The box is 0.1 x 0.08 x 0.06 m: volume 4.8e-4 m^3, here with its sign reversed.
  const CommandRun c = run("candidates -q -n 2 --object " + open + " -o " + dir.file("pools"));
  EXPECT_EQ(c.code, 2) << c.output;
  EXPECT_FALSE(fs::exists(dir.file("pools")));
  // Allowed: a warning naming what still holds, and the run goes on.
  CommandRun r = run("simulate -q --allow-open-mesh --candidate 0 -n 1 --object " + open + " --json " + dir.file("open.json"));
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: " + open + ": object mesh: 3 boundary edges (the mesh is open); used as it is (--allow-open-mesh): "
                          "the closing still runs on its triangles"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(fs::exists(dir.file("open.json")));
  r = run("simulate -q --allow-open-mesh --candidate 0 -n 1 --object " + inside);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("contact normals taken from it point into the object"), std::string::npos) << r.output;
}

TEST(UrdfTrees, ADetachedCycleIsRefusedAtTheUrdfLine) {
  // The gripper with joint left_1 hung from left_3 instead of the palm:
  // left_1 -> left_2 -> left_3 -> left_1 is a cycle that no chain from the
  // palm enters (before: "springs.left_1: unknown joint").
  const eigenhand::test::TempDir dir;
  fs::create_directories(dir.file("gripper2f"));
  std::string urdf = read_text(data + "/designs/gripper2f/gripper2f.urdf");
  const auto at = urdf.find("<joint name=\"left_1\"");
  urdf.replace(urdf.find("<parent link=\"palm\"/>", at), 21, "<parent link=\"left_3\"/>");
  std::ofstream(dir.file("gripper2f/gripper2f.urdf")) << urdf;
  std::ofstream(dir.file("gripper2f/gripper2f.yaml")) << read_text(data + "/designs/gripper2f/gripper2f.yaml");
  const int line = eigenhand::test::line_of(urdf, "<joint name=\"left_1\"");
  expect_refused(dir, "analyze -q --design " + dir.file("gripper2f"),
                 dir.file("gripper2f/gripper2f.urdf") + ":" + std::to_string(line) +
                     ": links 'left_1', 'left_2' and 'left_3' hang in a cycle of joints ('left_1', 'left_2' and 'left_3') "
                     "detached from the root 'palm': the links must form one tree from the root (give the cycle's first "
                     "link a parent on the hand)");
}

namespace {

// Four distinct gripper2f postures (joint values in rad, within the limits).
const std::string kPostures =
    "left_1,left_2,left_3,right_1,right_2,right_3\n"
    "0.1,0.2,0.3,0.1,0.2,0.3\n"
    "0.4,0.3,0.2,0.4,0.3,0.2\n"
    "0.2,0.5,0.1,0.3,0.5,0.1\n"
    "0.6,0.1,0.4,0.5,0.2,0.4\n";

}  // namespace

TEST(PostureCsv, AByteOrderMarkIsNotPartOfTheFirstColumnsName) {
  // Before: "column '\xEF\xBB\xBFleft_1' is not a joint". The fit with the
  // mark is the fit without it, byte for byte.
  const eigenhand::test::TempDir dir;
  const std::string plain = dir.write("plain.csv", kPostures), bom = dir.write("bom.csv", "\xEF\xBB\xBF" + kPostures);
  const CommandRun a = run("eigengrasps fit -q " + plain + " -k 2 -o " + dir.file("plain.yaml"));
  const CommandRun b = run("eigengrasps fit -q " + bom + " -k 2 -o " + dir.file("bom.yaml"));
  ASSERT_EQ(a.code, 0) << a.output;
  ASSERT_EQ(b.code, 0) << b.output;
  // The files differ only in the comment naming the command that made them.
  auto body = [](const std::string& text) { return text.substr(std::min(text.find("\nformat:"), text.size())); };
  const std::string fitted = body(read_text(dir.file("plain.yaml")));
  EXPECT_NE(fitted.find("origin: {left_1: 0.325,"), std::string::npos) << fitted;  // the mean of 0.1, 0.4, 0.2, 0.6
  EXPECT_EQ(body(read_text(dir.file("bom.yaml"))), fitted);
}

TEST(PostureCsv, IdenticalPosturesAreRefusedAtTheirLines) {
  const eigenhand::test::TempDir dir;
  const std::string csv = dir.write("same.csv", std::string("left_1,left_2,left_3,right_1,right_2,right_3\n") +
                                                    "0.1,0.2,0.3,0.1,0.2,0.3\n0.1,0.2,0.3,0.1,0.2,0.3\n0.1,0.2,0.3,0.1,0.2,0.3\n");
  const CommandRun r = run("eigengrasps fit " + csv + " -k 1 -o " + dir.file("fit.yaml"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(csv + ":2: postures: all 3 postures (lines 2-4) are the same: no variance to fit eigengrasps to "
                                "(record postures that differ)"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir.file("fit.yaml")));
}

namespace {

// A one-cell sdm4f sweep spec over `grid` (lines from 7 on), output "out" beside it.
std::string sweep_spec(const eigenhand::test::TempDir& dir, const std::string& grid) {
  return dir.write("sweep.yaml", "format: eigenhand-sweep/1\ndesign: " + data + "/designs/sdm4f\ncandidates: 1\nobjects:\n  - " + data +
                                     "/pools/objects/glass.obj\ngrid:\n" + grid + "output: out\n");
}

void expect_sweep_refused(const eigenhand::test::TempDir& dir, const std::string& spec, const std::string& message) {
  const CommandRun r = run("sweep -q --no-plots --no-search --threads 1 " + spec);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << "expected '" << message << "' in: " << r.output;
  EXPECT_FALSE(fs::exists(dir.file("out"))) << "written despite the refusal";
}

}  // namespace

TEST(SweepGrid, UnknownParametersAndValuesOutsideTheDesignsRangeAreRefusedAtTheirLine) {
  const eigenhand::test::TempDir dir;
  std::string spec = sweep_spec(dir, "  torque_ratoi: [0.4]\n");
  expect_sweep_refused(dir, spec,
                       spec + ":7: grid: torque_ratoi: design 'sdm4f' has no parameter 'torque_ratoi' (its parameters: ");
  // sdm4f declares torque_ratio in [0.2, 1.0] and stiffness_ratio in [0.1, 1.0].
  spec = sweep_spec(dir, "  torque_ratio:\n    - 0.4\n    - 1.5\n");
  expect_sweep_refused(dir, spec,
                       spec + ":9: grid: torque_ratio: value 1.5 lies outside the design's range [0.2, 1] for it (keep the "
                              "grid within it, or widen min/max in ");
  spec = sweep_spec(dir, "  stiffness_ratio: {from: 0.5, to: 1.3, step: 0.4}\n");
  expect_sweep_refused(dir, spec, spec + ":7: grid: stiffness_ratio: value 1.3 lies outside the design's range [0.1, 1]");
}
