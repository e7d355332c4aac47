#include "solvers/block_qp_ipm.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "solvers/active_set_lsq.hpp"
#include "solvers/block_qp_ipopt.hpp"
#include "tests/support/planar_design_qp.hpp"

namespace eigenhand::solvers {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
constexpr double kInf = std::numeric_limits<double>::infinity();
using test::PlanarContact;
using test::PlanarGrasp;
using test::planar_design_qp;

// Two blocks, one shared parameter p in [-1, 3]:
//   block 1: (x1 - p - 2)^2 + (x2 - 0.5)^2,      x1 + x2 = 1,       x >= 0
//   block 2: (x1 - 1)^2 + (x2 - 1)^2 + (x3 + 1)^2, x1 + x2 + x3 = 1, x >= 0 (no p)
// Block 1 with x2 = t, x1 = 1 - t: (t + p + 1)^2 + (t - 0.5)^2, minimized at
// t = -(p + 0.5)/2 with value (p + 1.5)^2 / 2: increasing for p >= -1.5, so the
// lower bound is active: p = -1, x = (0.75, 0.25), value 0.125, and
// df/dp = -2 (x1 - p - 2) = 0.5 > 0 is the bound multiplier.
// Block 2 projects (1, 1, -1) onto the simplex: x = (0.5, 0.5, 0), value 1.5,
// gradient 2 (x - a) = (-1, -1, 2), lambda = -1, multiplier of x3 = 3 > 0.
// Optimum: 1.625.
BlockQp hand_problem() {
  BlockQp qp;
  QpBlock b1;
  b1.M = MatrixXd::Identity(2, 2);
  b1.B = MatrixXd{{1.0}, {0.0}};
  b1.a = VectorXd{{2.0, 0.5}};
  b1.Aeq = MatrixXd{{1.0, 1.0}};
  b1.beq = VectorXd{{1.0}};
  QpBlock b2;
  b2.M = MatrixXd::Identity(3, 3);
  b2.B = MatrixXd::Zero(3, 1);
  b2.a = VectorXd{{1.0, 1.0, -1.0}};
  b2.Aeq = MatrixXd{{1.0, 1.0, 1.0}};
  b2.beq = VectorXd{{1.0}};
  qp.blocks = {b1, b2};
  qp.p_lower = VectorXd{{-1.0}};
  qp.p_upper = VectorXd{{3.0}};
  qp.C.resize(0, 1);
  qp.d.resize(0);
  return qp;
}

void expect_hand_optimum(const BlockQpResult& r) {
  ASSERT_EQ(r.status, QpStatus::optimal) << r.message;
  EXPECT_EQ(r.backend, "ipm");
  ASSERT_EQ(r.x.size(), 2u);
  ASSERT_EQ(r.p.size(), 1);
  EXPECT_NEAR(r.objective, 1.625, 1e-9);
  EXPECT_NEAR(r.p[0], -1.0, 1e-9);
  EXPECT_NEAR(r.x[0][0], 0.75, 1e-8);
  EXPECT_NEAR(r.x[0][1], 0.25, 1e-8);
  EXPECT_NEAR(r.x[1][0], 0.5, 1e-8);
  EXPECT_NEAR(r.x[1][1], 0.5, 1e-8);
  EXPECT_NEAR(r.x[1][2], 0.0, 1e-8);
  EXPECT_NEAR(r.block_residual[0], std::sqrt(0.125), 1e-8);
  EXPECT_LE(r.primal_residual, 1e-9);
  EXPECT_LE(r.dual_residual, 1e-8);
  EXPECT_LE(r.complementarity, 1e-8);
  EXPECT_GT(r.iterations, 0);
  EXPECT_GT(r.seconds, 0.0);
}

TEST(BlockQpIpm, HandSolvedActiveParameterBound) { expect_hand_optimum(solve_block_qp_ipm(hand_problem())); }

TEST(BlockQpIpm, HandSolvedWithFixedParameter) {
  BlockQp qp = hand_problem();
  qp.p_upper[0] = -1.0;  // zero-width box: the slacks start away from it, p must still land on -1
  expect_hand_optimum(solve_block_qp_ipm(qp));
}

TEST(BlockQpIpm, HandSolvedWithDependentEqualityRows) {
  // Block 1's row duplicated and block 2's row doubled: rank-deficient Aeq, same feasible set.
  BlockQp qp = hand_problem();
  qp.blocks[0].Aeq = MatrixXd{{1.0, 1.0}, {1.0, 1.0}};
  qp.blocks[0].beq = VectorXd{{1.0, 1.0}};
  qp.blocks[1].Aeq = MatrixXd{{1.0, 1.0, 1.0}, {2.0, 2.0, 2.0}};
  qp.blocks[1].beq = VectorXd{{1.0, 2.0}};
  expect_hand_optimum(solve_block_qp_ipm(qp));
}

// Feasible by construction: x0 > 0 uniform, beq = Aeq x0; the last Aeq row is
// the normalization sum(x) = F. (x0 with zeros would make degenerate vertices,
// where evaluate_block_solution's minimum-norm lambda is not a valid multiplier
// and its dual measure is meaningless.) M, B, a are divided by sqrt(blocks)
// so that objectives are O(1) whatever the block count. With r - (n - e) >= 2
// per block the parameter Hessian sum B'(I - Pi_j)B has full rank, so p is
// unique. a_scale > 1 moves a out of reach of M x + B p; M, B, a are then also
// divided by a_scale sqrt(r).
BlockQp random_problem(std::uint32_t seed, int blocks, int n, int e, int r, int P, int c, double a_scale = 1.0) {
  std::mt19937 g(seed);
  std::normal_distribution<double> N(0.0, 1.0);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  auto randn = [&](int rows, int cols) { return MatrixXd(MatrixXd::NullaryExpr(rows, cols, [&] { return N(g); })); };
  const double shrink = std::sqrt(double(blocks)) * (a_scale > 1 ? a_scale * std::sqrt(double(r)) : 1.0);
  BlockQp qp;
  for (int j = 0; j < blocks; ++j) {
    QpBlock b;
    b.Aeq = randn(e, n);
    b.Aeq.row(e - 1).setOnes();
    VectorXd x0(n);
    for (int i = 0; i < n; ++i) x0[i] = U(g);
    b.beq = b.Aeq * x0;
    b.M = randn(r, n) / (std::sqrt(double(n)) * shrink);
    b.B = randn(r, P) / (std::sqrt(double(P)) * shrink);
    b.a = randn(r, 1) * (a_scale / shrink);
    qp.blocks.push_back(b);
  }
  qp.p_lower.resize(P), qp.p_upper.resize(P);
  for (int i = 0; i < P; ++i) {
    const double lo[4] = {-kInf, -0.2, -0.2, -kInf}, hi[4] = {kInf, 0.2, kInf, 0.1};
    qp.p_lower[i] = lo[i % 4], qp.p_upper[i] = hi[i % 4];
  }
  qp.C = randn(c, P);
  const VectorXd pf = VectorXd::NullaryExpr(P, [&] { return 0.05 * (2 * U(g) - 1); });  // inside the box
  qp.d = qp.C * pf;
  return qp;
}

// The first four grasps of pools/gripper2f-basics.yaml (fingertip pinches of cylinders).
std::vector<PlanarGrasp> basic_pinches() {
  auto pinch = [](double q1, double q2, double q3, double oy, double py, double mu, bool soft) {
    return PlanarGrasp{{q1, q2, q3, q1, q2, q3}, 0.0, oy, {{0, 2, 0.006, py, 1, 0, mu, soft}, {1, 2, -0.006, py, -1, 0, mu, soft}}};
  };
  return {pinch(-0.1, 0.1, 0.2973032941183674, 0.0849276070425786, 0.014860605070371116, 0.8, true),
          pinch(-0.15, 0.1, 0.3459514884307371, 0.0806174592668604, 0.01214396759410073, 0.6, true),
          pinch(-0.3, 0.1, 0.48333168145324795, 0.0837952265910663, 0.020037593041846515, 0.7, false),
          pinch(-0.45, 0.1, 0.6016538628921309, 0.08640189196134578, 0.027623527129045575, 0.5, true)};
}

// Two wraps of pools/gripper2f-basics.yaml (envelop-cyl-r040 with its palm contact, envelop-box-w078-h025):
// both are balanced exactly by some design, so the optimum of the pair is zero.
std::vector<PlanarGrasp> basic_wraps() {
  const double a = -0.5245793764209505, b = 0.8349827614684613, c = 0.8054316831613244, y1 = 0.01959591794226543,
               y2 = 0.02040408205773455, y3 = 0.01959591794226546;
  PlanarGrasp cyl{{a, b, c, a, b, c}, 0.0, 0.04,
                  {{0, 0, 0.006, y1, 1, 0, 1.0, true}, {0, 1, 0.006, y2, 1, 0, 1.0, true}, {0, 2, 0.006, y3, 1, 0, 1.0, true},
                   {1, 0, -0.006, y1, -1, 0, 1.0, true}, {1, 1, -0.006, y2, -1, 0, 1.0, true}, {1, 2, -0.006, y3, -1, 0, 1.0, true},
                   {-1, 0, 0.0, 0.0, 0, 1, 1.0, true}}};
  const double d = 1.1523083136935663, y4 = 0.020274558151419955;
  PlanarGrasp box{{-0.6, 1.0, d, -0.6, 1.0, d}, 0.0, 0.036686132219781786,
                  {{0, 0, 0.006, 0.025, 1, 0, 0.8, false}, {0, 1, 0.006, y4, 1, 0, 0.8, false},
                   {1, 0, -0.006, 0.025, -1, 0, 0.8, false}, {1, 1, -0.006, y4, -1, 0, 0.8, false}}};
  return {cyl, box};
}

// Independent reference: the whole problem as one dense nonnegative least-squares problem for
// the active-set solver, with p = lower + s, s + t = upper - lower, s, t >= 0 (finite bounds, no C).
double dense_objective(const BlockQp& qp) {
  const Eigen::Index P = qp.shared();
  Eigen::Index nx = 0, rows = 0, eqs = 0;
  for (const QpBlock& b : qp.blocks) nx += b.M.cols(), rows += b.M.rows(), eqs += b.Aeq.rows();
  LsqProblem lp;
  lp.A.setZero(rows, nx + 2 * P), lp.f.setZero(rows);
  lp.E.setZero(eqs + P, nx + 2 * P), lp.b.setZero(eqs + P);
  Eigen::Index c = 0, r = 0, e = 0;
  for (const QpBlock& b : qp.blocks) {
    lp.A.block(r, c, b.M.rows(), b.M.cols()) = b.M, lp.A.block(r, nx, b.M.rows(), P) = -b.B;
    lp.f.segment(r, b.M.rows()) = b.a + b.B * qp.p_lower;
    lp.E.block(e, c, b.Aeq.rows(), b.Aeq.cols()) = b.Aeq, lp.b.segment(e, b.Aeq.rows()) = b.beq;
    c += b.M.cols(), r += b.M.rows(), e += b.Aeq.rows();
  }
  lp.E.block(e, nx, P, P).setIdentity(), lp.E.block(e, nx + P, P, P).setIdentity();
  lp.b.segment(e, P) = qp.p_upper - qp.p_lower;
  ActiveSetSettings s;
  s.max_iterations = 20000;
  const QpResult res = solve_lsq_active_set(lp, s);
  EXPECT_EQ(res.status, QpStatus::optimal) << res.message;
  return res.objective;
}

BlockQpResult ipopt_reference(const BlockQp& qp) {
  IpoptSettings s;
  s.tolerance = 1e-12;
  return solve_block_qp_ipopt(qp, s);
}

// evaluate_block_solution's dual measure is only checked where it is meaningful:
// with C rows it fits nu on the parameters strictly inside their bounds, and it
// treats a parameter with an infinite bound as on both bounds (span = inf), so
// such parameters neither enter the fit nor get checked.
void expect_agreement(const BlockQp& qp, const BlockQpResult& ipm, const BlockQpResult& ref, bool p_unique,
                      double dual_tol = 1e-7) {
  ASSERT_EQ(ref.status, QpStatus::optimal) << ref.message;
  ASSERT_EQ(ipm.status, QpStatus::optimal) << ipm.message;
  ASSERT_EQ(ipm.x.size(), qp.blocks.size());
  EXPECT_GT(ref.objective, 1e-2);  // a nonzero optimum, so the relative comparison means something
  EXPECT_LT(ref.objective, 1e2);   // and O(1), so Ipopt's absolute accuracy is relative too
  EXPECT_NEAR(ipm.objective, ref.objective, 1e-6 * ref.objective);
  if (p_unique) {
    for (int i = 0; i < qp.shared(); ++i) EXPECT_NEAR(ipm.p[i], ref.p[i], 1e-5) << "p[" << i << "]";
  }
  EXPECT_LE(ipm.primal_residual, 1e-9);
  EXPECT_LE(ipm.complementarity, 1e-8);
  const bool infinite_bound = !qp.p_lower.allFinite() || !qp.p_upper.allFinite();
  if (qp.C.rows() == 0 || !infinite_bound) {
    EXPECT_LE(ipm.dual_residual, dual_tol);
  }
}

struct Case {
  int blocks, n, e, r, P, c;
};

TEST(BlockQpIpm, RandomProblemsAgreeWithIpopt) {
  // The last case has square Aeq (x pinned to a vertex; the least-squares start has z ~ 0).
  const Case cases[] = {{1, 4, 2, 6, 4, 0},  {1, 4, 2, 6, 4, 2},   {5, 7, 3, 6, 8, 0},  {5, 7, 3, 6, 8, 3},
                        {50, 8, 4, 6, 12, 0}, {50, 8, 4, 6, 12, 4}, {2, 3, 3, 6, 2, 0}};
  std::uint32_t seed = 11;
  for (const Case& k : cases) {
    SCOPED_TRACE(std::to_string(k.blocks) + " blocks, P = " + std::to_string(k.P) + ", C rows " + std::to_string(k.c));
    const BlockQp qp = random_problem(seed++, k.blocks, k.n, k.e, k.r, k.P, k.c);
    expect_agreement(qp, solve_block_qp_ipm(qp), ipopt_reference(qp), true);
  }
}

TEST(BlockQpIpm, GraspShapedBlocksAgreeWithIpopt) {
  // n = 30, 7 rows (6 + normalization), no C rows so that the dual measure counts. With 23 free
  // directions per block a small a is fitted exactly (objective 0, where a relative comparison is
  // void); a 20 times larger a lies outside what M x + B p can reach. Only the objective and KKT
  // measures are compared: p is not guaranteed unique here. The dual measure divides by the largest
  // gradient entry while the IPM's complementarity test is in objective units, so a small basic
  // x_i with x_i z_i ~ 1e-11 reads as ~1e-7..1e-6 (measured 5.9e-7; Ipopt at 1e-12: 3.5e-8).
  const BlockQp qp = random_problem(3, 20, 30, 7, 6, 12, 0, 20.0);
  expect_agreement(qp, solve_block_qp_ipm(qp), ipopt_reference(qp), false, 1e-5);
}

TEST(BlockQpIpm, RandomDependentRowsGiveTheSameOptimum) {
  const BlockQp qp = random_problem(5, 5, 7, 3, 6, 8, 2);
  BlockQp dep = qp;
  for (QpBlock& b : dep.blocks) {  // append row0 + row1: rank stays 3
    b.Aeq.conservativeResize(4, Eigen::NoChange);
    b.Aeq.row(3) = b.Aeq.row(0) + b.Aeq.row(1);
    b.beq.conservativeResize(4);
    b.beq[3] = b.beq[0] + b.beq[1];
  }
  const BlockQpResult r = solve_block_qp_ipm(dep);
  expect_agreement(dep, r, ipopt_reference(qp), true);
}

bool same_bits(const VectorXd& a, const VectorXd& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * std::size_t(a.size())) == 0;
}

TEST(BlockQpIpm, BitwiseIdenticalForAnyThreadCount) {
  const BlockQp qp = random_problem(7, 203, 12, 4, 6, 12, 3);  // 13 chunks of 16, the last one partial
  IpmSettings s;
  const BlockQpResult one = solve_block_qp_ipm(qp, s);
  ASSERT_EQ(one.status, QpStatus::optimal) << one.message;
  for (int threads : {2, 3}) {
    s.threads = threads;
    const BlockQpResult many = solve_block_qp_ipm(qp, s);
    ASSERT_EQ(many.status, QpStatus::optimal) << many.message;
    EXPECT_EQ(many.iterations, one.iterations);
    EXPECT_TRUE(same_bits(many.p, one.p)) << threads << " threads";
    ASSERT_EQ(many.x.size(), one.x.size());
    for (std::size_t j = 0; j < one.x.size(); ++j) ASSERT_TRUE(same_bits(many.x[j], one.x[j])) << "block " << j;
    EXPECT_EQ(std::memcmp(&many.objective, &one.objective, sizeof(double)), 0);
  }
}

TEST(BlockQpIpm, InvalidInputIsReported) {
  BlockQp qp = hand_problem();
  qp.p_upper = VectorXd{{1.0, 2.0}};  // size disagrees with p_lower
  BlockQpResult r = solve_block_qp_ipm(qp);
  EXPECT_EQ(r.status, QpStatus::invalid_problem);
  EXPECT_FALSE(r.message.empty());
  EXPECT_TRUE(r.x.empty());
  qp = hand_problem();
  qp.blocks[1].M(0, 0) = std::nan("");
  EXPECT_EQ(solve_block_qp_ipm(qp).status, QpStatus::invalid_problem);
  IpmSettings s;
  s.threads = 0;
  EXPECT_EQ(solve_block_qp_ipm(hand_problem(), s).status, QpStatus::invalid_problem);
  s = IpmSettings{};
  s.tolerance = 0;
  EXPECT_EQ(solve_block_qp_ipm(hand_problem(), s).status, QpStatus::invalid_problem);
}

TEST(BlockQpIpm, IterationLimit) {
  IpmSettings s;
  s.max_iterations = 2;
  const BlockQp qp = random_problem(13, 5, 7, 3, 6, 8, 2);
  const BlockQpResult r = solve_block_qp_ipm(qp, s);
  EXPECT_EQ(r.status, QpStatus::iteration_limit) << r.message;
  EXPECT_EQ(r.iterations, 2);
  EXPECT_EQ(r.x.size(), qp.blocks.size());  // the last iterate is returned
  EXPECT_EQ(r.p.size(), qp.shared());
}

TEST(BlockQpIpm, InfeasibleBlockIsDetected) {
  BlockQp qp = hand_problem();
  qp.blocks[1].beq[0] = -1.0;  // x1 + x2 + x3 = -1 with x >= 0
  const BlockQpResult r = solve_block_qp_ipm(qp);
  EXPECT_EQ(r.status, QpStatus::infeasible) << r.message;
  EXPECT_NE(r.message.find("block 1"), std::string::npos) << r.message;
}

TEST(BlockQpIpm, InfeasibleSharedConstraintsAreDetected) {
  BlockQp qp = hand_problem();
  qp.C = MatrixXd{{1.0}};
  qp.d = VectorXd{{5.0}};  // p = 5 outside [-1, 3]
  const BlockQpResult r = solve_block_qp_ipm(qp);
  EXPECT_EQ(r.status, QpStatus::infeasible) << r.message;
}

// Regression for the design QP (lib/design): on these planar blocks the IPM stopped with "a block
// matrix failed to factor after 42 iterations (relative primal 2.31e-05, ...)" (the pinches at
// F = 0.1 are the design QP of the first four grasps of the basics pool), and with a gap test
// absolute in the objective it was off by up to 3.5e-5 relative at the small objectives of a
// light grasp force. The wraps have a zero optimum.
TEST(BlockQpIpm, DesignShapedPlanarBlocksMatchADenseSolve) {
  std::vector<PlanarGrasp> both = basic_pinches();
  for (const PlanarGrasp& g : basic_wraps()) both.push_back(g);
  for (const double F : {0.1, 0.01, 0.003}) {
    for (const auto& [name, grasps] : {std::pair{"pinches", basic_pinches()}, std::pair{"both", both}}) {
      SCOPED_TRACE(std::string(name) + ", F = " + std::to_string(F));
      const BlockQp qp = planar_design_qp(grasps, F);
      const BlockQpResult r = solve_block_qp_ipm(qp);
      ASSERT_EQ(r.status, QpStatus::optimal) << r.message;
      const double ref = dense_objective(qp);
      ASSERT_GT(ref, 1e-8);
      EXPECT_NEAR(r.objective, ref, 1e-8 * ref);
      EXPECT_LE(r.primal_residual, 1e-12);
    }
    const BlockQpResult zero = solve_block_qp_ipm(planar_design_qp(basic_wraps(), F));
    ASSERT_EQ(zero.status, QpStatus::optimal) << zero.message;
    EXPECT_LE(zero.objective, 1e-16) << "F = " << F;
    EXPECT_LE(zero.primal_residual, 1e-12);
  }
}

TEST(BlockQpIpm, DesignShapedBlocksBitwiseIdenticalForAnyThreadCount) {
  std::vector<PlanarGrasp> grasps;
  std::mt19937 g(20261212);
  std::normal_distribution<double> N(0.0, 1e-3);
  for (int rep = 0; rep < 7; ++rep) {  // 42 blocks: 3 chunks of 16, the last one partial
    for (PlanarGrasp gr : basic_pinches()) {
      for (double& q : gr.q) q += N(g);
      grasps.push_back(gr);
    }
    for (const PlanarGrasp& gr : basic_wraps()) grasps.push_back(gr);
  }
  const BlockQp qp = planar_design_qp(grasps, 0.03);
  IpmSettings s;
  const BlockQpResult one = solve_block_qp_ipm(qp, s);
  ASSERT_EQ(one.status, QpStatus::optimal) << one.message;
  for (int threads : {2, 3}) {
    s.threads = threads;
    const BlockQpResult many = solve_block_qp_ipm(qp, s);
    ASSERT_EQ(many.status, QpStatus::optimal) << many.message;
    EXPECT_EQ(many.iterations, one.iterations);
    EXPECT_TRUE(same_bits(many.p, one.p)) << threads << " threads";
    for (std::size_t j = 0; j < one.x.size(); ++j) ASSERT_TRUE(same_bits(many.x[j], one.x[j])) << "block " << j;
    EXPECT_EQ(std::memcmp(&many.objective, &one.objective, sizeof(double)), 0);
  }
}

// The refinement pass only where the direction's row error matters (IpmSettings::
// refine_every_step): against the plain path, the same optimum, on the design-shaped blocks
// (checked against the dense solve too) and on random blocks with C rows; the points differ in
// their last bits, so the passes were skipped.
TEST(BlockQpIpm, SkippedRefinementGivesTheOptimumOfThePlainPath) {
  std::vector<PlanarGrasp> grasps = basic_pinches();
  for (const PlanarGrasp& g : basic_wraps()) grasps.push_back(g);
  const BlockQp planar = planar_design_qp(grasps, 0.03);
  const BlockQp random = random_problem(7, 40, 12, 4, 6, 12, 3);
  for (const BlockQp* qp : {&planar, &random}) {
    SCOPED_TRACE(qp == &planar ? "planar design blocks" : "random blocks with C rows");
    IpmSettings plain;
    plain.refine_every_step = true;
    const BlockQpResult ref = solve_block_qp_ipm(*qp, plain), r = solve_block_qp_ipm(*qp);
    ASSERT_EQ(ref.status, QpStatus::optimal) << ref.message;
    ASSERT_EQ(r.status, QpStatus::optimal) << r.message;
    EXPECT_NEAR(r.objective, ref.objective, 1e-9 * ref.objective);
    EXPECT_LE((r.p - ref.p).lpNorm<Eigen::Infinity>(), 1e-7 * (1.0 + ref.p.lpNorm<Eigen::Infinity>()));
    EXPECT_LE(r.primal_residual, std::max(1e-12, 10 * ref.primal_residual));
    EXPECT_FALSE(same_bits(r.p, ref.p)) << "no refinement pass was skipped";
    if (qp == &planar) EXPECT_NEAR(r.objective, dense_objective(planar), 1e-8 * r.objective);
  }
}

TEST(BlockQpIpm, ResidualRowsInTheEqualityRowSpaceAgreeWithIpopt) {
  // As in the planar blocks: residual rows that are combinations of Aeq rows (constant on the
  // feasible set up to the rest), a duplicated row and a zero row, so [Aeq; M] has short rank.
  for (const int c : {0, 2}) {
    SCOPED_TRACE("C rows " + std::to_string(c));
    BlockQp qp = random_problem(17, 6, 9, 4, 6, 8, c);
    for (QpBlock& b : qp.blocks) {
      const double s = b.M.norm() / b.Aeq.norm();
      b.M.row(0) = s * (0.3 * b.Aeq.row(0) - 0.2 * b.Aeq.row(2));
      b.M.row(2) = b.M.row(1);
      b.M.row(3).setZero();
      b.M.row(4) = s * b.Aeq.row(3) + 0.5 * b.M.row(5);
    }
    expect_agreement(qp, solve_block_qp_ipm(qp), ipopt_reference(qp), false);
  }
}

TEST(BlockQpIpm, UnreachableToleranceIsNeverReportedAsMet) {
  // Rounding keeps the gap measure above ~2e-14 here: at tolerance 1e-15 the best iterate within
  // 100 x tolerance is returned as acceptable; at 1e-18 none is, and the solver gives up without
  // claiming optimal.
  const BlockQp qp = planar_design_qp(basic_pinches(), 0.003);
  IpmSettings s;
  s.tolerance = 1e-15;
  const BlockQpResult r = solve_block_qp_ipm(qp, s);
  ASSERT_EQ(r.status, QpStatus::optimal) << r.message;
  EXPECT_NE(r.message.find("acceptable"), std::string::npos) << r.message;
  EXPECT_NEAR(r.objective, dense_objective(qp), 1e-10 * r.objective);
  s.tolerance = 1e-18;
  const BlockQpResult none = solve_block_qp_ipm(qp, s);
  EXPECT_EQ(none.status, QpStatus::numerical_error) << none.message;
  EXPECT_LT(none.iterations, s.max_iterations);
  EXPECT_EQ(none.x.size(), qp.blocks.size());
}

}  // namespace
}  // namespace eigenhand::solvers
