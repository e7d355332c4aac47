// Triangle meshes as plain data: what the curvature fit (curvature.hpp) and
// collision queries read. Files are OBJ or PLY (own readers), OFF or STL
// (assimp); coordinates are taken as metres
// (conventions: SI everywhere; a mesh in other units is rescaled with
// scale_mesh, e.g. by length_unit_metres("mm")).
#pragma once

#include <Eigen/Core>
#include <string>

namespace eigenhand::geometry {

struct Mesh {
  Eigen::MatrixX3d vertices;   // N x 3, m
  Eigen::MatrixX3i triangles;  // M x 3, indices into vertices; counter-clockwise seen from outside
  // N x 3, unit: the area-weighted mean of the normals of the triangles around
  // each vertex (zero for a vertex no triangle uses). The winding decides the
  // side: a mesh wound clockwise has inward normals, and then every curvature
  // computed on it changes sign.
  Eigen::MatrixX3d normals;
  std::string file;            // where it was read from (empty if built in memory)

  int vertex_count() const { return static_cast<int>(vertices.rows()); }
  int triangle_count() const { return static_cast<int>(triangles.rows()); }
};

// Reads a mesh file: .obj and .ply with eigenhand's own readers
// (obj_reader.hpp, ply_reader.hpp: assimp 5.2.5's OBJ importer corrupts the
// heap and its PLY importer crashes on malformed input), .off and .stl with
// assimp (ValidateDataStructure only); any other
// extension is refused (assimp would guess the format from the content, OBJ
// included). Polygons are split into triangle fans, sub-meshes merged,
// vertices at identical positions welded (STL repeats each vertex per face,
// and assimp's join keeps them apart when their per-face normals differ),
// points, lines and triangles that collapse after the weld dropped, and the
// vertex normals computed. Coordinates are single precision in every format
// (assimp's, and the OBJ and PLY readers round to float). A missing or unreadable
// file, one with no triangles or with non-finite coordinates, is an
// io::InputError(path, line or 0, reason).
Mesh load_mesh(const std::string& path);

// load_mesh through assimp whatever the format, OBJ and PLY included: for the
// tests that check the OBJ and PLY readers against assimp on the shipped
// files. Never on files from elsewhere.
Mesh load_mesh_with_assimp(const std::string& path);

// A mesh from arrays (tests, generated shapes): checks indices and finiteness
// (std::invalid_argument) and computes the vertex normals.
Mesh make_mesh(Eigen::MatrixX3d vertices, Eigen::MatrixX3i triangles);

// Recomputes mesh.normals from the vertices and triangles (area weighting:
// each triangle adds its un-normalized cross product, twice its area times its
// unit normal, so slivers count for little).
void compute_vertex_normals(Mesh& mesh);

// Metres per unit for a mesh's length unit: m 1, cm 0.01, mm 0.001, in
// 0.0254. False (and *metres untouched) for any other word.
bool length_unit_metres(const std::string& unit, double* metres);

// Multiplies every vertex by s (> 0, finite), rounded to single precision as
// the readers round, so that a mesh in millimetres scaled by 0.001 gives the
// vertices the same mesh written in metres reads as. Normals are unit and
// stay as they are.
void scale_mesh(Mesh& mesh, double s);

// Area of triangle t, m^2.
double triangle_area(const Mesh& mesh, int t);

// Writes an ASCII OFF file with round-trip precision (17 significant digits).
// Throws std::runtime_error if the file cannot be written.
void write_off(const Mesh& mesh, const std::string& path);

}  // namespace eigenhand::geometry
