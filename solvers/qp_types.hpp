// Problem and result types shared by every QP backend in solvers/ (each
// backend's settings are in its own header: ActiveSetSettings, IpoptSettings,
// IpmSettings). Problems are plain data; a backend takes a problem and settings and returns
// a result whose status says what happened (a failure is a status, never an
// exception or a silent zero).
#pragma once

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <string>

namespace eigenhand::solvers {

enum class QpStatus {
  optimal,          // KKT conditions met to the settings' tolerances
  infeasible,       // no y >= 0 satisfies the equalities (within tolerance)
  iteration_limit,  // stopped at max_iterations; y is the last iterate
  numerical_error,  // the backend could not make progress (rank trouble, NaN)
  invalid_problem,  // sizes disagree or the data holds NaN/Inf
  not_run,
};
const char* to_string(QpStatus status);

// Dense nonnegative least-squares QP with equalities:
//   minimize ||A y - f||^2   subject to   E y = b,   y >= 0.
// The per-grasp equilibrium QP has this shape once friction cones are written
// in edge form (every unknown is a nonnegative generator weight).
struct LsqProblem {
  Eigen::MatrixXd A;  // m x n
  Eigen::VectorXd f;  // m
  Eigen::MatrixXd E;  // p x n
  Eigen::VectorXd b;  // p
};

// General sparse convex QP:
//   minimize 1/2 y' H y + c' y   subject to   Aeq y = beq,  Ain y <= bin,  lb <= y <= ub
// H holds both triangles (symmetric). Infinite bounds are +-infinity.
struct SparseQp {
  Eigen::SparseMatrix<double> H;    // n x n, symmetric
  Eigen::VectorXd c;                // n
  Eigen::SparseMatrix<double> Aeq;  // p x n
  Eigen::VectorXd beq;              // p
  Eigen::SparseMatrix<double> Ain;  // q x n (may have 0 rows)
  Eigen::VectorXd bin;              // q
  Eigen::VectorXd lb, ub;           // n
};

struct QpResult {
  QpStatus status = QpStatus::not_run;
  Eigen::VectorXd y;          // primal solution
  Eigen::VectorXd lambda;     // equality multipliers (convention: grad = E' lambda + mu, mu >= 0)
  double objective = 0.0;     // value of the problem's own objective at y
  double equality_residual = 0.0;  // ||E y - b||_inf (for infeasible: the least achievable)
  int iterations = 0;
  double seconds = 0.0;
  std::string backend;        // "active_set", "ipopt", ...
  std::string message;        // the backend's own words on how it ended
  std::string fallback;       // empty, or what the front door (solve.hpp) did after the first backend's failure
};

}  // namespace eigenhand::solvers
