// Orthographic views of the base frame: front (from +z: x right, y up), side
// (from +x: -z right, y up), top (from +y: x right, -z up) and isometric
// (from (1,1,1): the base y axis up). A view maps a point p to screen
// coordinates u = r.p (right), v = t.p (up) and a depth d = b.p (towards the
// viewer), with (r, t, b) a right-handed orthonormal triple.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

namespace eigenhand::render {

enum class View { front, side, top, iso };
const char* to_string(View v);
inline constexpr std::array<View, 4> kAllViews = {View::front, View::side, View::top, View::iso};

// Rows: right, up, towards the viewer.
Eigen::Matrix3d view_rotation(View v);

struct Projected {
  double u = 0, v = 0, depth = 0;
};
Projected project(View view, const Eigen::Vector3d& p);

}  // namespace eigenhand::render
