// One view of one grasp drawn on an SvgCanvas: the triangles of the links (at
// their poses) and of the object, flat-shaded (Lambert, a fixed light in view
// space, both faces lit) and drawn back to front by the depth of their
// centroids (painter's algorithm), then the contacts on top: friction cones
// as translucent fans (the convex hull of the apex and the edge tips), the
// normals, the contact points, the contact forces as arrows of
// scene.force_scale metres per newton and, for an unbalanced grasp, the net
// wrench's force at the object's origin. A point p of the base frame lands at
// (s u, -s v) for the view's (u, v) (svg_view.hpp) and s pixels per metre:
// SVG's y axis points down.
#pragma once

#include <Eigen/Core>
#include <string>

#include "lib/render/scene.hpp"
#include "lib/render/svg_canvas.hpp"
#include "lib/render/svg_view.hpp"

namespace eigenhand::render {

struct PaintStyle {
  std::string palm_colour = "#5d6d85", link_colour = "#8fb0d8", object_colour = "#e0a458";
  std::string cone_colour = "#f2c12e", normal_colour = "#2a9d8f", point_colour = "#1a1a1a";
  std::string force_colour = "#d62828", wrench_colour = "#9b2fae";
  double ambient = 0.35;
  Eigen::Vector3d light = Eigen::Vector3d(-0.35, 0.55, 0.76);  // view space: from the upper left, in front
  double normal_px = 22.0;  // drawn length of normals and cone edges, px
  double point_px = 2.6;    // contact point radius, px
  double line_px = 1.4;
  double head_px = 7.0;
  bool contacts = true;  // cones, normals, points, forces, wrench
  double cone_opacity = 0.3;
};

// (s u, -s v) of p.
Eigen::Vector2d to_canvas(const Eigen::Matrix3d& R, const Eigen::Vector3d& p, double pixels_per_metre);

// The projected box of the grasp's links and object in view `view`, in
// metres (u, -v): what sets a picture's scale.
Box2 geometry_extent(const Scene& scene, const SceneGrasp& g, View view);

void paint_grasp(SvgCanvas& canvas, const Scene& scene, const SceneGrasp& g, View view, double pixels_per_metre,
                 const PaintStyle& style);

// "#rrggbb" of a status: stable green, unbalanced orange, slip red, anything else grey.
std::string status_colour(const std::string& status);

}  // namespace eigenhand::render
