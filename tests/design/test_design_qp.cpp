// The global design QP: linear actuation against the routing-point model and
// the closed form, and the optimum from three independent methods.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "lib/blocks/linear_actuation.hpp"
#include "lib/design/design_problem.hpp"
#include "lib/pool/transpose.hpp"
#include "solvers/active_set_lsq.hpp"
#include "solvers/block_qp_ipm.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/planar_design_qp.hpp"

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
  solvers::ActiveSetSettings s;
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
    const auto la = blocks::linear_actuation(m, spec.values, spec.free, spec.lower, spec.upper, q, 1.0);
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
    const Eigen::VectorXd tau = blocks::actuation_torque(m, v, q, 1.0);
    EXPECT_LT((tau - (la.B * p + la.a)).cwiseAbs().maxCoeff(), 1e-12) << "trial " << trial;
  }
}

// The linearization evaluates the tendon torques once per distinct routing (a spring parameter
// leaves the routes unchanged): B and a must be bit for bit those of evaluating every perturbed
// design on its own, the central differences with steps h_k = max(1e-3 (upper - lower), 1e-9).
TEST(LinearActuation, SharedTendonTermsGiveTheSameBitsAsEachPerturbationAlone) {
  const auto& m = test::gripper2f();
  const auto spec = gripper_spec();
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> uq(-0.9, 1.25);
  const auto P = static_cast<Eigen::Index>(spec.free.size());
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd q(6);
    for (int i = 0; i < 6; ++i) q[i] = uq(rng);
    const auto la = blocks::linear_actuation(m, spec.values, spec.free, spec.lower, spec.upper, q, 1.0);
    Eigen::MatrixXd B(6, P);
    Eigen::VectorXd p0(P);
    for (Eigen::Index k = 0; k < P; ++k) {
      const auto i = static_cast<std::size_t>(spec.free[static_cast<std::size_t>(k)]);
      const double h = std::max(1e-3 * (spec.upper[k] - spec.lower[k]), 1e-9);
      std::vector<double> v = spec.values;
      p0[k] = v[i];
      v[i] = spec.values[i] + h;
      const Eigen::VectorXd tp = blocks::actuation_torque(m, v, q, 1.0);
      v[i] = spec.values[i] - h;
      const Eigen::VectorXd tm = blocks::actuation_torque(m, v, q, 1.0);
      B.col(k) = (tp - tm) / (2 * h);
    }
    const Eigen::VectorXd a = blocks::actuation_torque(m, spec.values, q, 1.0) - B * p0;
    EXPECT_EQ((la.B - B).cwiseAbs().maxCoeff(), 0.0) << "trial " << trial;
    EXPECT_EQ((la.a - a).cwiseAbs().maxCoeff(), 0.0) << "trial " << trial;
  }
}

TEST(LinearActuation, RefusesBoundsWhereTheTendonWrapsTheOtherWay) {
  // r cos(q/2) - l sin(q/2) > 0 fails for l = 0.02 at q = 1.2: not linear there.
  const auto& m = test::gripper2f();
  auto spec = gripper_spec();
  spec.upper[0] = 0.02;
  Eigen::VectorXd q = Eigen::VectorXd::Constant(6, 1.2);
  EXPECT_THROW(blocks::linear_actuation(m, spec.values, spec.free, spec.lower, spec.upper, q, 1.0), std::invalid_argument);
}

TEST(DesignQp, ThreeMethodsAgreeOnSmallPools) {
  const auto& m = test::gripper2f();
  const auto spec = gripper_spec();
  for (const std::size_t n : {4u, 6u, 10u, 12u, 15u}) {
    pool::Pool p = basics();
    p.grasps.resize(std::min(n, p.grasps.size()));
    const auto pr = design::build_design_problem(m, p, spec);
    ASSERT_LE(pr.qp.blocks.size(), 20u);
    const auto ip = design::solve_design(pr, solvers::Backend::ipopt);
    const auto ipm = design::solve_design(pr, solvers::Backend::ipm);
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
  const auto sol = design::solve_design(pr, solvers::Backend::ipopt);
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
  // The baseline is not optimal (strictly worse), and no design drawn in the
  // bounds does better than the optimum (each one's objective from per-grasp
  // re-solves, independent of the global solve).
  EXPECT_LT(sol.objective, ob * (1 - 1e-3));
  std::mt19937 rng(149);
  std::uniform_real_distribution<double> u01(0, 1);
  for (int t = 0; t < 20; ++t) {
    Eigen::VectorXd d(base.size());
    for (Eigen::Index k = 0; k < d.size(); ++k) d[k] = spec.lower[k] + u01(rng) * (spec.upper[k] - spec.lower[k]);
    double od = 0;
    for (const double r : design::fixed_design_residuals(pr, d)) od += r * r;
    EXPECT_GE(od, sol.objective * (1 - 1e-6)) << "design " << t;
  }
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

// The build over the grasps in parallel (DesignSpec::threads) gives the same
// problem, bit for bit, as one thread; a grasp left out and an error keep
// their place in pool order.
TEST(DesignQp, ParallelBuildEqualsTheSequentialOne) {
  const auto& m = test::gripper2f();
  pool::Pool p = with_transposes(basics());
  p.grasps[2].contacts.resize(1);  // left out
  auto spec = gripper_spec();
  const auto one = design::build_design_problem(m, p, spec);
  spec.threads = 3;
  const auto three = design::build_design_problem(m, p, spec);
  ASSERT_EQ(one.qp.blocks.size(), three.qp.blocks.size());
  ASSERT_EQ(one.excluded.size(), three.excluded.size());
  bool two_left_out = false;
  for (std::size_t i = 0; i < one.excluded.size(); ++i) {
    EXPECT_EQ(one.excluded[i].grasp, three.excluded[i].grasp);
    EXPECT_EQ(one.excluded[i].reason, three.excluded[i].reason);
    two_left_out = two_left_out || three.excluded[i].grasp == 2;
  }
  EXPECT_TRUE(two_left_out);
  EXPECT_EQ(one.grasp_of_block, three.grasp_of_block);
  EXPECT_EQ(one.block_cols, three.block_cols);
  EXPECT_EQ(one.block_rows, three.block_rows);
  EXPECT_EQ(one.block_stops, three.block_stops);
  for (std::size_t j = 0; j < one.qp.blocks.size(); ++j) {
    const auto &a = one.qp.blocks[j], &b = three.qp.blocks[j];
    EXPECT_TRUE(a.M == b.M && a.B == b.B && a.a == b.a && a.Aeq == b.Aeq && a.beq == b.beq) << "block " << j;
  }
  spec.strict = true;
  EXPECT_THROW(design::build_design_problem(m, p, spec), std::invalid_argument);
  spec.strict = false, spec.threads = 0;
  EXPECT_THROW(design::build_design_problem(m, p, spec), std::invalid_argument);
}

namespace {

// The pool's grasps as the hand-built planar fixtures take them: posture by
// joint name, contacts in link frames (or the base frame on the palm),
// fingers 0 (left) and 1 (right), links 0..2 proximal to distal.
std::vector<test::PlanarGrasp> planar_grasps(const model::HandModel& m, const pool::Pool& p) {
  std::vector<test::PlanarGrasp> out;
  const char* joints[6] = {"left_1", "left_2", "left_3", "right_1", "right_2", "right_3"};
  for (const pool::Grasp& g : p.grasps) {
    test::PlanarGrasp pg{};
    for (int i = 0; i < 6; ++i) pg.q[i] = g.q[m.joints[static_cast<std::size_t>(m.joint_index(joints[i]))].dof];
    pg.ox = g.object_origin.x(), pg.oy = g.object_origin.y();
    EXPECT_EQ(g.object_origin.z(), 0.0) << g.id;
    for (const pool::Contact& c : g.contacts) {
      const std::string& link = m.links[static_cast<std::size_t>(c.link)].name;
      test::PlanarContact pc{};
      if (link == "palm") {
        pc.finger = -1, pc.link = 0;
      } else {
        pc.finger = link.rfind("left_", 0) == 0 ? 0 : 1;
        pc.link = link.back() - '1';
      }
      EXPECT_EQ(c.position.z(), 0.0) << g.id;
      EXPECT_EQ(c.normal.z(), 0.0) << g.id;
      pc.px = c.position.x(), pc.py = c.position.y(), pc.nx = c.normal.x(), pc.ny = c.normal.y();
      pc.mu = c.friction;
      pc.soft = c.model == model::ContactModel::soft;
      if (pc.soft) EXPECT_EQ(c.torsion, 0.002) << g.id;  // the fixture's torsion
      pg.contacts.push_back(pc);
    }
    out.push_back(pg);
  }
  return out;
}

// Squared residual of one hand-built block at the scaled design ps: the block
// QP with p fixed, min ||M x - (B ps + a)||^2, Aeq x = beq, x >= 0.
double hand_block_objective(const solvers::QpBlock& b, const Eigen::VectorXd& ps) {
  solvers::LsqProblem lp;
  lp.A = b.M;
  lp.f = b.B * ps + b.a;
  lp.E = b.Aeq;
  lp.b = b.beq;
  solvers::ActiveSetSettings s;
  s.max_iterations = 20000;
  const auto r = solvers::solve_lsq_active_set(lp, s);
  EXPECT_EQ(r.status, solvers::QpStatus::optimal) << r.message;
  return r.objective;
}

}  // namespace

// The assembled design QP against the same problem written by hand from the
// planar kinematics of the gripper (tests/support/planar_design_qp.hpp), on
// every grasp of the basics pool: the parameter terms B p + a entry by entry
// (SI units, parameters matched by name), and each grasp's least residual at
// random designs in the bounds, which depends on the contact-force terms
// (M, the friction generators, the wrench balance) whatever their column
// order or the equality rows the assembly drops as dependent.
TEST(DesignQp, AssemblyMatchesTheHandBuiltPlanarProblem) {
  const auto& m = test::gripper2f();
  const auto spec = gripper_spec();
  ASSERT_EQ(m.length_scale, 0.05);
  ASSERT_EQ(spec.tendon_force, 1.0);
  ASSERT_EQ(spec.free.size(), 12u);
  const double rho = 0.05, torque_scale = spec.tendon_force * rho;  // the fixture's scales
  // Hand-built parameter order: l_left_1..3, l_right_1..3, k_left_1..3, k_right_1..3.
  std::vector<int> hand_index;
  std::vector<double> hand_scale;
  for (const int f : spec.free) {
    const std::string& name = m.parameters[static_cast<std::size_t>(f)].name;
    const int side = name.find("right") != std::string::npos ? 3 : 0;
    const int j = name.back() - '1';
    ASSERT_TRUE(name.rfind("l_", 0) == 0 || name.rfind("k_", 0) == 0) << name;
    hand_index.push_back((name[0] == 'k' ? 6 : 0) + side + j);
    hand_scale.push_back(name[0] == 'k' ? 0.002 : 0.005);
  }
  const pool::Pool& p = basics();
  const auto pr = design::build_design_problem(m, p, spec);
  const solvers::BlockQp hand = test::planar_design_qp(planar_grasps(m, p), spec.grasp_force);
  ASSERT_EQ(pr.grasp_of_block.size() + pr.excluded.size(), p.grasps.size());
  ASSERT_GE(pr.grasp_of_block.size(), 12u);
  const Eigen::Index P = 12;
  std::mt19937 rng(30);
  std::uniform_real_distribution<double> u01(0, 1);
  std::vector<Eigen::VectorXd> designs;  // SI, in spec.free order
  for (int t = 0; t < 6; ++t) {
    Eigen::VectorXd d(P);
    for (Eigen::Index k = 0; k < P; ++k) d[k] = spec.lower[k] + u01(rng) * (spec.upper[k] - spec.lower[k]);
    designs.push_back(d);
  }
  std::vector<std::vector<double>> lib_res;
  for (const auto& d : designs) lib_res.push_back(design::fixed_design_residuals(pr, d));
  double worst_b = 0, worst_r = 0;
  for (std::size_t blk = 0; blk < pr.grasp_of_block.size(); ++blk) {
    const int g = pr.grasp_of_block[blk];
    SCOPED_TRACE(p.grasps[static_cast<std::size_t>(g)].id);
    const solvers::QpBlock& L = pr.qp.blocks[blk];
    const solvers::QpBlock& H = hand.blocks[static_cast<std::size_t>(g)];
    ASSERT_EQ(L.B.rows(), 6);
    for (Eigen::Index i = 0; i < 6; ++i) {
      worst_b = std::max(worst_b, std::abs(L.a[i] * pr.torque_scale - H.a[i] * torque_scale));
      for (Eigen::Index k = 0; k < P; ++k) {
        const double lib = L.B(i, k) * pr.torque_scale / pr.p_scale[k];
        const double own = H.B(i, hand_index[static_cast<std::size_t>(k)]) * torque_scale / hand_scale[static_cast<std::size_t>(k)];
        worst_b = std::max(worst_b, std::abs(lib - own));
      }
    }
    for (std::size_t t = 0; t < designs.size(); ++t) {
      Eigen::VectorXd ps(P);
      for (Eigen::Index k = 0; k < P; ++k)
        ps[hand_index[static_cast<std::size_t>(k)]] = designs[t][k] / hand_scale[static_cast<std::size_t>(k)];
      const double own = hand_block_objective(H, ps) * torque_scale * torque_scale;  // (N m)^2
      const double lib = lib_res[t][blk] * lib_res[t][blk];
      worst_r = std::max(worst_r, std::abs(lib - own) / (1e-6 + own) * 1e-6);
      EXPECT_NEAR(lib, own, 1e-8 * own + 1e-14) << "design " << t;
    }
  }
  EXPECT_LT(worst_b, 1e-8);
  std::printf("[ measured ] %zu grasps, B p + a worst %.2e N m, residual^2 worst relative %.2e\n",
              pr.grasp_of_block.size(), worst_b, worst_r * 1e6);
  // The optimum over every grasp, both ways (same IPM, different assembly).
  const auto sol = design::solve_design(pr, solvers::Backend::ipm);
  ASSERT_EQ(sol.solver.status, solvers::QpStatus::optimal) << sol.solver.message;
  solvers::BlockQp hand_used;
  hand_used.p_lower = hand.p_lower, hand_used.p_upper = hand.p_upper, hand_used.C = hand.C, hand_used.d = hand.d;
  for (const int g : pr.grasp_of_block) hand_used.blocks.push_back(hand.blocks[static_cast<std::size_t>(g)]);
  const auto own = solvers::solve_block_qp_ipm(hand_used);
  ASSERT_EQ(own.status, solvers::QpStatus::optimal) << own.message;
  EXPECT_NEAR(sol.objective, own.objective * torque_scale * torque_scale, 1e-6 * sol.objective);
}

// The two wraps (envelop-cyl-r040 with its palm contact, envelop-box-w078-h025)
// are each balanced exactly by some design within the bounds, so the design
// QP of the pair has a zero optimum; a sign error in the torque balance or in
// the tendon terms would leave a residual.
TEST(DesignQp, TheTwoWrapsAreBalancedExactly) {
  const auto& m = test::gripper2f();
  pool::Pool wraps = basics();
  wraps.grasps.clear();
  for (const auto& g : basics().grasps)
    if (g.id == "envelop-cyl-r040" || g.id == "envelop-box-w078-h025") wraps.grasps.push_back(g);
  ASSERT_EQ(wraps.grasps.size(), 2u);
  const auto pr = design::build_design_problem(m, wraps, gripper_spec());
  ASSERT_EQ(pr.grasp_of_block.size(), 2u);
  for (const auto backend : {solvers::Backend::ipopt, solvers::Backend::ipm}) {
    const auto sol = design::solve_design(pr, backend);
    ASSERT_EQ(sol.solver.status, solvers::QpStatus::optimal) << sol.solver.message;
    // (N m)^2; the baseline design leaves about 1e-6 (checked below).
    EXPECT_LT(sol.objective, 1e-14) << solvers::to_string(backend);
    const auto res = design::fixed_design_residuals(pr, sol.p);
    for (const double r : res) EXPECT_LT(r, 1e-7) << solvers::to_string(backend);
  }
  const auto spec = gripper_spec();
  Eigen::VectorXd base(static_cast<Eigen::Index>(spec.free.size()));
  for (std::size_t k = 0; k < spec.free.size(); ++k) base[static_cast<Eigen::Index>(k)] = spec.values[static_cast<std::size_t>(spec.free[k])];
  double ob = 0;
  for (const double r : design::fixed_design_residuals(pr, base)) ob += r * r;
  EXPECT_GT(ob, 1e-10);
}
