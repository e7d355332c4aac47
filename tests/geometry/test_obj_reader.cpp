// The OBJ reader (lib/geometry/obj_reader.hpp), which load_mesh uses instead
// of assimp's (heap corruption on fuzzed input, tests/fuzz/README.md): the
// shipped object files load to exactly the mesh assimp made of them; the OBJ
// forms it takes; and each malformed line is an io::InputError naming the
// file, the line and the field.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "lib/geometry/mesh.hpp"
#include "lib/geometry/obj_reader.hpp"
#include "lib/io/input_error.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;
namespace fs = std::filesystem;

namespace {

const std::string data = EIGENHAND_DATA_DIR;

// The io::InputError `load_mesh(file)` throws ("" if none, and then the mesh in *out).
std::string error_of(const std::string& file, geometry::Mesh* out = nullptr) {
  try {
    geometry::Mesh m = geometry::load_mesh(file);
    if (out) *out = std::move(m);
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ObjReader, ShippedObjFilesLoadAsAssimpLoadsThem) {
  std::vector<std::string> files;
  for (const char* folder : {"pools", "designs"})
    for (const auto& e : fs::recursive_directory_iterator(fs::path(data) / folder))
      if (e.is_regular_file() && e.path().extension() == ".obj") files.push_back(e.path().string());
  ASSERT_GE(files.size(), 8u);  // pools/objects: the thesis' five test objects and three primitives
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    const geometry::Mesh ours = geometry::load_mesh(f);
    const geometry::Mesh theirs = geometry::load_mesh_with_assimp(f);
    ASSERT_EQ(ours.vertex_count(), theirs.vertex_count());
    ASSERT_EQ(ours.triangle_count(), theirs.triangle_count());
    EXPECT_GT(ours.triangle_count(), 100);
    EXPECT_TRUE(ours.triangles == theirs.triangles);
    // Same vertices in the same order, both rounded to float; assimp's
    // fast_atof is one float ulp off now and then (2 coordinates of
    // mug.obj: "4.95714921e-05" read as 4.95714885e-05), the reader rounds
    // correctly (std::from_chars).
    int off_by_one_ulp = 0;
    for (int v = 0; v < ours.vertex_count(); ++v)
      for (int j = 0; j < 3; ++j) {
        const float a = static_cast<float>(ours.vertices(v, j)), b = static_cast<float>(theirs.vertices(v, j));
        ASSERT_EQ(static_cast<double>(a), ours.vertices(v, j)) << "not a float: vertex " << v;
        if (a == b) continue;
        EXPECT_TRUE(std::nextafter(b, a) == a) << "vertex " << v << ": " << a << " vs assimp's " << b;
        ++off_by_one_ulp;
      }
    EXPECT_LE(off_by_one_ulp, 4);
    EXPECT_LT((ours.normals - theirs.normals).cwiseAbs().maxCoeff(), 1e-5);
  }
}

TEST(ObjReader, FacesInEveryCornerFormNegativeIndicesPolygonsAndGroups) {
  const test::TempDir dir;
  // A unit square pyramid: a quad base (fan-split) and four triangles, written
  // with every corner form, negative indices, groups, a continued line,
  // comments, homogeneous and coloured vertices.
  const std::string text =
      "# pyramid\n"
      "mtllib pyramid.mtl\n"
      "o pyramid\n"
      "v 0 0 0\n"
      "v 2 0 0 2\n"              // x y z w: (1, 0, 0)
      "v 1 1 0 0.5 0.5 0.5\n"    // x y z r g b
      "v 0 1 0   # a comment\n"
      "v 0.5 0.5 1\n"
      "vt 0 0\nvt 1 0\nvt 1 1\n"
      "vn 0 0 -1\nvn 0 0 1\n"
      "g base\nusemtl stone\ns off\n"
      "f 1/1/1 4/2/1 3/3/1 2/1/1\n"  // the base, seen from below
      "g sides\n"
      "f 1//2 2//2 5//2\n"
      "f -4/-3 -3/-2 -1/-1\n"         // 2 3 5
      "f 3 4 \\\n 5\n"                // continued
      "f 4/1 1/2 5/3\n"
      "l 1 5\np 5\n";
  const std::string file = dir.write("pyramid.obj", text);
  const geometry::ObjPolygons p = geometry::read_obj(file);
  ASSERT_EQ(p.vertices.size(), 5u);
  EXPECT_EQ(p.vertices[1], Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(p.vertices[2], Eigen::Vector3d(1, 1, 0));
  ASSERT_EQ(p.faces(), 5);
  EXPECT_EQ(p.corners, (std::vector<int>{0, 3, 2, 1, 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4}));
  EXPECT_EQ(p.face_line, (std::vector<int>{17, 19, 20, 21, 23}));

  geometry::Mesh m;
  ASSERT_EQ(error_of(file, &m), "");
  EXPECT_EQ(m.vertex_count(), 5);
  EXPECT_EQ(m.triangle_count(), 6);  // the quad as two triangles
  // Closed and wound outward: the signed volume is the pyramid's, 1/3.
  double volume = 0;
  for (int t = 0; t < m.triangle_count(); ++t) {
    const Eigen::Vector3d a = m.vertices.row(m.triangles(t, 0)), b = m.vertices.row(m.triangles(t, 1)),
                          c = m.vertices.row(m.triangles(t, 2));
    volume += a.dot(b.cross(c)) / 6;
  }
  EXPECT_NEAR(volume, 1.0 / 3, 1e-12);
  // The apex is first used by the second face: vertices are numbered as faces use them.
  EXPECT_EQ(m.vertices.row(4), Eigen::RowVector3d(0.5, 0.5, 1));
}

TEST(ObjReader, CoordinatesAreRoundedToFloatAsAssimpStoresThem) {
  const test::TempDir dir;
  const std::string file = dir.write("t.obj", "v 0.1 0 0\nv 1 0 0\nv 0 1 +0.3\nf 1 2 3\n");
  const geometry::ObjPolygons p = geometry::read_obj(file);
  EXPECT_EQ(p.vertices[0].x(), static_cast<double>(0.1f));
  EXPECT_EQ(p.vertices[2].z(), static_cast<double>(0.3f));
}

TEST(ObjReader, MalformedLinesNameFileLineAndField) {
  const test::TempDir dir;
  const std::string ok = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  struct Case {
    std::string text, message;
  };
  const std::vector<Case> cases = {
      {ok + "f 1 2 x\n", ":4: f: corner 3 'x': vertex index 'x' is not an integer (1-based, or negative from the last)"},
      {ok + "f 1 2 0\n", ":4: f: corner 3 '0': vertex index 0 (indices start at 1; negative ones count back from the last)"},
      {ok + "f 1 2 4\n", ":4: f: vertex index 4 is out of range (the file has 3 vertices)"},
      {ok + "f 1 2 -4\n", ":4: f: corner 3 '-4': vertex index -4 reaches before the first (3 read so far)"},
      {ok + "f 1 2 99999999999999\n", ":4: f: corner 3 '99999999999999': vertex index '99999999999999' is not an integer"},
      {ok + "f 1 2\n", ":4: f: a face needs at least 3 corners, got 2"},
      {ok + "f 1/1 2 3\n", ":4: f: texture index 1 is out of range (the file has 0 texture coordinates)"},
      {ok + "vn 0 0 1\nf 1//2 2//1 3//1\n", ":5: f: normal index 2 is out of range (the file has 1 normals)"},
      {ok + "f 1/ 2 3\n", ":4: f: corner 1 '1/': empty texture index"},
      {ok + "f 1/1/1/1 2 3\n", ":4: f: corner 1 '1/1/1/1': more than v/vt/vn"},
      {"v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n", ":2: v: y 'nan' is not a finite number"},
      {"v 0 0 0\nv 1 0 inf\nv 0 1 0\nf 1 2 3\n", ":2: v: z 'inf' is not a finite number"},
      {"v 0 0 0\nv 1e40 0 0\nv 0 1 0\nf 1 2 3\n", ":2: v: x '1e40' is out of range (beyond single precision)"},
      {"v 0 0 0\nv 1,5 0 0\n", ":2: v: x '1,5' is not a number"},
      {"v 0 0\n", ":1: v: expected x y z, x y z w or x y z r g b, got 2 number(s)"},
      {"v 1 0 0 0\n", ":1: v: w is 0 (homogeneous coordinates x/w, y/w, z/w)"},
      {ok + "vn 0 1\n", ":4: vn: expected a normal (i j k), got 2 number(s)"},
      {ok + "vt 0 x\n", ":4: vt: component 2 'x' is not a number"},
      {ok + "curv 0 1 1 2\n", ":4: curv: free-form curves and surfaces are not supported (export the object as polygons)"},
      {ok + "vertex 0 0 0\n", ":4: unknown statement 'vertex'"},
      {std::string("v 0 0 0\n\x01\xff\n", 11), ":2: unknown statement '\\x01\\xff'"},
      {ok, ": mesh has no triangles"},
      {ok + "f 1 1 2\n", ": mesh has no triangles"},  // collapses to a line
      {ok + "l 1 2 3\n", ": mesh has no triangles"},
  };
  for (const Case& c : cases) {
    const std::string file = dir.write("bad.obj", c.text);
    const std::string e = error_of(file);
    EXPECT_EQ(e.rfind(file + c.message, 0), 0u) << "input:\n" << c.text << "got: " << e;
  }
  EXPECT_EQ(error_of(dir.file("missing.obj")), dir.file("missing.obj") + ": cannot read mesh: no such file");
}

TEST(ObjReader, OtherExtensionsThanObjOffStlPlyAreRefused) {
  // assimp would have guessed the format from the content, its OBJ importer included.
  const test::TempDir dir;
  const std::string file = dir.write("tetra.mesh", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  EXPECT_EQ(error_of(file), file + ": cannot read mesh: unsupported format '.mesh' (eigenhand reads .obj, .off, .stl and .ply)");
  const std::string upper = dir.write("TETRA.OBJ", test::read_text(file));
  geometry::Mesh m;
  EXPECT_EQ(error_of(upper, &m), "");
  EXPECT_EQ(m.triangle_count(), 4);
}
