// eigenhand simulate: one grasp execution (thesis Algorithm 2) of a design on an
// object, from a given object pose or from one of the candidate starts; can
// dump the posture along the tension ramp and the contact events for plotting.
#include <iostream>
#include <memory>

#include "lib/io/output_plan.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/sim/simulate_report.hpp"
#include "lib/sim/simulate_run.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/option_checks.hpp"
#include "tools/eigenhand/closing_options.hpp"
#include "tools/eigenhand/commands.hpp"

namespace eigenhand::cli {
namespace {

struct SimulateOptions {
  ClosingOptions common;
  std::string object = data_path("pools/objects/cylinder.obj");
  std::vector<double> position, rpy;
  int candidate = -1, count = 400;
  std::string json, trace;
  bool quiet = false;
};

int run_simulate(const SimulateOptions& o) {
  const model::HandModel m = load_hand(o.common.design, parse_overrides(o.common.set), o.common.package_path);
  io::OutputPlan plan("simulate");
  plan_design_inputs(plan, o.common.design, m);
  plan.input("--object", o.object);
  plan.file("--json", o.json);
  plan.file("--trace", o.trace);
  sim::SimulateRequest req;
  req.object_file = o.object;
  req.object = object_mesh_options(o.common.allow_open_mesh, o.common.units.metres());
  req.closing = o.common.closing;
  req.candidate = o.candidate;
  req.count = o.count;
  req.position = o.position;
  req.rpy = o.rpy;
  req.trace = !o.trace.empty();
  const sim::CandidateResult r = sim::run_simulate(m, req);
  if (!o.json.empty()) plan.put(o.json, sim::simulate_json(m, o.object, r));
  if (!o.trace.empty()) plan.put(o.trace, sim::simulate_trace_csv(m, r.closing));
  plan.publish();
  if (!o.quiet) std::cout << sim::simulate_summary(m, o.object, r);
  return kOk;
}

}  // namespace

Runner add_simulate_command(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  app.description(
      "One grasp execution (thesis Algorithm 2): the actuation rises from zero to the design's force; free joints\n"
      "follow the tendon-spring equilibrium, a link that touches the object stops with every joint up to the palm,\n"
      "the others keep closing; the per-grasp QP is solved at every contact event and at full force.\n"
      "Start from an object pose in the hand's base frame (--position, --rpy) or from a candidate start\n"
      "(--candidate K of -n N, as `eigenhand candidates` numbers them). --trace writes the posture along the\n"
      "ramp as CSV, --json the outcome, contacts and events. Defaults: designs/sdm4f, pools/objects/cylinder.obj.");
  add_closing_flags(app, o->common);
  app.add_option("--object", o->object, "object mesh (metres)")->capture_default_str();
  app.add_option("--position", o->position, "object position in the hand's base frame, x y z (m)")->check(finite_in(-10, 10, "m"))->expected(3);
  app.add_option("--rpy", o->rpy, "object orientation, roll pitch yaw (rad, about fixed x, y, z)")->check(finite_in(-10, 10, "rad"))->expected(3);
  app.add_option("--candidate", o->candidate, "run candidate K (0-based) of the -n candidate starts")->check(finite_in(0, 99999, ""));
  app.add_option("-n,--count", o->count, "number of candidate starts --candidate refers to")->check(finite_in(1, 100000, ""))->capture_default_str();
  app.add_option("--json", o->json, "write the outcome as JSON to FILE");
  app.add_option("--trace", o->trace, "write the posture along the ramp as CSV to FILE");
  app.add_flag("--quiet,-q", o->quiet, "no summary");
  return [o] { return run_simulate(*o); };
}

}  // namespace eigenhand::cli
