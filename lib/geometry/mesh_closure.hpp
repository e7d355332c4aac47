// Whether a triangle mesh bounds a solid the right way round: closed (every
// edge shared by exactly two triangles), consistently wound, and wound
// counter-clockwise seen from outside (positive signed volume). An object
// mesh that is open or inside out changes verdicts without a word: its
// outward normals, and so the contact normals, point into the object, and its
// volume (the object's mass in validation, its centre) is not defined.
#pragma once

#include <string>

#include "lib/geometry/mesh.hpp"

namespace eigenhand::geometry {

struct MeshClosure {
  int boundary_edges = 0;     // edges of one triangle only (holes, an open surface)
  int nonmanifold_edges = 0;  // edges of three or more triangles
  int flipped_edges = 0;      // edges two triangles traverse in the same direction (windings disagree)
  double signed_volume = 0;   // m^3: sum of v0 . (v1 x v2) / 6; > 0 when wound outward
  bool closed() const { return boundary_edges == 0 && nonmanifold_edges == 0 && flipped_edges == 0; }
};

MeshClosure mesh_closure(const Mesh& mesh);

// Empty if the mesh is closed, consistently wound and outward; otherwise what
// is wrong in words, with the counts ("12 boundary edges (the mesh is open)",
// "signed volume -4.6e-04 m^3 < 0 (wound inside out)").
std::string closure_problem(const MeshClosure& c);

}  // namespace eigenhand::geometry
