// Inputs that crashed, hung or escaped as the wrong exception type under the
// fuzz targets (tests/fuzz, README.md there), loaded through the normal API:
// each must now be an io::InputError with a message that says what is wrong.
// The files are tests/fuzz/regressions/TARGET/*, in the fuzz targets' own
// encoding.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "lib/geometry/mesh.hpp"
#include "lib/io/input_error.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/planner/eigengrasps.hpp"
#include "lib/planner/interactive_planner.hpp"
#include "lib/planner/posture_pca.hpp"
#include "lib/pool/pool.hpp"
#include "lib/sweep/sweep_spec.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;
namespace fs = std::filesystem;

namespace {

const std::string data = EIGENHAND_DATA_DIR;
const fs::path regressions = fs::path(data) / "tests/fuzz/regressions";

// The reason of the io::InputError `f` throws ("" if it throws none).
template <class F>
std::string input_error_of(F f) {
  try {
    f();
  } catch (const io::InputError& e) {
    return e.reason();
  }
  return "";
}

}  // namespace

TEST(FuzzRegressions, Meshes) {
  // file -> what the error must say (the start of it), or "" for a file that
  // loads (before the fixes: an abort in assimp's Triangulate step, assimp's
  // PLY header parser never returning, a 28-48 GB allocation for an OFF
  // header's counts, a SEGV in assimp's PLY importer). The PLY inputs are now
  // read by eigenhand's own reader (lib/geometry/ply_reader.cpp), which
  // refuses what assimp let through.
  const std::map<std::string, std::string> expected = {
      {"off-truncated-face-triangulate-abort", "cannot read mesh: "},
      {"off-huge-vertex-count-oom", "cannot read mesh: OFF header declares 3000000001 elements, more than the file can hold"},
      {"off-digits-glued-to-keyword-oom", "cannot read mesh: OFF header declares 22222222222222222222... elements"},
      // Four triangles, but the fourth vertex's x is "0\0)\0\0..." (assimp read 0).
      {"ply-faces-triangulate-abort", "vertex 3: x '0\\x00)\\x00\\x00"},
      {"ply-header-without-end-header-hang",
       "unknown header keyword '3' (format, comment, obj_info, element, property, end_header)"},
      {"ply-signature-no-end-header-hang", "ply: the first line must be 'ply', got 'ply\\xe5'"},
      {"ply-assimp-segv", "property: expected 'property TYPE NAME' or 'property list COUNTTYPE ITEMTYPE NAME', got 'property floatply'"},
  };
  test::TempDir dir;
  int seen = 0;
  // As the targets read them (fuzz_mesh.cpp): for fuzz_mesh the first byte
  // picks the extension; fuzz_ply and fuzz_obj take the whole file.
  const std::map<std::string, std::pair<const char*, const char*>> extensions = {
      {"mesh", {".off", ".stl"}}, {"ply", {".ply", nullptr}}, {"obj", {".obj", nullptr}}};
  for (const auto& [target, ext] : extensions) {
    if (!fs::exists(regressions / target)) continue;
    for (const auto& e : fs::directory_iterator(regressions / target)) {
      const std::string name = e.path().filename().string();
      const std::string bytes = test::read_text(e.path().string());
      ASSERT_FALSE(bytes.empty()) << name;
      const std::string file = ext.second ? dir.write(std::string("mesh") + (bytes[0] % 2 ? ext.second : ext.first), bytes.substr(1))
                                          : dir.write(std::string("mesh") + ext.first, bytes);
      int triangles = -1;
      const std::string why = input_error_of([&] { triangles = geometry::load_mesh(file).triangle_count(); });
      ASSERT_TRUE(expected.count(name)) << "no expected message for " << name << " (got '" << why << "')";
      if (expected.at(name).empty()) {
        EXPECT_EQ(why, "") << name;
        EXPECT_GT(triangles, 0) << name;
      } else {
        EXPECT_EQ(why.rfind(expected.at(name), 0), 0u) << name << ": got '" << why << "'";
      }
      ++seen;
    }
  }
  EXPECT_EQ(seen, static_cast<int>(expected.size()));
}

TEST(FuzzRegressions, DesignNamesAnUnusableUrdf) {
  // Before: std::filesystem_error ("File name too long") and std::ios_base::failure
  // (urdfdom reading a folder) escaped as internal errors (exit 1).
  test::TempDir dir;
  const std::string yaml = test::read_text(data + "/designs/gripper2f/gripper2f.yaml");
  const std::string long_name(300, 'a');
  const std::string a = dir.write("long.yaml", test::replace_once(yaml, "urdf: gripper2f.urdf", "urdf: " + long_name + ".urdf"));
  EXPECT_NE(input_error_of([&] { model::load_design(a); }).find("cannot open file"), std::string::npos);
  fs::create_directories(dir.path() / "folder.urdf");
  const std::string b = dir.write("folder.yaml", test::replace_once(yaml, "urdf: gripper2f.urdf", "urdf: folder.urdf"));
  EXPECT_NE(input_error_of([&] { model::load_design(b); }).find("folder.urdf: not a regular file"), std::string::npos);
  // A design path too long is a file that cannot be opened, too.
  EXPECT_EQ(input_error_of([&] { model::load_design(dir.file(long_name)); }), "cannot open file");
}

TEST(FuzzRegressions, Urdfs) {
  // URDFs, with the shipped spec naming them: the loader's own structure
  // check refuses them at their line before urdfdom sees them (urdfdom leaked
  // memory on one: tools/ci/lsan.supp; TinyXML overread another, finding 17; the
  // loop urdfdom let through made the walk of the tree recurse until the
  // stack overflowed, finding 18).
  const std::map<std::string, std::string> expected = {
      {"joint-loop-stack-overflow", "gripper2f.urdf:39: joint 'left_2': link 'left_2' is its own parent"},
      {"link-with-two-parents-urdfdom-leak", "gripper2f.urdf:39: joint 'left_2': link 'left_1' is its own parent"},
      {"tinyxml-utf8-step-over-terminator", "gripper2f.urdf:41: not well-formed XML: "},
  };
  test::TempDir dir;
  dir.write("gripper2f.yaml", test::read_text(data + "/designs/gripper2f/gripper2f.yaml"));
  int seen = 0;
  for (const auto& e : fs::directory_iterator(regressions / "urdf")) {
    dir.write("gripper2f.urdf", test::read_text(e.path().string()));
    const std::string why = input_error_of([&] { model::load_design(dir.file("gripper2f.yaml")); });
    const auto it = expected.find(e.path().filename().string());
    const std::string want = it != expected.end() ? it->second : "not a valid URDF (urdfdom could not parse it)";
    EXPECT_NE(why.find(want), std::string::npos) << e.path() << ": got '" << why << "'";
    ++seen;
  }
  EXPECT_GT(seen, 2);
}

// finding 18's other half: a chain deeper than the loader walks (a tree, but 1,001
// joints from the root) is refused, not recursed into.
TEST(FuzzRegressions, UrdfChainsDeeperThanAThousandJoints) {
  std::string urdf = "<?xml version=\"1.0\"?>\n<robot name=\"chain\">\n  <link name=\"l0\"/>\n";
  for (int i = 1; i <= 1001; ++i)
    urdf += "  <link name=\"l" + std::to_string(i) + "\"/>\n  <joint name=\"j" + std::to_string(i) +
            "\" type=\"fixed\"><parent link=\"l" + std::to_string(i - 1) + "\"/><child link=\"l" + std::to_string(i) +
            "\"/></joint>\n";
  urdf += "</robot>\n";
  test::TempDir dir;
  dir.write("gripper2f.yaml", test::read_text(data + "/designs/gripper2f/gripper2f.yaml"));
  dir.write("gripper2f.urdf", urdf);
  const std::string why = input_error_of([&] { model::load_design(dir.file("gripper2f.yaml")); });
  EXPECT_NE(why.find("link 'l1001' lies more than 1000 joints from the root"), std::string::npos) << why;
}

TEST(FuzzRegressions, PoolIsAFolder) {
  test::TempDir dir;
  const model::HandModel m = model::load_design(data + "/designs/gripper2f");
  EXPECT_EQ(input_error_of([&] { pool::load_pool(dir.path().string(), m); }), "is a folder, not a file");
}

// The files of regressions/TARGET, each with what its error must say (the start of the reason).
template <class Load>
void replay(const std::string& target, const std::map<std::string, std::string>& expected, Load load) {
  int seen = 0;
  for (const auto& e : fs::directory_iterator(regressions / target)) {
    const std::string name = e.path().filename().string();
    const std::string why = input_error_of([&] { load(test::read_text(e.path().string())); });
    ASSERT_TRUE(expected.count(name)) << "no expected message for " << name << " (got '" << why << "')";
    if (expected.at(name).empty())
      EXPECT_EQ(why, "") << name;
    else
      EXPECT_EQ(why.rfind(expected.at(name), 0), 0u) << name << ": got '" << why << "'";
    ++seen;
  }
  EXPECT_EQ(seen, static_cast<int>(expected.size()));
}

TEST(FuzzRegressions, SweepSpecs) {
  // Specs that loaded though their search bounds were [max, min] (refused
  // only when the search started, after the grid), or whose object mesh
  // named a folder (an object without a name).
  const std::map<std::string, std::string> expected = {
      {"search-bounds-min-above-max", "search.bounds[1]: expected [min, max] with min < max"},
      {"object-mesh-without-file-name", "objects[0]: mesh '../pools/objects/glas  - ../pools/objects/' names a folder, not a file"},
  };
  test::TempDir dir;
  replay("sweep_spec", expected, [&](const std::string& text) { sweep::load_sweep_spec(dir.write("spec.yaml", text)); });
}

TEST(FuzzRegressions, Eigengrasps) {
  // Amplitude limits of +-1e308 on two eigengrasps sharing a joint with
  // opposite signs: the posture at the limits was NaN (inf - inf), and
  // within_joint_limits took NaN for within.
  const std::map<std::string, std::string> expected = {
      {"amplitude-limits-overflow-nan-posture",
       "eigengrasps[0]: eigengrasp 'a': amplitudes in [min, max] take joint 'left_1' beyond any finite angle"},
  };
  const model::HandModel gripper2f = model::load_design(data + "/designs/gripper2f");
  test::TempDir dir;
  replay("eigengrasps", expected, [&](const std::string& text) { planner::load_eigengrasps(dir.write("eigengrasps.yaml", text), gripper2f); });
}

TEST(FuzzRegressions, PosturesCsv) {
  // Postures that `eigengrasps fit` read and fitted, but whose eigengrasp file
  // (`fit -o`) load_eigengrasps refused: the mean of three postures with
  // f1_1 at its upper limit 1.6 is 1.6000000000000003, an origin outside the
  // limits; three identical postures, whose rounded mean left an ulp of
  // "variance" and a component with min == max. Each file reads; then either
  // the fit refuses it (std::invalid_argument, what it must say) or it fits
  // for every k its data allow and the rendered fit loads back.
  const std::map<std::string, std::string> expected = {
      {"mean-an-ulp-beyond-joint-limit", ""},
      // Now refused when read, at the first posture's line.
      {"identical-postures-rounding-noise-fitted", "are the same: no variance to fit eigengrasps to (record postures that differ)"},
      // A posture value of 1e-320 (subnormal): the fitted origin 3.335e-321
      // was written, and the YAML reader (std::stod) refused it (finding 20).
      {"subnormal-mean-refused-by-yaml", ""},
  };
  const model::HandModel sdm4f = model::load_design(data + "/designs/sdm4f");
  test::TempDir dir;
  int seen = 0;
  for (const auto& e : fs::directory_iterator(regressions / "postures_csv")) {
    const std::string name = e.path().filename().string();
    ASSERT_TRUE(expected.count(name)) << "no expected message for " << name;
    planner::PostureTable t;
    const std::string read_error =
        input_error_of([&] { t = planner::read_postures_csv(dir.write("postures.csv", test::read_text(e.path().string())), sdm4f); });
    if (!read_error.empty()) {
      EXPECT_FALSE(expected.at(name).empty()) << name << ": " << read_error;
      EXPECT_NE(read_error.find(expected.at(name)), std::string::npos) << name << ": " << read_error;
      ++seen;
      continue;
    }
    int fitted = 0;
    std::string refused;
    for (int k = 1; k <= sdm4f.dofs(); ++k) {
      planner::PcaFit f;
      try {
        f = planner::fit_eigengrasps(t.postures, k, sdm4f);
      } catch (const std::invalid_argument& ex) {
        refused = ex.what();
        break;
      }
      EXPECT_TRUE(f.eigengrasps.space.within_joint_limits(f.eigengrasps.space.origin())) << name << ", k " << k;
      const std::string text = planner::render_eigengrasps(f.eigengrasps, sdm4f);
      EXPECT_EQ(input_error_of([&] { planner::load_eigengrasps(dir.write("fitted.yaml", text), sdm4f); }), "") << name << ", k " << k;
      ++fitted;
    }
    if (expected.at(name).empty())
      EXPECT_GE(fitted, 1) << name;
    else
      EXPECT_EQ(fitted == 0 ? refused : "fitted", expected.at(name)) << name;
    ++seen;
  }
  EXPECT_EQ(seen, static_cast<int>(expected.size()));
}

TEST(FuzzRegressions, OperatorStreams) {
  // The interactive planner's stream (plan --interactive --input): a rotation
  // vector with a component of 1e306 overflowed |r|^2 and made a NaN wrist (finding 19).
  const std::map<std::string, std::string> expected = {
      {"huge-rotation-vector-nan-wrist", "rx, ry, rz: a rotation vector of 1e+306 rad; at most 1000"},
  };
  const model::HandModel m = model::load_design(data + "/designs/gripper2f");
  const planner::EigengraspFile eg = planner::load_eigengrasps(data + "/designs/gripper2f", m);
  test::TempDir dir;
  int seen = 0;
  for (const auto& e : fs::directory_iterator(regressions / "operator_stream")) {
    const std::string name = e.path().filename().string();
    ASSERT_TRUE(expected.count(name)) << "no expected message for " << name;
    const std::string why = input_error_of(
        [&] { planner::read_operator_stream(dir.write("stream.csv", test::read_text(e.path().string())), eg.space); });
    EXPECT_EQ(why, expected.at(name)) << name;
    ++seen;
  }
  EXPECT_GT(seen, 0);
}
