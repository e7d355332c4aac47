// What a loaded (or fitted) eigengrasp subspace must satisfy whatever its
// input (fuzz_eigengrasps, fuzz_postures_csv): finite numbers of the right
// sizes, an origin inside the joint limits, amplitude ranges min < max,
// desired contacts on existing links with unit normals; postures projected
// onto the subspace and back finite and inside the joint limits; and the
// file render_eigengrasps writes read back by load_eigengrasps to the same
// doubles (its documented promise; `eigengrasps fit -o` writes that file).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "lib/io/input_error.hpp"
#include "lib/model/hand_model.hpp"
#include "lib/planner/eigengrasps.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace eigenhand::fuzz {

// A posture and what the subspace makes of it.
inline void check_projection(const planner::EigengraspSpace& s, const Eigen::VectorXd& q) {
  EIGENHAND_FUZZ_CHECK(q.size() == s.dofs() && q.allFinite());
  const Eigen::VectorXd a = s.amplitudes(q);
  EIGENHAND_FUZZ_CHECK(a.size() == s.size() && a.allFinite());
  const Eigen::VectorXd p = s.project(q);
  EIGENHAND_FUZZ_CHECK(p.allFinite() && s.within_joint_limits(p));
  const Eigen::VectorXd c = s.clamp_amplitudes(a);
  EIGENHAND_FUZZ_CHECK(c.allFinite());
  const Eigen::VectorXd pc = s.posture(c);
  EIGENHAND_FUZZ_CHECK(pc.allFinite() && s.within_joint_limits(pc));
}

inline void check_space(const planner::EigengraspSpace& s, const model::HandModel& m) {
  const int d = m.dofs(), k = s.size();
  EIGENHAND_FUZZ_CHECK(s.dofs() == d && k >= 1 && k <= d);
  EIGENHAND_FUZZ_CHECK(s.basis().rows() == d && s.basis().allFinite());
  EIGENHAND_FUZZ_CHECK(s.origin().allFinite() && s.within_joint_limits(s.origin()));
  EIGENHAND_FUZZ_CHECK(s.amplitude_min().size() == k && s.amplitude_max().size() == k);
  for (int i = 0; i < k; ++i) {
    EIGENHAND_FUZZ_CHECK(std::isfinite(s.amplitude_min()[i]) && std::isfinite(s.amplitude_max()[i]));
    EIGENHAND_FUZZ_CHECK(s.amplitude_min()[i] < s.amplitude_max()[i]);
    EIGENHAND_FUZZ_CHECK(s.basis().col(i).norm() > 0);
  }
  EIGENHAND_FUZZ_CHECK(static_cast<int>(s.names().size()) == k);
  EIGENHAND_FUZZ_CHECK(std::set<std::string>(s.names().begin(), s.names().end()).size() == s.names().size());
  // Postures: the origin, the middle and the ends of the joint ranges, and
  // the subspace's own postures at the amplitude limits and between them.
  std::vector<Eigen::VectorXd> qs = {s.origin(), (s.joint_lower() + s.joint_upper()) / 2, s.joint_lower(), s.joint_upper(),
                                     s.posture(s.amplitude_min()), s.posture(s.amplitude_max()),
                                     s.posture((s.amplitude_min() + s.amplitude_max()) / 2)};
  for (const auto& q : qs) check_projection(s, q);
}

inline void check_eigengrasp_file(const planner::EigengraspFile& f, const model::HandModel& m) {
  EIGENHAND_FUZZ_CHECK(f.design == m.name);
  check_space(f.space, m);
  EIGENHAND_FUZZ_CHECK(f.variance.empty() || static_cast<int>(f.variance.size()) == f.space.size());
  for (const double v : f.variance) EIGENHAND_FUZZ_CHECK(v >= 0 && v <= 1);
  for (const auto& c : f.desired_contacts) {
    EIGENHAND_FUZZ_CHECK(c.link >= 0 && c.link < static_cast<int>(m.links.size()));
    EIGENHAND_FUZZ_CHECK(c.position.allFinite() && c.normal.allFinite());
    EIGENHAND_FUZZ_CHECK(std::abs(c.normal.norm() - 1.0) < 1e-12);
  }
}

// render_eigengrasps, written as `name` in the scratch folder and loaded back: the same doubles.
inline void check_round_trip(const planner::EigengraspFile& f, const model::HandModel& m, const std::string& name) {
  const std::string path = Scratch::get().write(name, planner::render_eigengrasps(f, m, "round trip"));
  planner::EigengraspFile g;
  try {
    g = planner::load_eigengrasps(path, m);
  } catch (const io::InputError& e) {
    std::fprintf(stderr, "render_eigengrasps wrote a file load_eigengrasps refuses: %s\n", e.what());
    std::abort();
  }
  const planner::EigengraspSpace &a = f.space, &b = g.space;
  EIGENHAND_FUZZ_CHECK(g.design == f.design);
  EIGENHAND_FUZZ_CHECK(a.origin() == b.origin());
  EIGENHAND_FUZZ_CHECK(a.basis() == b.basis());
  EIGENHAND_FUZZ_CHECK(a.amplitude_min() == b.amplitude_min() && a.amplitude_max() == b.amplitude_max());
  EIGENHAND_FUZZ_CHECK(a.names() == b.names());
  EIGENHAND_FUZZ_CHECK(f.variance == g.variance);
  EIGENHAND_FUZZ_CHECK(f.desired_contacts.size() == g.desired_contacts.size());
  for (std::size_t i = 0; i < f.desired_contacts.size(); ++i) {
    EIGENHAND_FUZZ_CHECK(f.desired_contacts[i].link == g.desired_contacts[i].link);
    EIGENHAND_FUZZ_CHECK(f.desired_contacts[i].position == g.desired_contacts[i].position);
    EIGENHAND_FUZZ_CHECK(f.desired_contacts[i].normal == g.desired_contacts[i].normal);
  }
}

}  // namespace eigenhand::fuzz
