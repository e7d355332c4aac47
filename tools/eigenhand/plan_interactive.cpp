// eigenhand plan --interactive --input STREAM.csv: the thesis' interactive
// planner (ch. 5) replaying an operator stream (lib/planner/interactive_planner.hpp):
// a table of the form-closed grasps with when they were found, per approach
// the time to the first, and the pool and CSV of the candidates.
#include <cmath>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "lib/io/output_plan.hpp"
#include "lib/planner/interactive_planner.hpp"
#include "lib/pool/pool_writer.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/plan_inputs.hpp"

namespace eigenhand::cli {

int run_plan_interactive(const PlanOptions& o) {
  if (o.object.empty()) throw std::invalid_argument("--object is required");
  if (o.input.empty()) throw std::invalid_argument("--interactive needs --input STREAM.csv");
  if (o.approach.size() != 3) throw std::invalid_argument("--approach takes three numbers");
  const Loaded in = load_inputs(o.common.design, o.common.set, o.eigengrasps, o.object, o.dimensions, o.common.allow_open_mesh,
                                o.common.package_path, o.common.units.metres());
  io::OutputPlan plan("plan --interactive");
  declare_plan_files(plan, o, in);
  std::string why;
  if (!o.common.closing.IsValid(&why)) throw std::invalid_argument(why);
  const planner::OperatorStream stream = planner::read_operator_stream(o.input, in.eigengrasps.space);

  planner::InteractiveSettings s;
  s.iterations_per_second = o.iterations_per_second;
  s.duration = o.duration;
  s.candidates_per_run = o.candidates_per_run;
  s.planner.annealing.restart_every = o.restart_every;
  s.planner.annealing.seed = o.seed;
  s.planner.cone->approach = Eigen::Vector3d(o.approach[0], o.approach[1], o.approach[2]);
  s.planner.cone->max_distance = o.cone_distance;
  s.planner.cone->max_angle = o.cone_angle_deg * M_PI / 180.0;
  if (o.energy == "potential-quality") {  // as plan_command.cpp sets it
    s.planner.energy = planner::PlannerEnergy::potential_quality;
    s.planner.potential.friction = o.common.closing.friction;
    s.planner.potential.friction_edges = o.common.closing.gws_friction_edges;
    s.planner.potential.rho = in.model.length_scale;
    s.planner.annealing.acceptance_t0 = 0.1;
    s.planner.annealing.acceptance_final = 1e-4;
  }
  const planner::InteractiveResult r = planner::plan_interactive(
      in.model, in.eigengrasps, in.hand, in.object, in.object_name, stream, s, o.common.closing, o.threads);

  std::ostringstream table, csv;
  table << "eigenhand plan --interactive: design " << in.model.name << ", object " << in.object_name << ", stream "
        << o.input << " (" << stream.samples.size() << " samples), " << in.eigengrasps.space.size() << " eigengrasps, "
        << planner::to_string(s.planner.energy) << " energy, cone " << general(o.cone_distance) << " m / "
        << general(o.cone_angle_deg) << " deg, runs of " << o.restart_every << " iterations, "
        << general(o.iterations_per_second) << " iterations per stream second\n";
  table << r.iterations << " iterations (" << r.counters.illegal << " illegal states redrawn, " << r.counters.stuck
        << " stuck iterations), " << r.candidates.size()
        << " pre-grasps queued (" << r.repeats << " repeats of queued ones skipped), " << r.form_closed << " form-closed; wall " << fixed(r.wall_seconds, 2) << " s on "
        << o.threads << " closing thread(s)\n";
  table << "  cand  run  iteration  stream s  queued s  closed s  sample  quality   epsilon   (wall s since the start)\n";
  csv << "candidate,run,rank,iteration,stream_time,sample,quality,distance,theta,phi";
  for (const auto& name : in.eigengrasps.space.names()) csv << "," << name;
  csv << ",status,contacts,epsilon,form_closed\n";
  pool::Pool out;
  out.design = in.model.name;
  out.file = o.output;
  pool::PoolWriteOptions wo;
  for (std::size_t i = 0; i < r.candidates.size(); ++i) {
    const planner::InteractiveCandidate& c = r.candidates[i];
    const planner::PlannedGrasp& g = c.grasp;
    csv << i << "," << c.run << "," << g.rank << "," << c.iteration << "," << num(c.stream_time) << "," << c.sample << ","
        << num(g.quality);
    for (Eigen::Index k = 0; k < g.state.size(); ++k) csv << "," << num(g.state[k]);
    csv << "," << sim::to_string(g.closing.status) << "," << g.closing.contacts.size() << ","
        << (g.closing.contacts.empty() ? "" : num(g.gws.epsilon)) << "," << (g.form_closed ? 1 : 0) << "\n";
    if (!g.form_closed) continue;
    char line[160];
    std::snprintf(line, sizeof line, "  %4zu  %3d  %9ld  %8.3f  %8.3f  %8.3f  %6d  %8.4f  %s\n", i, c.run, c.iteration,
                  c.stream_time, c.queued_wall, c.closed_wall, c.sample, g.quality, general(g.gws.epsilon).c_str());
    table << line;
    out.grasps.push_back(g.grasp);
    wo.grasp_comments.push_back(g.grasp.id + ": found at iteration " + std::to_string(c.iteration) + " (stream " +
                                general(c.stream_time) + " s, sample " + std::to_string(c.sample) + "), pre-grasp quality " +
                                general(g.quality) + ", GWS epsilon " + general(g.gws.epsilon));
  }
  table << "per approach (a sample that moves the wrist), the first form-closed grasp:\n";
  for (const auto& a : r.approaches) {
    table << "  sample " << a.sample << " (line " << stream.samples[static_cast<std::size_t>(a.sample)].line << ", stream "
          << fixed(a.stream_time, 3) << " s): ";
    if (a.first_form_closed < 0) {
      table << "none\n";
      continue;
    }
    const planner::InteractiveCandidate& c = r.candidates[static_cast<std::size_t>(a.first_form_closed)];
    table << "candidate " << a.first_form_closed << ", " << fixed(c.stream_time - a.stream_time, 3)
          << " s of stream later; closed " << fixed(c.closed_wall - a.wall, 3) << " s of wall time after the approach\n";
  }

  if (!o.csv.empty()) plan.put(o.csv, csv.str());
  if (!o.output.empty()) {
    if (out.grasps.empty()) {
      if (!o.quiet) std::cout << table.str() << std::flush;
      std::cerr << "no form-closed grasp found: " << o.output << " not written\n";
      return kInternal;
    }
    wo.header = "GENERATED FILE, do not edit by hand: made by\n    eigenhand plan --interactive --input " + o.input +
                " --design " + o.common.design + " --object " + o.object + " --seed " + std::to_string(o.seed) + " -o " +
                o.output + "\nthe form-closed grasps of the interactive planner (thesis ch. 5) replaying the stream.";
    plan.put(o.output, pool::render_pool(out, in.model, wo));
    table << "wrote " << o.output << " (" << out.grasps.size() << " grasps)\n";
  }
  plan.publish();
  if (!o.quiet) std::cout << table.str();
  return kOk;
}

}  // namespace eigenhand::cli
