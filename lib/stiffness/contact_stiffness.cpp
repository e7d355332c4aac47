#include "lib/stiffness/contact_stiffness.hpp"

#include <cmath>

#include "lib/io/input_error.hpp"

namespace eigenhand::stiffness {

double soft_model_normal_stiffness(const std::string& pool_file, const pool::Contact& c, double load) {
  if (!c.soft_model)
    throw io::InputError(pool_file, c.line,
                         "soft_model: missing (the contact stiffness from the contact model needs the contact's "
                         "soft_model; give one, or a stiffness with --contact-stiffness)");
  if (!(load > 0.0)) return 0.0;
  contact::SoftFingerInput in = *c.soft_model;
  in.load = load;
  const contact::SoftFingerResult r = contact::soft_finger_model(in);
  if (!r.ok() || !(r.approach > 0.0))
    throw io::InputError(pool_file, c.line,
                         "soft_model: cannot evaluate at the equilibrium's normal force " + std::to_string(load) +
                             " N: " + r.message + " (fix the contact's geometry or materials)");
  // P = c * approach^e  =>  dP/d(approach) = e P / approach.
  const double exponent = in.model == contact::SoftModel::hertz ? 1.5 : 2.0;
  return exponent * load / r.approach;
}

std::vector<ContactStiffness> contact_stiffnesses(const std::string& pool_file, const pool::Grasp& g,
                                                  const Eigen::VectorXd& normal_forces,
                                                  const ContactStiffnessSettings& s) {
  std::vector<ContactStiffness> out(g.contacts.size());
  const double largest = normal_forces.size() ? normal_forces.maxCoeff() : 0.0;
  for (std::size_t i = 0; i < g.contacts.size(); ++i) {
    const pool::Contact& c = g.contacts[i];
    ContactStiffness& k = out[i];
    if (!(normal_forces[static_cast<Eigen::Index>(i)] > s.inactive_below * largest)) {
      k.active = false;
      continue;
    }
    k.normal = s.source == ContactStiffnessSettings::Source::given
                   ? s.normal
                   : soft_model_normal_stiffness(pool_file, c, normal_forces[static_cast<Eigen::Index>(i)]);
    k.tangential = s.tangential_ratio * k.normal;
    k.torsional = c.model == model::ContactModel::soft ? k.tangential * c.torsion * c.torsion : 0.0;
  }
  return out;
}

}  // namespace eigenhand::stiffness
