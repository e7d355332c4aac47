#include "lib/geometry/mesh.hpp"

#include <Eigen/Geometry>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "lib/geometry/assimp_backend.hpp"
#include "lib/geometry/obj_reader.hpp"
#include "lib/geometry/ply_reader.hpp"
#include "lib/io/input_error.hpp"
#include "lib/io/number_format.hpp"

namespace eigenhand::geometry {
namespace {

// Exact-position key for the weld: the bit patterns of the three coordinates
// (after +0.0 so that -0.0 and 0.0 weld).
struct PositionKey {
  std::array<std::uint64_t, 3> bits;
  bool operator==(const PositionKey& o) const { return bits == o.bits; }
};
struct PositionHash {
  std::size_t operator()(const PositionKey& k) const {
    std::size_t h = 1469598103934665603ull;
    for (const std::uint64_t b : k.bits) h = (h ^ b) * 1099511628211ull;
    return h;
  }
};
PositionKey key_of(double x, double y, double z) {
  PositionKey k;
  const double c[3] = {x + 0.0, y + 0.0, z + 0.0};
  for (int i = 0; i < 3; ++i) std::memcpy(&k.bits[static_cast<std::size_t>(i)], &c[i], sizeof(double));
  return k;
}

// assimp 5.2's PLY parser never returns on a header that lacks its
// end_header line (found by tests/fuzz/fuzz_mesh). load_mesh reads .ply with
// its own reader (ply_reader.hpp), but assimp takes any file whose first
// three bytes read "ply" (any case) for PLY, whatever its extension: an .off
// or .stl file starting so (and any file given to load_mesh_with_assimp)
// must have an end_header line before assimp sees it.
void check_ply_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[3] = {};
  if (!in.read(magic, 3)) return;
  if (std::tolower(static_cast<unsigned char>(magic[0])) != 'p' || std::tolower(static_cast<unsigned char>(magic[1])) != 'l' ||
      std::tolower(static_cast<unsigned char>(magic[2])) != 'y')
    return;
  std::string line;
  for (int n = 0; std::getline(in, line) && n < 100000; ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line == "end_header") return;
  }
  throw io::InputError(path, 0, "cannot read mesh: PLY header without an end_header line");
}

// assimp's OFF importer allocates the vertex and face arrays its header
// declares before reading them: headers claiming 3e9 vertices asked for
// 28-48 GB (found by tests/fuzz/fuzz_mesh). Every vertex and face takes at
// least two bytes of the file, so the first three numbers of an OFF file (the
// counts, wherever assimp finds them: "OFF 4 4 0", "OFF\n4 4 0", "4 4 0",
// digits glued to the keyword as in "OFF2222") may not exceed half its size.
void check_off_counts(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::ifstream in(path, std::ios::binary);
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  const bool keyword = head.rfind("OFF", 4) != std::string::npos;  // OFF, COFF, NOFF, STOFF, 4OFF...
  if (ext != ".off" && !keyword) return;
  std::error_code ec;
  const auto size = static_cast<double>(std::filesystem::file_size(path, ec));
  if (ec) return;
  int numbers = 0;
  for (std::size_t i = 0; i < head.size() && numbers < 3;) {
    if (head[i] == '#') {  // a comment line
      while (i < head.size() && head[i] != '\n') ++i;
      continue;
    }
    if (!std::isdigit(static_cast<unsigned char>(head[i]))) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < head.size() && std::isdigit(static_cast<unsigned char>(head[j]))) ++j;
    const std::string digits = head.substr(i, j - i);
    if (digits.size() > 15 || std::strtod(digits.c_str(), nullptr) > size / 2)
      throw io::InputError(path, 0, "cannot read mesh: OFF header declares " + (digits.size() > 20 ? digits.substr(0, 20) + "..." : digits) +
                                        " elements, more than the file can hold");
    ++numbers;
    i = j;
  }
}

}  // namespace

double triangle_area(const Mesh& mesh, int t) {
  const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, 0));
  const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(t, 1));
  const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(t, 2));
  return 0.5 * (b - a).cross(c - a).norm();
}

void compute_vertex_normals(Mesh& mesh) {
  mesh.normals = Eigen::MatrixX3d::Zero(mesh.vertices.rows(), 3);
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, 0));
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(t, 1));
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(t, 2));
    const Eigen::RowVector3d area_normal = (b - a).cross(c - a).transpose();  // 2 * area * unit normal
    for (int j = 0; j < 3; ++j) mesh.normals.row(mesh.triangles(t, j)) += area_normal;
  }
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    const double n = mesh.normals.row(v).norm();
    if (n > 0) mesh.normals.row(v) /= n;
  }
}

Mesh make_mesh(Eigen::MatrixX3d vertices, Eigen::MatrixX3i triangles) {
  if (!vertices.allFinite()) throw std::invalid_argument("make_mesh: non-finite vertex coordinates");
  if (triangles.size() > 0 && (triangles.minCoeff() < 0 || triangles.maxCoeff() >= vertices.rows()))
    throw std::invalid_argument("make_mesh: triangle index out of range");
  Mesh m;
  m.vertices = std::move(vertices);
  m.triangles = std::move(triangles);
  compute_vertex_normals(m);
  return m;
}

namespace {

// Welds vertices at identical positions and splits polygons into triangle
// fans: what every reader's output goes through.
class MeshBuilder {
 public:
  // The welded index of a vertex at (x, y, z); throws for non-finite coordinates.
  int vertex(const std::string& path, double x, double y, double z) {
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      throw io::InputError(path, 0, "mesh has a vertex with non-finite coordinates");
    const auto [it, inserted] = index_of_.try_emplace(key_of(x, y, z), static_cast<int>(vertices_.size()));
    if (inserted) vertices_.emplace_back(x, y, z);
    return it->second;
  }
  // A polygon of welded indices, split into a fan from its first corner
  // (right for the convex faces mesh exporters write); triangles that
  // collapse after the weld are dropped, and so are points and lines.
  void polygon(const int* corners, std::size_t n) {
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const Eigen::Vector3i t(corners[0], corners[i], corners[i + 1]);
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
      triangles_.push_back(t);
    }
  }
  Mesh finish(const std::string& path) {
    if (triangles_.empty()) throw io::InputError(path, 0, "mesh has no triangles");
    Mesh m;
    m.file = path;
    m.vertices.resize(static_cast<Eigen::Index>(vertices_.size()), 3);
    for (std::size_t i = 0; i < vertices_.size(); ++i) m.vertices.row(static_cast<Eigen::Index>(i)) = vertices_[i].transpose();
    m.triangles.resize(static_cast<Eigen::Index>(triangles_.size()), 3);
    for (std::size_t i = 0; i < triangles_.size(); ++i) m.triangles.row(static_cast<Eigen::Index>(i)) = triangles_[i].transpose();
    compute_vertex_normals(m);
    return m;
  }

 private:
  std::vector<Eigen::Vector3d> vertices_;
  std::vector<Eigen::Vector3i> triangles_;
  std::unordered_map<PositionKey, int, PositionHash> index_of_;
};

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

void check_regular_file(const std::string& path) {
  // assimp's own message for a missing file is about its IO system; say it plainly.
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw io::InputError(path, 0, "cannot read mesh: no such file");
  if (!std::filesystem::is_regular_file(path, ec)) throw io::InputError(path, 0, "cannot read mesh: not a regular file");
}

// OBJ through read_obj (obj_reader.hpp), never assimp: vertices are welded in
// the order faces use them, which is the order assimp's OBJ importer (one
// vertex per face corner) gave, so the result is the same mesh.
Mesh load_obj(const std::string& path) {
  const ObjPolygons obj = read_obj(path);
  MeshBuilder b;
  std::vector<int> welded;
  for (int f = 0; f < obj.faces(); ++f) {
    welded.clear();
    for (int k = obj.face_start[static_cast<std::size_t>(f)]; k < obj.face_start[static_cast<std::size_t>(f) + 1]; ++k) {
      const Eigen::Vector3d& p = obj.vertices[static_cast<std::size_t>(obj.corners[static_cast<std::size_t>(k)])];
      welded.push_back(b.vertex(path, p.x(), p.y(), p.z()));
    }
    b.polygon(welded.data(), welded.size());
  }
  return b.finish(path);
}

// PLY through read_ply (ply_reader.hpp), never assimp: every vertex record is
// welded in file order, used or not, as assimp's PLY importer keeps them all
// in file order, then the faces are split into fans: the same mesh.
Mesh load_ply(const std::string& path) {
  const PlyPolygons ply = read_ply(path);
  MeshBuilder b;
  std::vector<int> welded(ply.vertices.size()), corners;
  for (std::size_t v = 0; v < ply.vertices.size(); ++v) welded[v] = b.vertex(path, ply.vertices[v].x(), ply.vertices[v].y(), ply.vertices[v].z());
  for (int f = 0; f < ply.faces(); ++f) {
    corners.clear();
    for (std::size_t k = ply.face_start[static_cast<std::size_t>(f)]; k < ply.face_start[static_cast<std::size_t>(f) + 1]; ++k)
      corners.push_back(welded[static_cast<std::size_t>(ply.corners[k])]);
    b.polygon(corners.data(), corners.size());
  }
  return b.finish(path);
}

}  // namespace

Mesh load_mesh_with_assimp(const std::string& path) {
  check_regular_file(path);
  check_ply_header(path);
  check_off_counts(path);
  ImportedMeshes scene;
  std::string error;
  if (!assimp_backend().import(path, &scene, &error)) throw io::InputError(path, 0, "cannot read mesh: " + error);

  // Sub-meshes (OBJ groups, materials) are concatenated; node transforms are
  // ignored, since OFF, STL and PLY have none and OBJ's are the identity.
  // Polygons are split here (MeshBuilder::polygon), and the weld does what
  // assimp's JoinIdenticalVertices would.
  MeshBuilder b;
  std::vector<int> remap, welded;
  for (const ImportedMeshes::Part& part : scene.parts) {
    const std::size_t vertices = part.xyz.size() / 3;
    remap.assign(vertices, 0);
    for (std::size_t v = 0; v < vertices; ++v) remap[v] = b.vertex(path, part.xyz[3 * v], part.xyz[3 * v + 1], part.xyz[3 * v + 2]);
    std::size_t at = 0;
    for (const unsigned corners : part.face_sizes) {
      welded.clear();
      for (unsigned i = 0; i < corners; ++i, ++at) {
        if (part.corners[at] >= vertices) throw io::InputError(path, 0, "mesh has a face with a vertex index out of range");
        welded.push_back(remap[part.corners[at]]);
      }
      b.polygon(welded.data(), welded.size());
    }
  }
  return b.finish(path);
}

Mesh load_mesh(const std::string& path) {
  check_regular_file(path);
  const std::string ext = lower_extension(path);
  if (ext == ".obj") return load_obj(path);
  if (ext == ".ply") return load_ply(path);
  if (ext == ".off" || ext == ".stl") return load_mesh_with_assimp(path);
  // assimp picks its importer by extension for these two (except that it
  // takes any file starting "ply" for PLY: check_ply_header); for any other
  // name it guesses from the content, OBJ included.
  throw io::InputError(path, 0, "cannot read mesh: unsupported format '" + ext + "' (eigenhand reads .obj, .off, .stl and .ply)");
}

void write_off(const Mesh& mesh, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("write_off: cannot open '" + path + "' for writing");
  out << "OFF\n" << mesh.vertex_count() << ' ' << mesh.triangle_count() << " 0\n";
  for (int v = 0; v < mesh.vertex_count(); ++v)
    out << io::format_significant(mesh.vertices(v, 0), 17) << ' ' << io::format_significant(mesh.vertices(v, 1), 17) << ' '
        << io::format_significant(mesh.vertices(v, 2), 17) << '\n';
  for (int t = 0; t < mesh.triangle_count(); ++t)
    out << "3 " << mesh.triangles(t, 0) << ' ' << mesh.triangles(t, 1) << ' ' << mesh.triangles(t, 2) << '\n';
  if (!out) throw std::runtime_error("write_off: failed writing '" + path + "'");
}

bool length_unit_metres(const std::string& unit, double* metres) {
  double f = 0;
  if (unit == "m") f = 1.0;
  else if (unit == "cm") f = 0.01;
  else if (unit == "mm") f = 0.001;
  else if (unit == "in") f = 0.0254;
  else return false;
  *metres = f;
  return true;
}

void scale_mesh(Mesh& mesh, double s) {
  if (!(s > 0) || !std::isfinite(s)) throw std::invalid_argument("mesh scale must be positive and finite");
  if (s == 1.0) return;
  for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i)
    for (int k = 0; k < 3; ++k) {
      const double v = static_cast<double>(static_cast<float>(s * mesh.vertices(i, k)));
      if (!std::isfinite(v)) throw std::invalid_argument("mesh scale " + std::to_string(s) + " makes a coordinate overflow");
      mesh.vertices(i, k) = v;
    }
}

}  // namespace eigenhand::geometry
