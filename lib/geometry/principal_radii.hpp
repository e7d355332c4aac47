// Principal radii of curvature of one body at a point, m: what a curvature
// fit (lib/geometry/curvature.hpp) gives and what the soft-finger model
// (lib/contact/soft_finger.hpp) takes. +infinity is a flat direction; a
// concave direction has a negative radius; 0 is invalid.
#pragma once

#include <array>

namespace eigenhand::geometry {

using PrincipalRadii = std::array<double, 2>;

}  // namespace eigenhand::geometry
