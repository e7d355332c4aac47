// The mesh loader (lib/geometry/mesh.hpp): the same synthetic mesh written as
// OFF (the library's writer), OBJ, ASCII and binary STL and PLY (tiny writers
// here) loads as the same surface; bad files are io::InputError naming the file.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "lib/geometry/mesh.hpp"
#include "lib/io/input_error.hpp"
#include "tests/geometry/synthetic_meshes.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;

namespace {

// assimp stores coordinates as float: the test mesh is made of floats so that
// every format, text or binary, can represent it exactly.
geometry::Mesh float_mesh() {
  geometry::Mesh m = test::ellipsoid_mesh(0.03, 0.025, 0.02, 2);
  for (int i = 0; i < m.vertex_count(); ++i)
    for (int j = 0; j < 3; ++j) m.vertices(i, j) = static_cast<float>(m.vertices(i, j) + 0.01 * (j + 1));
  geometry::compute_vertex_normals(m);
  return m;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string vertex_text(const geometry::Mesh& m, int v) {
  return num(m.vertices(v, 0)) + " " + num(m.vertices(v, 1)) + " " + num(m.vertices(v, 2));
}

std::string obj_text(const geometry::Mesh& m) {
  std::string s = "# eigenhand test mesh\n";
  for (int v = 0; v < m.vertex_count(); ++v) s += "v " + vertex_text(m, v) + "\n";
  for (int t = 0; t < m.triangle_count(); ++t)
    s += "f " + std::to_string(m.triangles(t, 0) + 1) + " " + std::to_string(m.triangles(t, 1) + 1) + " " +
         std::to_string(m.triangles(t, 2) + 1) + "\n";
  return s;
}

Eigen::Vector3d face_normal(const geometry::Mesh& m, int t) {
  const Eigen::Vector3d a = m.vertices.row(m.triangles(t, 0)), b = m.vertices.row(m.triangles(t, 1)),
                        c = m.vertices.row(m.triangles(t, 2));
  return (b - a).cross(c - a).normalized();
}

std::string stl_ascii_text(const geometry::Mesh& m) {
  std::string s = "solid eigenhand\n";
  for (int t = 0; t < m.triangle_count(); ++t) {
    const Eigen::Vector3d n = face_normal(m, t);
    s += "  facet normal " + num(n.x()) + " " + num(n.y()) + " " + num(n.z()) + "\n    outer loop\n";
    for (int j = 0; j < 3; ++j) s += "      vertex " + vertex_text(m, m.triangles(t, j)) + "\n";
    s += "    endloop\n  endfacet\n";
  }
  return s + "endsolid eigenhand\n";
}

void write_stl_binary(const geometry::Mesh& m, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  const std::string header(80, ' ');
  out.write(header.data(), 80);
  const std::uint32_t count = static_cast<std::uint32_t>(m.triangle_count());
  out.write(reinterpret_cast<const char*>(&count), 4);
  for (int t = 0; t < m.triangle_count(); ++t) {
    const Eigen::Vector3d n = face_normal(m, t);
    float f[12] = {float(n.x()), float(n.y()), float(n.z())};
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) f[3 + 3 * j + k] = static_cast<float>(m.vertices(m.triangles(t, j), k));
    out.write(reinterpret_cast<const char*>(f), sizeof f);
    const std::uint16_t attributes = 0;
    out.write(reinterpret_cast<const char*>(&attributes), 2);
  }
}

std::string ply_text(const geometry::Mesh& m) {
  std::string s = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(m.vertex_count()) +
                  "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                  std::to_string(m.triangle_count()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  for (int v = 0; v < m.vertex_count(); ++v) s += vertex_text(m, v) + "\n";
  for (int t = 0; t < m.triangle_count(); ++t)
    s += "3 " + std::to_string(m.triangles(t, 0)) + " " + std::to_string(m.triangles(t, 1)) + " " +
         std::to_string(m.triangles(t, 2)) + "\n";
  return s;
}

// The surface independent of vertex numbering: each triangle as its three
// positions, rotated (not reflected: the winding is kept) to start at the
// smallest, then sorted.
using Position = std::array<double, 3>;
std::vector<std::array<Position, 3>> canonical(const geometry::Mesh& m) {
  std::vector<std::array<Position, 3>> out;
  for (int t = 0; t < m.triangle_count(); ++t) {
    std::array<Position, 3> tri;
    for (int j = 0; j < 3; ++j) tri[j] = {m.vertices(m.triangles(t, j), 0), m.vertices(m.triangles(t, j), 1), m.vertices(m.triangles(t, j), 2)};
    std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
    out.push_back(tri);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::map<Position, Eigen::Vector3d> normals_by_position(const geometry::Mesh& m) {
  std::map<Position, Eigen::Vector3d> out;
  for (int v = 0; v < m.vertex_count(); ++v) out[{m.vertices(v, 0), m.vertices(v, 1), m.vertices(v, 2)}] = m.normals.row(v);
  return out;
}

void expect_input_error(const std::string& path, const std::string& needle) {
  try {
    geometry::load_mesh(path);
    ADD_FAILURE() << "accepted " << path;
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 0);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(e.reason().find(needle), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(MeshIo, EveryFormatLoadsTheSameSurface) {
  const test::TempDir dir;
  const geometry::Mesh m = float_mesh();
  geometry::write_off(m, dir.file("m.off"));
  dir.write("m.obj", obj_text(m));
  dir.write("m.stl", stl_ascii_text(m));
  write_stl_binary(m, dir.file("m-binary.stl"));
  dir.write("m.ply", ply_text(m));
  const auto expected = canonical(m);
  const auto expected_normals = normals_by_position(m);
  for (const char* name : {"m.off", "m.obj", "m.stl", "m-binary.stl", "m.ply"}) {
    SCOPED_TRACE(name);
    const geometry::Mesh loaded = geometry::load_mesh(dir.file(name));
    EXPECT_EQ(loaded.file, dir.file(name));
    // STL repeats each vertex per face: the weld must bring the count back.
    EXPECT_EQ(loaded.vertex_count(), m.vertex_count());
    EXPECT_EQ(loaded.triangle_count(), m.triangle_count());
    EXPECT_EQ(canonical(loaded), expected);  // bit for bit, winding included
    for (const auto& [p, n] : normals_by_position(loaded)) EXPECT_LT((n - expected_normals.at(p)).norm(), 1e-12);
  }
}

TEST(MeshIo, OffRoundTripKeepsFloatPrecision) {
  // Arbitrary doubles come back rounded to float (assimp's ai_real), 6e-8 relative at most.
  const test::TempDir dir;
  const geometry::Mesh m = test::ellipsoid_mesh(0.031, 0.027, 0.019, 2);
  geometry::write_off(m, dir.file("m.off"));
  const geometry::Mesh back = geometry::load_mesh(dir.file("m.off"));
  ASSERT_EQ(back.vertex_count(), m.vertex_count());
  EXPECT_EQ(back.triangles, m.triangles);  // OFF keeps the numbering
  EXPECT_LT((back.vertices - m.vertices).cwiseAbs().maxCoeff(), 0.031 * 6e-8);
}

TEST(MeshIo, VertexNormalsAreAreaWeighted) {
  // Two triangles sharing vertex 0: one in z = 0 with area 2, one in x = 0 with area 0.5.
  Eigen::MatrixX3d v(5, 3);
  v << 0, 0, 0, 2, 0, 0, 0, 2, 0, 0, 1, 0, 0, 0, 1;
  Eigen::MatrixX3i t(2, 3);
  t << 0, 1, 2, 0, 3, 4;
  const geometry::Mesh m = geometry::make_mesh(v, t);
  EXPECT_LT((m.normals.row(0).transpose() - Eigen::Vector3d(0.5, 0, 2).normalized()).norm(), 1e-15);
  EXPECT_LT((m.normals.row(1).transpose() - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  EXPECT_DOUBLE_EQ(geometry::triangle_area(m, 0), 2.0);
  EXPECT_THROW(geometry::make_mesh(v, (Eigen::MatrixX3i(1, 3) << 0, 1, 5).finished()), std::invalid_argument);
}

TEST(MeshIo, BadFilesAreInputErrorsNamingTheFile) {
  const test::TempDir dir;
  expect_input_error(dir.file("missing.off"), "no such file");
  expect_input_error(dir.write("garbage.off", "this is not a mesh\n"), "cannot read mesh");
  expect_input_error(dir.write("empty.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), "");
  expect_input_error(dir.write("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n"), "");
  expect_input_error(dir.write("empty.stl", ""), "");
  expect_input_error(dir.write("mesh.xyz", "0 0 0\n"), "");
  // A folder is not a file.
  expect_input_error(dir.path().string(), "not a regular file");
}
