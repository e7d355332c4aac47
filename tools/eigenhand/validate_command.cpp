// eigenhand validate: the quasistatic verdict of a grasp against a dynamic
// test in MuJoCo (lib/validate/mujoco_rollout.hpp), for one grasp or, with
// --table, for every candidate of the five test objects (the thesis' Table
// 6.1: %G held over all candidates, %GA held among the best by analysis,
// times of both methods, and a confusion table).
#include <filesystem>
#include <iostream>
#include <memory>

#include "lib/io/output_plan.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/validate/mjcf_export.hpp"
#include "lib/validate/placement.hpp"
#include "lib/validate/single_validation.hpp"
#include "lib/validate/single_validation_report.hpp"
#include "lib/validate/validation_report.hpp"
#include "lib/validate/validation_table.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/option_checks.hpp"
#include "tools/eigenhand/closing_options.hpp"
#include "tools/eigenhand/commands.hpp"

namespace eigenhand::cli {
namespace {
namespace fs = std::filesystem;

struct ValidateOptions {
  ClosingOptions common;
  std::vector<std::string> objects;
  std::vector<double> position, rpy;
  int candidate = -1, count = 400, top = 10;
  std::string rank_by;  // --table: the order of #GA (empty: epsilon)
  double density = 500.0;
  validate::RolloutSettings rollout;
  double timestep = validate::MjcfSettings{}.timestep;
  double impratio = validate::MjcfSettings{}.impratio;
  int noslip = validate::MjcfSettings{}.noslip_iterations;
  bool table = false, quiet = false;
  bool timings = false;  // measured wall-clock times in --json and --csv too (they differ between runs)
  int threads = 1;
  std::string mjcf, json, csv, trace;
};

validate::MjcfSettings mjcf_settings(const ValidateOptions& o) {
  validate::MjcfSettings ms;
  validate::apply_closing_contacts(o.common.closing, ms);
  ms.timestep = o.timestep;
  ms.impratio = o.impratio;
  ms.noslip_iterations = o.noslip;
  std::string why;
  if (!ms.IsValid(&why)) throw std::invalid_argument(why);
  if (!o.rollout.IsValid(&why)) throw std::invalid_argument(why);
  return ms;
}

// ---------------------------------------------------------------------------
// One grasp (lib/validate/single_validation.hpp, its reporter single_validation_report.hpp).

int run_single(const ValidateOptions& o) {
  if (o.objects.size() > 1) throw std::invalid_argument("give one --object (or --table)");
  if (!o.rank_by.empty()) throw std::invalid_argument("--rank-by applies to --table only");
  if (o.candidate >= 0 && (!o.position.empty() || !o.rpy.empty()))
    throw std::invalid_argument("give --candidate or --position/--rpy, not both");
  const std::string object_path = o.objects.empty() ? data_path("pools/objects/cylinder.obj") : o.objects[0];
  const model::HandModel m = load_hand(o.common.design, parse_overrides(o.common.set), o.common.package_path);
  io::OutputPlan plan("validate");
  plan_design_inputs(plan, o.common.design, m);
  plan.input("--object", object_path);
  plan.file("--json", o.json);
  plan.file("--trace", o.trace);
  plan.file("--mjcf", o.mjcf);
  validate::SingleValidationRequest r;
  r.object_file = object_path;
  r.object = object_mesh_options(o.common.allow_open_mesh, o.common.units.metres());
  r.density = o.density;
  r.candidate = o.candidate;
  r.count = o.count;
  r.position = o.position;
  r.rpy = o.rpy;
  r.closing = o.common.closing;
  r.mjcf.timestep = o.timestep;
  r.mjcf.impratio = o.impratio;
  r.mjcf.noslip_iterations = o.noslip;
  r.rollout = o.rollout;
  r.trace = !o.trace.empty();
  const validate::SingleValidation v = validate::run_single_validation(m, r);
  if (!o.mjcf.empty()) {
    validate::MjcfSettings file_settings = v.mjcf;
    file_settings.mesh_file_prefix = fs::path(o.mjcf).stem().string() + ".meshes/";
    validate::stage_mjcf(plan, validate::export_mjcf(m, m.parameter_values(), &v.object, file_settings), o.mjcf,
                         file_settings.mesh_file_prefix);
  }
  if (!o.trace.empty()) plan.put(o.trace, validate::rollout_trace_csv(v.rollout));
  if (!o.json.empty()) plan.put(o.json, validate::single_validation_json(m, object_path, v, o.timings));
  plan.publish();
  if (!o.quiet) std::cout << validate::single_validation_summary(m, object_path, v);
  return kOk;
}

// ---------------------------------------------------------------------------
// Table 6.1 (lib/validate/validation_table.hpp, its reporter validation_report.hpp).

int run_table(const ValidateOptions& o) {
  const std::vector<std::string> objects = objects_or_the_five(o.objects);
  const model::HandModel m = load_hand(o.common.design, parse_overrides(o.common.set), o.common.package_path);
  io::OutputPlan plan("validate --table");
  plan_design_inputs(plan, o.common.design, m);
  for (const auto& f : objects) plan.input("--object", f);
  plan.file("--csv", o.csv);
  plan.file("--json", o.json);
  if (o.top < 1) throw std::invalid_argument("--top must be >= 1");
  validate::TableSettings s;
  s.candidates.count = o.count;
  s.candidates.threads = o.threads;
  s.candidates.closing = o.common.closing;
  std::string why;
  if (!s.candidates.IsValid(&why)) throw std::invalid_argument(why);
  s.mjcf = mjcf_settings(o);
  s.rollout = o.rollout;
  s.density = o.density;
  std::vector<validate::TableObject> inputs;
  for (const std::string& path : objects)
    inputs.push_back({cli::object_name(path), load_object(path, o.common.allow_open_mesh, o.common.units.metres())});
  // One progress line per phase, ended when the phase reports its total.
  std::unique_ptr<Progress> bar;
  std::string phase;
  s.progress = [&](const std::string& p, std::size_t done, std::size_t total) {
    if (p != phase || !bar) {
      bar = std::make_unique<Progress>(p, o.quiet);
      phase = p;
    }
    bar->update(done, total);
    if (done == total) bar->finish();
  };
  validate::ValidationTable table = validate::run_table(m, inputs, s);

  validate::TableReportOptions ro;
  ro.design = m.name;
  ro.count = o.count;
  ro.top = o.top;
  ro.rank_by = o.rank_by == "stiffness" ? sim::RankBy::stiffness : sim::RankBy::epsilon;
  ro.density = o.density;
  ro.timings = o.timings;
  ro.rollout = o.rollout;
  const validate::TableReport report = validate::report_table(table, ro);
  if (!o.csv.empty()) plan.put(o.csv, report.csv);
  if (!o.json.empty()) plan.put(o.json, report.json);
  plan.publish();
  if (!o.quiet) {
    std::cout << report.text;
    for (const validate::TableObjectResult& r : table.objects)
      std::cout << r.name << ": quasistatic " << num(r.quasistatic_seconds) << " s, MuJoCo " << num(r.mujoco_seconds)
                << " s wall (" << o.threads << " thread(s)), " << r.pieces << " convex pieces\n";
  }
  return kOk;
}

}  // namespace

Runner add_validate_command(CLI::App& app) {
  auto o = std::make_shared<ValidateOptions>();
  app.description(
      "Dynamic validation in MuJoCo of the quasistatic verdict (thesis Table 6.1). The design is exported as MJCF\n"
      "(see `eigenhand export mjcf`) with the object where the closing starts; the motors ramp to the actuator\n"
      "force while the object is held in place (as in the quasistatic closing); then the object is released and\n"
      "gravity pulls it along +x, -x, +y, -y, +z, -z of the hand's frame in turn (each from the released state):\n"
      "held if it stays within --position-tolerance and --angle-tolerance every time. Deterministic (fixed step,\n"
      "one thread per rollout). One grasp: --object with --position/--rpy or --candidate K -n N. --table: every\n"
      "candidate of the objects (default the five test objects), the thesis' Table 6.1 and a confusion table;\n"
      "--csv writes one row per candidate (its last column, stiffness: the smallest eigenvalue of the grasp stiffness\n"
      "K in the metric (f, tau/rho) per (v, rho w), N/m, beside epsilon; --rank-by stiffness orders #GA by it).");
  add_closing_flags(app, o->common);
  app.add_option("--object", o->objects, "object mesh (repeatable with --table; default cylinder, or the five)");
  app.add_option("--position", o->position, "object position in the hand's base frame, x y z (m)")->check(finite_in(-10, 10, "m"))->expected(3);
  app.add_option("--rpy", o->rpy, "object orientation, roll pitch yaw (rad, about fixed x, y, z)")->check(finite_in(-10, 10, "rad"))->expected(3);
  app.add_option("--candidate", o->candidate, "validate candidate K (0-based) of the -n candidate starts")->check(finite_in(0, 99999, ""));
  app.add_option("-n,--count", o->count, "candidates per object")->check(finite_in(1, 100000, ""))->capture_default_str();
  app.add_option("--density", o->density, "object density, kg/m^3")->check(finite_above(0, 1e5, "kg/m^3"))->capture_default_str();
  app.add_flag("--table", o->table, "every candidate of the objects: Table 6.1 and a confusion table");
  app.add_option("--top", o->top, "#GA: best candidates by analysis tested (stable ones, at most this many)")
      ->check(finite_in(1, 1e6, ""))
      ->capture_default_str();
  app.add_option("--rank-by", o->rank_by,
                 "--table: order #GA's stable candidates by epsilon (GWS quality; the default) or stiffness (smallest\n"
                 "eigenvalue of K, N/m)")
      ->check(CLI::IsMember({"epsilon", "stiffness"}));
  app.add_option("--threads", o->threads, "rollouts (and closings) in parallel with --table")->check(finite_in(1, 1024, ""))->capture_default_str();
  auto& r = o->rollout;
  app.add_option("--close-time", r.close_time, "s, motor ramp")->check(finite_above(0, 1e3, "s"))->capture_default_str();
  app.add_option("--settle-time", r.settle_time, "s at full force before release")->check(finite_in(0, 1e3, "s"))->capture_default_str();
  app.add_option("--hold-mass", r.hold_mass,
                 "kg the object weighs while held during closing, its own restored at the release (0: its own all along; "
                 "MuJoCo's contacts are softer on lighter bodies)")
      ->capture_default_str()
      ->check(finite_in(0, 1e3, "kg"));
  app.add_option("--release-time", r.release_time, "s free without gravity")->check(finite_in(0, 1e3, "s"))->capture_default_str();
  app.add_option("--hold-time", r.hold_time, "s under gravity per direction, after the ramp")->check(finite_in(0, 1e3, "s"))->capture_default_str();
  app.add_option("--gravity-ramp", r.gravity_ramp, "s")->check(finite_in(0, 1e3, "s"))->capture_default_str();
  app.add_option("--position-tolerance", r.position_tolerance, "m")->check(finite_above(0, 10, "m"))->capture_default_str();
  app.add_option("--angle-tolerance", r.angle_tolerance, "rad")->check(finite_above(0, 7, "rad"))->capture_default_str();
  app.add_option("--max-drift", r.max_drift_velocity, "m/s over the last half of a hold: above it the object still slides")
      ->check(finite_above(0, 100, "m/s"))
      ->capture_default_str();
  app.add_option("--timestep", o->timestep, "s, MuJoCo timestep")->check(finite_above(0, 0.1, "s"))->capture_default_str();
  app.add_option("--impratio", o->impratio, "MuJoCo impratio (friction stiffness; less creep)")->check(finite_above(0, 1e6, ""))->capture_default_str();
  app.add_option("--noslip-iterations", o->noslip, "MuJoCo noslip post-pass iterations (0: off)")->check(finite_in(0, 100000, ""))->capture_default_str();
  app.add_option("--mjcf", o->mjcf, "also write the exported model (one grasp)");
  app.add_option("--json", o->json, "write the result as JSON");
  app.add_option("--csv", o->csv, "--table: one row per candidate");
  app.add_flag("--timings", o->timings,
               "also write the measured wall-clock times into --json and --csv (then they differ from run to run; "
               "without it identical runs write identical files, and the times are only printed)");
  app.add_option("--trace", o->trace, "one grasp: the object's displacement every 5 ms, per phase, as CSV");
  app.add_flag("--quiet,-q", o->quiet, "no output on stdout");
  return [o] { return o->table ? run_table(*o) : run_single(*o); };
}

}  // namespace eigenhand::cli
