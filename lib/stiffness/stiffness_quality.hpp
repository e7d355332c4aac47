// Quality measures from a grasp's stiffness (docs/stiffness.md):
//  - the smallest eigenvalue of the symmetric part of K_s = S K S,
//    S = diag(1,1,1,1/rho,1/rho,1/rho) (N/m: the stiffness against the
//    weakest twist (v, rho w) of unit size);
//  - per axis and sign, the largest external wrench along it (N along the
//    force axes, N m along the torque axes) that the grasp resists before a
//    contact leaves its friction cone (Coulomb's circular cone, the soft
//    finger's ellipsoid ||(f_t / mu, m / e_z)|| <= f_n) or its normal force
//    turns negative, predicted linearly: lambda = lambda0 + t dlambda/dw.
#pragma once

#include <array>

#include "lib/stiffness/grasp_stiffness.hpp"

namespace eigenhand::stiffness {

struct StiffnessQuality {
  double min_eigenvalue = 0.0;  // N/m, scaled metric
  int rank = 0;
  // Largest wrench along +e_k and -e_k (k = fx, fy, fz, tx, ty, tz): N or N m;
  // +infinity when no contact would ever leave its cone along that direction.
  std::array<double, 6> slip_plus{}, slip_minus{};
  // min(slip_plus[k], slip_minus[k]): what the grasp resists both ways.
  double slip(int k) const;
};

// The largest t >= 0 for which every active contact's force f0 + t df
// (contact rows: dlambda) stays inside its cone (0 when one is on its edge
// and leaving it; +infinity when none ever leaves).
double largest_load(const pool::Grasp& g, const blocks::GraspBlocks& b, const GraspLoad& load,
                    const std::vector<ContactStiffness>& contacts, const Eigen::VectorXd& dlambda);

StiffnessQuality stiffness_quality(const pool::Grasp& g, const blocks::GraspBlocks& b, const GraspLoad& load,
                                   const GraspStiffness& k);

}  // namespace eigenhand::stiffness
