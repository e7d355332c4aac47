// The outline of a link's collision geometry in the plane z = 0, which the
// planar builder (planar_builder.hpp) closes with: the convex hull of the
// section of the link's collision mesh (model::load_link_meshes) by that
// plane. For a box whose faces are parallel or perpendicular to z that is the
// box's rectangle exactly; for a cylinder along z the inscribed polygon of its
// tessellation (32 sides); for a cylinder across z a rectangle; for a sphere
// the section of its tessellation; for a mesh the hull of its section (a
// concave section is closed by its hull, so contacts there can sit off the
// surface: the pool loader's geometry check reports them).
#pragma once

#include "lib/geometry/mesh.hpp"
#include "lib/pool/planar_objects.hpp"

namespace eigenhand::pool {

// The convex hull of the points where the mesh's edges cross z = 0 (and of
// its vertices on it), counterclockwise from the point of least (x, y),
// collinear points dropped. Empty when the mesh does not meet the plane in a
// region of positive area.
Polygon2 section_outline(const geometry::Mesh& mesh);

// Andrew's monotone chain: the convex hull of `points`, counterclockwise from
// the point of least (x, y), points on its edges dropped (exact arithmetic on
// the inputs' coordinates, so an axis-aligned rectangle keeps its corners
// bit for bit).
Polygon2 convex_hull(Polygon2 points);

}  // namespace eigenhand::pool
