// eigenhand optimize SPEC.yaml: the global design QP over a pool (thesis
// §6.4.2-6.4.3) and the export of the optimized gripper.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "lib/design/design_writer.hpp"
#include "lib/design/optimize_pipeline.hpp"
#include "lib/design/optimize_report.hpp"
#include "lib/io/input_error.hpp"
#include "lib/io/output_plan.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/render/png_maker.hpp"
#include "lib/render/per_grasp_plot.hpp"
#include "solvers/solve.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/commands.hpp"

namespace eigenhand::cli {
namespace {
namespace fs = std::filesystem;

struct OptimizeOptions {
  std::string spec;  // empty: the main job's spec, unless --design or --pool says otherwise
  std::string design, pool, output, backend, objective;
  std::vector<std::string> package_path;  // --package-path
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool timings = false;
  bool transpose = false, no_transpose = false, strict = false, no_plot = false, quiet = false, force = false;
  bool no_geometry_check = false;
};

// The spec: the one named; else, with --design or --pool, none (the design's
// own parameters and bounds, output optimize-<design>); else the main job's.
design::OptimizeSpec resolve_spec(const OptimizeOptions& o) {
  if (!o.spec.empty() || (o.design.empty() && o.pool.empty())) {
    design::OptimizeSpec spec = design::load_optimize_spec(o.spec.empty() ? data_path("examples/gripper2f-household.yaml") : o.spec);
    if (!o.design.empty()) spec.design = o.design;
    if (!o.pool.empty()) spec.pools = {{o.pool, 1.0}}, spec.pool = o.pool;
    return spec;
  }
  if (o.pool.empty()) throw std::invalid_argument("give --pool (or an optimize spec) to optimize --design " + o.design);
  const std::string design = o.design.empty() ? data_path("designs/gripper2f") : o.design;
  return design::spec_from_flags(design, load_hand(design, {}, o.package_path).name, o.pool);
}

std::string command_line(const OptimizeOptions& o, const design::OptimizeSpec& spec) {
  if (!o.spec.empty() || (o.design.empty() && o.pool.empty())) return "eigenhand optimize " + fs::path(spec.file).filename().string();
  return "eigenhand optimize --design " + spec.design + " --pool " + spec.pool;
}

int run_optimize(const OptimizeOptions& o) {
  design::OptimizeSpec spec = resolve_spec(o);
  if (!o.output.empty()) spec.output = o.output;
  if (!o.backend.empty()) solvers::backend_from_string(o.backend, &spec.backend);  // (CLI11 admits ipopt and ipm only)
  if (!o.objective.empty()) spec.objective = *design::objective_from_string(o.objective);
  if (o.transpose) spec.transpose = true;
  if (o.no_transpose) spec.transpose = false;
  if (o.strict) spec.strict = true;
  if (o.no_geometry_check) spec.geometry_check = false;

  const model::HandModel m = load_hand(spec.design, {}, o.package_path);
  // Every output is checked before the work, and published together after it.
  io::OutputPlan plan("optimize", o.force);
  plan.input("spec", spec.file);
  plan_design_inputs(plan, spec.design, m);
  for (const auto& wp : spec.pools) plan.input("--pool", wp.path);
  const std::string design_dir = m.name + "/";
  std::vector<std::string> files = {"params.yaml", "params.json", "per_grasp.csv", "rounds.csv", design_dir + m.name + ".yaml",
                                    design_dir + fs::path(m.urdf_file).filename().string()};
  if (!o.no_plot) files.insert(files.end(), {"per_grasp.png", "per_grasp.svg"});
  plan.folder("--output", spec.output, files);

  design::OptimizeSettings settings;
  settings.threads = o.threads;
  if (!o.quiet) settings.log = [](const std::string& line) { std::cerr << "optimize: " << line << "\n"; };
  design::OptimizeOutcome out = design::optimize(spec, m, settings);
  if (!out.solved()) {
    for (const auto& w : out.pool_warnings) std::cerr << "warning: " << w << "\n";
    std::cerr << "optimize: the solver did not reach an optimum: " << solvers::to_string(out.solution.solver.status) << " ("
              << out.solution.solver.message << "); nothing written\n";
    return kInternal;
  }
  for (const auto& w : out.warnings) std::cerr << "warning: " << w << "\n";
  // The design's own warnings (on stderr when it loaded) go into params.yaml/.json too.
  out.warnings.insert(out.warnings.begin(), m.warnings.begin(), m.warnings.end());

  const fs::path folder(spec.output);
  const std::string per_grasp = design::render_per_grasp_csv(out);
  plan.put((folder / "params.yaml").string(), design::render_params_yaml(out));
  plan.put((folder / "params.json").string(), design::render_params_json(out));
  plan.put((folder / "per_grasp.csv").string(), per_grasp);
  plan.put((folder / "rounds.csv").string(), design::render_rounds_csv(out, o.timings));
  plan.put((folder / files[4]).string(), design::design_yaml_with_values(m, out.optimized_values,
                                         "# " + m.name + " with parameters from " + command_line(o, spec) + "\n"));
  plan.put((folder / files[5]).string(), design::read_urdf_text(m));
  if (!o.no_plot) {  // the thesis's Figure 6.7, drawn from the CSV as written
    const std::string svg = render::per_grasp_svg(render::read_per_grasp_csv(per_grasp), m.name, design::to_string(out.objective));
    render::PngMaker pictures(o.threads);  // drawn in the process; rsvg-convert only for what it does not cover
    const std::optional<std::string> png = pictures.png(svg);
    if (const std::string note = pictures.take_note(); !note.empty()) std::cerr << "optimize: " << note << "\n";
    if (!png)
      std::cerr << "optimize: rsvg-convert not found on PATH: per_grasp.png not written, per_grasp.svg is (install librsvg2-bin)\n";
    else
      plan.put((folder / "per_grasp.png").string(), *png);
    plan.put((folder / "per_grasp.svg").string(), svg);
  }
  plan.publish();
  if (!o.quiet) std::cout << design::render_params_yaml(out) << design::render_counts_table(out) << "written to " << folder.string() << "/\n";
  return kOk;
}

}  // namespace

Runner add_optimize_command(CLI::App& app) {
  auto o = std::make_shared<OptimizeOptions>();
  app.description(
      "Global design optimization (thesis §6.4.2): tendon routes and joint stiffnesses that bring a whole pool closest to\n"
      "equilibrium, in one convex QP (a provable global optimum). Writes params.yaml/.json, per_grasp.csv, per_grasp.png/.svg\n"
      "and an optimized design folder that 'eigenhand analyze --design' loads. Flags override the spec.");
  app.add_option("spec", o->spec,
                 "optimize spec (eigenhand-optimize/1); default: examples/gripper2f-household.yaml (the main job), or no spec at "
                 "all when --design or --pool is given");
  app.add_option("--design", o->design, "design folder or YAML");
  add_package_path_flag(app, o->package_path);
  app.add_option("--pool", o->pool, "grasp pool");
  app.add_option("--output,-o", o->output, "output folder");
  app.add_option("--backend", o->backend, "ipm (structure-exploiting interior point; the default) or ipopt (the reference)")->check(CLI::IsMember({"ipopt", "ipm"}));
  app.add_option("--objective", o->objective, "squares (the thesis's), norms (sum of residual norms) or reweighted (rounds toward the most balanced grasps)")
      ->check(CLI::IsMember({"squares", "norms", "reweighted"}));
  app.add_option("--threads", o->threads, "worker threads for the per-grasp verdicts")->check(CLI::Range(1, 1024))->capture_default_str();
  app.add_flag("--timings", o->timings, "write each round's time into rounds.csv (files then differ between runs)");
  app.add_flag("--transpose", o->transpose, "add each grasp's transpose (fingers swapped)");
  app.add_flag("--no-transpose", o->no_transpose, "do not add transposes");
  app.add_flag("--strict", o->strict, "stop at the first grasp that is not form-closed");
  app.add_flag("--no-plot", o->no_plot, "skip per_grasp.png/.svg");
  add_no_geometry_check_flag(app, o->no_geometry_check);
  app.add_flag("--force", o->force, "write into an existing folder that holds other files (only optimize's files are replaced)");
  app.add_flag("--quiet,-q", o->quiet, "print nothing on success");
  return [o] { return run_optimize(*o); };
}

}  // namespace eigenhand::cli
