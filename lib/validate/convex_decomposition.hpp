// Convex pieces and mass properties of an object mesh, for a dynamic engine
// (MuJoCo) that collides a mesh geom by its convex hull only. A mug given to
// MuJoCo as one mesh would be a solid cylinder with a solid fin where its
// handle is; a flask would lose its neck. So the object is split first into
// its shells (connected components of the triangle mesh: the mug's body and
// handle, the airplane's fuselage, wing, tailplane and fin), then each
// concave shell into pieces by axis-aligned cuts, greedily, until every
// piece is nearly convex or the shell's budget is spent:
//
//   a piece is (shell solid) ∩ B for an axis-aligned box B; its hull is the
//   hull of the shell's triangles clipped to B plus the corners of B inside
//   the shell (exactly the hull of the clipped solid); its concavity is
//   hull volume - solid volume; the piece of largest concavity is cut by the
//   plane (3 axes x 5 positions) that leaves the least total concavity.
//
// Solid volumes come from z-rays on a fine x-y grid (depth counting of the
// oriented crossings, so overlapping shells count once in the union), cut
// positions in x and y lie on the grid's cell boundaries so that a box's
// solid volume is exact up to that quadrature. A shell is left whole when its
// hull exceeds its volume by at most `concavity_tolerance` of it.
//
// Mass properties (volume, centroid, inertia per unit density): the exact
// signed-tetrahedron sums when the object is one shell, else the ray grid's
// (the union of overlapping shells, each overlap once).
//
// Deterministic: no threads, no randomness; the same mesh gives the same
// pieces bit for bit.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "lib/geometry/mesh.hpp"

namespace eigenhand::validate {

struct DecompositionSettings {
  int max_pieces_per_shell = 16;
  double concavity_tolerance = 0.05;  // of the shell's volume: a piece with less hull excess is not cut
  double min_piece_size = 0.004;      // m: a box is not cut along an axis where it is shorter than twice this
  double ray_pitch = 0.0005;          // m, x-y grid of the volume rays
  bool IsValid(std::string* why) const;
};

struct ConvexPiece {
  int shell = 0;
  Eigen::MatrixX3d vertices;   // the hull's vertices (object frame)
  Eigen::MatrixX3i triangles;  // its faces, counter-clockwise seen from outside
  double hull_volume = 0, solid_volume = 0;  // m^3
};

struct MassProperties {
  double volume = 0;                                 // m^3
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // object frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();   // about the centroid, per unit density (m^5)
};

struct Decomposition {
  std::vector<ConvexPiece> pieces;
  int shells = 0;
  std::vector<double> shell_volumes;  // m^3 (each shell alone)
  MassProperties mass;
  // Sum over pieces of (hull - solid volume) / the object's volume: how much
  // volume the convex pieces add (0 for a convex object).
  double excess = 0;
};

// Throws std::invalid_argument for an empty mesh or invalid settings.
Decomposition decompose(const geometry::Mesh& mesh, const DecompositionSettings& s = {});

// Exact mass properties of a closed, outward-wound mesh (signed tetrahedra).
MassProperties mesh_mass_properties(const geometry::Mesh& mesh);

// The connected components of the triangles (shared vertices), as a shell
// index per triangle; returns the shell count.
int shell_of_triangles(const geometry::Mesh& mesh, std::vector<int>& shell);

// Volume of the convex hull of the points (Qhull); 0 if they are fewer than 4
// or flat. Optionally its vertices and triangles (outward wound).
double hull_volume(const Eigen::MatrixX3d& points, Eigen::MatrixX3d* hull_vertices = nullptr,
                   Eigen::MatrixX3i* hull_triangles = nullptr);

}  // namespace eigenhand::validate
