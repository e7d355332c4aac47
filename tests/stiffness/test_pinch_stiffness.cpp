// The pinch of tests/stiffness/pinch.hpp, K derived by hand.
//
// Per finger f (L, R) the contact sits on the proximal link, so only the
// proximal joint moves it: its Jacobian column is a x (p - o1) with a = -z
// (L) or +z (R), p - o1 = (+-0.006, 0.02, 0): j_L = (0.02, -0.006, 0), j_R =
// (-0.02, -0.006, 0). Contact stiffness K_f = diag(k_n, k_t, k_t) (normal
// along x). Object lever r_L = (-0.024, 0, 0), r_R = (0.024, 0, 0); contact
// grasp map G_f = [I ; [r_f]x].
// Geometric terms:
//  - H_J (proximal joint) = lambda0 . d2p/dq1^2 = lambda0 . (a x (a x (p - o1)))
//    = lambda0 . (-(p - o1)) = -0.006 nu for both fingers;
//  - T_q (proximal joint) = d/dq [delta (l cos(q/2) + r sin(q/2))] at 0 = delta r / 2 = 0.002 N m;
//  - H_G (rotation block) = sum_f [lambda0_f]x [r_f]x = sum_f (r_f lambda0_f' - (r_f . lambda0_f) I)
//    = 2 * 0.024 nu diag(0, 1, 1).
// The middle and distal joints touch nothing: their rows of B are zero and
// they drop out. So, with a_f = j_f' K_f j_f - 0.006 nu + k - delta r/2 and
// b_f = G_f K_f j_f,
//     K = sum_f G_f K_f G_f' - H_G - sum_f b_f b_f' / a_f.
// Closed forms that follow: K_zz = 2 k_t, K(tx,tx) = 0 (pcwf: nothing resists
// a turn about the line through the contacts; rank 5), K(ty,ty) = 2 k_t
// 0.024^2 - 0.048 nu. With the tendon locked (stiffness k_d, J_d = (l1, 0,
// 0, l1, 0, 0) at q = 0), A gains k_d l1^2 [[1, 1], [1, 1]] on the two
// proximal joints.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "lib/analysis/equilibrium.hpp"
#include "lib/stiffness/stiffness_quality.hpp"
#include "tests/stiffness/pinch.hpp"

namespace eigenhand::stiffness {
namespace {

constexpr double kn = 1000.0, kt = 500.0, k_spring = 0.001, delta = 1.0, r_joint = 0.004, l1 = 0.005;

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

struct HandPinch {
  Eigen::Matrix<double, 6, 3> G[2];
  Eigen::Matrix3d Kf = Eigen::Vector3d(kn, kt, kt).asDiagonal();
  Eigen::Vector3d j[2] = {Eigen::Vector3d(0.02, -0.006, 0), Eigen::Vector3d(-0.02, -0.006, 0)};
  double a = kn * 0.02 * 0.02 + kt * 0.006 * 0.006 - 0.006 * test::kPinchNu + k_spring - delta * r_joint / 2;
  Matrix6d HG = Matrix6d::Zero();
  HandPinch() {
    const Eigen::Vector3d r[2] = {Eigen::Vector3d(-0.024, 0, 0), Eigen::Vector3d(0.024, 0, 0)};
    for (int f = 0; f < 2; ++f) {
      G[f].topRows<3>().setIdentity();
      G[f].bottomRows<3>() = skew(r[f]);
    }
    HG.diagonal() << 0, 0, 0, 0, 0.048 * test::kPinchNu, 0.048 * test::kPinchNu;
  }
  // K with the proximal joints' 2 x 2 block A2 (constant force: diag(a, a)).
  Matrix6d K(const Eigen::Matrix2d& A2) const {
    Matrix6d koo = -HG;
    Eigen::Matrix<double, 6, 2> B;
    for (int f = 0; f < 2; ++f) {
      koo += G[f] * Kf * G[f].transpose();
      B.col(f) = G[f] * Kf * j[f];
    }
    return koo - B * A2.inverse() * B.transpose();
  }
};

GraspStiffness pinch_stiffness(TendonModel t, double kd, const pool::Grasp& g, const model::HandModel& m) {
  const model::ResolvedActuation act = model::resolve_actuation(m, m.parameter_values());
  blocks::GraspBlocks b;
  blocks::build_grasp_blocks(m, act, g, 8, b);
  const std::vector<ContactStiffness> k(2, ContactStiffness{kn, kt, 0.0});
  StiffnessSettings s;
  s.tendon = t;
  s.tendon_stiffness = kd;
  return grasp_stiffness(m, act, g, b, test::stiffness_pinch_load(m), k, s);
}

double rel(const Matrix6d& a, const Matrix6d& b) { return (a - b).norm() / b.norm(); }

TEST(PinchStiffness, TheEquilibriumIsTheOneDerivedByHand) {
  // nu = delta l1 / 0.02 = 0.25 N, from the per-grasp QP at delta = 1 N.
  const model::HandModel m = test::stiffness_pinch_model();
  const model::ResolvedActuation act = model::resolve_actuation(m, m.parameter_values());
  blocks::GraspBlocks b;
  blocks::build_grasp_blocks(m, act, test::stiffness_pinch_grasp(m), 8, b);
  analysis::EquilibriumSettings es;
  es.tendon_force = 1.0;
  const analysis::EquilibriumResult r = analysis::analyze_equilibrium(m, b, es);
  ASSERT_EQ(r.status, analysis::GraspStatus::stable) << r.message;
  EXPECT_NEAR(r.normal_forces[0], test::kPinchNu, 1e-9);
  EXPECT_NEAR(r.normal_forces[1], test::kPinchNu, 1e-9);
  const GraspLoad load = load_from_equilibrium(test::stiffness_pinch_grasp(m), b, 8, r);
  EXPECT_NEAR((load.forces[0] - Eigen::Vector3d(test::kPinchNu, 0, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((load.forces[1] - Eigen::Vector3d(-test::kPinchNu, 0, 0)).norm(), 0.0, 1e-9);
}

TEST(PinchStiffness, ConstantTensionMatchesTheHandDerivation) {
  const model::HandModel m = test::stiffness_pinch_model();
  const GraspStiffness k = pinch_stiffness(TendonModel::constant_force, 0.0, test::stiffness_pinch_grasp(m), m);
  const HandPinch h;
  const Matrix6d expected = h.K(Eigen::Vector2d(h.a, h.a).asDiagonal());
  EXPECT_LT(rel(k.K, expected), 1e-9) << "K =\n" << k.K << "\nexpected\n" << expected;
  // The closed forms.
  EXPECT_NEAR(k.K(2, 2), 2 * kt, 1e-9 * kn);
  EXPECT_NEAR(k.K(3, 3), 0.0, 1e-9 * kn * 1e-4);
  EXPECT_NEAR(k.K(4, 4), 2 * kt * 0.024 * 0.024 - 0.048 * test::kPinchNu, 1e-9 * kn * 1e-4);
  // The geometric pieces, entry by entry.
  const int p_left = m.joints[static_cast<std::size_t>(m.joint_index("left_1"))].dof;
  EXPECT_NEAR(k.HJ(p_left, p_left), -0.006 * test::kPinchNu, 1e-9);
  EXPECT_NEAR(k.Tq(p_left, p_left), delta * r_joint / 2, 1e-9);
  EXPECT_NEAR((k.HG - h.HG).norm(), 0.0, 1e-12);
  EXPECT_EQ(k.rank, 5);              // the free turn about the line through the two contacts
  EXPECT_EQ(k.internal_dimension, 1);  // the squeeze
}

TEST(PinchStiffness, LockedTendonMatchesTheHandDerivation) {
  const model::HandModel m = test::stiffness_pinch_model();
  const double kd = 2000.0;  // N/m
  const GraspStiffness k = pinch_stiffness(TendonModel::locked, kd, test::stiffness_pinch_grasp(m), m);
  const HandPinch h;
  Eigen::Matrix2d A2 = Eigen::Vector2d(h.a, h.a).asDiagonal();
  A2 += kd * l1 * l1 * Eigen::Matrix2d::Ones();
  const Matrix6d expected = h.K(A2);
  EXPECT_LT(rel(k.K, expected), 1e-9) << "K =\n" << k.K << "\nexpected\n" << expected;
  // Locking the tendon stiffens the hand: K grows in x (the squeeze direction is the tendon's).
  const GraspStiffness free = pinch_stiffness(TendonModel::constant_force, 0.0, test::stiffness_pinch_grasp(m), m);
  EXPECT_GT(k.K(1, 1), free.K(1, 1));
}

TEST(PinchStiffness, ActuationResponseMatchesTheHandDerivation) {
  // One unit of tension change: each proximal joint gets l1 of torque, so
  // dq_f = l1 / a on the held object and the wrench is F = sum_f b_f l1 / a:
  // the x parts cancel (b_Lx = -b_Rx = 0.02 k_n), the y parts add (-0.006 k_t
  // each): flexing drags the contacts toward the palm.
  const model::HandModel m = test::stiffness_pinch_model();
  const GraspStiffness k = pinch_stiffness(TendonModel::constant_force, 0.0, test::stiffness_pinch_grasp(m), m);
  const HandPinch h;
  ASSERT_EQ(k.wrench_per_input.cols(), 1);
  Vector6d F = Vector6d::Zero();
  for (int f = 0; f < 2; ++f) F += h.G[f] * h.Kf * h.j[f] * l1 / h.a;
  EXPECT_LT((k.wrench_per_input.col(0) - F).norm(), 1e-9 * F.norm());
  EXPECT_NEAR(F[0], 0.0, 1e-12);
  EXPECT_NEAR(F[1], -2 * 0.006 * kt * l1 / h.a, 1e-12);
  // The object's motion is the compliance times it (C the pseudo-inverse: the free turn about x is left out).
  EXPECT_LT((k.motion_per_input - k.C * k.wrench_per_input).norm(), 1e-12);
  // A single input that moves the object controls no internal force on its own.
  EXPECT_EQ(k.internal_forces.cols(), 0);
  // The force manipulability ellipsoid of one input: one axis, |S F| long.
  ASSERT_EQ(k.force.lengths.size(), 1);
  EXPECT_NEAR(k.force.lengths[0], F.norm(), 1e-9 * F.norm());  // F has no torque part here
}

TEST(PinchStiffness, SoftContactsAddTheTorsionAboutTheContactLine) {
  // Soft contacts with e_z = 2 mm: the torsional springs k_r = k_t e_z^2 resist
  // a turn about x, the line through the contacts (the hand cannot turn
  // about x at all), so K(tx, tx) = 2 k_r and K becomes full rank.
  const model::HandModel m = test::stiffness_pinch_model();
  const pool::Grasp g = test::stiffness_pinch_grasp(m, model::ContactModel::soft, 0.002);
  const model::ResolvedActuation act = model::resolve_actuation(m, m.parameter_values());
  blocks::GraspBlocks b;
  blocks::build_grasp_blocks(m, act, g, 8, b);
  const double kr = kt * 0.002 * 0.002;
  const std::vector<ContactStiffness> k(2, ContactStiffness{kn, kt, kr});
  const GraspStiffness s = grasp_stiffness(m, act, g, b, test::stiffness_pinch_load(m), k, StiffnessSettings{});
  EXPECT_NEAR(s.K(3, 3), 2 * kr, 1e-9 * kr);
  EXPECT_EQ(s.rank, 6);
  const HandPinch h;
  Matrix6d expected = h.K(Eigen::Vector2d(h.a, h.a).asDiagonal());
  expected(3, 3) += 2 * kr;
  EXPECT_LT(rel(s.K, expected), 1e-9);
}

TEST(PinchStiffness, SlipWrenchAlongTheFingersIsTheFrictionLimit) {
  // Pushing the object along +-y: by symmetry both contacts share the load;
  // the linear model splits it into tangential forces f_t and changes of the
  // normal forces. A contact slips when |f_t| = mu f_n: the predicted wrench
  // is checked against that condition at the predicted limit.
  const model::HandModel m = test::stiffness_pinch_model();
  const pool::Grasp g = test::stiffness_pinch_grasp(m, model::ContactModel::soft, 0.002);
  const model::ResolvedActuation act = model::resolve_actuation(m, m.parameter_values());
  blocks::GraspBlocks b;
  blocks::build_grasp_blocks(m, act, g, 8, b);
  const std::vector<ContactStiffness> k(2, ContactStiffness{kn, kt, kt * 0.002 * 0.002});
  const GraspLoad load = test::stiffness_pinch_load(m);
  const GraspStiffness s = grasp_stiffness(m, act, g, b, load, k, StiffnessSettings{});
  const StiffnessQuality q = stiffness_quality(g, b, load, s);
  for (int sign : {1, -1}) {
    const double t = sign > 0 ? q.slip_plus[1] : q.slip_minus[1];
    ASSERT_TRUE(std::isfinite(t));
    const Eigen::VectorXd lam = sign * t * s.force_per_wrench.col(1);
    double worst = -1;  // the contact closest to its cone: |f_t| / (mu f_n) - 1
    for (int c = 0; c < 2; ++c) {
      const Eigen::Vector3d f = load.forces[static_cast<std::size_t>(c)] + lam.segment<3>(4 * c);
      const Eigen::Vector3d n = b.contacts[static_cast<std::size_t>(c)].normal;
      const double fn = n.dot(f);
      const double ft = (f - fn * n).norm();
      const double m_t = lam[4 * c + 3];
      worst = std::max(worst, std::hypot(ft / 0.5, m_t / 0.002) / fn - 1.0);
    }
    EXPECT_NEAR(worst, 0.0, 1e-9);
  }
  // Not the same both ways along y (the fingers' flexion changes the normal
  // forces with the sign of the push), but both ways along x: the pinch is
  // its own mirror image across x = 0.
  EXPECT_GT(std::abs(q.slip_plus[1] - q.slip_minus[1]), 0.01);
  EXPECT_NEAR(q.slip_plus[0], q.slip_minus[0], 1e-9 * q.slip_plus[0]);
}

}  // namespace
}  // namespace eigenhand::stiffness
