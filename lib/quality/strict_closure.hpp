// A second form-closure test, by linear programming and without a convex
// hull, to check the Qhull one (gws.hpp) against: is the origin strictly
// inside conv(W), W the 6 x N scaled wrench points of the norm-1 GWS?
//
//     maximize t   subject to   W y = 0,   1'y = 1,   y_i >= t  (i = 1..N),
//
// over y in R^N and t in R (both free). Claim: the origin is in the interior
// of conv(W) iff  (a) W spans R^6 affinely  and  (b) t* > 0.
//
// Why. For a finite set, the relative interior of its convex hull is exactly
// the set of its strictly positive convex combinations (Rockafellar, Convex
// Analysis, Thm 6.9). Direct argument: if x = sum l_i w_i with every l_i > 0,
// any direction d = sum m_i w_i with sum m_i = 0 (any direction of the affine
// hull) gives x + s d = sum (l_i + s m_i) w_i, still a convex combination for
// small |s|: x is relatively interior. Conversely, if x is relatively interior
// and c = (1/N) sum w_i, then z = x - s (c - x) is in conv(W) for some small
// s > 0, and x = (z + s c) / (1 + s) puts weight >= s / ((1 + s) N) > 0 on
// every w_i. So t* > 0 iff the origin is in the RELATIVE interior. That is the
// interior of conv(W) in R^6 only when the affine hull is all of R^6 (a flat
// set of points, e.g. +-e_1..+-e_5 in R^6, has t* = 1/10 but no interior at
// all), hence condition (a), checked by the same rank rule as the hull
// (quality::affine_rank). Given (a), the LP is always feasible (the origin
// has affine coordinates) and bounded (t <= 1/N), so t* is finite: negative
// when the origin is outside conv(W), 0 on its boundary.
//
// Solved with Ipopt (solvers/ipopt_qp.hpp) as a SparseQp with H = 0; about
// 15 ms for a 4-contact soft grasp (109 unknowns): a check, not the
// production path.
#pragma once

#include <Eigen/Core>
#include <string>

#include "solvers/qp_types.hpp"

namespace eigenhand::quality {

// Strictly inside iff t* > kStrictWeightTolerance (weights sum to 1, so t* is
// at most 1/N; Ipopt is asked for 1e-12).
constexpr double kStrictWeightTolerance = 1e-9;

struct StrictClosure {
  bool strictly_inside = false;
  double t = 0.0;        // min_i y_i at Ipopt's solution (t*); 0 when not solved
  double residual = 0.0;  // ||W y||_2 + |1'y - 1| at that solution
  int rank = 0;           // affine rank of W; the LP runs only when it is 6
  solvers::QpStatus solver = solvers::QpStatus::not_run;
  std::string message;
  bool solved() const { return solver == solvers::QpStatus::optimal; }
};

StrictClosure strict_form_closure_lp(const Eigen::MatrixXd& wrenches);

}  // namespace eigenhand::quality
