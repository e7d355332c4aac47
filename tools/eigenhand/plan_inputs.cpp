#include "tools/eigenhand/plan_inputs.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "lib/io/number_format.hpp"
#include "lib/model/link_shapes.hpp"
#include "lib/model/design_loader.hpp"
#include "tools/eigenhand/cli_common.hpp"

namespace eigenhand::cli {

// The links that touch, each once, in the model's link order, space-separated
// (one CSV cell: link names hold no spaces or commas, the design loader's rule).
std::string contact_links(const model::HandModel& model, const std::vector<pool::Contact>& contacts) {
  std::vector<bool> touching(model.links.size(), false);
  for (const pool::Contact& c : contacts) touching[static_cast<std::size_t>(c.link)] = true;
  std::string out;
  for (std::size_t l = 0; l < touching.size(); ++l)
    if (touching[l]) out += (out.empty() ? "" : " ") + model.links[l].name;
  return out;
}


std::string fixed(double v, int digits) { return io::format_fixed(v, digits); }

std::string general(double v) { return io::format_significant(v, 6); }


Loaded load_inputs(const std::string& design, const std::vector<std::string>& set, const std::string& eigengrasps,
                   const std::string& object, int dimensions, bool allow_open_mesh,
                   const std::vector<std::string>& package_path, double mesh_scale) {
  Loaded in{load_hand(design, parse_overrides(set), package_path), {}, {}, {}, {}};
  const std::string eg = eigengrasps.empty()
                             ? (std::filesystem::path(in.model.design_file).parent_path() / "eigengrasps.yaml").string()
                             : eigengrasps;
  in.eigengrasps = planner::load_eigengrasps(eg, in.model);
  if (dimensions > 0) {  // the subspace of the first K eigengrasps (the thesis' Figure 4.4 varies K)
    const planner::EigengraspSpace& s = in.eigengrasps.space;
    if (dimensions > s.size())
      throw std::invalid_argument("--dimensions " + std::to_string(dimensions) + ": " + eg + " defines " +
                                  std::to_string(s.size()) + " eigengrasps");
    const std::vector<std::string> names(s.names().begin(), s.names().begin() + std::min<std::ptrdiff_t>(dimensions, static_cast<std::ptrdiff_t>(s.names().size())));
    in.eigengrasps.space = planner::EigengraspSpace(s.origin(), s.basis().leftCols(dimensions), s.amplitude_min().head(dimensions),
                                                    s.amplitude_max().head(dimensions), s.joint_lower(), s.joint_upper(), names);
    if (!in.eigengrasps.variance.empty()) in.eigengrasps.variance.resize(static_cast<std::size_t>(dimensions));
  }
  in.hand = sim::make_hand_geometry(in.model, model::load_link_meshes(in.model));
  in.object = load_object(object, allow_open_mesh, mesh_scale);
  in.object_name = std::filesystem::path(object).stem().string();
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
