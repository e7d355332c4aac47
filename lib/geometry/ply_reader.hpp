// A strict reader for PLY polygon meshes (Turk's Stanford format), used by
// load_mesh (mesh.hpp) instead of assimp for .ply files: Debian's assimp
// 5.2.5 PLY importer crashed (SEGV) on fuzzed input, as its OBJ importer had
// corrupted the heap before (tests/fuzz/README.md, obj_reader.hpp).
//
// Header: `ply`, `format ascii 1.0`, `format binary_little_endian 1.0` or
// `format binary_big_endian 1.0`, `comment` and `obj_info` lines, `element
// NAME COUNT`, `property TYPE NAME`, `property list COUNTTYPE ITEMTYPE NAME`,
// `end_header`; LF or CRLF line endings. Types: char/int8, uchar/uint8,
// short/int16, ushort/uint16, int/int32, uint/uint32, float/float32,
// double/float64. What is kept: x, y and z of each `vertex` record (any
// scalar type; other vertex properties are read and ignored) and the
// `vertex_indices` (or `vertex_index`) list of each `face` record (an integer
// type, three or more corners); every other element is read through, list
// properties included, and skipped. In ASCII each record is one line (blank
// lines are skipped); binary data must end with the last record.
//
// Strict where assimp guessed or trusted the header: every element's count
// must fit in what is left of the file (each ASCII value takes two bytes at
// least, each binary one its type's size), so no header can make the reader
// allocate more than a small multiple of the file's size; a vertex element
// needs x, y and z, a face element its index list; indices are checked
// against the vertex count, coordinates must be finite, values of the
// declared type, records complete. Coordinates are rounded to float, as
// assimp stores them, so that an object reads to the same numbers from OBJ,
// OFF, STL and PLY.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

namespace eigenhand::geometry {

struct PlyPolygons {
  std::vector<Eigen::Vector3d> vertices;  // every vertex record, in file order (float values)
  std::vector<int> corners;               // 0-based vertex indices of every face, face after face
  std::vector<std::size_t> face_start;    // face f is corners[face_start[f] .. face_start[f + 1]), size faces + 1
  int faces() const { return static_cast<int>(face_start.size()) - 1; }
};

// Throws io::InputError(path, LINE, "FIELD: what is wrong") on a malformed
// file. LINE is the header line, or in an ASCII body the record's line; in a
// binary body it is 0 and the message names the record ("vertex 3: z: ...",
// records counted from 0 as face indices count vertices; corners from 1).
// A line of 0 with "cannot read mesh: ..." when the file cannot be read.
PlyPolygons read_ply(const std::string& path);

}  // namespace eigenhand::geometry
