// The reporter of `eigenhand validate --table`: ranks the rows of a
// ValidationTable (validation_table.hpp) (the best by analysis, and by the loaded
// analysis) and writes the thesis' Table 6.1 beside ours, the confusion
// tables, one CSV row per candidate and the JSON summary.
#pragma once

#include <Eigen/Core>
#include <string>

#include "lib/sim/candidates_report.hpp"
#include "lib/validate/mujoco_rollout.hpp"
#include "lib/validate/validation_table.hpp"

namespace eigenhand::validate {

struct TableReportOptions {
  std::string design;
  int count = 0;        // candidates per object
  int top = 10;         // #GA: best candidates by analysis
  sim::RankBy rank_by = sim::RankBy::epsilon;  // how #GA's stable candidates are ordered
  double density = 500;  // kg/m^3
  bool timings = false;  // measured times in the CSV and JSON too
  RolloutSettings rollout;
};

struct TableReport {
  std::string text, csv, json;
};

// Sets the rows' top flags and renders the table.
TableReport report_table(ValidationTable& table, const TableReportOptions& o);

// "+x", "-y", ...: the gravity direction d names (one of the six).
const char* axis_label(const Eigen::Vector3d& d);

}  // namespace eigenhand::validate
