// Stiffness analysis of the grasps of a pool, and of one grasp given its
// equilibrium (a closed candidate's final QP, say): the equilibrium's forces
// (lib/analysis), the contacts' stiffness, K and its quality.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lib/analysis/equilibrium.hpp"
#include "lib/stiffness/stiffness_quality.hpp"

namespace eigenhand::stiffness {

struct PoolStiffnessSettings {
  analysis::EquilibriumSettings equilibrium;  // its stops are joined by each grasp's own
  ContactStiffnessSettings contact;
  StiffnessSettings stiffness;                // its rho is replaced by each grasp's (object_radius or length_scale)
  int threads = 1;
};

struct GraspStiffnessResult {
  analysis::EquilibriumResult equilibrium;
  bool analysed = false;  // K computed: the grasp is stable (anything else has no equilibrium to linearize about)
  double rho = 0.0;
  GraspLoad load;
  GraspStiffness stiffness;
  StiffnessQuality quality;
};

// One grasp whose equilibrium is known (its stops must be those the
// equilibrium was solved with). Throws io::InputError for a contact whose
// soft_model cannot give a stiffness (with --contact-model-stiffness).
GraspStiffnessResult grasp_stiffness_at(const model::HandModel& m, const model::ResolvedActuation& act,
                                        const std::string& pool_file, const pool::Grasp& g, int friction_edges,
                                        const analysis::EquilibriumResult& eq, const ContactStiffnessSettings& cs,
                                        const StiffnessSettings& ss);

// Every grasp of the pool, in pool order (deterministic, whatever the threads).
std::vector<GraspStiffnessResult> pool_stiffness(const model::HandModel& m, const pool::Pool& p,
                                                 const PoolStiffnessSettings& s);

// The stiffness quality of a closed candidate (its final posture and contacts
// as a pool grasp, sim::closing_grasp, and its final QP): the smallest
// eigenvalue of K in the scaled metric, N/m; NaN unless the QP is stable.
double candidate_stiffness_quality(const model::HandModel& m, const pool::Grasp& g, int friction_edges,
                                   const analysis::EquilibriumResult& final_qp, const ContactStiffnessSettings& cs,
                                   const StiffnessSettings& ss);

}  // namespace eigenhand::stiffness
