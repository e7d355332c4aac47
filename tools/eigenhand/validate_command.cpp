// eigenhand validate: the quasistatic verdict of a grasp against a dynamic
// test in MuJoCo (lib/validate/mujoco_rollout.hpp), for one grasp or, with
// --table, for every candidate of the five test objects (the thesis' Table
// 6.1: %G held over all candidates, %GA held among the best by analysis,
// times of both methods, and a confusion table).
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "lib/io/number_format.hpp"
#include "lib/model/link_shapes.hpp"
#include "lib/io/output_plan.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/validate/mjcf_export.hpp"
#include "lib/validate/mujoco_rollout.hpp"
#include "lib/validate/placement.hpp"
#include "lib/validate/weight_loads.hpp"
#include "lib/io/json_numbers.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/option_checks.hpp"
#include "tools/eigenhand/json_number.hpp"
#include "tools/eigenhand/closing_options.hpp"
#include "tools/eigenhand/commands.hpp"
#include "lib/validate/validation_report.hpp"
#include "lib/validate/validation_table.hpp"

namespace eigenhand::cli {
namespace {
namespace fs = std::filesystem;

struct ValidateOptions {
  ClosingOptions common;
  std::vector<std::string> objects;
  std::vector<double> position, rpy;
  int candidate = -1, count = 400, top = 10;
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


// Four significant digits, for the summary on stdout (files keep round-trip precision).
std::string g4(double v) { return io::format_significant(v, 4); }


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

nlohmann::ordered_json rollout_json(const validate::RolloutResult& r, bool timings) {
  nlohmann::ordered_json j;
  j["outcome"] = r.outcome;
  j["held"] = r.held;
  j["contacts"] = r.contacts;
  j["contact_normal_force"] = cli::json_number(r.contact_normal_force);
  j["release_displacement"] = cli::json_number(r.release_displacement);
  j["release_rotation"] = cli::json_number(r.release_rotation);
  j["directions_held"] = r.directions_held;
  j["directions"] = nlohmann::json::array();
  for (const auto& d : r.directions)
    j["directions"].push_back({{"gravity_direction", {d.direction.x(), d.direction.y(), d.direction.z()}},
                               {"held", d.held},
                               {"max_displacement", cli::json_number(d.max_displacement)},
                               {"max_rotation", cli::json_number(d.max_rotation)},
                               {"drift_velocity", cli::json_number(d.drift_velocity)},
                               {"seconds_held", d.seconds_held}});
  j["steps"] = r.steps;
  j["simulated_seconds"] = r.simulated;
  if (timings) j["seconds"] = r.seconds;
  return j;
}

// ---------------------------------------------------------------------------
// One grasp.

int run_single(const ValidateOptions& o) {
  if (o.objects.size() > 1) throw std::invalid_argument("give one --object (or --table)");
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
  const std::vector<double> values = m.parameter_values();
  const validate::MjcfSettings ms = mjcf_settings(o);
  const sim::HandGeometry hand = sim::make_hand_geometry(m, model::load_link_meshes(m));
  validate::MjcfObject object;
  object.mesh = load_object(object_path, o.common.allow_open_mesh, o.common.units.metres());
  object.density = o.density;
  const geometry::CollisionMesh cm(object.mesh);
  sim::CandidateSettings s;
  s.count = o.count;
  s.closing = o.common.closing;
  std::string why;
  if (!s.IsValid(&why)) throw std::invalid_argument(why);
  sim::CandidateResult q;
  if (o.candidate >= 0) {
    q = validate::quasistatic_candidate(m, values, hand, cm, s, o.candidate);
  } else {
    q.object_pose = validate::pose_from_xyz_rpy(o.position, o.rpy);
    const geometry::Mesh& om = object.mesh;
    q.object_origin =
        q.object_pose * (0.5 * (om.vertices.colwise().minCoeff() + om.vertices.colwise().maxCoeff()).transpose());
    const auto t0 = std::chrono::steady_clock::now();
    q.closing = sim::simulate_closing(m, values, hand, cm, q.object_pose, q.object_origin, s.closing);
    q.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  object.pose = q.object_pose;
  const validate::MjcfExport e = validate::export_mjcf(m, values, &object, ms);
  validate::RolloutSettings rs = o.rollout;
  if (!o.trace.empty()) rs.trace_interval = 0.005;
  const validate::RolloutResult r = validate::run_rollout(e, rs);
  const std::string qs = q.miss ? "miss" : sim::to_string(q.closing.status);

  std::string json_text;
  if (!o.json.empty()) {
    nlohmann::ordered_json j;
    j["design"] = m.name;
    j["object"] = object_path;
    j["object_pose"] = pose_json(q.object_pose);
    j["object_mass"] = e.object_mass;
    j["object_pieces"] = e.object_pieces;
    j["quasistatic"] = {{"outcome", qs},
                        {"final_unbalance", cli::json_number(q.closing.final_unbalance)},
                        {"epsilon", cli::json_number(q.closing.epsilon)}};
    if (o.timings) j["quasistatic"]["seconds"] = q.seconds;
    j["mujoco"] = rollout_json(r, o.timings);
    json_text = io::shortest_json_numbers(j.dump(2)) + "\n";
  }
  if (!o.mjcf.empty()) {
    validate::MjcfSettings file_settings = ms;
    file_settings.mesh_file_prefix = fs::path(o.mjcf).stem().string() + ".meshes/";
    validate::stage_mjcf(plan, validate::export_mjcf(m, values, &object, file_settings), o.mjcf, file_settings.mesh_file_prefix);
  }
  if (!o.trace.empty()) {
    std::ostringstream t;
    t << "phase,time,displacement,rotation,actuation,contacts\n";
    for (const auto& x : r.trace)
      t << x.phase << "," << num(x.time) << "," << num(x.displacement) << "," << num(x.rotation) << ","
        << num(x.actuation) << "," << x.contacts << "\n";
    plan.put(o.trace, t.str());
  }
  if (!o.json.empty()) plan.put(o.json, json_text);
  plan.publish();
  if (!o.quiet) {
    std::cout << "design " << m.name << ", object " << object_path << " (" << e.object_pieces << " convex pieces, "
              << g4(e.object_mass) << " kg)\n";
    std::cout << "quasistatic: " << qs << ", final unbalance " << g4(q.closing.final_unbalance) << " N, epsilon "
              << g4(q.closing.epsilon) << ", " << g4(1e3 * q.seconds) << " ms\n";
    std::cout << "mujoco: " << r.outcome << " (" << r.contacts << " contacts, " << g4(r.contact_normal_force)
              << " N normal after closing; release moved " << g4(1e3 * r.release_displacement) << " mm)\n";
    for (const auto& d : r.directions)
      std::cout << "  gravity " << validate::axis_label(d.direction) << ": " << (d.held ? "held" : "lost") << ", max "
                << g4(1e3 * d.max_displacement) << " mm, " << g4(d.max_rotation) << " rad"
                << (d.held ? ", drift " + g4(1e6 * d.drift_velocity) + " um/s" : "") << "\n";
    std::cout << "  " << r.steps << " steps (" << g4(r.simulated) << " s simulated), " << g4(1e3 * r.seconds)
              << " ms\n";
  }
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
      "--csv writes one row per candidate.");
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
