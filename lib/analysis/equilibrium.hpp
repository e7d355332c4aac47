// Per-grasp quasistatic equilibrium (thesis §6.3; conventions "Per-grasp
// analysis"): with contact-force weights y >= 0 (edge form) and tendon
// tensions delta >= 0,
//     minimize ||W (G y + w_ext)||^2  subject to  J_c' D y - J_d' delta = tau_spring,
// or with delta fixed (tendon_force set): J_c' D y = tau_spring + J_d' delta;
// w_ext is an external wrench on the object (its weight, say; zero by
// default: the thesis' analysis, which knows nothing of the object's mass).
// Verdict: slip if infeasible; stable if ||W (G y + w_ext)|| <=
// stable_tolerance * sum(nu); otherwise unbalanced. A solver failure is its
// own status.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lib/blocks/grasp_blocks.hpp"
#include "solvers/qp_types.hpp"
#include "solvers/solve.hpp"

namespace eigenhand::analysis {

enum class GraspStatus { stable, unbalanced, slip, solver_failure };
const char* to_string(GraspStatus s);

struct EquilibriumSettings {
  std::optional<double> tendon_force;  // N, every actuator; unset: tensions are unknowns
  // active_set or ipopt (solvers/solve.hpp, which owns the fallback).
  solvers::Backend backend = solvers::Backend::active_set;
  bool fallback_to_ipopt = true;  // retry with Ipopt when the active-set solver reports trouble
  solvers::ActiveSetSettings active_set;
  // Joints whose balance the QP asks for; unset: all. The closing simulation
  // leaves out joints that still move freely (they sit at their spring-tendon
  // equilibrium by construction, and contacts cannot load them).
  std::optional<std::vector<int>> balanced_dofs;
  // Joints resting on a mechanical stop: (dof, +1) at its upper limit, (dof,
  // -1) at its lower. The stop adds an unknown torque that can only push away
  // from the limit (one more nonnegative unknown per stop, after the tensions).
  std::vector<std::pair<int, int>> stops;
  // Wrench the world applies to the object besides the contacts (N and N m,
  // base frame, about the grasp's object_origin as G's columns are).
  Eigen::Matrix<double, 6, 1> external_wrench = Eigen::Matrix<double, 6, 1>::Zero();
  // Warm start for the active-set backend (empty: none): the y of a solve
  // with the same blocks, tendon force, balanced dofs and stops, whatever its
  // external wrench (the loaded QPs of a closing). The optimum is the same
  // from any start; only the path to it is shorter. Ignored when infeasible.
  Eigen::VectorXd start;
  bool IsValid(std::string* why) const;
};

struct EquilibriumResult {
  GraspStatus status = GraspStatus::solver_failure;
  double unbalanced = 0.0;          // ||W (G y + w_ext)||: force (N) and torque / rho
  double total_normal_force = 0.0;  // sum of nu, N
  Eigen::VectorXd normal_forces;    // nu per contact, N
  Eigen::VectorXd tendon_forces;    // delta per actuator, N
  double joint_residual = 0.0;      // ||hand equilibrium residual||_inf, N m (least achievable when slipping)
  Eigen::Matrix<double, 6, 1> object_wrench = Eigen::Matrix<double, 6, 1>::Zero();  // G y, unscaled
  solvers::QpStatus solver_status = solvers::QpStatus::not_run;
  std::string backend;  // which solver gave the answer
  std::string fallback;  // empty, or the fallback the solver front door took (solvers::QpResult::fallback)
  int iterations = 0;
  double seconds = 0.0;
  std::string message;
  Eigen::VectorXd y, lambda;  // solver variables (generator weights, then free tensions, then stop torques)
};

// The QP in the solvers' least-squares form (exposed so that tests can hand it
// to a second solver and check KKT conditions).
solvers::LsqProblem equilibrium_problem(const model::HandModel& m, const blocks::GraspBlocks& b,
                                        const EquilibriumSettings& s);

EquilibriumResult analyze_equilibrium(const model::HandModel& m, const blocks::GraspBlocks& b, const EquilibriumSettings& s);

// The same verdict, bit for bit, from the QP that equilibrium_problem(m, b, s)
// builds, given: for a grasp analyzed under several external wrenches (loads,
// capacities), whose QPs differ only in the objective's right-hand side,
// build it once and set that side per wrench (set_external_wrench), and
// pass one `reuse` to each solve (what the active set derives from the QP's
// matrices is then derived once; solvers::ActiveSetReuse).
EquilibriumResult analyze_equilibrium(const model::HandModel& m, const blocks::GraspBlocks& b, const EquilibriumSettings& s,
                                      const solvers::LsqProblem& p, solvers::ActiveSetReuse* reuse = nullptr);
// Sets p's objective right-hand side to the external wrench w, as
// equilibrium_problem forms it (the rest of the QP does not depend on w).
void set_external_wrench(const model::HandModel& m, const Eigen::Matrix<double, 6, 1>& w, solvers::LsqProblem& p);

// How much of a load a grasp carries: the largest t in [0, max_multiple]
// such that the grasp still balances s.external_wrench + t * load (status
// stable). The leftover ||W (G y + w_ext + t load)|| minimized over the same
// feasible y is convex in t, so the t it balances form an interval from 0
// (the grasp must balance t = 0, which is not checked): found by doubling
// from t = 1, then bisection until the bracket is within rel_tol of its
// upper end (t below 1 the same way). A solve that fails counts as not
// balanced and is counted in `failures`.
struct LoadCapacity {
  double multiple = 0.0;  // the largest t found balanced (max_multiple: never lost)
  int solves = 0, failures = 0;
};
// `at_one`: the result of analyze_equilibrium with these settings and the
// external wrench s.external_wrench + 1 * load (the same start), when the
// caller has solved that QP already (the closing's loads hold it): the
// first solve, taken as it is. `reuse`: shared by the solves (one of the
// caller's, e.g. the one its loaded QPs used; otherwise one of its own).
LoadCapacity load_capacity(const model::HandModel& m, const blocks::GraspBlocks& b, const EquilibriumSettings& s,
                           const Eigen::Matrix<double, 6, 1>& load, double max_multiple = 1024.0,
                           double rel_tol = 1e-2, const EquilibriumResult* at_one = nullptr,
                           solvers::ActiveSetReuse* reuse = nullptr);

}  // namespace eigenhand::analysis
