// Linearized contact models against the conventions' definitions.
#include <gtest/gtest.h>

#include <cmath>

#include <random>

#include "lib/contact/wrench_samples.hpp"

using namespace eigenhand;

TEST(TangentBasis, OrthonormalRightHandedAndAsConventionsSay) {
  std::mt19937 rng(3);
  std::normal_distribution<double> nd;
  for (int i = 0; i < 200; ++i) {
    const double z = nd(rng), y = nd(rng), x = nd(rng);  // one draw per statement (argument order is unspecified): GCC's order
    const Eigen::Vector3d n = Eigen::Vector3d(x, y, z).normalized();
    const auto [t1, t2] = contact::tangent_basis(n);
    EXPECT_NEAR(t1.norm(), 1, 1e-14);
    EXPECT_NEAR(t2.norm(), 1, 1e-14);
    EXPECT_NEAR(t1.dot(n), 0, 1e-14);
    EXPECT_NEAR(t2.dot(n), 0, 1e-14);
    EXPECT_NEAR((t1.cross(t2) - n).norm(), 0, 1e-14);
    const Eigen::Vector3d e = std::abs(n.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
    EXPECT_NEAR((t1 - n.cross(e).normalized()).norm(), 0, 1e-14);
  }
  // n = x: t1 = x cross z = -y, t2 = x cross -y = -z.
  const auto [a, b] = contact::tangent_basis(Eigen::Vector3d::UnitX());
  EXPECT_NEAR((a - Eigen::Vector3d(0, -1, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((b - Eigen::Vector3d(0, 0, -1)).norm(), 0, 1e-15);
}

TEST(WrenchSamples, PcwfEdgesLieOnTheFrictionCircle) {
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.4, 0.5).normalized();
  const double mu = 0.7;
  const auto w = contact::wrench_samples(model::ContactModel::pcwf, n, mu, 0.0, 8);
  ASSERT_EQ(w.cols(), 8);
  const auto [t1, t2] = contact::tangent_basis(n);
  for (int j = 0; j < 8; ++j) {
    EXPECT_NEAR(w.col(j).head<3>().norm(), mu, 1e-14);
    EXPECT_NEAR(w.col(j).head<3>().dot(n), 0, 1e-14);
    EXPECT_NEAR(w.col(j).tail<3>().norm(), 0, 1e-15);
    EXPECT_NEAR(std::atan2(w.col(j).head<3>().dot(t2), w.col(j).head<3>().dot(t1)),
                std::remainder(2 * M_PI * j / 8, 2 * M_PI), 1e-12);
  }
}

TEST(WrenchSamples, SoftSamplesLieOnTheLimitEllipsoid) {
  // (|f_t| / mu)^2 + (tau_n / e_z)^2 = 1 for all 3k + 2 samples.
  const Eigen::Vector3d n = Eigen::Vector3d(0.1, 0.95, -0.2).normalized();
  const double mu = 0.5, ez = 0.003;
  const int k = 6;
  const auto w = contact::wrench_samples(model::ContactModel::soft, n, mu, ez, k);
  ASSERT_EQ(w.cols(), 3 * k + 2);
  int poles = 0;
  for (int j = 0; j < w.cols(); ++j) {
    const Eigen::Vector3d f = w.col(j).head<3>(), t = w.col(j).tail<3>();
    EXPECT_NEAR(f.dot(n), 0, 1e-15);
    EXPECT_NEAR((t - t.dot(n) * n).norm(), 0, 1e-15);  // torque along n only
    EXPECT_NEAR(std::pow(f.norm() / mu, 2) + std::pow(t.dot(n) / ez, 2), 1.0, 1e-12);
    poles += f.norm() < 1e-15;
  }
  EXPECT_EQ(poles, 2);
}

TEST(WrenchSamples, GeneratorsCarryUnitNormalForce) {
  const Eigen::Vector3d n = Eigen::Vector3d(-0.6, 0.0, 0.8);
  for (const auto m : {model::ContactModel::pcwf, model::ContactModel::soft}) {
    const auto g = contact::unit_normal_generators(m, n, 0.4, 0.002, 8);
    EXPECT_EQ(g.cols(), 1 + contact::sample_count(m, 8));
    EXPECT_EQ(g.rows(), m == model::ContactModel::soft ? 4 : 3);
    for (int j = 0; j < g.cols(); ++j) EXPECT_NEAR(g.col(j).head<3>().dot(n), 1.0, 1e-14);
    EXPECT_NEAR((g.col(0).head<3>() - n).norm(), 0, 1e-15);
    // The others lie on the friction boundary: tangential force mu (pcwf),
    // (|f_t| / mu)^2 + (torsion / e_z)^2 = 1 (soft); no two alike.
    for (int j = 1; j < g.cols(); ++j) {
      const double ft = (g.col(j).head<3>() - n).norm();
      const double tz = g.rows() == 4 ? g(3, j) : 0.0;
      EXPECT_NEAR(std::pow(ft / 0.4, 2) + std::pow(tz / 0.002, 2), 1.0, 1e-12) << j;
      for (int i = 1; i < j; ++i) EXPECT_GT((g.col(i) - g.col(j)).norm(), 1e-6) << i << " " << j;
    }
    // pcwf: the k tangential forces are the edges of a regular k-gon
    // (consecutive ones 2 pi / k apart).
    if (m == model::ContactModel::pcwf)
      for (int j = 1; j < g.cols(); ++j) {
        const Eigen::Vector3d a = g.col(j).head<3>() - n, b = g.col(j % 8 + 1).head<3>() - n;
        EXPECT_NEAR(a.dot(b), 0.4 * 0.4 * std::cos(2 * M_PI / 8), 1e-12) << j;
      }
  }
}
