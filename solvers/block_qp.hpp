// The block-diagonal least-squares QP of global design optimization (thesis
// §6.4.2): many small blocks, one per grasp, coupled only through a few
// shared parameters p (tendon offsets, stiffnesses):
//
//   minimize   sum_j || M_j x_j - B_j p - a_j ||^2
//   subject to Aeq_j x_j = beq_j,  x_j >= 0        (every block j)
//              p_lower <= p <= p_upper,  C p = d   (shared)
//
// Its KKT system is an arrowhead: block-diagonal plus a dense border in p.
// Backends: Ipopt on the sparse assembly (block_qp_ipopt.hpp, the
// reference) and a structure-exploiting interior-point method
// (block_qp_ipm.hpp) whose cost is linear in the number of blocks; the front
// door (solve.hpp) chooses between them. This header is the problem and
// result only: it includes no backend.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "solvers/qp_types.hpp"

namespace eigenhand::solvers {

struct QpBlock {
  Eigen::MatrixXd M;     // r_j x n_j
  Eigen::MatrixXd B;     // r_j x P
  Eigen::VectorXd a;     // r_j
  Eigen::MatrixXd Aeq;   // e_j x n_j
  Eigen::VectorXd beq;   // e_j
  // Aeq has full row rank: its dependent rows were dropped already
  // (solvers/presolve.hpp), so a backend does not test it again.
  bool independent_rows = false;
};

struct BlockQp {
  std::vector<QpBlock> blocks;
  Eigen::VectorXd p_lower, p_upper;  // P; +-infinity allowed
  Eigen::MatrixXd C;                 // c x P (may have 0 rows)
  Eigen::VectorXd d;                 // c
  int shared() const { return static_cast<int>(p_lower.size()); }
  // Empty string when sizes agree and data are finite; else what is wrong.
  std::string validate() const;
};

struct BlockQpResult {
  QpStatus status = QpStatus::not_run;
  std::vector<Eigen::VectorXd> x;     // per block
  Eigen::VectorXd p;
  double objective = 0.0;
  std::vector<double> block_residual;  // ||M_j x_j - B_j p - a_j|| per block
  // KKT measures at the returned point (computed from the problem data):
  double primal_residual = 0.0;       // max |Aeq x - beq|, |C p - d|, bound violation
  double dual_residual = 0.0;         // stationarity, relative to the gradient scale
  double complementarity = 0.0;       // max |mu_i * slack_i|
  int iterations = 0;
  double seconds = 0.0;
  std::string backend, message;
  std::string kkt;       // ipm: how the shared system was solved, "dense_schur" or "sparse_cholmod"
  std::string fallback;  // empty, or what the front door (solve.hpp) did after the first run failed
};

// Objective, per-block residuals and KKT measures of (x, p) with equality
// multipliers (lambda_j per block, nu for C) recovered by least squares.
// Shared by every backend so that they report the same numbers.
void evaluate_block_solution(const BlockQp& qp, BlockQpResult& result);

}  // namespace eigenhand::solvers
