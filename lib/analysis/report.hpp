// Renderings of a pool analysis: a table for people, JSON and CSV for
// programs. Pure functions of their inputs (no clocks, no paths of this
// machine), so equal inputs give byte-identical files.
#pragma once

#include <string>
#include <vector>

#include "lib/analysis/equilibrium.hpp"
#include "lib/pool/pool.hpp"

namespace eigenhand::analysis {

struct ReportContext {
  std::string design_name, design_file, pool_file;
  const EquilibriumSettings* settings = nullptr;
};

std::string render_table(const ReportContext& c, const pool::Pool& p, const std::vector<EquilibriumResult>& r);
std::string render_json(const ReportContext& c, const pool::Pool& p, const std::vector<EquilibriumResult>& r);
std::string render_csv(const pool::Pool& p, const std::vector<EquilibriumResult>& r);

}  // namespace eigenhand::analysis
