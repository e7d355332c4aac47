// What `eigenhand validate` reports of one grasp: the quasistatic verdict
// beside MuJoCo's as JSON, the object's displacement along the rollout as
// CSV, and a summary with four significant digits (files keep round-trip
// precision).
#pragma once

#include <string>

#include "lib/model/hand_model.hpp"
#include "lib/validate/single_validation.hpp"

namespace eigenhand::validate {

// design, object, pose, mass, pieces, the quasistatic outcome and MuJoCo's
// (outcome, contacts, release, each gravity direction); the measured
// wall-clock times only with `timings` (they differ between runs).
std::string single_validation_json(const model::HandModel& m, const std::string& object_file, const SingleValidation& v,
                                   bool timings);

// phase, time, displacement, rotation, actuation, contacts: one row per trace sample.
std::string rollout_trace_csv(const RolloutResult& r);

std::string single_validation_summary(const model::HandModel& m, const std::string& object_file,
                                      const SingleValidation& v);

}  // namespace eigenhand::validate
