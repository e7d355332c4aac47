// The potential quality of a pre-grasp (thesis §5.3.2, (5.1)): a grasp wrench
// space built as if every desired contact touched the object, each contact's
// wrenches scaled by its closeness 1 - Delta_i (Delta_i of (4.5)), contacts
// with 1 - Delta_i <= 0 left out:
//     GWS = ConvexHull( U_i (1 - Delta_i) R_i U_j w_ij )          (5.1)
// and its Ferrari-Canny epsilon is the quality (signed: negative when the
// origin lies outside, 0 when the hull is flat). Unlike the contact-distance
// energy it rewards postures that would hold the object, not ones that only
// envelop it (a fingertip pinch of a thin object). Each contact is a point
// contact with Coulomb friction, linearized in `friction_edges` edges, at the
// desired contact's point with its outward normal as the force direction.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "lib/quality/gws.hpp"

namespace eigenhand::planner {

struct PotentialContact {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   // object frame
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  // unit, from the hand toward the object
  double delta = 0.0;                                  // (4.5)
};

struct PotentialQualitySettings {
  double friction = 0.5;   // the closing's default
  int friction_edges = 4;  // edges of each linearized cone (the GWS prune's default)
  double rho = 0.05;       // m: torque scale of the wrench norm (the design's length_scale)
};

// (5.1) about `origin` (object frame). Never throws (gws_quality's statuses).
quality::GwsQuality potential_quality(const std::vector<PotentialContact>& contacts, const Eigen::Vector3d& origin,
                                      const PotentialQualitySettings& settings);

}  // namespace eigenhand::planner
