// Reads the posture trace `eigenhand simulate --trace` writes:
//   step,actuation,tension,contacts,JOINT,...   (one column per dof)
// one row per accepted step of the closing. Every field is checked; errors
// are io::InputError(path, line, "field: reason").
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "lib/model/hand_model.hpp"

namespace eigenhand::render {

struct TraceRow {
  double actuation = 0.0;  // s, fraction of the actuator forces
  int contacts = 0;
  Eigen::VectorXd q;       // in the model's dof order
};

std::vector<TraceRow> read_trace_csv(const std::string& path, const model::HandModel& model);

// At most `count` rows, evenly spaced over the trace, the first and last always among them.
std::vector<TraceRow> thin_trace(const std::vector<TraceRow>& rows, std::size_t count);

}  // namespace eigenhand::render
