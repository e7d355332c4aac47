// Random grasps whose hand equilibrium is feasible by construction, for
// solver-agreement tests and benchmarks. Random contacts alone almost always
// slip (a joint distal to every contact must balance its spring against the
// tendon exactly), so the posture is made to fit instead: draw contact-force
// weights y >= 0 and a tension delta, then solve the spring balance
//     -k (q - q0) = J_c(q)' D y - J_d(q)' delta
// for q by fixed-point iteration. The contacts stay where they are on their
// links; the result is feasible (slip impossible), usually unbalanced.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "tests/support/random_grasps.hpp"

namespace eigenhand::testdata {

struct FeasibleGraspSpec {
  RandomGraspSpec contacts;
  int friction_edges = 8;
  double total_normal_force = 0.02;  // N, scale of the drawn contact forces
  double tendon_min = 0.02, tendon_max = 0.08;  // N, drawn tension
  std::optional<double> tendon_force;           // fixed tension instead of a drawn one
  int max_attempts = 100;                       // per grasp, before giving up
};

// Throws std::invalid_argument if a spring has zero stiffness or no grasp can
// be made within max_attempts.
std::vector<pool::Grasp> feasible_random_grasps(const model::HandModel& m, const FeasibleGraspSpec& spec, int count,
                                                std::uint64_t seed);

}  // namespace eigenhand::testdata
