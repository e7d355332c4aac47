// Equilibrium feasibility, what the thesis's pool (§6.4.2) calls form
// closure: the contacts can apply a null resultant wrench to the object
// inside their friction constraints, with a nonzero total normal force,
// disregarding kinematics and actuation — what the global design QP needs of
// every grasp (G x = 0, sum(nu) = F, x in the friction cones;
// docs/conventions.md). It is weaker than form closure in the grasp wrench
// space sense (lib/quality/gws.hpp: the contacts resist every wrench; Ferrari
// & Canny 1992): a frictionless antipodal pinch is feasible but not
// GWS-form-closed. Messages and reports keep the thesis's word.
//
// With the edge-form generators of blocks::GraspBlocks (unit normal force per
// column, lib/contact/wrench_samples.hpp), the total normal force is the sum
// of all generator weights, so the test is
//
//     minimize ||W G y||^2   subject to   1'y = 1,  y >= 0,
//     W = diag(1, 1, 1, 1/rho, 1/rho, 1/rho)   (rho = model.length_scale),
//
// solved with solvers::solve_lsq_active_set (Ipopt as a fallback if it
// reports trouble); feasible iff the optimal ||W G y|| <= 1e-9 (newtons per
// newton of total normal force).
#pragma once

#include "lib/blocks/grasp_blocks.hpp"
#include "lib/model/hand_model.hpp"

namespace eigenhand::analysis {

constexpr double kEquilibriumFeasibilityTolerance = 1e-9;

// `residual` (optional) receives the optimal ||W G y||. Throws
// std::runtime_error if no solver reaches an optimum.
bool equilibrium_feasible(const model::HandModel& m, const blocks::GraspBlocks& b, double* residual = nullptr);

}  // namespace eigenhand::analysis
