// Form closure in the sense of the thesis' pool (§6.4.2): the contacts can
// apply a null resultant wrench to the object inside their friction
// constraints, with a nonzero total normal force, disregarding kinematics
// and actuation (GraspIt!'s Grasp Wrench Space test, Ferrari & Canny 1992,
// in the form of conventions.md's global design QP, which needs every grasp
// to admit G x = 0, sum(nu) = F, x in the friction cones).
//
// With the edge-form generators of grasp::GraspBlocks (unit normal force per
// column, lib/contact/wrench_samples.hpp), the total normal force is the sum
// of all generator weights, so the test is
//
//     minimize ||W G y||^2   subject to   1'y = 1,  y >= 0,
//     W = diag(1, 1, 1, 1/rho, 1/rho, 1/rho)   (rho = model.length_scale),
//
// solved with solvers::solve_lsq_active_set (Ipopt as a fallback if it
// reports trouble); form-closed iff the optimal ||W G y|| <= 1e-9 (newtons
// per newton of total normal force).
#pragma once

#include "lib/grasp/grasp_blocks.hpp"
#include "lib/model/hand_model.hpp"

namespace eigenhand::analysis {

constexpr double kFormClosureTolerance = 1e-9;

// `residual` (optional) receives the optimal ||W G y||. Throws
// std::runtime_error if no solver reaches an optimum.
bool form_closed(const model::HandModel& m, const grasp::GraspBlocks& b, double* residual = nullptr);

}  // namespace eigenhand::analysis
