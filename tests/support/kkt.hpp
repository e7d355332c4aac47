// KKT residuals of a solution of min ||A y - f||^2, E y = b, y >= 0, computed
// from the problem data alone, so that any backend can be checked the same way.
#pragma once

#include <algorithm>

#include "solvers/qp_types.hpp"

namespace eigenhand::test {

struct LsqKkt {
  double primal = 0;           // ||E y - b||_inf
  double min_y = 0;            // min_j y_j
  double min_mu = 0;           // min_j mu_j, mu = grad - E' lambda
  double complementarity = 0;  // max_j |mu_j y_j|
  // max(||grad||_inf, ||E' lambda||_inf, 1e-6 * (gradient size that a
  // residual the size of the data would give)): the floor keeps relative
  // checks meaningful at a zero optimum, where the gradient is pure rounding.
  double grad_scale = 1;
};

inline LsqKkt lsq_kkt(const solvers::LsqProblem& p, const Eigen::VectorXd& y, const Eigen::VectorXd& lambda) {
  LsqKkt k;
  const Eigen::VectorXd g = 2.0 * p.A.transpose() * (p.A * y - p.f);
  const Eigen::VectorXd Etl = p.E.rows() ? Eigen::VectorXd(p.E.transpose() * lambda) : Eigen::VectorXd::Zero(y.size());
  const Eigen::VectorXd mu = g - Etl;
  k.primal = p.E.rows() ? (p.E * y - p.b).cwiseAbs().maxCoeff() : 0.0;
  k.min_y = y.size() ? y.minCoeff() : 0.0;
  k.min_mu = mu.size() ? mu.minCoeff() : 0.0;
  k.complementarity = y.size() ? mu.cwiseProduct(y).cwiseAbs().maxCoeff() : 0.0;
  const double a = p.A.size() ? p.A.cwiseAbs().maxCoeff() : 0.0;
  const double natural = 2.0 * a * (p.f.cwiseAbs().sum() + a * y.cwiseAbs().sum());
  k.grad_scale = std::max({g.size() ? g.cwiseAbs().maxCoeff() : 0.0, Etl.size() ? Etl.cwiseAbs().maxCoeff() : 0.0,
                           1e-6 * natural, 1e-300});
  return k;
}

}  // namespace eigenhand::test
