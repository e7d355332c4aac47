// How candidate grasps are reported: a CSV row per candidate (misses
// included), a row of the per-object table (thesis Table 6.1: #G the
// candidates that touched the object, %G the fraction of them stable, time),
// and a pool of the touched candidates with each grasp's closing outcome as
// a comment. Numbers in shortest round-trip form.
#pragma once

#include <string>
#include <vector>

#include "lib/model/hand_model.hpp"
#include "lib/sim/candidates.hpp"

namespace eigenhand::sim {

// "-x", "+x", ..., "+z": approach along sign * box axis `axis`.
const char* axis_name(int axis, int sign);

std::string candidates_csv_header();
// The last column, stiffness, is the smallest eigenvalue of the grasp
// stiffness in the scaled metric, N/m (lib/stiffness, docs/stiffness.md:
// contacts 1000 N/m, tendon at constant tension), about the final QP; empty
// unless that QP is stable.
std::string candidates_csv_rows(const model::HandModel& m, int friction_edges, const std::string& object,
                                const std::vector<CandidateResult>& rs);

// "design NAME, N candidates per object, T thread(s)" and the column titles.
std::string candidates_table_header(const model::HandModel& m, int count, int threads);
std::string candidates_table_row(const std::string& object, int count, int miss, int touched, int stable,
                                 double seconds);

// The touched candidates as an eigenhand-pool/1 pool (empty when none
// touched); `command` is the command line its header names.
std::string candidates_pool_text(const model::HandModel& m, const std::string& object, const std::string& object_file,
                                 const std::vector<CandidateResult>& rs, const std::string& command, int friction_edges);

}  // namespace eigenhand::sim
