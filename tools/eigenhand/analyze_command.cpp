// eigenhand analyze: per-grasp equilibrium of every grasp of a pool.
#include <iostream>
#include <memory>
#include <thread>

#include "lib/analysis/pool_analysis.hpp"
#include "lib/analysis/report.hpp"
#include "lib/io/output_plan.hpp"
#include "lib/model/design_loader.hpp"
#include "solvers/solve.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/option_checks.hpp"
#include "tools/eigenhand/commands.hpp"

namespace eigenhand::cli {
namespace {

struct AnalyzeOptions {
  std::string design = data_path("designs/gripper2f");
  std::vector<std::string> package_path;  // --package-path
  std::string pool = data_path("pools/gripper2f-basics.yaml");
  double tendon_force = -1;
  std::string json, csv, backend = "active_set";
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool quiet = false;
  bool no_geometry_check = false;
};

int run_analyze(const AnalyzeOptions& o) {
  const model::HandModel m = load_hand(o.design, {}, o.package_path);
  io::OutputPlan plan("analyze");
  plan_design_inputs(plan, o.design, m);
  plan.input("--pool", o.pool);
  plan.file("--json", o.json);
  plan.file("--csv", o.csv);
  const pool::Pool p = load_command_pool(o.pool, m, o.no_geometry_check);
  analysis::PoolAnalysisSettings s;
  s.threads = o.threads;
  if (o.tendon_force >= 0) s.equilibrium.tendon_force = o.tendon_force;
  solvers::backend_from_string(o.backend, &s.equilibrium.backend);  // (CLI11 admits active_set and ipopt only)
  Progress progress("analyze", o.quiet);
  s.progress = [&](std::size_t d, std::size_t t) { progress.update(d, t); };
  const auto results = analysis::analyze_pool(m, p, s);
  progress.finish();

  analysis::ReportContext ctx{m.name, m.design_file, o.pool, &s.equilibrium};
  if (!o.json.empty()) plan.put(o.json, analysis::render_json(ctx, p, results));
  if (!o.csv.empty()) plan.put(o.csv, analysis::render_csv(p, results));
  plan.publish();
  if (!o.quiet) std::cout << analysis::render_table(ctx, p, results);
  for (const auto& r : results)
    if (r.status == analysis::GraspStatus::solver_failure) return kInternal;
  return kOk;
}

}  // namespace

Runner add_analyze_command(CLI::App& app) {
  auto o = std::make_shared<AnalyzeOptions>();
  app.description(
      "Solve the quasistatic equilibrium QP (thesis §6.3) of every grasp of a pool and label it stable, unbalanced or slip.\n"
      "Defaults: the shipped gripper2f design and pools/gripper2f-basics.yaml.\n"
      "Exit 0 on success (whatever the verdicts), 2 on bad input, 1 if a solver failed on some grasp.");
  app.add_option("--design", o->design, "design folder or YAML file")->capture_default_str();
  add_package_path_flag(app, o->package_path);
  app.add_option("--pool", o->pool, "grasp pool (eigenhand-pool/1)")->capture_default_str();
  app.add_option("--tendon-force", o->tendon_force, "fix every tendon tension to F newtons (default: tensions are unknowns)")
      ->check(finite_in(0, 1e4, "N"));
  app.add_option("--json", o->json, "write the full results as JSON to FILE");
  app.add_option("--csv", o->csv, "write one row per grasp as CSV to FILE");
  app.add_option("--backend", o->backend, "QP solver: active_set (fast) or ipopt (reference)")
      ->check(CLI::IsMember({"active_set", "ipopt"}))
      ->capture_default_str();
  app.add_option("--threads", o->threads, "worker threads")->check(finite_in(1, 1024, ""))->capture_default_str();
  add_no_geometry_check_flag(app, o->no_geometry_check);
  app.add_flag("--quiet,-q", o->quiet, "no table, no progress");
  return [o] { return run_analyze(*o); };
}

}  // namespace eigenhand::cli
