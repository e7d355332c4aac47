// What `eigenhand simulate` reports of one grasp execution: the outcome,
// final contacts and contact events as JSON, the posture along the tension
// ramp as CSV, and a short summary. Numbers in shortest round-trip form.
#pragma once

#include <string>

#include "lib/model/hand_model.hpp"
#include "lib/sim/candidates.hpp"

namespace eigenhand::sim {

// "miss" for a candidate that passed the object, else the closing's status.
std::string outcome_text(const CandidateResult& r);

// design, object (as named by `object_file`), outcome, message, object pose,
// unbalances, epsilon, actuation, distance, final joints by name, the joints
// resting on a limit (as a pool's `stops` names them), final contacts with
// their normal forces, and every contact event.
std::string simulate_json(const model::HandModel& m, const std::string& object_file, const CandidateResult& r);

// One row per accepted step: step, actuation, tension (actuation x the first
// actuator's force), contacts, then each dof's joint value.
std::string simulate_trace_csv(const model::HandModel& m, const ClosingResult& c);

// The lines printed after a run: design, object, outcome, and for a closing
// that started its counts, events and cost.
std::string simulate_summary(const model::HandModel& m, const std::string& object_file, const CandidateResult& r);

}  // namespace eigenhand::sim
