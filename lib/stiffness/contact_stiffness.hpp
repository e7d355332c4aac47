// Stiffness of each contact of a grasp (docs/stiffness.md): a normal
// stiffness k_n (N/m), a tangential one k_t = ratio * k_n, and for soft
// contacts a torsional one k_r = k_t * e_z^2 (N m/rad; e_z, the pool's
// `torsion`, is the torsional moment arm of the patch). k_n is either given
// or taken from the soft finger's Hertz or Winkler model under the normal
// force the contact carries at equilibrium: k_n = dP/d(approach), which for
// P ~ approach^(3/2) (Hertz) is 3P/(2 approach) and for P ~ approach^2
// (Winkler) 2P/approach. A contact that carries no load at equilibrium is
// left out (inactive).
#pragma once

#include <vector>

#include "lib/pool/pool.hpp"

namespace eigenhand::stiffness {

struct ContactStiffnessSettings {
  enum class Source { given, soft_model };
  Source source = Source::given;
  double normal = 1000.0;         // N/m, with Source::given
  double tangential_ratio = 1.0;  // k_t / k_n
  // A contact whose equilibrium normal force is at most this times the
  // grasp's largest is inactive: touching but unloaded, it has no two-sided
  // stiffness (a unilateral spring at zero load), so it gets none and the
  // slip check leaves it out.
  double inactive_below = 1e-6;
};

struct ContactStiffness {
  double normal = 0.0;      // N/m
  double tangential = 0.0;  // N/m
  double torsional = 0.0;   // N m/rad (soft contacts only)
  bool active = true;       // carries load at equilibrium (ContactStiffnessSettings::inactive_below)
};

// k_n = dP/d(approach) of the contact's soft-finger model at load `load` (N),
// the rest of its geometry and materials as the pool gives them. 0 at zero
// load (a Hertz or Winkler contact carrying nothing has no stiffness).
// Throws io::InputError (the pool's FILE:LINE) when the model cannot be
// evaluated (no soft_model on the contact, or its status is not ok).
double soft_model_normal_stiffness(const std::string& pool_file, const pool::Contact& c, double load);

// Per contact of `g`; normal_forces[i] is contact i's equilibrium normal force (N).
std::vector<ContactStiffness> contact_stiffnesses(const std::string& pool_file, const pool::Grasp& g,
                                                  const Eigen::VectorXd& normal_forces,
                                                  const ContactStiffnessSettings& s);

}  // namespace eigenhand::stiffness
