#include "solvers/ipopt_qp.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <vector>

namespace eigenhand::solvers {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
constexpr double kInf = std::numeric_limits<double>::infinity();

// min (y1 - f1)^2 + (y2 - f2)^2  s.t.  y1 + y2 = b, y >= 0.
LsqProblem two_var_lsq(double f1, double f2, double b) {
  LsqProblem p;
  p.A = MatrixXd::Identity(2, 2);
  p.f = VectorXd{{f1, f2}};
  p.E = MatrixXd{{1.0, 1.0}};
  p.b = VectorXd{{b}};
  return p;
}

// Checks the KKT conditions of an LsqProblem at r in the documented sign
// convention 2A'(Ay - f) = E' lambda + mu, mu >= 0, mu_i y_i = 0.
void expect_lsq_kkt(const LsqProblem& p, const QpResult& r, double tol) {
  ASSERT_EQ(r.y.size(), p.A.cols());
  ASSERT_EQ(r.lambda.size(), p.E.rows());
  const VectorXd grad = 2.0 * p.A.transpose() * (p.A * r.y - p.f);
  const VectorXd mu = grad - p.E.transpose() * r.lambda;
  const double scale = std::max({1.0, grad.lpNorm<Eigen::Infinity>(),
                                 (p.E.transpose() * r.lambda).lpNorm<Eigen::Infinity>()});
  EXPECT_LE((p.E * r.y - p.b).lpNorm<Eigen::Infinity>(), tol * std::max(1.0, p.b.lpNorm<Eigen::Infinity>()));
  EXPECT_LE(r.equality_residual, tol * std::max(1.0, p.b.lpNorm<Eigen::Infinity>()));
  EXPECT_GE(r.y.minCoeff(), -1e-9);
  EXPECT_GE(mu.minCoeff(), -tol * scale);
  EXPECT_LE(mu.cwiseProduct(r.y).cwiseAbs().maxCoeff(), tol * scale);
}

TEST(IpoptQp, HandSolvedLsqWithDegenerateBound) {
  // The projection of f = (1, 2) onto y1 + y2 = 1 is (0, 1): y1 sits on its
  // bound with mu1 = 0 (no strict complementarity), and lambda = 2 (y - f)_i = -2.
  // An interior point method gets such a y only to about sqrt(mu): at the
  // default tolerance 1e-10 Ipopt stops at y1 ~ 2e-6 (measured), so y is
  // checked to 1e-5 there and to 1e-7 at tolerance 1e-14; the objective is
  // first-order insensitive and meets 1e-8 either way.
  const LsqProblem p = two_var_lsq(1.0, 2.0, 1.0);
  for (const double tolerance : {1e-10, 1e-14}) {
    SCOPED_TRACE(tolerance > 1e-12 ? "tolerance 1e-10" : "tolerance 1e-14");
    IpoptSettings s;
    s.tolerance = tolerance;
    const double y_tol = tolerance > 1e-12 ? 1e-5 : 1e-7;
    const QpResult r = solve_lsq_ipopt(p, s);
    ASSERT_EQ(r.status, QpStatus::optimal) << r.message;
    EXPECT_EQ(r.backend, "ipopt");
    ASSERT_EQ(r.y.size(), 2);
    EXPECT_NEAR(r.y[0], 0.0, y_tol);
    EXPECT_NEAR(r.y[1], 1.0, y_tol);
    EXPECT_NEAR(r.objective, 2.0, 1e-8);
    ASSERT_EQ(r.lambda.size(), 1);
    EXPECT_NEAR(r.lambda[0], -2.0, 2 * y_tol);
    EXPECT_GT(r.iterations, 0);
    EXPECT_GT(r.seconds, 0.0);
    expect_lsq_kkt(p, r, 1e-7);
  }
}

TEST(IpoptQp, HandSolvedLsqPinsLambdaSign) {
  // f = (0, 3): the projection onto y1 + y2 = 1 is (-1, 2), so y1 = 0 is active:
  // y = (0, 1), grad = 2 (y - f) = (0, -4), lambda = grad_2 = -4 and
  // mu1 = grad_1 - lambda = +4. With the opposite sign mu1 would be -4.
  const LsqProblem p = two_var_lsq(0.0, 3.0, 1.0);
  const QpResult r = solve_lsq_ipopt(p);
  ASSERT_EQ(r.status, QpStatus::optimal) << r.message;
  EXPECT_NEAR(r.y[0], 0.0, 1e-7);
  EXPECT_NEAR(r.y[1], 1.0, 1e-7);
  EXPECT_NEAR(r.objective, 4.0, 1e-8);
  ASSERT_EQ(r.lambda.size(), 1);
  EXPECT_NEAR(r.lambda[0], -4.0, 1e-6);
  const VectorXd mu = 2.0 * (r.y - p.f) - p.E.transpose() * r.lambda;
  EXPECT_NEAR(mu[0], 4.0, 1e-6);
  EXPECT_NEAR(mu[1], 0.0, 1e-6);
  expect_lsq_kkt(p, r, 1e-7);
}

TEST(IpoptQp, InfeasibleEquality) {
  // Mehrotra mode cannot detect infeasibility (it crawled through all 3000
  // iterations, ~1.5 s); the backend must notice the stall and retry without it.
  for (const bool mehrotra : {true, false}) {
    SCOPED_TRACE(mehrotra ? "mehrotra" : "filter line search");
    IpoptSettings s;
    s.mehrotra = mehrotra;
    const QpResult r = solve_lsq_ipopt(two_var_lsq(1.0, 2.0, -1.0), s);
    EXPECT_EQ(r.status, QpStatus::infeasible) << r.message;
    EXPECT_EQ(r.message.rfind("Infeasible_Problem_Detected", 0), 0u) << r.message;
    EXPECT_LT(r.iterations, 100);
    ASSERT_EQ(r.y.size(), 2);
    EXPECT_NEAR(r.equality_residual, 1.0, 1e-6);  // the least achievable, at y = 0
  }
}

TEST(IpoptQp, MoreEqualitiesThanVariables) {
  // Ipopt itself refuses p > n (Not_Enough_Degrees_Of_Freedom); solve_lsq_ipopt keeps an
  // independent row subset. Here E y = b pins y = (0.5, 1), objective (0.5-1)^2 + 1^2 = 1.25.
  LsqProblem p;
  p.A = MatrixXd::Identity(2, 2);
  p.f = VectorXd{{1.0, 0.0}};
  p.E = MatrixXd{{1.0, 0.0}, {0.0, 1.0}, {1.0, 1.0}};
  p.b = VectorXd{{0.5, 1.0, 1.5}};
  const QpResult r = solve_lsq_ipopt(p);
  ASSERT_EQ(r.status, QpStatus::optimal) << r.message;
  EXPECT_NEAR(r.y[0], 0.5, 1e-7);
  EXPECT_NEAR(r.y[1], 1.0, 1e-7);
  EXPECT_NEAR(r.objective, 1.25, 1e-8);
  expect_lsq_kkt(p, r, 1e-7);  // lambda has all 3 entries and satisfies stationarity
  p.b[2] = 2.0;  // now the third row contradicts the first two
  const QpResult bad = solve_lsq_ipopt(p);
  EXPECT_EQ(bad.status, QpStatus::infeasible) << bad.message;
  EXPECT_NEAR(bad.equality_residual, 0.5, 1e-6);
}

TEST(IpoptQp, InconsistentDependentRowsAreInfeasible) {
  // y1 + y2 = 1 and y1 + y2 = 2 with a free-ish third variable: Mehrotra mode keeps
  // the violation constant (measured: 3000 iterations); the retry must classify it.
  LsqProblem p;
  p.A = MatrixXd::Identity(3, 3);
  p.f = VectorXd{{1.0, 1.0, 1.0}};
  p.E = MatrixXd{{1.0, 1.0, 0.0}, {1.0, 1.0, 0.0}};
  p.b = VectorXd{{1.0, 2.0}};
  for (const bool mehrotra : {true, false}) {
    IpoptSettings s;
    s.mehrotra = mehrotra;
    const QpResult r = solve_lsq_ipopt(p, s);
    EXPECT_EQ(r.status, QpStatus::infeasible) << r.message;
    EXPECT_LT(r.iterations, 200) << r.message;
  }
}

// min (y1-1)^2 + (y2-3)^2 - 10 + y3^2 + y1 y3
//   s.t. y3 = 2,  y1 + y2 <= 1.6,  y3 <= inf,  0.5 <= y1 <= 4,  0 <= y2 <= 1.2,  y3 free.
// With y3 = 2 the y1 terms are y1^2 + 1, pushing y1 to its bound 0.5; then
// y2 = 1.1 by the inequality (below its bound 1.2). KKT: grad = H y + c =
// (1, -3.8, 4.5); the inequality multiplier 3.8 >= 0, the bound multiplier of
// y1 is 1 + 3.8 = 4.8 >= 0, and lambda = grad_3 = 4.5. Objective
// 0.25 + 3.61 - 10 + 4 + 1 = -1.14.
SparseQp hand_sparse_qp() {
  SparseQp qp;
  std::vector<Eigen::Triplet<double>> h = {{0, 0, 2}, {1, 1, 2}, {2, 2, 2}, {0, 2, 1}, {2, 0, 1}};
  qp.H.resize(3, 3);
  qp.H.setFromTriplets(h.begin(), h.end());
  qp.c = VectorXd{{-2.0, -6.0, 0.0}};
  qp.Aeq = MatrixXd{{0.0, 0.0, 1.0}}.sparseView();
  qp.beq = VectorXd{{2.0}};
  qp.Ain = MatrixXd{{1.0, 1.0, 0.0}, {0.0, 0.0, 1.0}}.sparseView();
  qp.bin = VectorXd{{1.6, kInf}};
  qp.lb = VectorXd{{0.5, 0.0, -kInf}};
  qp.ub = VectorXd{{4.0, 1.2, kInf}};
  return qp;
}

TEST(IpoptQp, HandSolvedSparseQpWithInequalityAndBounds) {
  const SparseQp qp = hand_sparse_qp();
  const QpResult r = solve_qp_ipopt(qp);
  ASSERT_EQ(r.status, QpStatus::optimal) << r.message;
  ASSERT_EQ(r.y.size(), 3);
  EXPECT_NEAR(r.y[0], 0.5, 1e-7);
  EXPECT_NEAR(r.y[1], 1.1, 1e-7);
  EXPECT_NEAR(r.y[2], 2.0, 1e-7);
  EXPECT_NEAR(r.objective, -1.14, 1e-8);
  ASSERT_EQ(r.lambda.size(), 1);
  EXPECT_NEAR(r.lambda[0], 4.5, 1e-6);
  EXPECT_LE(r.equality_residual, 1e-9);
  // Exact Hessian of a QP: a wrong Hessian structure shows as many more iterations.
  EXPECT_LE(r.iterations, 30);
}

TEST(IpoptQp, NoEqualityRowsAndNoInequalityRows) {
  // min (y1 - 1)^2 + (y2 + 1)^2, y >= 0 -> y = (1, 0), objective 1/2 y'Hy + c'y = -1.
  SparseQp qp;
  qp.H = MatrixXd{{2.0, 0.0}, {0.0, 2.0}}.sparseView();
  qp.c = VectorXd{{-2.0, 2.0}};
  qp.lb = VectorXd::Zero(2);
  qp.ub = VectorXd::Constant(2, kInf);
  const QpResult r = solve_qp_ipopt(qp);
  ASSERT_EQ(r.status, QpStatus::optimal) << r.message;
  EXPECT_NEAR(r.y[0], 1.0, 1e-7);
  EXPECT_NEAR(r.y[1], 0.0, 1e-7);
  EXPECT_NEAR(r.objective, -1.0, 1e-8);
  EXPECT_EQ(r.lambda.size(), 0);
}

TEST(IpoptQp, InvalidInputIsRejectedWithoutSolving) {
  LsqProblem bad_size = two_var_lsq(1.0, 2.0, 1.0);
  bad_size.f = VectorXd::Zero(3);
  LsqProblem bad_e = two_var_lsq(1.0, 2.0, 1.0);
  bad_e.E = MatrixXd::Ones(1, 3);
  LsqProblem nan_a = two_var_lsq(1.0, 2.0, 1.0);
  nan_a.A(1, 0) = std::nan("");
  LsqProblem inf_b = two_var_lsq(1.0, 2.0, 1.0);
  inf_b.b[0] = kInf;
  for (const LsqProblem* p : {&bad_size, &bad_e, &nan_a, &inf_b}) {
    const QpResult r = solve_lsq_ipopt(*p);
    EXPECT_EQ(r.status, QpStatus::invalid_problem) << r.message;
    EXPECT_FALSE(r.message.empty());
    EXPECT_EQ(r.iterations, 0);
    EXPECT_EQ(r.y.size(), 0);
  }
  SparseQp nan_h = hand_sparse_qp();
  nan_h.H.coeffRef(1, 1) = std::nan("");
  SparseQp asym_h = hand_sparse_qp();
  asym_h.H.coeffRef(0, 2) = 0.5;
  SparseQp short_lb = hand_sparse_qp();
  short_lb.lb = VectorXd::Zero(2);
  SparseQp bad_ain = hand_sparse_qp();
  bad_ain.bin = VectorXd{{1.6}};
  SparseQp nan_ub = hand_sparse_qp();
  nan_ub.ub[1] = std::nan("");
  for (const SparseQp* qp : {&nan_h, &asym_h, &short_lb, &bad_ain, &nan_ub}) {
    const QpResult r = solve_qp_ipopt(*qp);
    EXPECT_EQ(r.status, QpStatus::invalid_problem) << r.message;
    EXPECT_EQ(r.y.size(), 0);
  }
  IpoptSettings bad_settings;
  bad_settings.tolerance = -1;
  std::string why;
  EXPECT_FALSE(bad_settings.IsValid(&why));
  EXPECT_FALSE(why.empty());
  EXPECT_EQ(solve_qp_ipopt(hand_sparse_qp(), bad_settings).status, QpStatus::invalid_problem);
}

TEST(IpoptQp, IterationLimit) {
  IpoptSettings s;
  s.max_iterations = 2;
  const QpResult r = solve_qp_ipopt(hand_sparse_qp(), s);
  EXPECT_EQ(r.status, QpStatus::iteration_limit) << r.message;
  EXPECT_EQ(r.message, "Maximum_Iterations_Exceeded");
  EXPECT_EQ(r.iterations, 2);
  EXPECT_EQ(r.y.size(), 3);
}

TEST(IpoptQp, SilentAtPrintLevelZeroAndVerboseOtherwise) {
  testing::internal::CaptureStdout();
  const QpResult quiet = solve_lsq_ipopt(two_var_lsq(0.0, 3.0, 1.0));
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(quiet.status, QpStatus::optimal);
  IpoptSettings loud;
  loud.print_level = 5;
  testing::internal::CaptureStdout();
  solve_lsq_ipopt(two_var_lsq(0.0, 3.0, 1.0), loud);
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_NE(out.find("EXIT: Optimal Solution Found"), std::string::npos);  // the capture does work
  EXPECT_EQ(out.find("Ipopt is released as open source"), std::string::npos);  // sb yes
}

TEST(IpoptQp, IgnoresIpoptOptFileInWorkingDirectory) {
  namespace fs = std::filesystem;
  const fs::path old_cwd = fs::current_path();
  const fs::path dir = fs::temp_directory_path() / ("eigenhand_ipopt_opt_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "ipopt.opt") << "max_iter 1\nprint_level 5\n";
  fs::current_path(dir);
  testing::internal::CaptureStdout();
  const QpResult r = solve_qp_ipopt(hand_sparse_qp());
  const std::string out = testing::internal::GetCapturedStdout();
  fs::current_path(old_cwd);
  fs::remove_all(dir);
  EXPECT_EQ(r.status, QpStatus::optimal) << r.message;
  EXPECT_GT(r.iterations, 1);
  EXPECT_EQ(out, "");
}

TEST(IpoptQp, RandomFeasibleLsqFamilyMeetsKkt) {
  std::mt19937 rng(20240611);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    LsqProblem p;
    p.A = MatrixXd::NullaryExpr(6, 30, [&] { return normal(rng); });
    p.f = VectorXd::NullaryExpr(6, [&] { return normal(rng); });
    p.E = MatrixXd::NullaryExpr(6, 30, [&] { return normal(rng); });
    // Zero some weights of the feasible point so the optimum can sit on bounds.
    const VectorXd y0 = VectorXd::NullaryExpr(30, [&] { return uniform(rng) < 0.5 ? 0.0 : uniform(rng); });
    p.b = p.E * y0;
    const QpResult r = solve_lsq_ipopt(p);
    ASSERT_EQ(r.status, QpStatus::optimal) << r.message;
    expect_lsq_kkt(p, r, 1e-6);
    EXPECT_LE(r.objective, (p.A * y0 - p.f).squaredNorm() + 1e-9);  // no worse than a feasible point
    EXPECT_NEAR(r.objective, (p.A * r.y - p.f).squaredNorm(), 1e-12);
  }
}

}  // namespace
}  // namespace eigenhand::solvers
