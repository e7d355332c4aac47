// eigenhand quality: grasp wrench space epsilon and volume of every grasp of
// a pool (lib/quality/gws.hpp), optionally pruning the pool below an epsilon.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "lib/io/number_format.hpp"
#include "lib/io/output_plan.hpp"
#include "lib/io/input_error.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/pool/pool_writer.hpp"
#include "lib/quality/quality_report.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/option_checks.hpp"
#include "tools/eigenhand/commands.hpp"

namespace eigenhand::cli {
namespace {

struct QualityOptions {
  std::string design = data_path("designs/gripper2f");
  std::vector<std::string> package_path;  // --package-path
  std::string pool = data_path("pools/household-2f.yaml");
  std::string csv, json, output;
  double min_epsilon = 0.05;
  bool prune = false;  // --min-epsilon given
  bool quiet = false;
  bool no_geometry_check = false;
};

std::string number(double v) { return io::format_significant(v); }

int run_quality(const QualityOptions& o) {
  const bool prune = o.prune;
  if (prune != !o.output.empty()) throw std::invalid_argument("--min-epsilon and -o/--output go together");
  if (prune && !std::isfinite(o.min_epsilon)) throw std::invalid_argument("--min-epsilon must be a finite number");
  const model::HandModel m = load_hand(o.design, {}, o.package_path);
  io::OutputPlan plan("quality");
  plan_design_inputs(plan, o.design, m);
  plan.input("--pool", o.pool);
  plan.file("--json", o.json);
  plan.file("--csv", o.csv);
  plan.file("--output", o.output);
  const pool::Pool p = load_command_pool(o.pool, m, o.no_geometry_check);
  const std::vector<quality::GwsQuality> q = quality::pool_quality(m, p);

  quality::QualityReportContext ctx{m.name, m.design_file, o.pool};
  if (prune) ctx.threshold = o.min_epsilon;
  // Render everything first, then write: a failure leaves no file behind.
  const std::string json = o.json.empty() ? "" : quality::render_quality_json(ctx, m, p, q);
  const std::string csv = o.csv.empty() ? "" : quality::render_quality_csv(m, p, q);
  std::string pruned_text;
  std::size_t kept = 0;
  if (prune) {
    pool::Pool out = p;
    out.file = o.output;
    out.grasps.clear();
    pool::PoolWriteOptions wo;
    for (std::size_t i = 0; i < p.grasps.size(); ++i) {
      if (!(q[i].epsilon >= o.min_epsilon)) continue;
      out.grasps.push_back(p.grasps[i]);
      wo.grasp_comments.push_back(p.grasps[i].id + ": GWS epsilon " + number(q[i].epsilon) + ", volume " +
                                  number(q[i].volume) + " (" + quality::to_string(q[i].status) + ")");
    }
    kept = out.grasps.size();
    // A pool must hold a grasp (load_pool refuses an empty one): say so, write nothing.
    if (out.grasps.empty())
      throw io::InputError(o.pool, 0, "no grasp has GWS epsilon >= " + number(o.min_epsilon) + "; nothing written");
    wo.header = "GENERATED FILE, do not edit by hand: made by\n"
                "    eigenhand quality --design " + o.design + " --pool " + o.pool + " --min-epsilon " +
                number(o.min_epsilon) + " -o " + o.output + "\n" +
                "the grasps of " + o.pool + " whose norm-1 grasp wrench space epsilon (lib/quality/gws.hpp) is at\n" +
                "least " + number(o.min_epsilon) + ": " + std::to_string(kept) + " of " + std::to_string(p.grasps.size()) +
                " (the thesis, §6.3, prunes below 0.05).";
    pruned_text = pool::render_pool(out, m, wo);
  }
  if (!o.json.empty()) plan.put(o.json, json);
  if (!o.csv.empty()) plan.put(o.csv, csv);
  if (prune) plan.put(o.output, pruned_text);
  plan.publish();
  if (!o.quiet) {
    std::cout << quality::render_quality_table(ctx, m, p, q);
    if (prune) std::cout << "wrote " << o.output << " (" << kept << " of " << p.grasps.size() << " grasps)\n";
  }
  for (const auto& e : q)
    if (e.status == quality::GwsStatus::error) return kInternal;
  return kOk;
}

}  // namespace

Runner add_quality_command(CLI::App& app) {
  auto o = std::make_shared<QualityOptions>();
  app.description(
      "Grasp wrench space quality (thesis §2.1.3): for every grasp of a pool, the epsilon (radius of the largest\n"
      "origin-centred ball inside the norm-1 GWS, wrenches (f, tau/rho) of unit normal force, rho = the grasp's\n"
      "object_radius or the design's length_scale) and the volume, by Qhull. Status: ok (form-closed),\n"
      "not_form_closed (epsilon <= 0), degenerate (the wrenches do not span 6-D: epsilon 0), error.\n"
      "With --min-epsilon E -o POOL, also writes the grasps with epsilon >= E as a pool (the thesis, §6.3, prunes below 0.05).\n"
      "Defaults: the shipped gripper2f design and pools/household-2f.yaml.\n"
      "Exit 0 on success, 2 on bad input (FILE:LINE: reason, nothing written), 1 if Qhull failed on some grasp.");
  app.add_option("--design", o->design, "design folder or YAML file")->capture_default_str();
  add_package_path_flag(app, o->package_path);
  app.add_option("--pool", o->pool, "grasp pool (eigenhand-pool/1)")->capture_default_str();
  app.add_option("--csv", o->csv, "write one row per grasp as CSV to FILE");
  app.add_option("--json", o->json, "write the results as JSON to FILE");
  CLI::Option* min_epsilon =
      app.add_option("--min-epsilon", o->min_epsilon, "keep grasps with epsilon >= E in the pool written by -o")->check(finite_in(0, 1e3, ""));
  app.add_option("-o,--output", o->output, "pruned pool to write (with --min-epsilon)");
  add_no_geometry_check_flag(app, o->no_geometry_check);
  app.add_flag("--quiet,-q", o->quiet, "no table");
  return [o, min_epsilon] {
    o->prune = min_epsilon->count() > 0;
    return run_quality(*o);
  };
}

}  // namespace eigenhand::cli
