#include "lib/contact/wrench_samples.hpp"

#include <algorithm>
#include <cmath>

namespace eigenhand::contact {

std::pair<Eigen::Vector3d, Eigen::Vector3d> tangent_basis(const Eigen::Vector3d& n) {
  const Eigen::Vector3d e = std::abs(n.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d t1 = n.cross(e).normalized();
  return {t1, n.cross(t1)};
}

int sample_count(model::ContactModel m, int k) { return m == model::ContactModel::soft ? 3 * k + 2 : k; }

Eigen::MatrixXd wrench_samples(model::ContactModel m, const Eigen::Vector3d& n, double friction, double torsion, int k) {
  const double mu = std::min(friction, kMaxFriction);
  const auto [t1, t2] = tangent_basis(n);
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(6, sample_count(m, k));
  for (int j = 0; j < k; ++j) {
    const double a = 2.0 * M_PI * j / k;
    const Eigen::Vector3d d = std::cos(a) * t1 + std::sin(a) * t2;
    w.block<3, 1>(0, j) = mu * d;
    if (m == model::ContactModel::soft) {
      const double c45 = std::sqrt(0.5);
      w.block<3, 1>(0, k + 2 + 2 * j) = mu * c45 * d;
      w.block<3, 1>(3, k + 2 + 2 * j) = torsion * c45 * n;
      w.block<3, 1>(0, k + 3 + 2 * j) = mu * c45 * d;
      w.block<3, 1>(3, k + 3 + 2 * j) = -torsion * c45 * n;
    }
  }
  if (m == model::ContactModel::soft) {
    w.block<3, 1>(3, k) = torsion * n;
    w.block<3, 1>(3, k + 1) = -torsion * n;
  }
  return w;
}

Eigen::MatrixXd unit_normal_generators(model::ContactModel m, const Eigen::Vector3d& n, double mu, double torsion, int k) {
  const Eigen::MatrixXd w = wrench_samples(m, n, mu, torsion, k);
  const int rows = m == model::ContactModel::soft ? 4 : 3;
  Eigen::MatrixXd g(rows, 1 + w.cols());
  g.col(0).head<3>() = n;
  if (rows == 4) g(3, 0) = 0.0;
  for (Eigen::Index j = 0; j < w.cols(); ++j) {
    g.col(1 + j).head<3>() = n + w.block<3, 1>(0, j);
    if (rows == 4) g(3, 1 + j) = n.dot(w.block<3, 1>(3, j));
  }
  return g;
}

}  // namespace eigenhand::contact
