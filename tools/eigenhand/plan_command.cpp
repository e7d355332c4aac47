// eigenhand plan: eigengrasp grasp planning (thesis ch. 4): simulated
// annealing over the palm pose and the eigengrasp amplitudes with the
// contact-distance energy, the best distinct pre-grasps closed by the
// quasistatic closing, the form-closed ones written as a pool.
#include <iostream>
#include <memory>

#include "lib/io/output_plan.hpp"
#include "lib/planner/plan_report.hpp"
#include "lib/planner/plan_run.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/option_checks.hpp"
#include "tools/eigenhand/closing_options.hpp"
#include "tools/eigenhand/commands.hpp"
#include "tools/eigenhand/plan_inputs.hpp"

namespace eigenhand::cli {
namespace {

int run_plan(PlanOptions o) {
  if (o.interactive) return run_plan_interactive(o);
  if (!o.input.empty()) throw std::invalid_argument("--input is for --interactive");
  if (o.object.empty()) throw std::invalid_argument("--object is required");
  if (o.runs < 1) throw std::invalid_argument("--runs must be >= 1");
  if (o.threads < 1) throw std::invalid_argument("--threads must be >= 1");
  std::string why;
  if (!o.common.closing.IsValid(&why)) throw std::invalid_argument(why);
  const Loaded in = load_inputs(o.common.design, o.common.set, o.eigengrasps, o.object, o.dimensions, o.common.allow_open_mesh,
                                o.common.package_path, o.common.units.metres());
  io::OutputPlan plan("plan");
  declare_plan_files(plan, o, in);
  planner::PlanRequest r;
  r.settings.annealing.iterations = o.iterations;
  r.settings.annealing.best_count = o.best;
  if (!o.trace.empty()) r.settings.annealing.trace_every = o.trace_every;
  if (o.energy == "potential-quality") planner::use_potential_quality(r.settings, o.common.closing, in.model.length_scale);
  r.closing = o.common.closing;
  r.seed = o.seed;
  r.runs = o.runs;
  r.threads = o.threads;
  const planner::PlanOutcome out = planner::run_plan(in.model, in.eigengrasps, in.hand, in.object, in.object_name, r);
  const planner::PlanReportContext ctx{o.object, in.object_name, o.common.design, o.output};
  std::string table = planner::plan_table(in.model, in.eigengrasps, r, out, ctx);
  if (!o.csv.empty()) plan.put(o.csv, planner::plan_csv(in.model, in.eigengrasps, out));
  if (!o.trace.empty()) plan.put(o.trace, planner::plan_trace_csv(out));
  if (!o.output.empty()) {
    if (out.pool.grasps.empty()) {
      if (!o.quiet) std::cout << table << std::flush;
      std::cerr << "no pre-grasp closed into a form-closed grasp: " << o.output << " not written\n";
      return kInternal;
    }
    plan.put(o.output, planner::plan_pool_text(in.model, r, out, ctx));
    table += "wrote " + o.output + " (" + std::to_string(out.pool.grasps.size()) + " grasps)\n";
  }
  plan.publish();
  if (!o.quiet) std::cout << table;
  return kOk;
}

}  // namespace

Runner add_plan_command(CLI::App& app) {
  auto o = std::make_shared<PlanOptions>();
  o->common.design = data_path("designs/gripper2f");
  app.description(
      "Eigengrasp grasp planning (thesis ch. 4): simulated annealing after Ingber (1989) over the palm pose (position\n"
      "and rotation vector in the object's frame) and the eigengrasp amplitudes of the design's eigengrasps.yaml,\n"
      "with the contact-distance energy (4.5)-(4.6) (gamma = 0.05 m) over its desired contacts; then the best\n"
      "distinct pre-grasps (palm 20% of the object size or 20 degrees apart) are closed by the quasistatic closing\n"
      "(springs at rest in the pre-grasp posture) and the form-closed ones (GWS epsilon > 0 of the contacts where\n"
      "the closing ended, whatever its status) written as an eigenhand-pool/1 pool. --runs N repeats with seeds S..S+N-1 and reports the mean and\n"
      "SD of the form-closed count (the thesis' Table 4.1).\n"
      "Exit 0 on success, 2 on bad input (FILE:LINE: reason, nothing written), 1 if -o was given and no grasp\n"
      "was form-closed (nothing written) or on an internal failure.");
  add_closing_flags(app, o->common);
  app.add_option("--object", o->object, "object mesh (OBJ, OFF, STL, PLY; metres)")->required();
  app.add_option("-o,--output", o->output, "pool of the form-closed grasps to write");
  app.add_option("--eigengrasps", o->eigengrasps, "eigengrasp file (default: eigengrasps.yaml beside the design)");
  app.add_option("--iterations", o->iterations, "annealing iterations per run")->check(CLI::Range(0L, 100000000L))->capture_default_str();
  app.add_option("--seed", o->seed, "seed of the first run")->check(finite_in(0, 1e18, ""))->capture_default_str();
  app.add_option("--runs", o->runs, "runs with seeds seed, seed+1, ...")->check(CLI::Range(1, 1000))->capture_default_str();
  app.add_option("--best", o->best, "distinct pre-grasps kept and closed per run")->check(CLI::Range(1, 10000))->capture_default_str();
  app.add_option("--threads", o->threads, "threads closing pre-grasps")->check(CLI::Range(1, 256))->capture_default_str();
  app.add_option("--csv", o->csv, "write every closed pre-grasp as a CSV row to FILE: run, seed, rank, quality, palm pose, amplitudes, closing status, contacts, epsilon, form_closed, q_JOINT (the posture where the closing ended, rad or m), contact_links (the links touching, in link order, separated by spaces)");
  app.add_option("--energy", o->energy,
                 "what the annealing maximizes: contact-distance (the quality Q of (4.5)-(4.6)) or potential-quality "
                 "(the GWS epsilon of (5.1): each desired contact's friction cone, --friction, --gws-friction-edges "
                 "edges, scaled by its closeness 1 - Delta_i; rewards pinches, costs a 6-D hull per iteration)")
      ->check(CLI::IsMember({"contact-distance", "potential-quality"}))
      ->capture_default_str();
  app.add_option("--trace", o->trace,
                 "write the annealing's progress as CSV to FILE: run, seed, iteration, best and current quality Q, the two "
                 "temperatures, every --trace-every iterations and at the end (the thesis' Figure 4.4)");
  app.add_option("--trace-every", o->trace_every, "iterations between --trace rows")->check(CLI::Range(1L, 100000000L))->capture_default_str();
  app.add_option("--dimensions", o->dimensions,
                 "plan in the subspace of the file's first K eigengrasps (the thesis' Table 4.1: 2; default: all)")
      ->check(CLI::Range(1, 1000));
  app.add_flag("--interactive", o->interactive,
               "the interactive planner (thesis ch. 5): replay --input, an operator stream of wrist poses and eigengrasp "
               "targets; annealing over the cone [|l|, theta, phi] from the wrist plus the amplitudes, restarted every "
               "--restart-every iterations, each run's best --candidates-per-run queued and closed on --threads workers");
  app.add_option("--input", o->input,
                 "operator stream CSV for --interactive: header time,x,y,z,rx,ry,rz[,NAME,sigma_NAME]... (wrist = palm "
                 "frame in the object's frame, m and rotation vector; per eigengrasp an amplitude target and its "
                 "confidence in [0, 1], empty: none), times non-decreasing from 0 s");
  app.add_option("--iterations-per-second", o->iterations_per_second,
                 "--interactive: stream seconds advance by 1/this per iteration (a deterministic replay)")
      ->check(finite_above(0, 1e9, "1/s"))->capture_default_str();
  app.add_option("--duration", o->duration, "--interactive: stream seconds to replay (default: the last sample + 2 s)")->check(finite_above(0, 1e5, "s"));
  app.add_option("--candidates-per-run", o->candidates_per_run, "--interactive: best distinct pre-grasps of each run closed")
      ->check(CLI::Range(1, 1000))->capture_default_str();
  app.add_option("--restart-every", o->restart_every, "--interactive: iterations per annealing run (the thesis: 2000)")
      ->check(CLI::Range(1L, 100000000L))->capture_default_str();
  app.add_option("--approach", o->approach, "--interactive: the search direction l in the palm frame (default 0 0 1, the palm normal)")
      ->check(finite_in(-1e3, 1e3, ""))
      ->expected(3);
  app.add_option("--cone-distance", o->cone_distance, "--interactive: m, largest |l| along the search direction")
      ->check(finite_in(0, 10, "m"))->capture_default_str();
  app.add_option("--cone-angle", o->cone_angle_deg, "--interactive: degrees, half-angle of the search cone")
      ->check(CLI::Range(0.0, 180.0))->capture_default_str();
  app.add_flag("--quiet,-q", o->quiet, "no table");
  return [o] { return run_plan(*o); };
}

}  // namespace eigenhand::cli
