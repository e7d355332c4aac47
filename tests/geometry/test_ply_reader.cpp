// The PLY reader (lib/geometry/ply_reader.hpp), which load_mesh uses instead
// of assimp's (a SEGV on fuzzed input, tests/fuzz/README.md): the shipped PLY
// files load to exactly the mesh assimp made of them; ASCII, binary little-
// and big-endian files (written here byte by byte) of a tetrahedron and a
// cube of quads; every scalar type; extra elements and properties skipped;
// and each malformed header line or record is an io::InputError naming the
// file, the line (0 in a binary body, with the record named instead) and the
// field.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "lib/geometry/mesh.hpp"
#include "lib/geometry/ply_reader.hpp"
#include "lib/io/input_error.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;
namespace fs = std::filesystem;

namespace {

// (Names unlike the other test_geometry files': the tests are unity-built.)
// The io::InputError `load_mesh(file)` throws ("" if none, and then the mesh in *out).
std::string ply_load_error(const std::string& file, geometry::Mesh* out = nullptr) {
  try {
    geometry::Mesh m = geometry::load_mesh(file);
    if (out) *out = std::move(m);
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}

// Bytes from hex digits ("0000803f" -> 00 00 80 3f); spaces are ignored.
std::string from_hex(const std::string& hex) {
  std::string out, digits;
  for (const char c : hex)
    if (c != ' ') digits += c;
  for (std::size_t i = 0; i + 1 < digits.size(); i += 2) out += static_cast<char>(std::stoi(digits.substr(i, 2), nullptr, 16));
  return out;
}

// Binary values in a given byte order.
class Bytes {
 public:
  explicit Bytes(bool big_endian) : big_(big_endian) {}
  template <class T>
  Bytes& put(T v) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof v);
    if (big_) std::reverse(b, b + sizeof b);
    s_.append(reinterpret_cast<const char*>(b), sizeof b);
    return *this;
  }
  const std::string& str() const { return s_; }

 private:
  bool big_;
  std::string s_;
};

double signed_volume(const geometry::Mesh& m) {
  double volume = 0;
  for (int t = 0; t < m.triangle_count(); ++t) {
    const Eigen::Vector3d a = m.vertices.row(m.triangles(t, 0)), b = m.vertices.row(m.triangles(t, 1)),
                          c = m.vertices.row(m.triangles(t, 2));
    volume += a.dot(b.cross(c)) / 6;
  }
  return volume;
}

// The same vertices (bit for bit) and triangles as assimp's importer gives.
void expect_same_as_assimp(const std::string& file) {
  SCOPED_TRACE(file);
  const geometry::Mesh ours = geometry::load_mesh(file);
  const geometry::Mesh theirs = geometry::load_mesh_with_assimp(file);
  ASSERT_EQ(ours.vertex_count(), theirs.vertex_count());
  ASSERT_EQ(ours.triangle_count(), theirs.triangle_count());
  EXPECT_TRUE(ours.triangles == theirs.triangles);
  EXPECT_TRUE(ours.vertices == theirs.vertices) << "max difference " << (ours.vertices - theirs.vertices).cwiseAbs().maxCoeff();
  EXPECT_LT((ours.normals - theirs.normals).cwiseAbs().maxCoeff(), 1e-12);
}

const std::vector<Eigen::Vector3d> cube_vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                                    {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
const std::vector<std::vector<int>> cube_quads = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                                  {2, 3, 7, 6}, {0, 4, 7, 3}, {1, 2, 6, 5}};  // outward

// A unit cube of six quads with extra properties and elements around what is
// read: a `tag` element (a list of floats, a scalar) before the vertices, a
// normal component and a colour between the coordinates, face flags and a
// list of weights beside the indices, an `edge` element after.
std::string cube_header(const char* format) {
  return std::string("ply\nformat ") + format +
         " 1.0\ncomment a cube of quads\nobj_info made by hand\n"
         "element tag 2\nproperty list uchar float diffuse\nproperty int shininess\n"
         "element vertex 8\nproperty double nx\nproperty float x\nproperty uchar red\nproperty float y\nproperty float z\n"
         "element face 6\nproperty uchar flags\nproperty list uchar int vertex_indices\nproperty list int float weights\n"
         "element edge 2\nproperty int vertex1\nproperty int vertex2\nproperty list ushort short marks\n"
         "end_header\n";
}

std::string cube_binary(bool big_endian) {
  Bytes b(big_endian);
  for (int m = 0; m < 2; ++m) {
    b.put<std::uint8_t>(3).put(0.5f).put(0.25f).put(1.0f);
    b.put<std::int32_t>(10 * m);
  }
  for (const Eigen::Vector3d& v : cube_vertices) {
    b.put(-1.0).put(static_cast<float>(v.x())).put<std::uint8_t>(200).put(static_cast<float>(v.y())).put(static_cast<float>(v.z()));
  }
  for (const std::vector<int>& q : cube_quads) {
    b.put<std::uint8_t>(7).put<std::uint8_t>(4);
    for (const int i : q) b.put<std::int32_t>(i);
    b.put<std::int32_t>(8);
    for (int k = 0; k < 8; ++k) b.put(0.125f * static_cast<float>(k));
  }
  for (int e = 0; e < 2; ++e) b.put<std::int32_t>(e).put<std::int32_t>(e + 1).put<std::uint16_t>(2).put<std::int16_t>(-1).put<std::int16_t>(300);
  return cube_header(big_endian ? "binary_big_endian" : "binary_little_endian") + b.str();
}

std::string cube_ascii() {
  std::string s = cube_header("ascii") + "3 0.5 0.25 1 0\n3 0.5 0.25 1 10\n";
  for (const Eigen::Vector3d& v : cube_vertices)
    s += "-1 " + std::to_string(static_cast<int>(v.x())) + " 200 " + std::to_string(static_cast<int>(v.y())) + " " +
         std::to_string(static_cast<int>(v.z())) + "\n";
  for (const std::vector<int>& q : cube_quads) {
    s += "7 4";
    for (const int i : q) s += " " + std::to_string(i);
    s += " 8 0 0.125 0.25 0.375 0.5 0.625 0.75 0.875\n";
  }
  return s + "0 1 2 -1 300\n1 2 2 -1 300\n";
}

void expect_cube(const std::string& file) {
  SCOPED_TRACE(file);
  const geometry::PlyPolygons p = geometry::read_ply(file);
  ASSERT_EQ(p.vertices, cube_vertices);
  ASSERT_EQ(p.faces(), 6);
  for (int f = 0; f < 6; ++f)
    EXPECT_EQ(std::vector<int>(p.corners.begin() + static_cast<std::ptrdiff_t>(p.face_start[static_cast<std::size_t>(f)]),
                               p.corners.begin() + static_cast<std::ptrdiff_t>(p.face_start[static_cast<std::size_t>(f) + 1])),
              cube_quads[static_cast<std::size_t>(f)]);
  geometry::Mesh m;
  ASSERT_EQ(ply_load_error(file, &m), "");
  EXPECT_EQ(m.vertex_count(), 8);
  ASSERT_EQ(m.triangle_count(), 12);  // each quad as two triangles
  EXPECT_EQ(m.triangles.row(0), Eigen::RowVector3i(0, 3, 2));  // the fan from the first corner
  EXPECT_EQ(m.triangles.row(1), Eigen::RowVector3i(0, 2, 1));
  EXPECT_NEAR(signed_volume(m), 1.0, 1e-12);  // closed and wound outward
}

// A tetrahedron with the given header lines for the vertex and face elements
// and the records (ASCII) or bytes (binary) after the header.
const char* const tetra_ascii_body = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

}  // namespace

TEST(PlyReader, ShippedPlyFilesLoadAsAssimpLoadsThem) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(fs::path(EIGENHAND_DATA_DIR) / "pools/objects"))
    if (e.path().extension() == ".ply") files.push_back(e.path().string());
  for (const auto& e : fs::recursive_directory_iterator(fs::path(EIGENHAND_DATA_DIR) / "tests"))
    if (e.is_regular_file() && e.path().extension() == ".ply") files.push_back(e.path().string());
  ASSERT_GE(files.size(), 3u);  // pools/objects/cylinder.ply, tests/fuzz/seeds/ply/*
  int triangles = 0;
  for (const std::string& f : files) {
    expect_same_as_assimp(f);
    triangles += geometry::load_mesh(f).triangle_count();
  }
  EXPECT_GT(triangles, 1920);
}

TEST(PlyReader, AsciiTetrahedron) {
  const test::TempDir dir;
  const std::string file = dir.write("tetra.ply",
                                     "ply\nformat ascii 1.0\ncomment units: metres\nelement vertex 4\nproperty float x\nproperty float y\n"
                                     "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n" +
                                         std::string(tetra_ascii_body));
  const geometry::PlyPolygons p = geometry::read_ply(file);
  ASSERT_EQ(p.vertices.size(), 4u);
  EXPECT_EQ(p.vertices[1], Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(p.corners, (std::vector<int>{0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3}));
  EXPECT_EQ(p.face_start, (std::vector<std::size_t>{0, 3, 6, 9, 12}));
  geometry::Mesh m;
  ASSERT_EQ(ply_load_error(file, &m), "");
  EXPECT_EQ(m.triangle_count(), 4);
  EXPECT_NEAR(signed_volume(m), 1.0 / 6, 1e-12);
  expect_same_as_assimp(file);
}

TEST(PlyReader, BinaryTetrahedronFromKnownBytes) {
  // float 1 is 3f800000, int 2 is 00000002 (big-endian); the reader must swap
  // exactly the big-endian file on this (little-endian) machine.
  const std::string header = "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                             "element face 4\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string le = from_hex(
      "00000000 00000000 00000000  0000803f 00000000 00000000  00000000 0000803f 00000000  00000000 00000000 0000803f"
      "03 00000000 02000000 01000000  03 00000000 01000000 03000000  03 00000000 03000000 02000000  03 01000000 02000000 03000000");
  const std::string be = from_hex(
      "00000000 00000000 00000000  3f800000 00000000 00000000  00000000 3f800000 00000000  00000000 00000000 3f800000"
      "03 00000000 00000002 00000001  03 00000000 00000001 00000003  03 00000000 00000003 00000002  03 00000001 00000002 00000003");
  ASSERT_EQ(le.size(), 4u * 12 + 4 * 13);
  const test::TempDir dir;
  const std::string ascii = dir.write("a.ply", "ply\nformat ascii 1.0\n" + header + tetra_ascii_body);
  const std::string little = dir.write("le.ply", "ply\nformat binary_little_endian 1.0\n" + header + le);
  const std::string big = dir.write("be.ply", "ply\nformat binary_big_endian 1.0\n" + header + be);
  const geometry::PlyPolygons a = geometry::read_ply(ascii);
  for (const std::string& f : {little, big}) {
    SCOPED_TRACE(f);
    const geometry::PlyPolygons p = geometry::read_ply(f);
    EXPECT_EQ(p.vertices, a.vertices);
    EXPECT_EQ(p.corners, a.corners);
    EXPECT_EQ(p.face_start, a.face_start);
    expect_same_as_assimp(f);
  }
  // The test's own writer agrees with the known bytes.
  EXPECT_EQ(Bytes(true).put(1.0f).put<std::int32_t>(2).str(), from_hex("3f800000 00000002"));
  EXPECT_EQ(Bytes(false).put(1.0f).put<std::int32_t>(2).str(), from_hex("0000803f 02000000"));
}

TEST(PlyReader, CubeOfQuadsWithExtraElementsAndPropertiesInEveryFormat) {
  const test::TempDir dir;
  expect_cube(dir.write("ascii.ply", cube_ascii()));
  expect_cube(dir.write("le.ply", cube_binary(false)));
  expect_cube(dir.write("be.ply", cube_binary(true)));
  // Not compared with assimp, which misreads an element before the vertices:
  // assimp 5.2.5 took the tag records of the ASCII file for vertices (7
  // vertices, 6 triangles), refused the binary ones (face index out of
  // range), and on the int-counted weights list asked for 32 GB, which ASan's
  // allocator refuses. tests/fuzz/seeds/ply/cube-quads*.ply are this cube with
  // the extra element last and uchar-counted weights, which assimp reads: the
  // shipped-file test compares those.
}

TEST(PlyReader, QuadIsSplitIntoTwoTriangles) {
  const test::TempDir dir;
  const std::string file = dir.write("quad.ply",
                                     "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                                     "element face 1\nproperty list uchar uint vertex_index\nend_header\n"
                                     "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  geometry::Mesh m;
  ASSERT_EQ(ply_load_error(file, &m), "");
  ASSERT_EQ(m.triangle_count(), 2);
  EXPECT_EQ(m.triangles.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(m.triangles.row(1), Eigen::RowVector3i(0, 2, 3));
  expect_same_as_assimp(file);
}

TEST(PlyReader, EveryIndexAndCoordinateType) {
  // Index lists of every integer type and count type, in ASCII and both byte
  // orders; coordinates of every scalar type (char to double).
  struct Case {
    const char *count_type, *index_type;
  };
  const std::vector<Case> cases = {{"uchar", "int"},    {"uchar", "uint"},   {"uchar", "short"},   {"uchar", "ushort"},
                                   {"uint8", "uchar"},  {"char", "char"},    {"int", "int32"},     {"uint", "uint32"},
                                   {"short", "int16"},  {"ushort", "uint16"}, {"int8", "int8"},     {"uint16", "uint8"}};
  const char* const coordinate_types[][3] = {{"char", "uchar", "short"}, {"ushort", "int", "uint"}, {"float", "double", "int8"},
                                             {"uint8", "int16", "uint16"}, {"int32", "uint32", "float32"}, {"float64", "float", "double"}};
  const test::TempDir dir;
  int n = 0;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const char* const* ct = coordinate_types[c % 6];
    const std::string header = "element vertex 4\nproperty " + std::string(ct[0]) + " x\nproperty " + ct[1] + " y\nproperty " + ct[2] +
                               " z\nelement face 4\nproperty list " + cases[c].count_type + " " + cases[c].index_type +
                               " vertex_indices\nend_header\n";
    for (const int format : {0, 1, 2}) {
      SCOPED_TRACE(header + std::to_string(format));
      std::string body;
      if (format == 0) {
        body = tetra_ascii_body;
      } else {
        Bytes b(format == 2);
        const auto put = [&b](const std::string& type, int v) {
          if (type == "char" || type == "int8") b.put(static_cast<std::int8_t>(v));
          else if (type == "uchar" || type == "uint8") b.put(static_cast<std::uint8_t>(v));
          else if (type == "short" || type == "int16") b.put(static_cast<std::int16_t>(v));
          else if (type == "ushort" || type == "uint16") b.put(static_cast<std::uint16_t>(v));
          else if (type == "int" || type == "int32") b.put(static_cast<std::int32_t>(v));
          else if (type == "uint" || type == "uint32") b.put(static_cast<std::uint32_t>(v));
          else if (type == "float" || type == "float32") b.put(static_cast<float>(v));
          else b.put(static_cast<double>(v));
        };
        const int vertices[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
        for (const auto& v : vertices)
          for (int k = 0; k < 3; ++k) put(ct[k], v[k]);
        for (const auto& f : faces) {
          put(cases[c].count_type, 3);
          for (const int i : f) put(cases[c].index_type, i);
        }
        body = b.str();
      }
      static const char* const formats[] = {"ascii", "binary_little_endian", "binary_big_endian"};
      const std::string file = dir.write("t" + std::to_string(n++) + ".ply", "ply\nformat " + std::string(formats[format]) + " 1.0\n" + header + body);
      const geometry::PlyPolygons p = geometry::read_ply(file);
      EXPECT_EQ(p.vertices, (std::vector<Eigen::Vector3d>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}));
      EXPECT_EQ(p.corners, (std::vector<int>{0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3}));
    }
  }
}

TEST(PlyReader, CrlfHeaderAndBody) {
  const test::TempDir dir;
  const std::string header = "ply\r\nformat ascii 1.0\r\nelement vertex 4\r\nproperty float x\r\nproperty float y\r\nproperty float z\r\n"
                             "element face 4\r\nproperty list uchar int vertex_indices\r\nend_header\r\n";
  std::string body;
  for (const char c : std::string(tetra_ascii_body)) body += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const std::string ascii = dir.write("crlf.ply", header + body);
  EXPECT_EQ(geometry::read_ply(ascii).corners.size(), 12u);
  // Binary after a CRLF header: the data starts after end_header's \n.
  std::string binary = header;
  binary.replace(binary.find("ascii"), 5, "binary_little_endian");
  Bytes b(false);
  for (const float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f}) b.put(v);
  for (const auto& f : {std::array{0, 2, 1}, std::array{0, 1, 3}, std::array{0, 3, 2}, std::array{1, 2, 3}}) {
    b.put<std::uint8_t>(3);
    for (const int i : f) b.put<std::int32_t>(i);
  }
  const std::string bin = dir.write("crlf-binary.ply", binary + b.str());
  geometry::Mesh m;
  ASSERT_EQ(ply_load_error(bin, &m), "");
  EXPECT_NEAR(signed_volume(m), 1.0 / 6, 1e-12);
}

TEST(PlyReader, CoordinatesAreRoundedToFloatAsAssimpStoresThem) {
  const test::TempDir dir;
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty float y\nproperty double z\n"
                           "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string file = dir.write("t.ply", head + "0.1 0 0\n1 +0.3 0\n0 1 0.7\n3 0 1 2\n");
  const geometry::PlyPolygons p = geometry::read_ply(file);
  EXPECT_EQ(p.vertices[0].x(), static_cast<double>(0.1f));
  EXPECT_EQ(p.vertices[1].y(), static_cast<double>(0.3f));
  EXPECT_EQ(p.vertices[2].z(), static_cast<double>(0.7f));
  expect_same_as_assimp(file);
}

TEST(PlyReader, MalformedHeadersNameFileLineAndField) {
  const test::TempDir dir;
  const std::string vertex = "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string face = "element face 4\nproperty list uchar int vertex_indices\n";
  const std::string ok_body = tetra_ascii_body;
  const std::string a = "ply\nformat ascii 1.0\n";
  struct Case {
    std::string text, message;
  };
  const std::vector<Case> cases = {
      {"", ": ply: empty file (a PLY file starts with the line 'ply')"},
      {"PLY\nformat ascii 1.0\n", ":1: ply: the first line must be 'ply', got 'PLY'"},
      {"ply\n" + vertex, ":2: element: before the format line"},
      {"ply\nformat binary 1.0\n", ":2: format: unknown format 'binary' (ascii, binary_little_endian or binary_big_endian)"},
      {"ply\nformat ascii 2.0\n", ":2: format: version '2.0' is not supported (1.0 only)"},
      {"ply\nformat ascii\n", ":2: format: expected 'format ascii 1.0', 'format binary_little_endian 1.0' or 'format binary_big_endian 1.0'"},
      {a + "format ascii 1.0\n", ":3: format: a second format line"},
      {a + "elemnt vertex 4\n", ":3: unknown header keyword 'elemnt' (format, comment, obj_info, element, property, end_header)"},
      {a + "element vertex\n", ":3: element: expected 'element NAME COUNT', got 1 word(s) after 'element'"},
      {a + "element vertex -4\n", ":3: element vertex: count '-4' is not a non-negative integer"},
      {a + "element vertex 4x\n", ":3: element vertex: count '4x' is not a non-negative integer"},
      {a + "element vertex 99999999999999999999999\n", ":3: element vertex: count 99999999999999999999999 is more than the file can hold"},
      {a + vertex + vertex, ":7: element: a second 'vertex' element"},
      {a + "property float x\n", ":3: property: before any element"},
      {a + "element vertex 4\nproperty float x\nproperty floatply\n",
       ":5: property: expected 'property TYPE NAME' or 'property list COUNTTYPE ITEMTYPE NAME', got 'property floatply'"},
      {a + "element vertex 4\nproperty real x\n",
       ":4: property: unknown type 'real' (char, uchar, short, ushort, int, uint, float, double, or int8, uint8, ..., float32, float64)"},
      {a + vertex + "element face 4\nproperty list float int vertex_indices\n", ":8: property list: the count type 'float' is not an integer type"},
      {a + vertex + "property float x\n", ":7: property: a second 'x' in element 'vertex'"},
      {a + "element vertex 4\nproperty list uchar float x\n", ":4: property: vertex x is a list (a coordinate is one number)"},
      {a + vertex + "element face 4\nproperty int vertex_indices\n",
       ":8: property: face vertex_indices is not a list (property list COUNTTYPE INDEXTYPE vertex_indices)"},
      {a + vertex + "element face 4\nproperty list uchar float vertex_indices\n",
       ":8: property: face vertex_indices of type 'float' (vertex indices are integers)"},
      {a + vertex + face + "property list uchar int vertex_index\n", ":9: property: face has both vertex_indices and vertex_index"},
      {a + "element vertex 4\nproperty float x\nproperty float y\nelement face 4\n", ":3: element vertex: no property z (a vertex needs x, y and z)"},
      {a + vertex + "element face 4\nproperty list uchar int corners\nend_header\n",
       ":7: element face: no property list vertex_indices (or vertex_index)"},
      {a + vertex + face + "element marker 2\nend_header\n" + ok_body, ":9: element marker: 2 records without properties"},
      {a + vertex + face, ": end_header: missing (the header runs to the end of the file)"},
      {a + vertex + face + "end_header now\n" + ok_body, ":9: end_header: unexpected 'now' after it"},
      // The header's counts against the file's size: 4 vertices and 4 faces
      // take 48 bytes at least in ASCII (2 a value), 4000 vertices cannot.
      {a + "element vertex 4000\nproperty float x\nproperty float y\nproperty float z\n" + face + "end_header\n" + ok_body,
       ":3: element vertex: 4000 records of at least 6 bytes each do not fit in the rest of the file (56 bytes after the header)"},
      {a + vertex + "element face 400\nproperty list uchar int vertex_indices\nend_header\n" + ok_body,
       ":7: element face: 400 records of at least 2 bytes each do not fit in the rest of the file (56 bytes after the header, at least 24 "
       "of them taken by the elements before)"},
  };
  for (const Case& c : cases) {
    const std::string file = dir.write("bad.ply", c.text);
    const std::string e = ply_load_error(file);
    EXPECT_EQ(e, file + c.message) << "input:\n" << c.text;
  }
  EXPECT_EQ(ply_load_error(dir.file("missing.ply")), dir.file("missing.ply") + ": cannot read mesh: no such file");
}

TEST(PlyReader, MalformedAsciiRecordsNameTheirLine) {
  const test::TempDir dir;
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                           "element face 4\nproperty list uchar int vertex_indices\nend_header\n";  // 9 lines
  const std::string v = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";                                          // lines 10-13
  const std::string f3 = "3 0 2 1\n3 0 1 3\n3 0 3 2\n";                                          // lines 14-16
  struct Case {
    std::string body, message;
  };
  const std::vector<Case> cases = {
      {"0 0 0\n1 0 0\n0 1 x\n0 0 1\n" + f3 + "3 1 2 3\n", ":12: vertex 2: z 'x' is not a number"},
      {"0 0 0\n1 nan 0\n0 1 0\n0 0 1\n" + f3 + "3 1 2 3\n", ":11: vertex 1: y 'nan' is not a finite number"},
      {"0 0 0\n1 0 -inf\n0 1 0\n0 0 1\n" + f3 + "3 1 2 3\n", ":11: vertex 1: z '-inf' is not a finite number"},
      {"0 0 0\n1e40 0 0\n0 1 0\n0 0 1\n" + f3 + "3 1 2 3\n", ":11: vertex 1: x '1e40' is out of range (beyond single precision)"},
      {"0 0 0\n1,5 0 0\n0 1 0\n0 0 1\n" + f3 + "3 1 2 3\n", ":11: vertex 1: x '1,5' is not a number"},
      {"0 0 0\n1 0\n0 1 0\n0 0 1\n" + f3 + "3 1 2 3\n", ":11: vertex 1: the line ends before z"},
      {"0 0 0\n1 0 0 0\n0 1 0\n0 0 1\n" + f3 + "3 1 2 3\n", ":11: vertex 1: '0' after the last property (z)"},
      {v + f3 + "2 1 2\n", ":17: face 3: vertex_indices: a face needs at least 3 corners, got 2"},
      {v + f3 + "3 1 2\n", ":17: face 3: vertex_indices: the line ends after 2 of 3 corners"},
      {v + f3 + "3 1 2 4\n", ":17: face 3: vertex_indices: corner 3: vertex index 4 is out of range (the file has 4 vertices)"},
      {v + f3 + "3 1 -2 3\n", ":17: face 3: vertex_indices: corner 2: vertex index -2 is out of range (the file has 4 vertices)"},
      {v + f3 + "3 1 2.5 3\n", ":17: face 3: vertex_indices: corner 2 '2.5' is not an integer"},
      {v + f3 + "300 1 2 3\n", ":17: face 3: vertex_indices '300' is out of range for uchar (0 to 255)"},
      {v + f3 + "3 1 2 3 4\n", ":17: face 3: '4' after the last property (vertex_indices)"},
      {v + f3, ":16: face 3: truncated: the file ends after 3 of 4 face records"},
      {v + f3 + "3 1 2 3\njunk\n", ":18: trailing data: 'junk' after the last record (face 3)"},
      // Blank lines are skipped and still counted.
      {v + "\n  \n" + f3 + "3 1 2 x\n", ":19: face 3: vertex_indices: corner 3 'x' is not an integer"},
  };
  for (const Case& c : cases) {
    const std::string file = dir.write("bad.ply", head + c.body);
    EXPECT_EQ(ply_load_error(file), file + c.message) << "body:\n" << c.body;
  }
  // Only vertices: a point cloud, no surface.
  const std::string cloud = dir.write("cloud.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                                                   "property float z\nend_header\n" + v);
  EXPECT_EQ(ply_load_error(cloud), cloud + ": mesh has no triangles");
  // A degenerate face (repeated corner) collapses after the weld.
  const std::string flat = dir.write("flat.ply", head + v + "3 0 1 1\n3 0 0 1\n3 2 2 2\n3 1 0 1\n");
  EXPECT_EQ(ply_load_error(flat), flat + ": mesh has no triangles");
}

TEST(PlyReader, MalformedBinaryRecordsNameTheRecord) {
  const test::TempDir dir;
  const std::string head = "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty double z\n"
                           "element face 4\nproperty list char int vertex_indices\nend_header\n";
  const auto vertices = [](float y1, double x2_z) {
    Bytes b(false);
    b.put(0.f).put(0.f).put(0.0);
    b.put(1.f).put(y1).put(0.0);
    b.put(0.f).put(1.f).put(x2_z);
    b.put(0.f).put(0.f).put(1.0);
    return b.str();
  };
  const auto faces = [](int count3, int index7) {
    Bytes b(false);
    const int f[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    for (int i = 0; i < 4; ++i) {
      b.put<std::int8_t>(static_cast<std::int8_t>(i == 3 ? count3 : 3));
      for (int k = 0; k < 3; ++k) b.put<std::int32_t>(i == 2 && k == 1 ? index7 : f[i][k]);
    }
    return b.str();
  };
  const std::string good = vertices(0, 0) + faces(3, 3);
  struct Case {
    std::string body, message;
  };
  const std::vector<Case> cases = {
      {vertices(std::numeric_limits<float>::quiet_NaN(), 0) + faces(3, 3), ": vertex 1: y = nan is not a finite number"},
      {vertices(std::numeric_limits<float>::infinity(), 0) + faces(3, 3), ": vertex 1: y = inf is not a finite number"},
      {vertices(0, 1e300) + faces(3, 3), ": vertex 2: z = 1e+300 is out of range (beyond single precision)"},
      {vertices(0, 0) + faces(3, 7), ": face 2: vertex_indices: corner 2: vertex index 7 is out of range (the file has 4 vertices)"},
      {vertices(0, 0) + faces(3, -1), ": face 2: vertex_indices: corner 2: vertex index -1 is out of range (the file has 4 vertices)"},
      {vertices(0, 0) + faces(-1, 3), ": face 3: vertex_indices: negative list length -1"},
      {vertices(0, 0) + faces(2, 3), ": face 3: vertex_indices: a face needs at least 3 corners, got 2"},
      {vertices(0, 0) + faces(100, 3), ": face 3: vertex_indices: truncated: 100 items of 4 bytes, the file has 12 left"},
      {good.substr(0, good.size() - 2), ": face 3: vertex_indices: truncated: 3 items of 4 bytes, the file has 10 left"},
      // 4 vertices of 16 bytes and 4 faces of 1 byte at least: the header's counts ask for more.
      {good.substr(0, 2 * 16 + 10), ":3: element vertex: 4 records of at least 16 bytes each do not fit in the rest of the file (42 bytes after the header)"},
      {good.substr(0, 64 + 26), ": face 2: truncated: the file ends after 2 of 4 face records"},
      {good + "\n", ": trailing data: 1 byte(s) after the last record (face 3)"},
      {good + std::string(100, '\0'), ": trailing data: 100 byte(s) after the last record (face 3)"},
  };
  for (const Case& c : cases) {
    const std::string file = dir.write("bad.ply", head + c.body);
    EXPECT_EQ(ply_load_error(file), file + c.message) << "bytes: " << c.body.size();
  }
  geometry::Mesh m;
  ASSERT_EQ(ply_load_error(dir.write("good.ply", head + good), &m), "");
  EXPECT_NEAR(signed_volume(m), 1.0 / 6, 1e-12);
  // A scalar after a face's list, cut short.
  Bytes q(false);
  for (const auto& f : {std::array{0, 2, 1}, std::array{0, 1, 3}, std::array{0, 3, 2}, std::array{1, 2, 3}}) {
    q.put<std::int8_t>(3);
    for (const int i : f) q.put<std::int32_t>(i);
    q.put(0.5f);
  }
  std::string cut = vertices(0, 0) + q.str();
  cut.resize(cut.size() - 2);
  const std::string quality =
      dir.write("quality.ply", test::replace_once(head, "vertex_indices\n", "vertex_indices\nproperty float quality\n") + cut);
  EXPECT_EQ(ply_load_error(quality), quality + ": face 3: quality: truncated: the file ends inside the record");
}

TEST(PlyReader, HeaderCountsCannotExceedTheFile) {
  // A 4 KB file announcing 10^9 vertices is refused at its header line,
  // before anything is allocated for them (24 GB as doubles).
  const test::TempDir dir;
  const std::string head = "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\n"
                           "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string file = dir.write("lie.ply", head + std::string(4096 - head.size(), '\0'));
  EXPECT_EQ(ply_load_error(file), file + ":3: element vertex: 1000000000 records of at least 12 bytes each do not fit in the rest of the file (" +
                                std::to_string(4096 - head.size()) + " bytes after the header)");
  // Faces: a list takes its count's size at least; other elements count too.
  const std::string head2 = "ply\nformat binary_big_endian 1.0\nelement edge 300\nproperty list uint int vertices\n"
                            "element vertex 0\nproperty float x\nproperty float y\nproperty float z\n"
                            "element face 1000000\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string file2 = dir.write("lie2.ply", head2 + std::string(2000, '\0'));
  EXPECT_EQ(ply_load_error(file2), file2 + ":9: element face: 1000000 records of at least 1 bytes each do not fit in the rest of the file (2000 "
                                     "bytes after the header, at least 1200 of them taken by the elements before)");
  // ... and the same counts with the data there load (300 empty edge lists, no vertices, no faces).
  const std::string file3 = dir.write("edges.ply", "ply\nformat binary_big_endian 1.0\nelement edge 300\nproperty list uint int vertices\n"
                                                    "end_header\n" + std::string(1200, '\0'));
  EXPECT_EQ(ply_load_error(file3), file3 + ": mesh has no triangles");
}
