// The CLI loads FCL, assimp, Ipopt and CHOLMOD only when a command asks for them
// (cmake/backends.cmake): a command that needs none of them starts without
// those libraries, one that needs one loads its module, and a binary whose
// modules are missing says which and where it looked, with exit code 1 and
// no output file, while the commands that need no module still run.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/support/run_command.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;
namespace fs = std::filesystem;

namespace {

const std::string kShippedData = EIGENHAND_DATA_DIR;
const std::string kBasicsPool = kShippedData + "/pools/gripper2f-basics.yaml";
const std::string kCylinderStl = kShippedData + "/pools/objects/cylinder.stl";

// The shared objects the dynamic loader opened for `args` (glibc's
// LD_DEBUG=files lines "file=NAME [0];  needed by ..." / "... dynamically
// loaded by ..."), as one text to search.
std::string loaded_files(const std::string& args) {
  const test::CommandRun r =
      test::run_shell("LD_DEBUG=files " + std::string(test::eigenhand_binary()) + " " + args + " 2>&1 >/dev/null | grep 'file='");
  return r.output;
}

// Whether `library` (a file name's start) was opened, by name or by path.
bool opened(const std::string& files, const std::string& library) {
  return files.find("file=" + library) != std::string::npos || files.find("/" + library) != std::string::npos;
}

// The shipped gripper with cylinders for finger links: no longer boxes, so
// their distances to an object go through FCL (a box's go through the
// object's own tree).
std::string write_cylinder_fingered_gripper(const test::TempDir& dir) {
  const std::string src = kShippedData + "/designs/gripper2f/";
  fs::create_directories(dir.path() / "cylinders");
  std::string urdf = test::read_text(src + "gripper2f.urdf");
  for (std::size_t at; (at = urdf.find("<box size=\"0.012 0.032 0.02\"/>")) != std::string::npos;)
    urdf.replace(at, 30, "<cylinder radius=\"0.006\" length=\"0.02\"/>");
  dir.write("cylinders/gripper2f.urdf", urdf);
  for (const char* f : {"gripper2f.yaml", "eigengrasps.yaml"}) dir.write(std::string("cylinders/") + f, test::read_text(src + f));
  return (dir.path() / "cylinders").string();
}

const std::string kSimulate = "simulate -q --object " + kShippedData + "/pools/objects/cylinder.obj --candidate 0 -n 4 ";

TEST(BackendModules, ACommandThatNeedsNoneStartsWithoutThem) {
  test::TempDir dir;
  const std::string files = loaded_files("analyze -q --pool " + kBasicsPool + " --csv " + dir.file("a.csv"));
  ASSERT_TRUE(opened(files, "libyaml-cpp")) << "LD_DEBUG gave no file list: " << files;
  for (const char* lib : {"libfcl", "libassimp", "libipopt", "libcholmod", "libeigenhand_fcl", "libeigenhand_assimp", "libeigenhand_ipopt",
                          "libeigenhand_cholmod"})
    EXPECT_FALSE(opened(files, lib)) << lib << " was loaded:\n" << files;
}

TEST(BackendModules, ACommandLoadsTheModuleItNeeds) {
  test::TempDir dir;
  const std::string ipopt = loaded_files("analyze -q --backend ipopt --pool " + kBasicsPool + " --csv " + dir.file("a.csv"));
  EXPECT_TRUE(opened(ipopt, "libeigenhand_ipopt")) << ipopt;
  EXPECT_TRUE(opened(ipopt, "libipopt")) << ipopt;
  EXPECT_FALSE(opened(ipopt, "libfcl")) << ipopt;
  const std::string stl = loaded_files("simulate -q --object " + kCylinderStl + " --json " + dir.file("s.json"));
  EXPECT_TRUE(opened(stl, "libeigenhand_assimp")) << stl;
  EXPECT_TRUE(opened(stl, "libassimp")) << stl;
  EXPECT_FALSE(opened(stl, "libfcl")) << "box links against a mesh need no FCL tree:\n" << stl;
  EXPECT_TRUE(fs::exists(dir.file("s.json")));
  const std::string cholmod = loaded_files("bench optimize --params 120 --param-blocks 40 --kkt sparse_cholmod --backends ipm --threads 1");
  EXPECT_TRUE(opened(cholmod, "libeigenhand_cholmod")) << cholmod;
  EXPECT_TRUE(opened(cholmod, "libcholmod")) << cholmod;
  const std::string cylinders = write_cylinder_fingered_gripper(dir);
  const std::string fcl = loaded_files(kSimulate + "--design " + cylinders + " --json " + dir.file("c.json"));
  EXPECT_TRUE(opened(fcl, "libeigenhand_fcl")) << fcl;
  EXPECT_TRUE(opened(fcl, "libfcl")) << fcl;
  EXPECT_NE(test::read_text(dir.file("c.json")).find("\"outcome\": \"slip\""), std::string::npos);
}

// The binary copied alone into a folder (its data through EIGENHAND_DATA_DIR).
TEST(BackendModules, AMissingModuleIsNamedAndNothingIsWritten) {
  test::TempDir dir;
  const fs::path lonely = dir.path() / "eigenhand";
  fs::copy_file(test::eigenhand_binary(), lonely);
  const std::string run = "EIGENHAND_DATA_DIR=" + kShippedData + " " + lonely.string() + " ";

  test::CommandRun r = test::run_shell(run + "analyze -q --pool " + kBasicsPool + " --csv " + dir.file("plain.csv") + " 2>&1");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir.file("plain.csv")));

  r = test::run_shell(run + "analyze -q --backend ipopt --pool " + kBasicsPool + " --csv " + dir.file("ipopt.csv") + " 2>&1");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("cannot find the Ipopt module libeigenhand_ipopt.so beside eigenhand (" + dir.path().string() +
                          ") or in ../lib/eigenhand"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir.file("ipopt.csv")));

  r = test::run_shell(run + "simulate -q --object " + kCylinderStl + " --json " + dir.file("s.json") + " 2>&1");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("cannot find the assimp module libeigenhand_assimp.so"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.file("s.json")));

  r = test::run_shell(run + kSimulate + "--design " + write_cylinder_fingered_gripper(dir) + " --json " + dir.file("c.json") + " 2>&1");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("cannot find the FCL module libeigenhand_fcl.so"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.file("c.json")));
}

}  // namespace
