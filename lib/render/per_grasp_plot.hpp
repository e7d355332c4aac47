// The per-grasp picture of `eigenhand optimize` (the thesis's Figure 6.7),
// drawn from its per_grasp.csv: each used grasp's unbalanced joint torque,
// optimized against baseline, grouped by object (objects in order of first
// appearance, inside each by baseline residual), the grasps each design
// holds marked and counted in the title, and under it each grasp's status
// for both designs as a strip of coloured cells, every status counted in the
// strip's legend.
//
// The statuses that rank designs are the _status_fixed columns (at the
// actuator force) when any row has one, else the _status_free ones (tension
// free). The SVG names its parts for readers and tests: the plot frame
// <rect id="residual-frame"> with the y range it shows (data-ymin,
// data-ymax, N m) and the x range (data-xmin, data-xmax, grasp index), the
// groups "residual-baseline" and "residual-optimized" (one marker per grasp
// in plotting order: <circle>, resp. <rect> centred on the point), and
// "status-baseline" and "status-optimized" (one <rect> per grasp, filled with
// its status's colour, render::status_colour as in the grasp pictures).
#pragma once

#include <string>
#include <vector>

namespace eigenhand::render {

struct PerGraspRow {
  std::string id, object;
  double baseline = 0.0, optimized = 0.0;  // residuals, N m
  std::string baseline_status, optimized_status;  // the ranking columns; "(none)" when empty
};

struct PerGraspTable {
  std::vector<PerGraspRow> used;  // the used grasps in plotting order
  int total = 0;                  // every row of the CSV (used or not)
  int held_baseline = 0, held_optimized = 0;  // stable in the ranking columns, over every row
  std::string mode;               // "at the actuator force" or "tension free"
};

// Reads per_grasp.csv text (the columns by name; other columns ignored).
// Throws std::invalid_argument naming the line on a missing column or a
// residual that is not a number.
PerGraspTable read_per_grasp_csv(const std::string& csv);

// The SVG document; `design` and `objective` go into the title and the key.
std::string per_grasp_svg(const PerGraspTable& table, const std::string& design, const std::string& objective);

}  // namespace eigenhand::render
