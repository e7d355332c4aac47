// The region a stroke covers, as contours for the coverage rasterizer: a
// quadrilateral per segment, a piece per join (round, miter within SVG's
// default limit of 4, else bevel) and per cap (butt, round, square). All
// pieces are wound one way, so that their union (coverage clamped at 1)
// paints each pixel once; a ring (a rectangle's or a circle's outline) is an
// outer contour and a reversed inner one.
#pragma once

#include <vector>

#include "lib/render/coverage_raster.hpp"

namespace eigenhand::render {

enum class LineCap { butt, round, square };
enum class LineJoin { miter, round, bevel };

// The stroke of width `width` along `points` (closed: back to the first point). `tolerance` bounds how far
// round pieces may be from true circles (user units).
std::vector<Contour> stroke_path(const std::vector<Eigen::Vector2d>& points, bool closed, double width, LineCap cap,
                                 LineJoin join, double tolerance);
// The stroke of an axis-aligned rectangle (its corners joined by `join`).
std::vector<Contour> stroke_rect(const Eigen::Vector2d& corner, double w, double h, double width, LineJoin join, double tolerance);
// The stroke of a circle: the ring between r - width/2 and r + width/2.
std::vector<Contour> stroke_circle(const Eigen::Vector2d& centre, double r, double width, double tolerance);

}  // namespace eigenhand::render
