// The global design QP over a grasp pool (thesis §6.4.2; conventions "Global
// design QP"): per-grasp blocks assembled into one block-diagonal problem
// over the contact-force weights x^j of every grasp and the shared free
// parameters p (tendon offsets, stiffnesses, ...):
//
//   minimize  sum_j || J_c^j' D^j x^j + S^j t^j - (B^j p + a^j) ||^2
//   s.t.      G^j x^j = 0,  sum(nu^j) = F,  x^j >= 0   (edge form: friction inside),  t^j >= 0
//             p_min <= p <= p_max,  C p = d
//
// where t^j are the torques of the joints grasp j rests on a stop (S^j: the
// stop's side, +1 upper, -1 lower, in the joint's row; pool::Grasp::stops),
// with the tendon tension fixed (delta, default 1 N) and each grasp's total
// normal force fixed at F (the design's grasp_force). Grasps that cannot meet
// G x = 0 with sum(nu) = F (not form-closed under their contact model) are
// left out and listed. The solver sees a scaled problem (parameters divided by
// their bound magnitude, torques by delta * length_scale) so that every
// backend works on O(1) numbers; results come back in SI units.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "lib/model/hand_model.hpp"
#include "lib/pool/pool.hpp"
#include "solvers/block_qp.hpp"
#include "solvers/solve.hpp"

namespace eigenhand::design {

struct DesignSpec {
  std::vector<int> free;         // indices into HandModel::parameters
  Eigen::VectorXd lower, upper;  // per free parameter
  Eigen::MatrixXd C;             // equalities among free parameters: C p = d
  Eigen::VectorXd d;
  double grasp_force = 0.1;   // N, per grasp
  std::vector<double> grasp_forces;  // N, per pool grasp when they differ (empty: grasp_force for every grasp)
  double tendon_force = 1.0;  // N, every actuator
  bool strict = false;        // a grasp that is not form-closed stops the build
  std::vector<double> values; // full parameter vector the linearization is taken around (design values)
  // Weight of each pool grasp in the objective (its residual counts w times;
  // empty: all 1). Integer weights equal duplicating the grasp.
  std::vector<double> grasp_weight;
  // Workers of build_design_problem over the grasps (>= 1); the problem does
  // not depend on it.
  int threads = 1;
};

// Sets spec.lower/upper to the design's bounds of the parameters in spec.free.
void set_design_bounds(const model::HandModel& m, DesignSpec& spec);

// The design's own choice: every parameter it marks free, within its bounds,
// no equalities, its grasp_force, delta = 1 N, linearized at its values.
DesignSpec default_design_spec(const model::HandModel& m);

struct ExcludedGrasp {
  int grasp = -1;  // index into the pool
  std::string reason;
};

struct DesignProblem {
  solvers::BlockQp qp;           // scaled, as solved
  Eigen::VectorXd p_scale;       // p = p_scale .* p_solver
  double torque_scale = 1.0;     // torque = torque_scale * residual_solver
  std::vector<int> grasp_of_block;
  std::vector<ExcludedGrasp> excluded;
  // Where each block sits in the assembled problem (the Ipopt backend's
  // order: x^1..x^g, r^1..r^g, p; rows: per block its equalities then its
  // residual rows, then C): first index and count.
  std::vector<std::pair<long, long>> block_cols, block_rows;
  // Per block: how many of its x are stop torques (the last ones, one per
  // stop of its grasp, in the grasp's order; pool::Grasp::stops).
  std::vector<Eigen::Index> block_stops;
  // Weight of each block in the objective: its residual rows are scaled by
  // sqrt(w) in `qp`; reported residuals are unweighted (N m).
  std::vector<double> block_weight;
};

// `base` with block j's objective weight multiplied by w[j] (its residual
// rows scaled by sqrt(w[j])): what an iteratively reweighted solve changes.
DesignProblem reweighted_problem(const DesignProblem& base, const std::vector<double>& w);

// Throws std::invalid_argument (non-linear actuation, a non-form-closed grasp
// with strict, no grasp left, inconsistent equalities).
DesignProblem build_design_problem(const model::HandModel& m, const pool::Pool& pool, const DesignSpec& spec);

struct DesignSolution {
  solvers::BlockQpResult solver;      // as the backend returned it (scaled units)
  Eigen::VectorXd p;                  // free parameter values, SI
  double objective = 0.0;             // sum of weighted squared joint-torque residuals, (N m)^2
  std::vector<double> grasp_residual; // per block, N m
  std::vector<int> active;            // per free parameter: -1 at lower bound, +1 at upper, 0 inside
  std::vector<Eigen::VectorXd> stop_torque;  // per block: the magnitude t >= 0 of each stop's torque, N m
};

// The design QP through the solvers' front door (solvers/solve.hpp), which
// owns Ipopt's retry; backend ipm or ipopt. `threads`: the interior point's
// workers over the blocks (its result does not depend on them; Ipopt ignores it).
DesignSolution solve_design(const DesignProblem& problem, solvers::Backend backend, int threads = 1);

// Per-grasp residual of a fixed design (e.g. the baseline): for each block's
// grasp, min_x || J_c' D x - tau(p) || with G x = 0, sum(nu) = F, x >= 0 (the
// design QP with p fixed, which separates per grasp). N m, in block order.
std::vector<double> fixed_design_residuals(const DesignProblem& problem, const Eigen::VectorXd& p);

// Block j's QP at the fixed design: min || M y - (B p_s + a) ||^2 with Aeq y = beq, y >= 0, p_s the
// parameters in the problem's scaling (p / p_scale). fixed_design_residuals solves these.
solvers::LsqProblem fixed_design_block(const DesignProblem& problem, const Eigen::VectorXd& p_scaled, std::size_t j);

}  // namespace eigenhand::design
