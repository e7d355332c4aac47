// Grasp wrench space epsilon (lib/quality/gws.hpp) on polytopes whose answer
// is known by hand, on a frictional pinch derived by hand, under rigid
// motions, on degenerate input, and against the LP test of strict form
// closure (lib/quality/strict_closure.hpp) on random grasps.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "lib/contact/wrench_samples.hpp"
#include "tests/support/random_grasps.hpp"
#include "lib/quality/gws.hpp"
#include "lib/quality/quality_report.hpp"
#include "lib/quality/strict_closure.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/test_scale.hpp"

using namespace eigenhand;
using quality::GwsContact;
using quality::GwsStatus;

namespace {

// The 12 signed unit vectors of R^6 (the cross-polytope), shifted by `c`.
Eigen::MatrixXd cross_polytope(const Eigen::VectorXd& c = Eigen::VectorXd::Zero(6)) {
  Eigen::MatrixXd w(6, 12);
  for (int i = 0; i < 6; ++i) {
    w.col(2 * i) = c + Eigen::VectorXd::Unit(6, i);
    w.col(2 * i + 1) = c - Eigen::VectorXd::Unit(6, i);
  }
  return w;
}

// The contacts of a grasp's blocks, in the base frame, with the pool's friction data.
std::vector<GwsContact> base_contacts(const pool::Grasp& g, const blocks::GraspBlocks& b) {
  std::vector<GwsContact> out;
  for (std::size_t i = 0; i < g.contacts.size(); ++i)
    out.push_back({b.contacts[i].point, b.contacts[i].normal, g.contacts[i].friction, g.contacts[i].model, g.contacts[i].torsion});
  return out;
}

}  // namespace

TEST(GwsPolytopes, CrossPolytopeHasInscribedRadiusOneOverSqrt6) {
  // Facets: the 64 simplices x . s = 1, s in {-1, 1}^6; the origin is at
  // distance 1/|s| = 1/sqrt(6) from each. Volume 2^6 / 6!.
  const auto q = quality::gws_quality(cross_polytope());
  ASSERT_EQ(q.status, GwsStatus::ok) << q.message;
  EXPECT_NEAR(q.epsilon, 1.0 / std::sqrt(6.0), 1e-12);
  EXPECT_NEAR(q.volume, 64.0 / 720.0, 1e-12);
  EXPECT_EQ(q.facets, 64);
  EXPECT_EQ(q.rank, 6);
  EXPECT_TRUE(quality::strict_form_closure_lp(cross_polytope()).strictly_inside);
  // Without the volume: the same hull, epsilon and status.
  const auto nv = quality::gws_quality(cross_polytope(), /*volume=*/false);
  EXPECT_EQ(nv.status, GwsStatus::ok);
  EXPECT_EQ(nv.epsilon, q.epsilon);
  EXPECT_EQ(nv.facets, 64);
  EXPECT_EQ(nv.volume, 0.0);
}

TEST(GwsPolytopes, HypercubeHasInscribedRadiusOne) {
  Eigen::MatrixXd w(6, 64);
  for (int v = 0; v < 64; ++v)
    for (int i = 0; i < 6; ++i) w(i, v) = (v >> i) & 1 ? 1.0 : -1.0;
  const auto q = quality::gws_quality(w);
  ASSERT_EQ(q.status, GwsStatus::ok) << q.message;
  EXPECT_NEAR(q.epsilon, 1.0, 1e-12);
  EXPECT_NEAR(q.volume, 64.0, 1e-10);
  EXPECT_EQ(q.facets, 12);
}

// gws_epsilon (an expanding hull over subsets of the points) against the
// whole hull: the hypercube's known radius, and seeded random clouds of 200
// points in R^6 around shifted centres (form-closed with margins from large
// to tiny, and not), whose epsilon it must match to the hulls' widths.
TEST(GwsEpsilon, MatchesTheWholeHull) {
  Eigen::MatrixXd cube(6, 64);
  for (int v = 0; v < 64; ++v)
    for (int i = 0; i < 6; ++i) cube(i, v) = (v >> i) & 1 ? 1.0 : -1.0;
  const auto c = quality::gws_epsilon(cube);
  ASSERT_EQ(c.status, GwsStatus::ok) << c.message;
  EXPECT_NEAR(c.epsilon, 1.0, 1e-12);
  EXPECT_EQ(c.volume, 0.0);
  // Too few points to save anything, and the not-form-closed cross-polytope:
  // the whole hull's own answers.
  EXPECT_EQ(quality::gws_epsilon(cross_polytope()).epsilon, quality::gws_quality(cross_polytope(), false).epsilon);
  const Eigen::MatrixXd shifted = cross_polytope(2 * Eigen::VectorXd::Unit(6, 0));
  EXPECT_EQ(quality::gws_epsilon(shifted).status, GwsStatus::not_form_closed);
  EXPECT_EQ(quality::gws_epsilon(shifted).epsilon, quality::gws_quality(shifted, false).epsilon);
  std::mt19937_64 rng(20261224);
  std::normal_distribution<double> n(0.0, 1.0);
  int closed = 0, open = 0;
  for (int k = 0; k < test::scaled(60, 12); ++k) {
    Eigen::MatrixXd w(6, 200);
    for (Eigen::Index j = 0; j < w.size(); ++j) w.data()[j] = n(rng);
    // Squash some axes (GWS clouds are flat along torques) and shift the centre.
    for (int i = 0; i < 6; ++i) w.row(i) *= 0.2 + 0.15 * ((k + i) % 6);
    Eigen::VectorXd shift(6);
    for (int i = 0; i < 6; ++i) shift[i] = 0.25 * (k % 8) * n(rng);
    w.colwise() += shift;
    const auto full = quality::gws_quality(w, false), lazy = quality::gws_epsilon(w);
    ASSERT_EQ(lazy.status, full.status) << k;
    EXPECT_NEAR(lazy.epsilon, full.epsilon, full.width + lazy.width + 1e-12) << k;
    (full.form_closed() ? closed : open) += 1;
    if (full.form_closed()) EXPECT_LT(lazy.facets, full.facets) << k;  // a hull of fewer points
  }
  EXPECT_GT(closed, 0);
  EXPECT_GT(open, 0);
}

TEST(GwsPolytopes, OriginOutsideOrOnTheBoundaryIsNotFormClosed) {
  // Shifted by c, facet s has the origin at signed distance (1 + s.c)/sqrt(6)
  // inside: min over s is (1 - 2)/sqrt(6) for c = 2 e_1, and 0 for c = e_1.
  const auto outside = quality::gws_quality(cross_polytope(2.0 * Eigen::VectorXd::Unit(6, 0)));
  EXPECT_EQ(outside.status, GwsStatus::not_form_closed);
  EXPECT_NEAR(outside.epsilon, -1.0 / std::sqrt(6.0), 1e-12);
  EXPECT_NEAR(outside.volume, 64.0 / 720.0, 1e-12);
  const auto boundary = quality::gws_quality(cross_polytope(Eigen::VectorXd::Unit(6, 0)));
  EXPECT_EQ(boundary.status, GwsStatus::not_form_closed);
  EXPECT_NEAR(boundary.epsilon, 0.0, 1e-12);
  for (const double shift : {2.0, 1.0}) {
    const auto lp = quality::strict_form_closure_lp(cross_polytope(shift * Eigen::VectorXd::Unit(6, 0)));
    EXPECT_TRUE(lp.solved()) << lp.message;
    EXPECT_FALSE(lp.strictly_inside) << "shift " << shift << ", t* = " << lp.t;
  }
}

// Two soft contacts pinching along x: p1 = (-a,0,0) pushing +x, p2 = (a,0,0)
// pushing -x, object origin 0, rho = a, friction mu, torsion e_z, k edges.
// By the conventions' tangent basis (t1 = -y, t2 = -z at p1; t1 = y, t2 = -z
// at p2), a friction edge at angle th gives the scaled wrenches
//   p1: (f; tau/a) = (1, -mu c, -mu s ; tau_x, -mu s, mu c)
//   p2:              (-1, mu c, -mu s ; tau_x,  mu s, mu c)   (c, s = cos, sin th)
// In the orthonormal coordinates (f_x, tau_x, A, P, B, Q) with
// A = (tau_z - f_y)/sqrt2, B = (tau_z + f_y)/sqrt2, P = (f_z + tau_y)/sqrt2,
// Q = (tau_y - f_z)/sqrt2, contact 1 is (1, tau_x, m c, -m s, 0, 0) and
// contact 2 is (-1, tau_x, 0, 0, m c, m s), m = sqrt2 mu: each contact is one
// copy of the same 3-D set S (its ring of edges of radius m, the torsion
// poles at +-e, e = e_z/a, two latitude rings, its centre) at f_x = +-1.
// For a unit direction u = (u0, w) the support value is
//   h(u) = max(u0 + H(w1), -u0 + H(w2)),   H = the support function of S,
// and minimizing over u0 on the sphere (h is a max of two concave branches
// in the angle of u0: the minimum is at their crossing or at u0 = +-1, h = 1)
//   epsilon = min(1, min over unit w of  ((a+b)/2) / sqrt(1 + (b-a)^2/4)),
// a = H(w1), b = H(w2). This is increasing in a and b while a, b <= 2 sqrt2.
// Let kappa = cos(pi/k). The ring alone gives H(w) >= m kappa |w_ring| (a
// direction halfway between two edges is the worst), the poles give
// H(w) >= e |w_tau|. The candidate w1 = a unit ring direction halfway between
// edges, w2 = 0 has a = m kappa, b = 0 (ring directions see the latitude
// rings at only 1/sqrt2 of that) and gives
//   epsilon = (m kappa / 2) / sqrt(1 + (m kappa)^2 / 4) = mu kappa / sqrt(2 + mu^2 kappa^2).
// No direction does better when e >= mu kappa (E = e / (m kappa) >= 1/sqrt2):
// write w = (t, r1, r2) for its torsion part and the sizes of its two ring
// parts, t^2 + r1^2 + r2^2 = 1, r1 >= r2; by monotonicity take a = m kappa
// max(E t, r1), b = m kappa max(E t, r2). If E t >= r1: a = b, t^2 >=
// 1 / (1 + 2 E^2), so a + b >= m kappa. If r1 >= E t >= r2: (r1 + E t)^2 >=
// 1 - t^2 + 2 E t r1 >= 1. If r2 >= E t: (r1 + r2)^2 >= 1 - r2^2 / E^2 +
// 2 r1 r2 >= 1. In every case a + b >= m kappa and |b - a| <= m kappa,
// hence the value >= the candidate's. (Qhull agrees to 1e-10 below.)
TEST(GwsHandChecked, SymmetricSoftPinch) {
  struct Case { double mu; int k; };
  for (const Case c : {Case{0.5, 8}, Case{0.8, 4}, Case{0.3, 16}}) {
    const double a = 0.02, torsion = 0.02;  // e = 1 >= mu kappa, and max(e, sqrt2 mu) <= 2 sqrt2
    const std::vector<GwsContact> contacts = {
        {Eigen::Vector3d(-a, 0, 0), Eigen::Vector3d::UnitX(), c.mu, model::ContactModel::soft, torsion},
        {Eigen::Vector3d(a, 0, 0), -Eigen::Vector3d::UnitX(), c.mu, model::ContactModel::soft, torsion}};
    const Eigen::MatrixXd w = quality::gws_wrenches(contacts, Eigen::Vector3d::Zero(), c.k, a);
    const auto q = quality::gws_quality(w);
    const double mk = c.mu * std::cos(M_PI / c.k);
    ASSERT_EQ(q.status, GwsStatus::ok) << q.message;
    EXPECT_NEAR(q.epsilon, mk / std::sqrt(2.0 + mk * mk), 1e-10) << "mu " << c.mu << ", k " << c.k;
    EXPECT_TRUE(quality::strict_form_closure_lp(w).strictly_inside);
  }
}

TEST(GwsHandChecked, ThinHullAndItsDegenerateLimit) {
  // The cross-polytope squashed along e_6 by d has facets sum_i<6 s_i x_i +
  // s_6 x_6 / d = 1 at distance 1/sqrt(5 + 1/d^2). Thinner than the rank
  // tolerance it is flat: degenerate, epsilon 0. In between, Qhull may call
  // it flat too; never anything else, never a crash.
  for (const double d : {1e-2, 1e-4, 1e-6, 1e-8, 3e-9, 1e-9, 1e-10, 1e-12, 1e-15, 0.0}) {
    Eigen::MatrixXd w = cross_polytope();
    w.row(5) *= d;
    const auto q = quality::gws_quality(w);
    if (d >= 1e-8) {
      ASSERT_EQ(q.status, GwsStatus::ok) << "d = " << d << ": " << q.message;
      EXPECT_NEAR(q.epsilon, 1.0 / std::sqrt(5.0 + 1.0 / (d * d)), 1e-9 * d) << "d = " << d;
      EXPECT_NEAR(q.volume, d * 64.0 / 720.0, 1e-9 * d) << "d = " << d;
    } else if (d < 1e-9) {
      EXPECT_EQ(q.status, GwsStatus::degenerate) << "d = " << d;
    } else {
      EXPECT_TRUE(q.status == GwsStatus::ok || q.status == GwsStatus::degenerate) << "d = " << d << ": " << q.message;
    }
    if (q.status == GwsStatus::degenerate) {
      EXPECT_EQ(q.epsilon, 0.0);
      EXPECT_EQ(q.volume, 0.0);
      EXPECT_FALSE(q.message.empty());
    }
  }
}

TEST(GwsDegenerate, FrictionlessCoincidentAndEmptyGivesZeroWithAStatus) {
  const Eigen::Vector3d o(0.0, 0.07, 0.0);
  // Coplanar and frictionless: forces in the x-y plane, torques along z only.
  std::vector<GwsContact> planar;
  for (int i = 0; i < 4; ++i) {
    const double a = M_PI / 2 * i + 0.3;
    planar.push_back({o + 0.02 * Eigen::Vector3d(std::cos(a), std::sin(a), 0), -Eigen::Vector3d(std::cos(a), std::sin(a), 0),
                      0.0, model::ContactModel::pcwf, 0.0});
  }
  // Frictionless in 3-D: one wrench per contact, 6 points cannot span R^6.
  std::vector<GwsContact> frictionless;
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d n = Eigen::Vector3d(std::cos(i), std::sin(2.0 * i), std::cos(3.0 * i)).normalized();
    frictionless.push_back({o - 0.02 * n, n, 0.0, model::ContactModel::pcwf, 0.0});
  }
  // Coincident frictional point contacts: torques (p - o) x f are a linear image of f.
  std::vector<GwsContact> coincident;
  for (const Eigen::Vector3d& n : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-0.5, 0.8, 0.1), Eigen::Vector3d(-0.5, -0.8, -0.2)})
    coincident.push_back({o + Eigen::Vector3d(0.01, 0.0, 0.0), n.normalized(), 0.7, model::ContactModel::pcwf, 0.0});
  // Two frictional point contacts: no torque about the line through them.
  std::vector<GwsContact> two_point = {{o - Eigen::Vector3d(0.02, 0, 0), Eigen::Vector3d::UnitX(), 0.8, model::ContactModel::pcwf, 0.0},
                                       {o + Eigen::Vector3d(0.02, 0, 0), -Eigen::Vector3d::UnitX(), 0.8, model::ContactModel::pcwf, 0.0}};
  for (const auto& [name, contacts] : std::vector<std::pair<std::string, std::vector<GwsContact>>>{
           {"coplanar frictionless", planar}, {"frictionless", frictionless}, {"coincident", coincident},
           {"two pcwf", two_point}, {"no contacts", {}}}) {
    const Eigen::MatrixXd w = quality::gws_wrenches(contacts, o, 8, 0.05);
    const auto q = quality::gws_quality(w);
    EXPECT_EQ(q.status, GwsStatus::degenerate) << name << ": " << q.message;
    EXPECT_LT(q.rank, 6) << name;
    EXPECT_EQ(q.epsilon, 0.0) << name;
    EXPECT_EQ(q.volume, 0.0) << name;
    EXPECT_FALSE(q.message.empty()) << name;
    EXPECT_FALSE(quality::strict_form_closure_lp(w).strictly_inside) << name;
    // Nearly so (rounding-sized noise): still an answer, no crash.
    Eigen::MatrixXd noisy = w;
    if (noisy.size()) noisy += 1e-13 * Eigen::MatrixXd::Random(noisy.rows(), noisy.cols());
    const auto qn = quality::gws_quality(noisy);
    EXPECT_NE(qn.status, GwsStatus::error) << name << ": " << qn.message;
    EXPECT_LE(qn.epsilon, 1e-9) << name;
  }
}

TEST(GwsDegenerate, BadNumbersAreAnErrorStatus) {
  Eigen::MatrixXd w = cross_polytope();
  w(2, 3) = std::nan("");
  const auto q = quality::gws_quality(w);
  EXPECT_EQ(q.status, GwsStatus::error);
  EXPECT_EQ(q.epsilon, 0.0);
  EXPECT_FALSE(q.message.empty());
  EXPECT_EQ(quality::gws_quality(Eigen::MatrixXd::Ones(5, 20)).status, GwsStatus::error);
  EXPECT_FALSE(quality::strict_form_closure_lp(w).strictly_inside);
}

TEST(GwsGrasps, WrenchesFromContactsMatchTheGraspMap) {
  const auto& m = test::gripper2f();
  const auto act = model::resolve_actuation(m, m.parameter_values());
  const auto grasps = testdata::random_grasps(m, testdata::gripper2f_four_contact_spec(model::ContactModel::soft, 2, 3), 5, 99);
  blocks::GraspBlocks b;
  for (const auto& g : grasps) {
    blocks::build_grasp_blocks(m, act, g, 8, b);
    const Eigen::MatrixXd from_blocks = quality::gws_wrenches(b, 0.05);
    const Eigen::MatrixXd from_contacts = quality::gws_wrenches(base_contacts(g, b), b.object_origin, 8, 0.05);
    EXPECT_LE((from_blocks - from_contacts).cwiseAbs().maxCoeff(), 1e-15) << g.id;
    EXPECT_EQ(from_blocks.cols(), 4 * (1 + 3 * 8 + 2));
  }
}

TEST(GwsGrasps, EpsilonIsInvariantUnderRigidMotions) {
  const auto& m = test::gripper2f();
  const auto act = model::resolve_actuation(m, m.parameter_values());
  testdata::RandomGraspSpec spec = testdata::gripper2f_four_contact_spec(model::ContactModel::soft, 1, 2);
  const auto grasps = testdata::random_grasps(m, spec, 40, 4242);
  const Eigen::Vector3d shift(0.3, -0.2, 0.15);
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(2.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  blocks::GraspBlocks b;
  int closed = 0;
  for (const auto& g : grasps) {
    blocks::build_grasp_blocks(m, act, g, 8, b);
    const auto contacts = base_contacts(g, b);
    const auto q = quality::gws_quality(quality::gws_wrenches(contacts, b.object_origin, 8, 0.05));
    ASSERT_TRUE(q.status == GwsStatus::ok || q.status == GwsStatus::not_form_closed) << g.id << ": " << q.message;
    closed += q.form_closed();
    // (a) About z, through the whole pipeline: the tangent basis picks its
    // helper axis by |n_z|, which a turn about z keeps, so the friction
    // edges turn with the grasp exactly.
    std::vector<GwsContact> moved = contacts;
    for (auto& c : moved) c.point = Rz * c.point + shift, c.normal = Rz * c.normal;
    const auto qz = quality::gws_quality(quality::gws_wrenches(moved, Rz * b.object_origin + shift, 8, 0.05));
    EXPECT_NEAR(qz.epsilon, q.epsilon, 1e-9) << g.id;
    EXPECT_NEAR(qz.volume, q.volume, 1e-9 * q.volume) << g.id;
    // (b) Any rotation, with the friction edges carried along (a new tangent
    // basis would turn each polygonal cone about its normal: another grasp).
    Eigen::MatrixXd w(6, b.generators());
    for (const auto& c : b.contacts) {
      const auto& pc = g.contacts[static_cast<std::size_t>(&c - b.contacts.data())];
      const Eigen::MatrixXd gen = contact::unit_normal_generators(c.model, c.normal, pc.friction, pc.torsion, 8);
      for (int j = 0; j < c.cols; ++j)
        w.col(c.col0 + j) = blocks::object_wrench(R * c.point + shift, R * c.normal, R * b.object_origin + shift,
                                                 R * gen.col(j).head<3>(), c.rows == 4 ? gen(3, j) : 0.0);
    }
    w.bottomRows(3) /= 0.05;
    const auto qr = quality::gws_quality(w);
    EXPECT_NEAR(qr.epsilon, q.epsilon, 1e-9) << g.id;
    EXPECT_NEAR(qr.volume, q.volume, 1e-9 * q.volume) << g.id;
  }
  EXPECT_GT(closed, 0);  // the motions are checked on form-closed grasps too
}

TEST(GwsGrasps, ShippedPoolIsFormClosedByBothTests) {
  const auto& m = test::gripper2f();
  const pool::Pool p = pool::load_pool(test::data("pools/household-2f.yaml"), m);
  const auto q = quality::pool_quality(m, p);
  const auto act = model::resolve_actuation(m, m.parameter_values());
  blocks::GraspBlocks b;
  for (std::size_t i = 0; i < p.grasps.size(); ++i) {
    EXPECT_EQ(q[i].status, GwsStatus::ok) << p.grasps[i].id << ": " << q[i].message;
    EXPECT_GT(q[i].epsilon, 1e-3) << p.grasps[i].id;
    blocks::build_grasp_blocks(m, act, p.grasps[i], p.friction_edges, b);
    EXPECT_TRUE(quality::strict_form_closure_lp(quality::gws_wrenches(b, quality::gws_length_scale(m, p.grasps[i]))).strictly_inside)
        << p.grasps[i].id;
  }
}

// Hull and LP verdicts on random gripper2f grasps (contacts on inner faces,
// random postures, friction 0.1..1): a mix of form-closed and not.
struct AgreementCase {
  model::ContactModel contact_model;
  int first, second;  // links of each finger; second = 0: one contact per finger (link `first`)
  int count;
};

void PrintTo(const AgreementCase& c, std::ostream* os) {
  *os << model::to_string(c.contact_model) << " on links " << c.first << "," << c.second << ", " << c.count << " grasps";
}

class HullLpAgreement : public ::testing::TestWithParam<AgreementCase> {};

TEST_P(HullLpAgreement, VerdictsAgree) {
  const AgreementCase c = GetParam();
  const auto& m = test::gripper2f();
  const auto act = model::resolve_actuation(m, m.parameter_values());
  testdata::RandomGraspSpec spec = testdata::gripper2f_four_contact_spec(c.contact_model, c.first, c.second ? c.second : c.first);
  if (!c.second) spec.sites = {spec.sites[0], spec.sites[2]};
  spec.friction_min = 0.1;
  // EIGENHAND_TEST_SCALE: the first grasps of the same random family under the sanitizers.
  const auto grasps = testdata::random_grasps(m, spec, test::scaled(c.count, 30), 31337 + 10 * c.first + c.second);
  blocks::GraspBlocks b;
  int closed = 0, open = 0;
  for (const auto& g : grasps) {
    blocks::build_grasp_blocks(m, act, g, 8, b);
    const Eigen::MatrixXd w = quality::gws_wrenches(b, quality::gws_length_scale(m, g));
    const auto q = quality::gws_quality(w);
    const auto lp = quality::strict_form_closure_lp(w);
    ASSERT_NE(q.status, GwsStatus::error) << g.id << ": " << q.message;
    EXPECT_EQ(q.form_closed(), lp.strictly_inside)
        << g.id << ": epsilon " << q.epsilon << " (" << to_string(q.status) << "), LP t* " << lp.t << " ("
        << solvers::to_string(lp.solver) << ", residual " << lp.residual << ")";
    if (q.rank == 6) {
      EXPECT_TRUE(lp.solved()) << g.id << ": " << lp.message;
      EXPECT_EQ(q.epsilon > 0, lp.t > 0) << g.id;  // the signs agree too, not only the verdicts
    }
    // The expanding hull gives the same verdict and epsilon (closings use it).
    const auto e = quality::gws_epsilon(w);
    EXPECT_EQ(e.status, q.status) << g.id;
    EXPECT_NEAR(e.epsilon, q.epsilon, e.width + q.width + 1e-12) << g.id;
    (q.form_closed() ? closed : open) += 1;
  }
  RecordProperty("form_closed", closed);
  RecordProperty("not_form_closed", open);
  if (c.second) {
    EXPECT_GT(closed, 0);
  }
  EXPECT_GT(open, 0);
}

// 4 x 130 four-contact grasps plus 40 two-contact pcwf pinches (rank 5, degenerate): 560.
INSTANTIATE_TEST_SUITE_P(RandomGrasps, HullLpAgreement,
                         ::testing::Values(AgreementCase{model::ContactModel::soft, 1, 2, 130},
                                           AgreementCase{model::ContactModel::soft, 2, 3, 130},
                                           AgreementCase{model::ContactModel::pcwf, 2, 3, 130},
                                           AgreementCase{model::ContactModel::pcwf, 1, 3, 130},
                                           AgreementCase{model::ContactModel::pcwf, 3, 0, 40}),
                         [](const ::testing::TestParamInfo<AgreementCase>& i) {
                           return std::string(model::to_string(i.param.contact_model)) + "_links_" + std::to_string(i.param.first) +
                                  "_" + std::to_string(i.param.second);
                         });
