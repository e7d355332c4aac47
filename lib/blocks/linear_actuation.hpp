// Actuation torques linear in the free design parameters (thesis §6.4.2, App. B):
//     tau(q; p) = J_d(q; p)' delta + tau_spring(q; p) = B(q) p + a(q)
// over the free parameters p. For gripper2f this is the closed form
// tau_i = delta (l_i cos(q_i/2) + r sin(q_i/2)) - k_i q_i. Rather than a
// derivation per design, B and a are read off the routing-point model by
// central differences (exact for a linear map up to rounding), and linearity
// is then verified at the corners of the parameter box: a design whose torques
// are not linear over its bounds is refused with the parameter named.
//
// The parameters move routing points, pulley radii and springs, never the
// kinematic tree (a link length is folded in at load and cannot be free,
// lib/model/design_loader.cpp), so every perturbed torque reuses the
// posture's link poses; only the tendon Jacobian is evaluated again per
// perturbation that moves routing points or pulleys, because a segment's
// direction depends on where its routing points sit (a spring parameter leaves
// the routes as they are: their tendon torques are evaluated once), and within one posture each
// routing point's Jacobian is evaluated once (PointJacobians: a tendon-offset parameter moves a
// single routing point, the other segments keep theirs). The perturbed actuations themselves do not depend on the
// posture: ActuationLinearization resolves them once for a whole pool.
#pragma once

#include <Eigen/Geometry>
#include <deque>
#include <string>
#include <vector>

#include "lib/model/hand_model.hpp"

namespace eigenhand::blocks {

struct LinearActuation {
  Eigen::MatrixXd B;  // dofs x free parameters
  Eigen::VectorXd a;  // dofs
};

// The joint torque of tendons (each actuator at `tendon_force`) and springs at
// posture q for full parameter vector `values`.
Eigen::VectorXd actuation_torque(const model::HandModel& m, const std::vector<double>& values, const Eigen::VectorXd& q,
                                 double tendon_force);

// The same for an actuation already resolved, at posture q whose link poses
// are `poses` (model::forward_kinematics of q). Throws std::invalid_argument
// if a tendon segment has zero length.
Eigen::VectorXd actuation_torque(const model::HandModel& m, const model::ResolvedActuation& act, const Eigen::VectorXd& q,
                                 const std::vector<Eigen::Isometry3d>& poses, double tendon_force);

// The Jacobians (3 x dofs, linear velocity) of the routing points met at one posture, by link and
// world point: the perturbed routings share every routing point but the one a parameter moves.
class PointJacobians {
 public:
  // model::point_jacobian of world point p on link `link`, evaluated on first use.
  const Eigen::MatrixXd& get(const model::HandModel& m, const std::vector<Eigen::Isometry3d>& poses, int link,
                             const Eigen::Vector3d& p);

 private:
  struct Entry {
    int link = 0;
    Eigen::Vector3d p;
    Eigen::MatrixXd J;
  };
  std::deque<Entry> entries_;  // (a deque: get's references survive later insertions)
  Eigen::MatrixXd Jw_;         // the angular part, unused
};

// B, a around the parameter values `values` for the parameters `free`
// (indices into m.parameters) with bounds [lower, upper], at any posture.
class ActuationLinearization {
 public:
  // Throws std::invalid_argument if a parameter folded into a product at load
  // (Parameter::folded) is free or given a value other than its load-time one.
  ActuationLinearization(const model::HandModel& m, const std::vector<double>& values, const std::vector<int>& free,
                         const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, double tendon_force);

  // B, a at posture q with link poses `poses`. Throws std::invalid_argument
  // naming the parameter if the torque is not linear over [lower, upper]
  // (relative 1e-9).
  LinearActuation at(const model::HandModel& m, const Eigen::VectorXd& q,
                     const std::vector<Eigen::Isometry3d>& poses) const;

 private:
  // Where the linearity is checked: the free parameters at p, and the
  // actuation resolved there.
  struct Probe {
    Eigen::VectorXd p;
    model::ResolvedActuation act;
    std::string where;
  };
  // The joint torque of actuation `act`, whose tendon routes are route set `id`: the tendon part
  // J_d' delta is evaluated once per posture and route set (`tendon`, filled on first use), so a
  // perturbation that moves only springs reuses its route set's tendon Jacobian.
  Eigen::VectorXd torque(const model::HandModel& m, const model::ResolvedActuation& act, int id,
                         const Eigen::VectorXd& q, const std::vector<Eigen::Isometry3d>& poses,
                         std::vector<Eigen::VectorXd>& tendon, PointJacobians& points) const;
  // model::tendon_jacobian with the routing points' Jacobians from `points` (the same bits).
  static bool tendon_jacobian(const model::HandModel& m, const model::ResolvedActuation& act,
                              const std::vector<Eigen::Isometry3d>& poses, PointJacobians& points, Eigen::MatrixXd& Jd);
  // Index of act's routes among route_sets_ (exact comparison), added if new.
  int route_set(const model::ResolvedActuation& act);
  double tendon_force_;
  Eigen::VectorXd p0_, h_;
  model::ResolvedActuation base_;
  std::vector<model::ResolvedActuation> plus_, minus_;  // per free parameter: at p0 +- h
  std::vector<Probe> probes_;
  // The distinct tendon routings among base_, plus_, minus_ and the probes (the first actuation
  // that has each, copied), and which one each actuation has.
  std::vector<model::ResolvedActuation> route_sets_;
  int base_id_ = 0;
  std::vector<int> plus_id_, minus_id_, probe_id_;
};

// One posture: forward kinematics once, then ActuationLinearization::at.
LinearActuation linear_actuation(const model::HandModel& m, const std::vector<double>& values,
                                 const std::vector<int>& free, const Eigen::VectorXd& lower,
                                 const Eigen::VectorXd& upper, const Eigen::VectorXd& q, double tendon_force);

}  // namespace eigenhand::blocks
