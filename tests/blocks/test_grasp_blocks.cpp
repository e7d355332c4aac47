// The per-grasp block builder against a reference assembled here from the
// model's own functions, the way the blocks were built before they had one
// builder: forward kinematics evaluated afresh for the contacts and again for
// every torque of the central differences. Entry by entry on the shipped
// pools and on a hand made here (three non-parallel joints, a pulley, soft
// and point contacts); then B p + a against the actuation torque, B against
// hand-derived columns and a finite difference of its own, and the stop columns.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "lib/blocks/grasp_blocks.hpp"
#include "lib/blocks/linear_actuation.hpp"
#include "lib/contact/wrench_samples.hpp"
#include "lib/design/design_problem.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/model/kinematics.hpp"
#include "lib/model/tendon.hpp"
#include "lib/pool/pool.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;

namespace {

struct Reference {
  Eigen::MatrixXd Jc, JcT_D, G, Jd, B;
  Eigen::VectorXd tau_spring, a;
};

// The blocks as two separate passes computed them: contacts from one
// forward kinematics, B and a by central differences of the actuation torque
// with forward kinematics inside every torque.
Reference reference_blocks(const model::HandModel& m, const pool::Grasp& g, int edges, const design::DesignSpec& spec) {
  Reference r;
  const auto act = model::resolve_actuation(m, spec.values);
  std::vector<Eigen::Isometry3d> poses;
  model::forward_kinematics(m, g.q, poses);
  const int n = m.dofs();
  int rows = 0, cols = 0;
  for (const auto& c : g.contacts) {
    rows += c.model == model::ContactModel::soft ? 4 : 3;
    cols += 1 + contact::sample_count(c.model, edges);
  }
  r.Jc.setZero(rows, n);
  r.JcT_D.resize(n, cols);
  r.G.setZero(6, cols);
  Eigen::MatrixXd Jv(3, n), Jw(3, n);
  int row = 0, col = 0;
  for (const auto& c : g.contacts) {
    const Eigen::Isometry3d& t = poses[static_cast<std::size_t>(c.link)];
    const Eigen::Vector3d p = t * c.position, nrm = (t.linear() * c.normal).normalized();
    const int nr = c.model == model::ContactModel::soft ? 4 : 3;
    model::point_jacobian(m, poses, c.link, p, Jv, Jw);
    r.Jc.middleRows(row, 3) = Jv;
    if (nr == 4) r.Jc.row(row + 3) = nrm.transpose() * Jw;
    const Eigen::MatrixXd gen = contact::unit_normal_generators(c.model, nrm, c.friction, c.torsion, edges);
    r.JcT_D.middleCols(col, gen.cols()).noalias() = r.Jc.middleRows(row, nr).transpose() * gen;
    for (Eigen::Index j = 0; j < gen.cols(); ++j) {
      const Eigen::Vector3d f = gen.col(j).head<3>();
      r.G.col(col + j).head<3>() = f;
      r.G.col(col + j).tail<3>() = (p - g.object_origin).cross(f) + (nr == 4 ? gen(3, j) : 0.0) * nrm;
    }
    row += nr;
    col += static_cast<int>(gen.cols());
  }
  EXPECT_TRUE(model::tendon_jacobian(m, act, poses, r.Jd));
  r.tau_spring = -act.stiffness.cwiseProduct(g.q - act.rest);
  const auto P = static_cast<Eigen::Index>(spec.free.size());
  r.B.resize(n, P);
  std::vector<double> v = spec.values;
  Eigen::VectorXd p0(P);
  for (Eigen::Index k = 0; k < P; ++k) {
    const auto i = static_cast<std::size_t>(spec.free[static_cast<std::size_t>(k)]);
    const double h = std::max(1e-3 * (spec.upper[k] - spec.lower[k]), 1e-9);
    v[i] = spec.values[i] + h;
    const Eigen::VectorXd tp = blocks::actuation_torque(m, v, g.q, spec.tendon_force);
    v[i] = spec.values[i] - h;
    const Eigen::VectorXd tm = blocks::actuation_torque(m, v, g.q, spec.tendon_force);
    v[i] = spec.values[i];
    r.B.col(k) = (tp - tm) / (2 * h);
    p0[k] = spec.values[i];
  }
  r.a = blocks::actuation_torque(m, spec.values, g.q, spec.tendon_force) - r.B * p0;
  return r;
}

double max_diff(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y) {
  if (x.rows() != y.rows() || x.cols() != y.cols()) return INFINITY;
  return x.size() ? (x - y).cwiseAbs().maxCoeff() : 0.0;
}

// Builder output equals the reference entry by entry (the same operations on
// the same numbers: no tolerance).
void expect_same_blocks(const model::HandModel& m, const pool::Pool& pool, const design::DesignSpec& spec) {
  const auto act = model::resolve_actuation(m, spec.values);
  const blocks::ActuationLinearization lin(m, spec.values, spec.free, spec.lower, spec.upper, spec.tendon_force);
  blocks::GraspBlocks b;
  for (const pool::Grasp& g : pool.grasps) {
    blocks::build_grasp_blocks(m, act, g, pool.friction_edges, b);
    blocks::add_linear_actuation(m, lin, g, b);
    const Reference r = reference_blocks(m, g, pool.friction_edges, spec);
    EXPECT_EQ(max_diff(b.Jc, r.Jc), 0.0) << g.id;
    EXPECT_EQ(max_diff(b.JcT_D, r.JcT_D), 0.0) << g.id;
    EXPECT_EQ(max_diff(b.G, r.G), 0.0) << g.id;
    EXPECT_EQ(max_diff(b.Jd, r.Jd), 0.0) << g.id;
    EXPECT_EQ(max_diff(b.tau_spring, r.tau_spring), 0.0) << g.id;
    EXPECT_EQ(max_diff(b.B, r.B), 0.0) << g.id;
    EXPECT_EQ(max_diff(b.a, r.a), 0.0) << g.id;
    EXPECT_TRUE(b.tendons_defined) << g.id;
  }
}

// A hand of our own: three revolute joints with non-parallel axes, a tendon
// through routing points on every link plus a pulley of free radius `r` on
// j1; free stiffness `k3` of j3 and free rest angle `q1` of j1's spring.
std::string own_urdf() {
  const std::string limit = "<limit lower=\"-1.5\" upper=\"1.5\" effort=\"1\" velocity=\"1\"/>";
  const std::string box = "<collision><geometry><box size=\"0.02 0.01 0.01\"/></geometry></collision>";
  return "<robot name=\"own\">\n"
         "<link name=\"base\">" + box + "</link>\n<link name=\"l1\">" + box + "</link>\n<link name=\"l2\">" + box +
         "</link>\n<link name=\"l3\">" + box + "</link>\n"
         "<joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"l1\"/><origin xyz=\"0 0 0.01\"/>"
         "<axis xyz=\"0 0 1\"/>" + limit + "</joint>\n"
         "<joint name=\"j2\" type=\"revolute\"><parent link=\"l1\"/><child link=\"l2\"/><origin xyz=\"0.04 0 0\" rpy=\"0.3 0 0\"/>"
         "<axis xyz=\"0 0.3 1\"/>" + limit + "</joint>\n"
         "<joint name=\"j3\" type=\"revolute\"><parent link=\"l2\"/><child link=\"l3\"/><origin xyz=\"0.03 0 0\"/>"
         "<axis xyz=\"0 1 0\"/>" + limit + "</joint>\n</robot>\n";
}

std::string own_yaml() {
  return "format: eigenhand-design/1\nname: own\nurdf: own.urdf\n"
         "parameters:\n"
         "  r: {value: 0.004, free: true, min: 0.002, max: 0.006}\n"
         "  k3: {value: 0.02, free: true, min: 0.01, max: 0.03}\n"
         "  q1: {value: 0.1, free: true, min: -0.2, max: 0.3}\n"
         "springs:\n  j1: {stiffness: 0.01, rest: q1}\n  j2: {stiffness: 0.015, rest: 0}\n  j3: {stiffness: k3, rest: 0.1}\n"
         "actuators:\n  a: {force: 1}\n"
         "tendons:\n  t:\n    actuator: a\n    points:\n"
         "      - {link: base, position: [0.0, 0.005, 0]}\n"
         "      - {link: l1, position: [0.02, 0.005, 0]}\n"
         "      - {link: l2, position: [0.02, 0.005, 0.001]}\n"
         "      - {link: l3, position: [0.01, 0.004, 0.002]}\n"
         "    pulleys:\n      - {joint: j1, radius: r}\n";
}

struct OwnHand {
  test::TempDir dir;
  model::HandModel m;
  OwnHand() {
    dir.write("own.urdf", own_urdf());
    m = model::load_design(dir.write("own.yaml", own_yaml()));
  }
};

// Random postures with one soft contact on l3 and point contacts on l1, l2
// (positions and normals in link frames, unit normals).
pool::Pool own_pool(const model::HandModel& m, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uq(-1.2, 1.2), u(-1, 1);
  pool::Pool p;
  p.friction_edges = 6;
  for (int i = 0; i < count; ++i) {
    pool::Grasp g;
    g.id = "own-" + std::to_string(i);
    g.q.resize(m.dofs());
    for (int d = 0; d < m.dofs(); ++d) g.q[d] = uq(rng);
    g.object_origin = Eigen::Vector3d(0.05 * u(rng), 0.05 * u(rng), 0.02 + 0.02 * u(rng));
    for (const char* link : {"l1", "l2", "l3"}) {
      pool::Contact c;
      c.link = m.link_index(link);
      c.position = Eigen::Vector3d(0.01 + 0.005 * u(rng), 0.005 * u(rng), 0.005);
      c.normal = Eigen::Vector3d(0.3 * u(rng), 0.3 * u(rng), 1.0).normalized();
      c.friction = 0.5 + 0.3 * u(rng);
      c.model = std::string(link) == "l3" ? model::ContactModel::soft : model::ContactModel::pcwf;
      c.torsion = c.model == model::ContactModel::soft ? 0.002 : 0.0;
      g.contacts.push_back(c);
    }
    p.grasps.push_back(g);
  }
  return p;
}

}  // namespace

TEST(BlockBuilder, EqualsTheSeparatePassesOnTheShippedPools) {
  const auto& m = test::gripper2f();
  const auto spec = design::default_design_spec(m);
  for (const char* name : {"pools/gripper2f-basics.yaml", "pools/household-2f.yaml"}) {
    SCOPED_TRACE(name);
    expect_same_blocks(m, pool::load_pool(test::data(name), m), spec);
  }
}

TEST(BlockBuilder, EqualsTheSeparatePassesOnAHandOfOurOwn) {
  const OwnHand h;
  ASSERT_EQ(h.m.dofs(), 3);
  expect_same_blocks(h.m, own_pool(h.m, 20, 7), design::default_design_spec(h.m));
}

// B p + a is the actuation torque at any parameters inside the box; the
// columns are what the model says by hand: the pulley radius gives delta at
// j1, the rest angle q1 gives k1 = 0.01 at j1, k3 gives -(q3 - 0.1) at j3.
TEST(BlockBuilder, LinearActuationIsTheTorqueAndItsDerivative) {
  const OwnHand h;
  const auto& m = h.m;
  const auto spec = design::default_design_spec(m);
  ASSERT_EQ(spec.free.size(), 3u);
  const pool::Pool pool = own_pool(m, 15, 11);
  const auto act = model::resolve_actuation(m, spec.values);
  const blocks::ActuationLinearization lin(m, spec.values, spec.free, spec.lower, spec.upper, spec.tendon_force);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u01(0, 1);
  blocks::GraspBlocks b;
  for (const pool::Grasp& g : pool.grasps) {
    blocks::build_grasp_blocks(m, act, g, pool.friction_edges, b);
    blocks::add_linear_actuation(m, lin, g, b);
    ASSERT_EQ(b.B.cols(), 3);
    Eigen::Matrix3d expected = Eigen::Matrix3d::Zero();
    expected(0, 0) = spec.tendon_force;  // d tau / d r: a pulley of radius r gives delta r at its joint
    expected(2, 1) = -(g.q[2] - 0.1);    // d tau / d k3
    expected(0, 2) = 0.01;               // d tau / d q1 = k1
    EXPECT_LT((b.B - expected).cwiseAbs().maxCoeff(), 1e-10) << g.id;
    for (int trial = 0; trial < 5; ++trial) {
      std::vector<double> v = spec.values;
      Eigen::VectorXd p(3);
      for (Eigen::Index k = 0; k < 3; ++k) {
        p[k] = spec.lower[k] + (spec.upper[k] - spec.lower[k]) * u01(rng);
        v[static_cast<std::size_t>(spec.free[static_cast<std::size_t>(k)])] = p[k];
      }
      EXPECT_LT((blocks::actuation_torque(m, v, g.q, spec.tendon_force) - (b.B * p + b.a)).cwiseAbs().maxCoeff(), 1e-10)
          << g.id << " trial " << trial;
    }
    // A one-sided difference of the tendon-and-spring torque with a step of
    // its own (1e-5 of the span; the builder's central step is 1e-3).
    for (Eigen::Index k = 0; k < 3; ++k) {
      std::vector<double> v = spec.values;
      const auto i = static_cast<std::size_t>(spec.free[static_cast<std::size_t>(k)]);
      const double step = 1e-5 * (spec.upper[k] - spec.lower[k]);
      v[i] += step;
      const Eigen::VectorXd fd = (blocks::actuation_torque(m, v, g.q, spec.tendon_force) -
                                  blocks::actuation_torque(m, spec.values, g.q, spec.tendon_force)) / step;
      EXPECT_LT((fd - b.B.col(k)).cwiseAbs().maxCoeff(), 1e-8) << g.id << " parameter " << k;
    }
    // The tendon torque block is J_d' delta.
    EXPECT_LT((b.tendon_torque(2.0) - 2.0 * b.Jd.transpose() * Eigen::VectorXd::Ones(1)).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(BlockBuilder, StopColumnsCarryTheSideInTheJointsRow) {
  const OwnHand h;
  pool::Pool pool = own_pool(h.m, 1, 5);
  pool::Grasp& g = pool.grasps[0];
  g.stops = {{2, 1}, {0, -1}};
  const auto act = model::resolve_actuation(h.m, h.m.parameter_values());
  blocks::GraspBlocks b;
  blocks::build_grasp_blocks(h.m, act, g, pool.friction_edges, b);
  ASSERT_TRUE(b.stops_valid);
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(3, 2);
  expected(2, 0) = 1;
  expected(0, 1) = -1;
  EXPECT_EQ(max_diff(b.stops, expected), 0.0);
  EXPECT_EQ(b.B.size(), 0);  // not asked for
  g.stops = {{3, 1}};  // the hand has dofs 0..2
  blocks::build_grasp_blocks(h.m, act, g, pool.friction_edges, b);
  EXPECT_FALSE(b.stops_valid);
  EXPECT_EQ(b.stops.cols(), 0);
  g.stops = {{1, 0}};  // a side must be +-1
  blocks::build_grasp_blocks(h.m, act, g, pool.friction_edges, b);
  EXPECT_FALSE(b.stops_valid);
}
