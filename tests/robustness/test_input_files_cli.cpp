// Input files that are well-formed but do not describe what they claim:
// object meshes that are open or inside out, URDFs whose links do not form
// one tree. Each is refused with FILE[:LINE]: what is wrong (the fix), exit
// code 2, nothing written; --allow-open-mesh turns the mesh refusals into
// warnings that say what still holds.
#include <gtest/gtest.h>

#include <filesystem>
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
