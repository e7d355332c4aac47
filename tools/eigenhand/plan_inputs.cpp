#include "tools/eigenhand/plan_inputs.hpp"

#include "lib/io/number_format.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "lib/model/link_shapes.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/planner/plan_report.hpp"
#include "lib/planner/plan_run.hpp"
#include "tools/eigenhand/cli_common.hpp"

namespace eigenhand::cli {

std::string contact_links(const model::HandModel& model, const std::vector<pool::Contact>& contacts) {
  return planner::contact_links(model, contacts);
}

std::string fixed(double v, int digits) { return io::format_fixed(v, digits); }

std::string general(double v) { return io::format_significant(v, 6); }


Loaded load_inputs(const std::string& design, const std::vector<std::string>& set, const std::string& eigengrasps,
                   const std::string& object, int dimensions, bool allow_open_mesh,
                   const std::vector<std::string>& package_path, double mesh_scale) {
  Loaded in{load_hand(design, parse_overrides(set), package_path), {}, {}, {}, {}};
  planner::PlanInputs p = planner::load_plan_inputs(in.model, eigengrasps, object, dimensions,
                                                    object_mesh_options(allow_open_mesh, mesh_scale));
  in.eigengrasps = std::move(p.eigengrasps);
  in.hand = std::move(p.hand);
  in.object = std::move(p.object);
  in.object_name = std::move(p.object_name);
  return in;
}

void declare_plan_files(io::OutputPlan& plan, const PlanOptions& o, const Loaded& in) {
  plan_design_inputs(plan, o.common.design, in.model);
  plan.input("--eigengrasps", o.eigengrasps);
  plan.input("--object", o.object);
  if (o.interactive) plan.input("--input", o.input);
  if (!o.interactive) plan.file("--trace", o.trace);
  plan.file("--csv", o.csv);
  plan.file("--output", o.output);
}

}  // namespace eigenhand::cli
