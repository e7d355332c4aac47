// Collision primitives as triangle meshes: a box, a cylinder and a sphere
// tessellated, and meshes merged under a pose. Every shape becomes a mesh so
// that all queries go through FCL's exact triangle-triangle distance (its GJK
// paths for primitives have had frame and accuracy bugs,
// FCL issues #127, #275, #508); the price is that a cylinder or sphere is a
// polyhedron (inscribed, with the tessellation below), which is stated with
// every result that depends on it.
#pragma once

#include <Eigen/Geometry>

#include "lib/geometry/mesh.hpp"

namespace eigenhand::geometry {

struct Tessellation {
  int cylinder_sides = 32;     // a cylinder is a prism over an inscribed regular polygon
  int sphere_subdivisions = 2;  // an icosahedron subdivided this many times, projected (320 faces)
};

Mesh box_mesh(const Eigen::Vector3d& size);  // centred, edges along the axes
Mesh cylinder_mesh(double radius, double length, int sides);  // axis z, centred
Mesh sphere_mesh(double radius, int subdivisions);

// Appends `part`, moved by `pose`, to `into` (vertex normals recomputed).
void append_mesh(Mesh& into, const Mesh& part, const Eigen::Isometry3d& pose);

}  // namespace eigenhand::geometry
