// The global design QP: linear actuation against the routing-point model and
// the closed form, and the optimum from three independent methods.
#include <gtest/gtest.h>

#include <random>

#include "lib/design/design_problem.hpp"
#include "lib/design/linear_actuation.hpp"
#include "lib/pool/transpose.hpp"
#include "solvers/active_set_lsq.hpp"
#include "tests/support/fixtures.hpp"

using namespace eigenhand;

namespace {

design::DesignSpec gripper_spec() { return design::default_design_spec(test::gripper2f()); }

const pool::Pool& basics() {
  static const pool::Pool p = pool::load_pool(test::data("pools/gripper2f-basics.yaml"), test::gripper2f());
  return p;
}

pool::Pool with_transposes(pool::Pool p) {
  const auto map = pool::transpose_map(test::gripper2f());
  const std::size_t n = p.grasps.size();
  for (std::size_t i = 0; i < n; ++i) p.grasps.push_back(pool::transpose_grasp(map, p.grasps[i]));
  return p;
}

// Third method: the whole (small) design QP as one dense problem for the
// active-set solver, with p = lower + s, s + t = upper - lower, s, t >= 0.
solvers::QpResult dense_solve(const design::DesignProblem& pr, double* objective_si) {
  const auto& qp = pr.qp;
  const Eigen::Index P = qp.shared();
  Eigen::Index nx = 0, rows = 0, eqs = 0;
  for (const auto& b : qp.blocks) nx += b.M.cols(), rows += b.M.rows(), eqs += b.Aeq.rows();
  solvers::LsqProblem lp;
  lp.A.setZero(rows, nx + 2 * P);
  lp.f.setZero(rows);
  lp.E.setZero(eqs + P + qp.C.rows(), nx + 2 * P);
  lp.b.setZero(eqs + P + qp.C.rows());
  Eigen::Index c = 0, r = 0, e = 0;
  for (const auto& b : qp.blocks) {
    lp.A.block(r, c, b.M.rows(), b.M.cols()) = b.M;
    lp.A.block(r, nx, b.M.rows(), P) = -b.B;
    lp.f.segment(r, b.M.rows()) = b.a + b.B * qp.p_lower;
    lp.E.block(e, c, b.Aeq.rows(), b.Aeq.cols()) = b.Aeq;
    lp.b.segment(e, b.Aeq.rows()) = b.beq;
    c += b.M.cols(), r += b.M.rows(), e += b.Aeq.rows();
  }
  lp.E.block(e, nx, P, P).setIdentity();
  lp.E.block(e, nx + P, P, P).setIdentity();
  lp.b.segment(e, P) = qp.p_upper - qp.p_lower;
  if (qp.C.rows()) {
    lp.E.block(e + P, nx, qp.C.rows(), P) = qp.C;
    lp.b.tail(qp.C.rows()) = qp.d - qp.C * qp.p_lower;
  }
  solvers::QpSettings s;
  s.max_iterations = 20000;
  const auto res = solvers::solve_lsq_active_set(lp, s);
  *objective_si = res.objective * pr.torque_scale * pr.torque_scale;
  return res;
}

}  // namespace

TEST(LinearActuation, MatchesRoutingPointsAndTheClosedForm) {
  const auto& m = test::gripper2f();
  const auto spec = gripper_spec();
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> uq(-0.9, 1.25), u01(0, 1);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q(6);
    for (int i = 0; i < 6; ++i) q[i] = uq(rng);
    const auto la = design::linear_actuation(m, spec.values, spec.free, spec.lower, spec.upper, q, 1.0);
    // Closed form (conventions): tau_i = l_i cos(q_i/2) + r sin(q_i/2) - k_i q_i.
    for (std::size_t k = 0; k < spec.free.size(); ++k) {
      const std::string& name = m.parameters[static_cast<std::size_t>(spec.free[k])].name;
      const int side = name.find("right") != std::string::npos ? 3 : 0;
      const int dof = side + (name.back() - '1');
      for (int i = 0; i < 6; ++i) {
        const double expected = i != dof ? 0.0 : name[0] == 'l' ? std::cos(q[i] / 2) : -q[i];
        EXPECT_NEAR(la.B(i, static_cast<Eigen::Index>(k)), expected, 1e-10) << name << " row " << i;
      }
    }
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(la.a[i], 0.004 * std::sin(q[i] / 2), 1e-12);
    // Against the routing-point model at random parameters inside the bounds.
    std::vector<double> v = spec.values;
    Eigen::VectorXd p(static_cast<Eigen::Index>(spec.free.size()));
    for (std::size_t k = 0; k < spec.free.size(); ++k) {
      const auto kk = static_cast<Eigen::Index>(k);
      p[kk] = spec.lower[kk] + (spec.upper[kk] - spec.lower[kk]) * u01(rng);
      v[static_cast<std::size_t>(spec.free[k])] = p[kk];
    }
    const Eigen::VectorXd tau = design::actuation_torque(m, v, q, 1.0);
    EXPECT_LT((tau - (la.B * p + la.a)).cwiseAbs().maxCoeff(), 1e-12) << "trial " << trial;
  }
}

TEST(LinearActuation, RefusesBoundsWhereTheTendonWrapsTheOtherWay) {
  // r cos(q/2) - l sin(q/2) > 0 fails for l = 0.02 at q = 1.2: not linear there.
  const auto& m = test::gripper2f();
  auto spec = gripper_spec();
  spec.upper[0] = 0.02;
  Eigen::VectorXd q = Eigen::VectorXd::Constant(6, 1.2);
  EXPECT_THROW(design::linear_actuation(m, spec.values, spec.free, spec.lower, spec.upper, q, 1.0), std::invalid_argument);
}

TEST(DesignQp, ThreeMethodsAgreeOnSmallPools) {
  const auto& m = test::gripper2f();
  const auto spec = gripper_spec();
  for (const std::size_t n : {4u, 6u, 10u, 12u, 15u}) {
    pool::Pool p = basics();
    p.grasps.resize(std::min(n, p.grasps.size()));
    const auto pr = design::build_design_problem(m, p, spec);
    ASSERT_LE(pr.qp.blocks.size(), 20u);
    const auto ip = design::solve_design(pr, design::DesignBackend::ipopt);
    const auto ipm = design::solve_design(pr, design::DesignBackend::ipm);
    ASSERT_EQ(ip.solver.status, solvers::QpStatus::optimal) << n << " grasps: " << ip.solver.message;
    ASSERT_EQ(ipm.solver.status, solvers::QpStatus::optimal) << n << " grasps: " << ipm.solver.message;
    double dense = 0;
    const auto dr = dense_solve(pr, &dense);
    ASSERT_EQ(dr.status, solvers::QpStatus::optimal) << dr.message;
    EXPECT_NEAR(ip.objective, dense, 1e-6 * dense) << n << " grasps";
    EXPECT_NEAR(ipm.objective, dense, 1e-6 * dense) << n << " grasps";
  }
}

TEST(DesignQp, BeatsTheBaselineAndIsSymmetricWithTransposes) {
  const auto& m = test::gripper2f();
  const auto spec = gripper_spec();
  const pool::Pool p = with_transposes(basics());
  const auto pr = design::build_design_problem(m, p, spec);
  const auto sol = design::solve_design(pr, design::DesignBackend::ipopt);
  ASSERT_EQ(sol.solver.status, solvers::QpStatus::optimal);
  Eigen::VectorXd base(static_cast<Eigen::Index>(spec.free.size()));
  for (std::size_t k = 0; k < spec.free.size(); ++k) base[static_cast<Eigen::Index>(k)] = spec.values[static_cast<std::size_t>(spec.free[k])];
  const auto rb = design::fixed_design_residuals(pr, base);
  const auto ro = design::fixed_design_residuals(pr, sol.p);
  double ob = 0, oo = 0;
  int better = 0;
  for (std::size_t j = 0; j < rb.size(); ++j) {
    ob += rb[j] * rb[j];
    oo += ro[j] * ro[j];
    better += ro[j] < rb[j];
  }
  EXPECT_NEAR(oo, sol.objective, 1e-6 * sol.objective);  // per-grasp re-solves add up to the global optimum
  EXPECT_LE(sol.objective, ob);
  EXPECT_GT(better, static_cast<int>(rb.size()) / 2);
  // Left/right symmetry: parameter k of the left finger equals its right twin.
  for (std::size_t k = 0; k < spec.free.size(); ++k) {
    std::string name = m.parameters[static_cast<std::size_t>(spec.free[k])].name;
    if (name.find("left") == std::string::npos) continue;
    const std::string twin = name.replace(name.find("left"), 4, "right");
    for (std::size_t t = 0; t < spec.free.size(); ++t)
      if (m.parameters[static_cast<std::size_t>(spec.free[t])].name == twin)
        EXPECT_NEAR(sol.p[static_cast<Eigen::Index>(k)], sol.p[static_cast<Eigen::Index>(t)],
                    1e-6 * (spec.upper[static_cast<Eigen::Index>(k)] - spec.lower[static_cast<Eigen::Index>(k)]))
            << twin;
  }
}

TEST(DesignQp, ExcludesGraspsThatAreNotFormClosed) {
  const auto& m = test::gripper2f();
  pool::Pool p = basics();
  p.grasps.resize(3);
  p.grasps[1].contacts.resize(1);  // one contact cannot hold G x = 0 with sum(nu) = F
  auto spec = gripper_spec();
  const auto pr = design::build_design_problem(m, p, spec);
  ASSERT_EQ(pr.excluded.size(), 1u);
  EXPECT_EQ(pr.excluded[0].grasp, 1);
  EXPECT_EQ(pr.qp.blocks.size(), 2u);
  spec.strict = true;
  EXPECT_THROW(design::build_design_problem(m, p, spec), std::invalid_argument);
}
