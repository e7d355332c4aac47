// GWS quality of a whole pool and its renderings (table for people, CSV and
// JSON for programs). Pure functions of their inputs, so equal inputs give
// byte-identical files.
#pragma once

#include <string>
#include <vector>

#include "lib/model/hand_model.hpp"
#include "lib/pool/pool.hpp"
#include "lib/quality/gws.hpp"

namespace eigenhand::quality {

// Epsilon of every grasp of `p`, in pool order (generators with the pool's
// friction_edges; rho per gws_length_scale). Never throws for a loaded pool.
std::vector<GwsQuality> pool_quality(const model::HandModel& m, const pool::Pool& p);

struct QualityReportContext {
  std::string design_name, design_file, pool_file;
  double threshold = 0.05;  // the count of grasps with epsilon >= threshold is reported (thesis §6.3 prunes below 0.05)
};

std::string render_quality_table(const QualityReportContext& c, const model::HandModel& m, const pool::Pool& p,
                                 const std::vector<GwsQuality>& q);
std::string render_quality_csv(const model::HandModel& m, const pool::Pool& p, const std::vector<GwsQuality>& q);
std::string render_quality_json(const QualityReportContext& c, const model::HandModel& m, const pool::Pool& p,
                                const std::vector<GwsQuality>& q);

// Number of grasps with epsilon >= threshold.
int count_at_least(const std::vector<GwsQuality>& q, double threshold);

}  // namespace eigenhand::quality
