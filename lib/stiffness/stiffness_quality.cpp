#include "lib/stiffness/stiffness_quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lib/contact/wrench_samples.hpp"

namespace eigenhand::stiffness {

double StiffnessQuality::slip(int k) const {
  return std::min(slip_plus[static_cast<std::size_t>(k)], slip_minus[static_cast<std::size_t>(k)]);
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Smallest t > 0 with a t^2 + b t + c < 0, given c >= 0 (inf if none).
double first_negative(double a, double b, double c) {
  const double scale = std::abs(a) + std::abs(b) + std::abs(c);
  if (scale == 0) return kInf;
  if (std::abs(a) <= 1e-14 * scale) {  // linear
    return b < 0 ? c / -b : kInf;
  }
  const double disc = b * b - 4 * a * c;
  if (disc < 0) return a > 0 ? kInf : 0.0;  // never zero: always positive (a > 0), or always negative
  const double sq = std::sqrt(disc);
  // Roots without cancellation.
  const double qq = -0.5 * (b + std::copysign(sq, b));
  double r1 = qq / a, r2 = qq != 0 ? c / qq : 0.0;
  if (r1 > r2) std::swap(r1, r2);
  if (a > 0) return r1 >= 0 ? r1 : (r2 > 0 ? kInf : kInf);  // negative between the roots
  return r2 >= 0 ? r2 : 0.0;                                // negative beyond the larger root
}

}  // namespace

double largest_load(const pool::Grasp& g, const blocks::GraspBlocks& b, const GraspLoad& load,
                    const std::vector<ContactStiffness>& contacts, const Eigen::VectorXd& dlambda) {
  double t = kInf;
  for (std::size_t i = 0; i < b.contacts.size(); ++i) {
    if (!contacts[i].active) continue;
    const blocks::ContactFrame& f = b.contacts[i];
    const pool::Contact& c = g.contacts[i];
    const Eigen::Vector3d& n = f.normal;
    const Eigen::Vector3d f0 = load.forces[i], df = dlambda.segment<3>(f.row0);
    const double fn0 = n.dot(f0), dfn = n.dot(df);
    const Eigen::Vector3d ft0 = f0 - fn0 * n, dft = df - dfn * n;
    const double mu = std::min(c.friction, contact::kMaxFriction);
    // Normal force stays >= 0.
    if (dfn < 0) t = std::min(t, std::max(0.0, fn0 / -dfn));
    // g(t) = mu^2 fn^2 - |ft|^2 - (mu/e_z)^2 m^2 >= 0 (soft), without the last term for pcwf.
    double a = mu * mu * dfn * dfn - dft.squaredNorm();
    double bb = 2 * (mu * mu * fn0 * dfn - ft0.dot(dft));
    double cc = mu * mu * fn0 * fn0 - ft0.squaredNorm();
    if (f.rows == 4) {
      const double m0 = load.torsions[i], dm = dlambda[f.row0 + 3];
      if (c.torsion > 0) {
        const double w = mu / c.torsion;
        a -= w * w * dm * dm;
        bb -= 2 * w * w * m0 * dm;
        cc -= w * w * m0 * m0;
      } else if (dm != 0) {
        t = 0;  // no torsion allowed at all
      }
    }
    // The equilibrium's force lies in the inscribed linearized cone, whose
    // vertices touch the circle: a negative c is rounding, the force is on the edge.
    if (cc < 0) cc = 0;
    t = std::min(t, first_negative(a, bb, cc));
  }
  return t + 0.0;  // no -0
}

StiffnessQuality stiffness_quality(const pool::Grasp& g, const blocks::GraspBlocks& b, const GraspLoad& load,
                                   const GraspStiffness& k) {
  StiffnessQuality q;
  q.min_eigenvalue = k.eigenvalues[0];
  q.rank = k.rank;
  for (int j = 0; j < 6; ++j) {
    q.slip_plus[static_cast<std::size_t>(j)] = largest_load(g, b, load, k.contacts, k.force_per_wrench.col(j));
    q.slip_minus[static_cast<std::size_t>(j)] = largest_load(g, b, load, k.contacts, -k.force_per_wrench.col(j));
  }
  return q;
}

}  // namespace eigenhand::stiffness
