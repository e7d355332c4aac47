// The binary with hands and objects as their users bring them: package://
// meshes found through --package-path and ROS_PACKAGE_PATH, an object in
// millimetres giving the pool the same object in metres gives, and a spec's
// relative paths meaning the same from any working folder.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "tests/support/run_command.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;
namespace fs = std::filesystem;

namespace {

// A one-joint hand whose finger's collision mesh is package://hand_meshes/finger.obj.
void write_package_hand(const test::TempDir& dir) {
  fs::create_directories(dir.path() / "ws" / "hand_meshes");
  dir.write("ws/hand_meshes/finger.obj",
            "v 0 -0.005 -0.005\nv 0.04 -0.005 -0.005\nv 0 0.005 -0.005\nv 0 -0.005 0.005\n"
            "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  fs::create_directories(dir.path() / "hand");
  dir.write("hand/hand.urdf",
            "<robot name=\"h\">\n"
            "<link name=\"palm\"><collision><geometry><box size=\"0.02 0.02 0.02\"/></geometry></collision></link>\n"
            "<link name=\"finger\"><collision><geometry><mesh filename=\"package://hand_meshes/finger.obj\"/></geometry>"
            "</collision></link>\n"
            "<joint name=\"j\" type=\"revolute\"><parent link=\"palm\"/><child link=\"finger\"/><origin xyz=\"0 0 0.02\"/>"
            "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n</robot>\n");
  dir.write("hand/hand.yaml",
            "format: eigenhand-design/1\nname: h\nurdf: hand.urdf\nsprings:\n  j: {stiffness: 0.01, rest: 0}\n");
}

// An octagonal prism 40 mm across and 80 mm tall whose vertices are whole
// millimetres: written in mm ("20") and in m ("0.02"), both read to the
// same single-precision metres.
std::string prism_obj(bool millimetres) {
  const int ring[8][2] = {{20, 0}, {14, 14}, {0, 20}, {-14, 14}, {-20, 0}, {-14, -14}, {0, -20}, {14, -14}};
  auto coord = [&](int mm) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", mm / 1000.0);
    return millimetres ? std::to_string(mm) : std::string(buf);
  };
  std::string t;
  for (int z : {-40, 40})
    for (const auto& p : ring) t += "v " + coord(p[0]) + " " + coord(p[1]) + " " + coord(z) + "\n";
  t += "v 0 0 " + coord(-40) + "\nv 0 0 " + coord(40) + "\n";
  for (int i = 0; i < 8; ++i) {
    const int j = (i + 1) % 8;  // 1-based below; outward normals
    auto f = [&](int a, int b, int c) { t += "f " + std::to_string(a + 1) + " " + std::to_string(b + 1) + " " + std::to_string(c + 1) + "\n"; };
    f(i, j, 8 + j);
    f(i, 8 + j, 8 + i);
    f(17, 8 + i, 8 + j);
    f(16, j, i);
  }
  return t;
}

// A pool without its header comment (which names the command that made it, paths included).
std::string pool_body(const std::string& path) {
  const std::string t = test::read_text(path);
  const auto at = t.find("\nformat:");
  return at == std::string::npos ? "" : t.substr(at + 1);
}

// The shipped gripper with each distal joint coupled to the middle one
// (q3 = 0.8 q2 + 0.05): 4 dofs. The distal springs go (mimic joints take
// none) and their stiffnesses become fixed (a free parameter nothing uses
// is refused).
std::string write_mimic_gripper(const test::TempDir& dir) {
  const std::string src = std::string(EIGENHAND_DATA_DIR) + "/designs/gripper2f/";
  std::string urdf = test::read_text(src + "gripper2f.urdf");
  for (const auto& [joint, master] : {std::pair<std::string, std::string>{"left_3", "left_2"}, {"right_3", "right_2"}}) {
    const auto at = urdf.find("</joint>", urdf.find("<joint name=\"" + joint + "\""));
    urdf.insert(at, "<mimic joint=\"" + master + "\" multiplier=\"0.8\" offset=\"0.05\"/>\n  ");
  }
  fs::create_directories(dir.path() / "mimic");
  dir.write("mimic/gripper2f.urdf", urdf);
  std::string y = test::read_text(src + "gripper2f.yaml");
  for (const std::string side : {"left", "right"}) {
    y = test::replace_once(y, "  " + side + "_3: {stiffness: k_" + side + "_3, rest: 0}\n", "");
    y = test::replace_once(y, "k_" + side + "_3: {value: 0.001, free: true", "k_" + side + "_3: {value: 0.001, free: false");
  }
  dir.write("mimic/coupled.yaml", y);
  return (dir.path() / "mimic").string();
}

}  // namespace

TEST(UserHandsCli, AHandWithMimicJointsClosesAnalyzesAndExports) {
  test::TempDir dir;
  const std::string design = write_mimic_gripper(dir), pool = dir.file("pool.yaml");
  auto r = test::run("candidates --design " + design + " --object " + std::string(EIGENHAND_DATA_DIR) +
                     "/pools/objects/cylinder.obj -n 6 -q -o " + pool);
  ASSERT_EQ(r.code, 0) << r.output;
  // The unused fixed stiffnesses: warnings at their lines.
  EXPECT_NE(r.output.find("coupled.yaml:28: parameters: fixed parameter 'k_left_3' is used by nothing (drop it)"),
            std::string::npos)
      << r.output;
  const std::string text = test::read_text(pool);
  // The pool lists the 4 dofs, masters only.
  EXPECT_NE(text.find("joints: {left_1: "), std::string::npos) << text;
  EXPECT_EQ(text.find("left_3:"), std::string::npos) << text;
  r = test::run("analyze -q --design " + design + " --pool " + pool);
  EXPECT_EQ(r.code, 0) << r.output;
  // A pool that lists a mimic joint is refused at its line.
  const std::string bad = dir.write("bad.yaml", test::replace_once(text, "joints: {left_1: ", "joints: {left_3: 0.1, left_1: "));
  r = test::run("analyze -q --design " + design + " --pool " + bad);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(bad + ":" + std::to_string(test::line_of(test::read_text(bad), "left_3: 0.1")) +
                          ": grasps[0].joints.left_3: joint 'left_3' mimics 'left_2': a pool lists dofs only (drop it; its "
                          "value follows its master's)"),
            std::string::npos)
      << r.output;
  r = test::run("export mjcf --design " + design + " -o " + dir.file("g.xml"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(test::read_text(dir.file("g.xml")).find("<joint joint1=\"left_3\" joint2=\"left_2\" polycoef=\"0.05 0.8 0 0 0\"/>"),
            std::string::npos);
}

TEST(UserHandsCli, PackageMeshesResolveThroughTheFlagAndRosPackagePath) {
  test::TempDir dir;
  write_package_hand(dir);
  const std::string design = (dir.path() / "hand").string(), ws = (dir.path() / "ws").string();
  const std::string out = dir.file("h.xml");
  // Unresolved: exit 2, the URI, the folders searched and the fix; nothing written.
  auto r = test::run_shell("env -u ROS_PACKAGE_PATH " + std::string(eigenhand::test::eigenhand_binary()) + " export mjcf --design " + design +
                           " -o " + out + " 2>&1");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("hand.urdf: link 'finger' <collision>: mesh 'package://hand_meshes/finger.obj': package "
                          "'hand_meshes' not found (searched: no folders); give --package-path DIR"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
  // --package-path DIR (DIR holds the package folder).
  r = test::run_shell("env -u ROS_PACKAGE_PATH " + std::string(eigenhand::test::eigenhand_binary()) + " export mjcf --design " + design +
                      " --package-path " + ws + " -o " + out + " 2>&1");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out));
  fs::remove(out);
  // ROS_PACKAGE_PATH, colon-separated, a missing folder first.
  r = test::run_shell("ROS_PACKAGE_PATH=" + dir.file("nowhere") + ":" + ws + " " + std::string(eigenhand::test::eigenhand_binary()) +
                      " export mjcf --design " + design + " -o " + out + " 2>&1");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out));
}

TEST(UserHandsCli, AnObjectInMillimetresGivesThePoolTheSameObjectInMetresGives) {
  test::TempDir dir;
  fs::create_directories(dir.path() / "mm");
  fs::create_directories(dir.path() / "m");
  const std::string mm = dir.write("mm/prism.obj", prism_obj(true)), m = dir.write("m/prism.obj", prism_obj(false));
  const std::string a = dir.file("a.yaml"), b = dir.file("b.yaml"), c = dir.file("c.yaml");
  auto r = test::run("candidates --object " + m + " -n 4 -q -o " + a);
  ASSERT_EQ(r.code, 0) << r.output;
  r = test::run("candidates --object " + mm + " --mesh-units mm -n 4 -q -o " + b);
  ASSERT_EQ(r.code, 0) << r.output;
  r = test::run("candidates --object " + mm + " --mesh-scale 0.001 -n 4 -q -o " + c);
  ASSERT_EQ(r.code, 0) << r.output;
  ASSERT_FALSE(pool_body(a).empty());
  EXPECT_NE(pool_body(a).find("  - id: prism-0\n"), std::string::npos);  // the hand touched it
  EXPECT_EQ(pool_body(a), pool_body(b));
  EXPECT_EQ(pool_body(a), pool_body(c));
  // The header's command reproduces the run.
  EXPECT_NE(test::read_text(b).find(" --mesh-units mm -o " + b + "\n"), std::string::npos) << test::read_text(b);
  // The two flags exclude each other.
  r = test::run("candidates --object " + mm + " --mesh-units mm --mesh-scale 0.001 -n 4 -q -o " + c);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("excludes"), std::string::npos) << r.output;
}

TEST(UserHandsCli, SpecPathsMeanTheSameFromAnyWorkingFolder) {
  test::TempDir dir;
  // The design folder's one YAML is named after neither the folder nor "design".
  fs::create_directories(dir.path() / "hands");
  fs::copy(std::string(EIGENHAND_DATA_DIR) + "/designs/gripper2f", dir.path() / "hands" / "g", fs::copy_options::recursive);
  fs::rename(dir.path() / "hands" / "g" / "gripper2f.yaml", dir.path() / "hands" / "g" / "hand.yaml");
  fs::create_directories(dir.path() / "sub");
  fs::copy_file(std::string(EIGENHAND_DATA_DIR) + "/pools/gripper2f-basics.yaml", dir.path() / "sub" / "pool.yaml");
  dir.write("sub/opt.yaml", "format: eigenhand-optimize/1\ndesign: ../hands/g\npool: pool.yaml\noutput: out\n");
  const fs::path sub = dir.path() / "sub";
  std::string first;
  for (const auto& [cwd, spec] : {std::pair<std::string, std::string>{sub.string(), "opt.yaml"},
                                  {dir.path().string(), "sub/opt.yaml"},
                                  {"/", (sub / "opt.yaml").string()}}) {
    fs::remove_all(sub / "out");
    const auto r = test::run_in(cwd, "optimize " + spec + " --no-plot");
    ASSERT_EQ(r.code, 0) << "from " << cwd << ": " << r.output;
    ASSERT_TRUE(fs::exists(sub / "out" / "params.yaml")) << "from " << cwd;
    const std::string params = test::read_text((sub / "out" / "params.yaml").string());
    if (first.empty()) first = params;
    EXPECT_EQ(params, first) << "from " << cwd;
  }
  // Two design YAMLs in the folder: the error lists them and names the fix.
  fs::copy_file(dir.path() / "hands" / "g" / "hand.yaml", dir.path() / "hands" / "g" / "other.yaml");
  const auto r = test::run_in(sub.string(), "optimize opt.yaml --no-plot --force");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("folder holds 2 design YAMLs (hand.yaml, other.yaml): name one (--design "), std::string::npos)
      << r.output;
}
