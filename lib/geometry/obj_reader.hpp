// A strict reader for Wavefront OBJ polygon meshes, used by load_mesh
// (mesh.hpp) instead of assimp for .obj files: Debian's assimp 5.2.5 OBJ
// importer corrupted the heap on fuzzed input (tests/fuzz/README.md; upstream
// fixed several overflows in ObjFileParser::getFace and
// ObjFileImporter::createVertexArray after 5.2.5), and an object file is
// exactly the kind of input designers get from other tools.
//
// Reads what eigenhand uses: `v` (x y z, x y z w — divided by w —, or x y z
// r g b with the colours ignored) and `f` (three or more corners, each
// `v`, `v/vt`, `v//vn` or `v/vt/vn`; indices from 1, negative ones counting
// back from the last vertex read so far). `vt` and `vn` are checked and
// counted, so that the indices naming them can be checked, but not kept;
// `l` and `p` (no surface), `o`, `g`, `s`, `mtllib`, `usemtl` and the other
// display statements are ignored; free-form geometry (`curv`, `surf`, ...)
// and unknown statements are errors. Lines may continue after a backslash.
// Coordinates are rounded to float, as assimp stores them, so that an
// object reads to the same numbers from OBJ, OFF, STL and PLY.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace eigenhand::geometry {

struct ObjPolygons {
  std::vector<Eigen::Vector3d> vertices;  // every `v`, in file order
  std::vector<int> corners;               // 0-based vertex indices of every face, face after face
  std::vector<int> face_start;            // face f is corners[face_start[f] .. face_start[f + 1]), size faces + 1
  std::vector<int> face_line;             // 1-based line of each face
  int faces() const { return static_cast<int>(face_line.size()); }
};

// Throws io::InputError(path, LINE, "STATEMENT: what is wrong") on a
// malformed file (a line of 0 for the file as a whole: cannot be read).
ObjPolygons read_obj(const std::string& path);

}  // namespace eigenhand::geometry
