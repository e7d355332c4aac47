// Grasp wrench space quality (thesis §2.1.3; Ferrari & Canny 1992): the norm-1
// GWS is the convex hull of every contact's wrenches of unit normal force,
// and its epsilon is the radius of the largest origin-centred ball inside it
// (the worst-case disturbance the grasp resists per newton of total normal
// force); the thesis prunes grasps with epsilon below 0.05 (§6.3).
//
// The wrench points are the columns of blocks::GraspBlocks::G (the edge-form
// generators of lib/contact/wrench_samples.hpp: [n;0] and [n;0] + w_j per
// contact, moved to the object origin), with the torque rows divided by rho,
// so that a wrench's size is ||(f, tau/rho)|| as conventions.md measures it.
// Since c = s[n;0] + sum_j beta_j([n;0] + w_j) with unit total weight spans
// exactly the friction set at unit normal force, their hull is the norm-1 GWS.
//
// The hull is computed by reentrant Qhull (libqhull_r, one qhT per call, so
// calls are thread-safe). See gws.cpp for the options and degeneracy rules.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "lib/blocks/grasp_blocks.hpp"
#include "lib/model/hand_model.hpp"
#include "lib/pool/pool.hpp"

namespace eigenhand::quality {

enum class GwsStatus {
  ok,               // full-dimensional hull, origin strictly inside: form-closed, epsilon > 0
  not_form_closed,  // full-dimensional hull, origin outside or on its boundary: epsilon <= 0 (signed, see below)
  degenerate,       // the points do not span R^6 affinely (or Qhull finds them flat): epsilon = volume = 0
  error,            // NaN/Inf input or a Qhull failure: message says what; epsilon = volume = 0
};
const char* to_string(GwsStatus s);

// Form-closed (status ok) iff epsilon > kEpsilonTolerance * scale, scale = the
// largest |coordinate| of the points (for grasps ~1: a unit normal force). The
// value matches lib/analysis/form_closure's 1e-9 and sits far above Qhull's
// rounding (~1e-15 * scale).
constexpr double kEpsilonTolerance = 1e-9;
// Singular values of the centred points below this times max(largest singular
// value, scale) count as zero when deciding whether the points span R^6.
constexpr double kRankTolerance = 1e-9;

struct GwsQuality {
  // min over hull facets of the origin's signed distance to the facet plane
  // (positive inside): the inscribed-ball radius when the origin is inside;
  // <= 0 when it is not (then -epsilon is the largest violation of a facet
  // inequality, not a distance to the hull). 0 for degenerate and error.
  double epsilon = 0.0;
  double volume = 0.0;  // 6-D volume of the hull in the scaled wrench coordinates (0 if not asked for)
  int facets = 0;       // hull facets (after Qhull's merging of coplanar ones)
  double width = 0.0;   // bound on epsilon's error from Qhull (facet width; joggle size with QJ)
  int points = 0;       // wrench points given
  int rank = 0;         // affine dimension of the points (6 unless degenerate)
  GwsStatus status = GwsStatus::error;
  std::string message;  // why, for degenerate and error; notes (e.g. joggled input) otherwise
  bool form_closed() const { return status == GwsStatus::ok; }
};

// A contact given directly in the base frame (tests, other front ends).
struct GwsContact {
  Eigen::Vector3d point = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::UnitX();  // normal unit, into the object
  double friction = 0.0;
  model::ContactModel model = model::ContactModel::pcwf;
  double torsion = 0.0;  // soft only, m
};

// 6 x N wrench points, built exactly as blocks::build_grasp_blocks builds G
// (same generators, same order), torque rows divided by rho.
Eigen::MatrixXd gws_wrenches(const std::vector<GwsContact>& contacts, const Eigen::Vector3d& object_origin,
                             int friction_edges, double rho);
// The same from per-grasp blocks: b.G with its torque rows divided by rho.
Eigen::MatrixXd gws_wrenches(const blocks::GraspBlocks& b, double rho);

// rho for a pool grasp: its object_radius when the pool gives one, else the
// design's length_scale.
double gws_length_scale(const model::HandModel& m, const pool::Grasp& g);

// Affine dimension of the columns of `points` (0 for fewer than two distinct points).
int affine_rank(const Eigen::MatrixXd& points, double rel_tol = kRankTolerance);

// Epsilon and volume of conv(columns of `wrenches`), a 6 x N matrix. Never
// throws: every failure is a status with a message.
// `volume` false skips the volume (about a tenth of Qhull's time in 6-D:
// the planner's closings and its potential-quality energy need only epsilon).
GwsQuality gws_quality(const Eigen::MatrixXd& wrenches, bool volume = true);

// Epsilon alone, by an expanding hull: Qhull on a subset of the points (the
// extremes both ways along the cloud's 6 principal axes), then, round by
// round, the farthest point beyond the subset hull's nearest facet is added
// to the same hull (qh_addpoint), until the nearest facet has no point
// beyond it (to 1e-12 times the coordinate scale plus the facet's width).
// That facet is then a facet of the whole hull, whose inscribed ball is at
// least the subset's, so epsilon is its distance: the same epsilon and
// status as gws_quality(w, false), to `width`, from a hull of a tenth of the
// points (the stable grasps of `bench candidates -n 100`: 10 rounds on
// average, at most 22, 21 of 209 points). `facets` counts the subset hull's facets;
// volume is 0. Anything else (not form-closed, degenerate, a Qhull failure on
// a subset, no progress) is gws_quality(w, false) itself.
GwsQuality gws_epsilon(const Eigen::MatrixXd& wrenches);

// Of a pool grasp whose blocks `b` were built from `g` (blocks::build_grasp_blocks).
GwsQuality grasp_quality(const model::HandModel& m, const pool::Grasp& g, const blocks::GraspBlocks& b,
                         bool volume = true);
GwsQuality grasp_epsilon(const model::HandModel& m, const pool::Grasp& g, const blocks::GraspBlocks& b);

}  // namespace eigenhand::quality
