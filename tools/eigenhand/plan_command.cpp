// eigenhand plan: eigengrasp grasp planning (thesis ch. 4): simulated
// annealing over the palm pose and the eigengrasp amplitudes with the
// contact-distance energy, the best distinct pre-grasps closed by the
// quasistatic closing, the form-closed ones written as a pool.
// eigenhand bench anneal: annealing iterations per second (a benchmark).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include <time.h>

#include "lib/geometry/primitives.hpp"
#include "lib/io/output_plan.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/planner/grasp_planner.hpp"
#include "lib/pool/pool_writer.hpp"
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
  planner::PlannerSettings ps;
  ps.annealing.iterations = o.iterations;
  ps.annealing.best_count = o.best;
  if (!o.trace.empty()) ps.annealing.trace_every = o.trace_every;
  if (o.energy == "potential-quality") {
    // (5.1): the closing's friction and prune cones, the design's torque
    // scale. epsilon spans about [-1, 0.5], not Q's [-n, n]: cooler acceptance.
    ps.energy = planner::PlannerEnergy::potential_quality;
    ps.potential.friction = o.common.closing.friction;
    ps.potential.friction_edges = o.common.closing.gws_friction_edges;
    ps.potential.rho = in.model.length_scale;
    ps.annealing.acceptance_t0 = 0.1;
    ps.annealing.acceptance_final = 1e-4;
  }
  if (!ps.annealing.IsValid(&why)) throw std::invalid_argument(why);

  std::ostringstream table, csv, trace;
  trace << "run,seed,iteration,best_quality,current_quality,generating_temperature,acceptance_temperature\n";
  csv << "run,seed,rank,quality,x,y,z,rx,ry,rz";
  for (const auto& name : in.eigengrasps.space.names()) csv << "," << name;
  csv << ",status,contacts,epsilon,form_closed";
  for (const int j : in.model.dof_joints) csv << ",q_" << in.model.joints[j].name;  // the posture where the closing ended
  csv << ",contact_links\n";
  table << "eigenhand plan: design " << in.model.name << ", object " << in.object_name << " (" << o.object << "), "
        << in.eigengrasps.space.size() << " eigengrasps, " << planner::to_string(ps.energy) << " energy, " << o.iterations
        << " iterations, best " << o.best << ", "
        << o.runs << " run(s)\n";
  pool::Pool out;
  out.design = in.model.name;
  out.friction_edges = o.common.closing.friction_edges;  // the cones the closing's QPs used
  out.file = o.output;
  pool::PoolWriteOptions wo;
  std::vector<int> counts;
  double anneal_seconds = 0, closing_seconds = 0;
  for (int run = 0; run < o.runs; ++run) {
    ps.annealing.seed = o.seed + static_cast<std::uint64_t>(run);
    const planner::PlanResult r =
        planner::plan_grasps(in.model, in.eigengrasps, in.hand, in.object, in.object_name, ps, o.common.closing, o.threads);
    anneal_seconds += r.anneal_seconds;
    closing_seconds += r.closing_seconds;
    for (const planner::AnnealTracePoint& t : r.annealing.trace)
      trace << run + 1 << "," << ps.annealing.seed << "," << t.iteration << "," << num(-t.best_energy) << ","
            << num(-t.current_energy) << "," << num(t.generating_temperature) << "," << num(t.acceptance_temperature) << "\n";
    const auto& c = r.annealing.counters;
    table << "run " << run + 1 << " (seed " << ps.annealing.seed << "): " << planner::to_string(r.annealing.status)
          << ", " << c.iterations << " iterations, " << c.illegal << " illegal states redrawn, " << c.stuck
          << " stuck iterations, annealing " << fixed(r.anneal_seconds, 2) << " s (" << fixed(1e6 * r.anneal_seconds / std::max<long>(1, c.iterations), 1)
          << " us/iteration), closing " << fixed(r.closing_seconds, 2) << " s\n";
    if (r.annealing.status != planner::AnnealStatus::finished) table << "  " << r.annealing.message << "\n";
    table << "  rank  quality Q  status              contacts  epsilon   form-closed\n";
    for (const planner::PlannedGrasp& g : r.grasps) {
      char line[160];
      std::snprintf(line, sizeof line, "  %4d  %9.4f  %-18s  %8zu  %-8s  %s\n", g.rank, g.quality,
                    sim::to_string(g.closing.status), g.closing.contacts.size(),
                    g.closing.contacts.empty() ? "-" : general(g.gws.epsilon).c_str(), g.form_closed ? "yes" : "no");
      table << line;
      csv << run + 1 << "," << ps.annealing.seed << "," << g.rank << "," << num(g.quality);
      for (Eigen::Index i = 0; i < g.state.size(); ++i) csv << "," << num(g.state[i]);
      csv << "," << sim::to_string(g.closing.status) << "," << g.closing.contacts.size() << ","
          << (g.closing.contacts.empty() ? "" : num(g.gws.epsilon)) << "," << (g.form_closed ? 1 : 0);
      for (Eigen::Index i = 0; i < g.closing.q.size(); ++i) csv << "," << num(g.closing.q[i]);
      csv << "," << contact_links(in.model, g.closing.contacts) << "\n";
      if (g.form_closed) {
        out.grasps.push_back(g.grasp);
        wo.grasp_comments.push_back(g.grasp.id + ": pre-grasp quality Q " + general(g.quality) + ", closing " +
                                    sim::to_string(g.closing.status) + ", GWS epsilon " + general(g.gws.epsilon));
      }
    }
    table << "  form-closed: " << r.form_closed << " of " << r.grasps.size() << "\n";
    counts.push_back(r.form_closed);
  }
  double mean = 0, var = 0;
  for (int c : counts) mean += c;
  mean /= static_cast<double>(counts.size());
  for (int c : counts) var += (c - mean) * (c - mean);
  const double sd = counts.size() > 1 ? std::sqrt(var / static_cast<double>(counts.size() - 1)) : 0.0;
  table << "form-closed grasps of the " << o.best << " best pre-grasps: mean " << fixed(mean, 1) << ", SD " << fixed(sd, 1)
        << " over " << o.runs << " run(s) (the thesis' Table 4.1); annealing " << fixed(anneal_seconds, 1)
        << " s, closing " << fixed(closing_seconds, 1) << " s in all\n";

  if (!o.csv.empty()) plan.put(o.csv, csv.str());
  if (!o.trace.empty()) plan.put(o.trace, trace.str());
  if (!o.output.empty()) {
    if (out.grasps.empty()) {
      if (!o.quiet) std::cout << table.str() << std::flush;
      std::cerr << "no pre-grasp closed into a form-closed grasp: " << o.output << " not written\n";
      return kInternal;
    }
    wo.header = "GENERATED FILE, do not edit by hand: made by\n    eigenhand plan --design " + o.common.design +
                " --object " + o.object + " --iterations " + std::to_string(o.iterations) + " --seed " +
                std::to_string(o.seed) + " --runs " + std::to_string(o.runs) + " -o " + o.output +
                "\nthe form-closed grasps from closing the " + std::to_string(o.best) +
                " best distinct pre-grasps of eigengrasp annealing (thesis ch. 4) with the contact energy (4.5)-(4.6).";
    plan.put(o.output, pool::render_pool(out, in.model, wo));
    table << "wrote " << o.output << " (" << out.grasps.size() << " grasps)\n";
  }
  plan.publish();
  if (!o.quiet) std::cout << table.str();
  return kOk;
}

struct BenchAnnealOptions {
  std::string design = data_path("designs/gripper2f");
  std::vector<std::string> package_path;  // --package-path
  std::string eigengrasps;
  std::vector<std::string> objects;
  long iterations = 20000;
  std::uint64_t seed = 1;
};

// CPU time of this thread (the machine may be shared: wall time is printed too).
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

int run_bench_anneal(const BenchAnnealOptions& o) {
  const std::vector<std::string> objects = objects_or_the_five(o.objects);
  std::printf("bench anneal: %ld iterations per object, contact energy (4.5)-(4.6), %u hardware threads, 1 used\n",
              o.iterations, std::thread::hardware_concurrency());
  std::printf("%-10s %9s %9s %12s %14s %12s %9s\n", "object", "wall [s]", "CPU [s]", "iter/s (CPU)",
              "us/iter (CPU)", "evals/iter", "illegal");
  for (const std::string& path : objects) {
    const Loaded in = load_inputs(o.design, {}, o.eigengrasps, path, 0, false, o.package_path);
    planner::PlannerSettings ps;
    ps.annealing.iterations = o.iterations;
    ps.annealing.seed = o.seed;
    const planner::EigengraspProblem problem(in.model, in.eigengrasps, in.hand, in.object, ps);
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    const planner::AnnealResult r = planner::Annealer(problem.annealing_problem(), ps.annealing).run();
    const double s = cpu_seconds() - c0;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto& c = r.counters;
    std::printf("%-10s %9.3f %9.3f %12.0f %14.2f %12.2f %8.1f%%\n", in.object_name.c_str(), wall, s,
                static_cast<double>(c.iterations) / s, 1e6 * s / static_cast<double>(std::max<long>(1, c.iterations)),
                static_cast<double>(c.evaluations) / static_cast<double>(std::max<long>(1, c.iterations)),
                100.0 * static_cast<double>(c.illegal) / static_cast<double>(std::max<long>(1, c.evaluations)));
  }
  std::printf("(the thesis: 2 ms per iteration)\n");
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

std::function<int()> add_bench_anneal_flags(CLI::App& app) {
  auto o = std::make_shared<BenchAnnealOptions>();
  app.add_option("--design", o->design, "design (with eigengrasps.yaml beside it)")->capture_default_str();
  add_package_path_flag(app, o->package_path);
  app.add_option("--eigengrasps", o->eigengrasps, "eigengrasp file (default: beside the design)");
  app.add_option("--objects", o->objects, "object meshes (default: the five thesis objects)");
  app.add_option("--iterations", o->iterations, "annealing iterations per object")->check(CLI::Range(1L, 100000000L))->capture_default_str();
  app.add_option("--seed", o->seed, "seed")->check(finite_in(0, 1e18, ""))->capture_default_str();
  return [o] { return run_bench_anneal(*o); };
}

}  // namespace eigenhand::cli
