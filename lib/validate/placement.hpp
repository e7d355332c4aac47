// Where the object sits for an export or a validation: a given pose, or the
// start of a quasistatic candidate's closing (lib/sim/candidates.hpp), and
// the MJCF contact settings that match a closing's.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "lib/sim/candidates.hpp"
#include "lib/sim/simulate_run.hpp"
#include "lib/validate/mjcf_export.hpp"

namespace eigenhand::validate {

// Position x y z and roll, pitch, yaw about the fixed x, y, z axes (R = Rz Ry Rx),
// as `eigenhand simulate` reads them; empty vectors give zero.
using sim::pose_from_xyz_rpy;

// Candidate k of s.count (as `eigenhand candidates` numbers them), closed
// quasistatically; its object_pose is the object at the start of closing.
// Throws std::invalid_argument if k is out of range.
sim::CandidateResult quasistatic_candidate(const model::HandModel& m, const std::vector<double>& values,
                                           const sim::HandGeometry& hand, const geometry::CollisionMesh& object,
                                           const sim::CandidateSettings& s, int k);

// The closing's contacts (friction, model, torsion) as MJCF contacts.
void apply_closing_contacts(const sim::ClosingSettings& c, MjcfSettings& s);

}  // namespace eigenhand::validate
