// Planar objects for grasp-pool construction (format eigenhand-objects/1) and
// their exact 2-D geometry in the base x-y plane of a planar hand such as
// designs/gripper2f (objects are prisms along z, seen in cross-section).
//
//   format: eigenhand-objects/1
//   design: gripper2f                 # optional: the design the placements are meant for
//   defaults: {friction: 0.8, model: soft, torsion: 0.002}   # optional, these values
//   objects:
//     - name: pen                     # [A-Za-z0-9_.-]+, unique; grasp ids are NAME-NN
//       shape: circle                 # circle | ellipse | rectangle | rounded_rectangle | polygon
//       size: {radius: 0.005}         # metres, see below
//       friction: 0.6                 # optional per-object contact defaults
//       model: soft                   # optional (pcwf | soft)
//       torsion: 0.002                # optional, soft only (m)
//       placements:                   # one grasp per placement
//         - {x: 0.0, y: 0.1}          # centre in the base frame, m
//         - {x: 0.003, on_palm: true, rotation: 0.2, start: [-0.3, 0, 0]}
//
// size: circle {radius}; ellipse {width, height} (full axes along the
// object's own x and y); rectangle {width, height}; rounded_rectangle
// {width, height, corner_radius} with 0 <= corner_radius <= min(width,
// height)/2; polygon {vertices: [[x, y], ...]} about the object's centre,
// convex, counterclockwise or clockwise, the centre strictly inside.
// placement: x, y of the centre in the base frame (or on_palm: true instead
// of y: the centre is raised until the object rests on the palm's top face,
// y = 0 on gripper2f), rotation about +z in radians (default 0), and optionally the
// fingers' start posture: a list of joint values for every finger, or a map
// finger -> list (fingers named by their joints' prefix: left, right).
// Every error is an io::InputError naming the file and line.
#pragma once

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lib/model/hand_model.hpp"

namespace eigenhand::pool {

enum class PlanarShapeKind { circle, ellipse, rectangle, rounded_rectangle, polygon };
const char* to_string(PlanarShapeKind k);

struct PlanarShape {
  PlanarShapeKind kind = PlanarShapeKind::circle;
  double radius = 0.0;                    // circle
  double width = 0.0, height = 0.0;       // ellipse, rectangles: full extents along the object's x and y
  double corner_radius = 0.0;             // rounded_rectangle
  std::vector<Eigen::Vector2d> vertices;  // polygon, counterclockwise (normalized on load), about the centre
};

struct PlanarPlacement {
  double x = 0.0;
  std::optional<double> y;  // absent when on_palm
  bool on_palm = false;
  double rotation = 0.0;
  // Start posture: "" -> values for every finger; otherwise per finger name.
  std::map<std::string, std::vector<double>> start;
  int line = 0;
};

struct PlanarObject {
  std::string name;
  PlanarShape shape;
  double friction = 0.8;
  model::ContactModel model = model::ContactModel::soft;
  double torsion = 0.002;
  std::vector<PlanarPlacement> placements;
  int line = 0;
};

struct PlanarObjects {
  std::string file;
  std::optional<std::string> design;
  int design_line = 0;
  std::vector<PlanarObject> objects;
};

// Reads and checks an objects file. Throws io::InputError (FILE:LINE).
PlanarObjects load_planar_objects(const std::string& path);

// ---------------------------------------------------------------------------
// 2-D geometry of a placed object (base frame).

// A convex polygon, counterclockwise, in the base frame (e.g. a link's box).
using Polygon2 = std::vector<Eigen::Vector2d>;

class PlacedShape {
 public:
  PlacedShape(const PlanarShape& shape, const Eigen::Vector2d& centre, double rotation);

  const Eigen::Vector2d& centre() const { return centre_; }
  double rotation() const { return rotation_; }

  // Exact signed distance of p to the boundary (negative inside). For the
  // ellipse it is computed by Eberly's robust bisection (to rounding).
  double signed_distance(const Eigen::Vector2d& p) const;

  // h(u) = max over the object of u . x (u need not be unit).
  double support_value(const Eigen::Vector2d& u) const;

  // The points of the object where u . x is largest (u nonzero): one point,
  // or the two ends of a flat edge that is perpendicular to u (within
  // `flat_tolerance` metres of the maximum).
  std::vector<Eigen::Vector2d> support_points(const Eigen::Vector2d& u, double flat_tolerance = 1e-10) const;

  // Separation from a convex polygon Q: > 0 when disjoint (the Euclidean
  // distance, except for the ellipse, where it is measured in the ellipse's
  // normalized frame), 0 when touching, < 0 when overlapping (minus the
  // penetration depth for polygons and rounded shapes). It has the sign of
  // the signed distance between the two sets, which is all root finding on
  // it needs.
  double separation(const Polygon2& q) const;

 private:
  PlanarShape shape_;
  Eigen::Vector2d centre_;
  double rotation_;
  Eigen::Matrix2d rot_;        // object -> base
  Polygon2 core_;              // base frame: the polygon whose Minkowski sum with a disc of radius_ is the object
  double radius_ = 0.0;        // (circle: one point; rectangle, polygon: radius 0; rounded: inner rectangle)
};

// Separation of two convex point sets given by their vertices
// (counterclockwise; p may have 1 or 2 vertices): the Euclidean distance when
// disjoint, minus the penetration depth (least overlap over the edge normals)
// otherwise.
double convex_separation(const Polygon2& p, const Polygon2& q);

}  // namespace eigenhand::pool
