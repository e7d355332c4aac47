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

#include "lib/geometry/shapes.hpp"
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
std::string g4(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}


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

const char* axis_label(const Eigen::Vector3d& d) {
  for (int k = 0; k < 6; ++k)
    if ((d - validate::gravity_direction(k)).norm() < 1e-12) return validate::gravity_direction_label(k);
  return "?";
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
  const sim::HandGeometry hand = sim::make_hand_geometry(m, geometry::load_link_meshes(m));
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
      std::cout << "  gravity " << axis_label(d.direction) << ": " << (d.held ? "held" : "lost") << ", max "
                << g4(1e3 * d.max_displacement) << " mm, " << g4(d.max_rotation) << " rad"
                << (d.held ? ", drift " + g4(1e6 * d.drift_velocity) + " um/s" : "") << "\n";
    std::cout << "  " << r.steps << " steps (" << g4(r.simulated) << " s simulated), " << g4(1e3 * r.seconds)
              << " ms\n";
  }
  return kOk;
}

// ---------------------------------------------------------------------------
// Table 6.1.

struct Row {
  std::string object;
  sim::CandidateResult q;  // q.seconds: closing and analysis from the approach's end
  double approach_seconds = 0;
  bool touched = false;
  validate::RolloutResult r;
  bool top = false;
  bool top_loaded_six = false, top_loaded_lift = false;
};

using validate::gravity_direction;
using validate::kLoadFactors;
constexpr int kLift = validate::kLiftDirection;

// The quasistatic analysis with the object's weight (validate::
// set_weight_loads): which directions a stable grasp balances, the leftover
// wrench over the weight in each (0 when balanced, +inf when the closing gave
// no loaded QP), and the margin: the largest factor it still balances (0: not
// even the weight).
struct Loaded {
  std::array<bool, 6> held{};
  std::array<double, 6> unbalance{};
  std::array<double, 6> margin{};
  int count = 0;
  double margins = 0;  // sum over the directions
  double lift_capacity = 0;  // the largest multiple of the weight balanced along +z (ClosingSettings::capacity_loads)
};
Loaded loaded_verdict(const sim::ClosingResult& c, double weight) {
  Loaded l;
  l.unbalance.fill(std::numeric_limits<double>::infinity());
  if (!sim::is_stable(c.status) || c.load_qp.size() != 6 * kLoadFactors.size()) return l;
  for (std::size_t f = 0; f < kLoadFactors.size(); ++f)
    for (std::size_t k = 0; k < 6; ++k) {
      const analysis::EquilibriumResult& e = c.load_qp[6 * f + k];
      const bool ok = e.status == analysis::GraspStatus::stable;
      if (ok) l.margin[k] = std::max(l.margin[k], kLoadFactors[f]);
      if (f > 0) continue;
      l.held[k] = ok;
      l.unbalance[k] = ok ? 0.0 : (std::isfinite(e.unbalanced) ? e.unbalanced / weight : l.unbalance[k]);
      l.count += ok;
    }
  for (double m : l.margin) l.margins += m;
  if (c.load_capacity.size() == 1) l.lift_capacity = c.load_capacity[0].multiple;
  return l;
}

// Held when gravity pulls the object out of the palm, toward the fingertips
// (+z of the hand's frame, its approach direction): the hand lifting the
// object from above, the thesis' "held in the hand against gravity".
bool held_lift(const validate::RolloutResult& r) {
  for (const auto& d : r.directions)
    if (d.direction.z() > 0.5) return d.held;
  return false;
}


bool balanced(sim::ClosingStatus s) { return s == sim::ClosingStatus::stable || s == sim::ClosingStatus::low_epsilon; }

// Ordered by the analysis (thesis §6.3.2): stable first; then by the final
// unbalanced wrench (balanced grasps count as 0); then by epsilon, larger first.
bool better(const Row& a, const Row& b) {
  const auto& x = a.q.closing;
  const auto& y = b.q.closing;
  const bool sx = sim::is_stable(x.status), sy = sim::is_stable(y.status);
  if (sx != sy) return sx;
  auto unb = [](const sim::ClosingResult& c) {
    if (balanced(c.status)) return 0.0;
    return std::isfinite(c.final_unbalance) ? c.final_unbalance : std::numeric_limits<double>::infinity();
  };
  if (unb(x) != unb(y)) return unb(x) < unb(y);
  const double ex = std::isfinite(x.epsilon) ? x.epsilon : -1.0, ey = std::isfinite(y.epsilon) ? y.epsilon : -1.0;
  if (ex != ey) return ex > ey;
  return a.q.start.index < b.q.start.index;
}

int run_table(const ValidateOptions& o) {
  std::vector<std::string> objects = o.objects;
  if (objects.empty())
    for (const char* n : {"glass", "flask", "mug", "phone", "airplane"})
      objects.push_back(data_path(std::string("pools/objects/") + n + ".obj"));
  const model::HandModel m = load_hand(o.common.design, parse_overrides(o.common.set), o.common.package_path);
  io::OutputPlan plan("validate --table");
  plan_design_inputs(plan, o.common.design, m);
  for (const auto& f : objects) plan.input("--object", f);
  plan.file("--csv", o.csv);
  plan.file("--json", o.json);
  const std::vector<double> values = m.parameter_values();
  const validate::MjcfSettings ms = mjcf_settings(o);
  const sim::HandGeometry hand = sim::make_hand_geometry(m, geometry::load_link_meshes(m));
  sim::CandidateSettings s;
  s.count = o.count;
  s.threads = o.threads;
  s.closing = o.common.closing;
  std::string why;
  if (!s.IsValid(&why)) throw std::invalid_argument(why);
  if (o.top < 1) throw std::invalid_argument("--top must be >= 1");
  // The thesis' Table 6.1 (its dynamic test; #GA is the number of best candidates it tested).
  const std::map<std::string, std::vector<double>> seed = {{"flask", {542, 13, 8, 100, 45.18}},
                                                           {"airplane", {849, 9, 10, 90, 75.14}},
                                                           {"mug", {337, 14, 10, 90, 29.56}},
                                                           {"phone", {177, 44, 10, 100, 16.17}},
                                                           {"glass", {220, 39, 10, 80, 36.9}}};

  std::vector<Row> rows;
  std::map<std::string, double> ap_time, qs_time, mj_time;
  std::map<std::string, int> pieces;
  std::map<std::string, double> weights;  // N
  for (const std::string& path : objects) {
    const std::string name = cli::object_name(path);
    validate::MjcfObject proto;
    proto.mesh = load_object(path, o.common.allow_open_mesh, o.common.units.metres());
    proto.density = o.density;
    proto.pieces = std::make_shared<validate::Decomposition>(validate::decompose(proto.mesh, ms.decomposition));
    const geometry::CollisionMesh cm(proto.mesh);
    // The weight along each rollout direction, at the centre of mass, for
    // the loaded analysis (the quasistatic counterpart of the rollout).
    const double weight = proto.density * proto.pieces->mass.volume * o.rollout.gravity;
    weights[name] = weight;
    sim::CandidateSettings so = s;
    validate::set_weight_loads(weight, proto.pieces->mass.centroid, so.closing);
    // The approach first, timed apart: it is where both methods start (the
    // rollout begins at its end), so the analysis is timed from there too.
    const auto ta = std::chrono::steady_clock::now();
    const std::vector<sim::Approach> approaches = sim::approach_candidates(m, values, hand, cm, so);
    ap_time[name] = std::chrono::duration<double>(std::chrono::steady_clock::now() - ta).count();
    Progress qp("quasistatic " + name, o.quiet);
    const auto t0 = std::chrono::steady_clock::now();
    auto rs = sim::run_candidates(m, values, hand, cm, so, [&](std::size_t d, std::size_t t) { qp.update(d, t); },
                                  &approaches);
    qs_time[name] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    qp.finish();
    const std::size_t first = rows.size();
    for (std::size_t i = 0; i < rs.size(); ++i) {
      Row row;
      row.object = name;
      row.touched = touched(rs[i]);
      row.approach_seconds = approaches[i].seconds;
      row.q = std::move(rs[i]);
      rows.push_back(std::move(row));
    }
    // MuJoCo rollouts of the touched candidates, on o.threads threads (each
    // rollout is single-threaded and deterministic, so the order of work does
    // not change any result).
    std::vector<std::size_t> work;
    for (std::size_t k = first; k < rows.size(); ++k)
      if (rows[k].touched) work.push_back(k);
    Progress mp("mujoco " + name, o.quiet);
    std::atomic<std::size_t> next{0}, done{0};
    std::mutex err_mutex;
    std::string error;
    const auto t1 = std::chrono::steady_clock::now();
    auto worker = [&] {
      for (;;) {
        const std::size_t i = next++;
        if (i >= work.size()) return;
        Row& row = rows[work[i]];
        try {
          validate::MjcfObject obj;
          obj.pieces = proto.pieces;
          obj.density = proto.density;
          obj.mesh = geometry::Mesh{};  // the pieces carry the geometry
          obj.pose = row.q.object_pose;
          const validate::MjcfExport e = validate::export_mjcf(m, values, &obj, ms);
          if (pieces.find(name) == pieces.end()) {
            std::lock_guard<std::mutex> l(err_mutex);
            pieces[name] = e.object_pieces;
          }
          row.r = validate::run_rollout(e, o.rollout);
        } catch (const std::exception& ex) {
          std::lock_guard<std::mutex> l(err_mutex);
          if (error.empty()) error = row.object + "-" + std::to_string(row.q.start.index) + ": " + ex.what();
        }
        ++done;
      }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < o.threads; ++t) pool.emplace_back(worker);
    // The calling thread works too and reports progress between rollouts.
    std::thread main_worker(worker);
    while (done.load() < work.size() && error.empty()) {
      mp.update(done.load(), work.size());
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    main_worker.join();
    for (auto& t : pool) t.join();
    mp.finish();
    if (!error.empty()) throw std::runtime_error("validate: " + error);
    mj_time[name] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  }

  // The table.
  std::ostringstream t;
  char line[400];
  const int v = mj_version();
  t << "design " << m.name << ", " << o.count << " candidates per object, MuJoCo " << v / 100 << "." << v / 10 % 10 << "."
    << v % 10 << ", object density " << num(o.density) << " kg/m^3\n";
  t << "held: after closing and release the object stays within " << num(1e3 * o.rollout.position_tolerance) << " mm and "
    << num(o.rollout.angle_tolerance) << " rad and comes to rest (drift < " << num(1e3 * o.rollout.max_drift_velocity)
    << " mm/s) under gravity, " << num(o.rollout.hold_time) << " s;\n"
    << "  all six: along each of +-x, +-y, +-z of the hand's frame in turn; lift: along +z (out of the palm).\n";
  t << "#G: candidates that touched the object; %G: held in MuJoCo among them; #GA: best by quasistatic analysis\n"
       "(stable ones, ordered by final unbalance then epsilon, at most "
    << o.top << "); %GA: held among them. Times: per touched candidate, mean, one thread's wall time: the\n"
       "approach (where both methods start), the quasistatic closing and analysis from there, the MuJoCo rollout\n"
       "from there; ratio: MuJoCo over analysis.\n";
  t << "                      ---- all six ----   --- lift (+z) ---                           ------------ ms ------------\n";
  t << "object     #G  stable  %G   #GA  %GA      %G   #GA  %GA   | seed: #G  %G #GA  %GA | approach analysis  MuJoCo ratio\n";
  std::vector<std::string> names;
  for (const auto& p : objects) names.push_back(cli::object_name(p));
  double sum_g = 0, sum_ga = 0, sum_gl = 0, sum_gal = 0, sum_ams = 0, sum_qms = 0, sum_mms = 0;
  int objects_with_ga = 0;
  std::map<std::string, std::array<int, 4>> confusion;  // qs label -> held six, not, held lift, not
  nlohmann::ordered_json per_object;  // the table's numbers, for --json
  for (const std::string& name : names) {
    std::vector<Row*> g;
    for (auto& r : rows)
      if (r.object == name && r.touched) g.push_back(&r);
    int held = 0, lift = 0, stable = 0;
    double ap_sum = 0, qs_sum = 0, mj_sum = 0;
    for (Row* r : g) {
      ap_sum += r->approach_seconds;
      held += r->r.held;
      lift += held_lift(r->r);
      stable += sim::is_stable(r->q.closing.status);
      qs_sum += r->q.seconds;
      mj_sum += r->r.seconds;
      auto& c = confusion[sim::to_string(r->q.closing.status)];
      ++c[r->r.held ? 0 : 1];
      ++c[held_lift(r->r) ? 2 : 3];
    }
    std::sort(g.begin(), g.end(), [](const Row* a, const Row* b) { return better(*a, *b); });
    int ga = 0, ga_held = 0, ga_lift = 0;
    for (Row* r : g) {
      if (ga >= o.top || !sim::is_stable(r->q.closing.status)) break;
      r->top = true;
      ++ga;
      ga_held += r->r.held;
      ga_lift += held_lift(r->r);
    }
    auto pct = [](int a, std::size_t b) { return b ? 100.0 * a / static_cast<double>(b) : 0.0; };
    const double pg = pct(held, g.size()), pga = pct(ga_held, static_cast<std::size_t>(ga));
    const double pgl = pct(lift, g.size()), pgal = pct(ga_lift, static_cast<std::size_t>(ga));
    sum_g += pg, sum_gl += pgl;
    if (ga) sum_ga += pga, sum_gal += pgal, ++objects_with_ga;
    const auto sd = seed.count(name) ? seed.at(name) : std::vector<double>{0, 0, 0, 0, 0};
    const double ams = g.empty() ? 0 : 1e3 * ap_sum / g.size(), qms = g.empty() ? 0 : 1e3 * qs_sum / g.size(),
                 mms = g.empty() ? 0 : 1e3 * mj_sum / g.size();
    sum_ams += ap_sum, sum_qms += qs_sum, sum_mms += mj_sum;
    nlohmann::ordered_json& jo = per_object[name];
    jo["touched"] = g.size();
    jo["stable"] = stable;
    jo["held_six"] = held;
    jo["held_lift"] = lift;
    jo["top"] = ga;
    jo["top_held_six"] = ga_held;
    jo["top_held_lift"] = ga_lift;
    if (o.timings) {
      jo["approach_ms_per_candidate"] = ams;
      jo["quasistatic_ms_per_candidate"] = qms;
      jo["mujoco_ms_per_candidate"] = mms;
    }
    std::snprintf(line, sizeof line,
                  "%-9s %4zu %5d %5.1f%% %4d %4.0f%%   %5.1f%% %4d %4.0f%%   | %7.0f %3.0f%% %3.0f %4.0f%% | %8.2f %8.2f %7.1f %4.0fx\n",
                  name.c_str(), g.size(), stable, pg, ga, pga, pgl, ga, pgal, sd[0], sd[1], sd[2], sd[3], ams, qms, mms,
                  qms > 0 ? mms / qms : 0.0);
    t << line;
  }
  std::size_t all_g = 0;
  for (const Row& r : rows) all_g += r.touched;
  const double n_obj = names.empty() ? 1.0 : static_cast<double>(names.size());
  std::snprintf(line, sizeof line,
                "mean                 %5.1f%%      %4.0f%%   %5.1f%%      %4.0f%%   |   seed:  24%%      92%%  | %8.2f %8.2f %7.1f %4.0fx\n",
                sum_g / n_obj, objects_with_ga ? sum_ga / objects_with_ga : 0.0, sum_gl / n_obj,
                objects_with_ga ? sum_gal / objects_with_ga : 0.0, all_g ? 1e3 * sum_ams / all_g : 0.0,
                all_g ? 1e3 * sum_qms / all_g : 0.0, all_g ? 1e3 * sum_mms / all_g : 0.0,
                sum_qms > 0 ? sum_mms / sum_qms : 0.0);
  t << line;
  std::snprintf(line, sizeof line, "counting the approach in the quasistatic time as well: %.0fx\n",
                sum_ams + sum_qms > 0 ? sum_mms / (sum_ams + sum_qms) : 0.0);
  t << line;
  t << "\nconfusion over all touched candidates (quasistatic outcome against MuJoCo):\n";
  t << "quasistatic          six: held  not held   lift: held  not held\n";
  int tp = 0, fp = 0, fn = 0, tn = 0, ltp = 0, lfp = 0, lfn = 0, ltn = 0;
  for (const auto& [label, c] : confusion) {
    std::snprintf(line, sizeof line, "%-20s %9d %9d %11d %9d\n", label.c_str(), c[0], c[1], c[2], c[3]);
    t << line;
    const bool st = label == "stable";
    (st ? tp : fn) += c[0];
    (st ? fp : tn) += c[1];
    (st ? ltp : lfn) += c[2];
    (st ? lfp : ltn) += c[3];
  }
  auto summary = [&](const char* what, const char* which, int a, int b, int c, int d) {
    std::snprintf(line, sizeof line,
                  "%s: of the %s, %d held and %d not (%.0f%%); of the others, %d held and %d not (%.0f%%)\n", what, which,
                  a, b, a + b ? 100.0 * a / (a + b) : 0.0, c, d, c + d ? 100.0 * c / (c + d) : 0.0);
    t << line;
  };
  summary("six", "stable", tp, fp, fn, tn);
  summary("lift", "stable", ltp, lfp, lfn, ltn);
  (void)sum_ga;

  // The same with the weight in the analysis: the final QP of every stable
  // grasp again with the object's weight along each rollout direction.
  t << "\nwith the weight in the quasistatic analysis (the final QP with the object's weight at its centre of mass\n"
       "along each direction, and twice and four times it; #GA: stable ones, ordered by directions balanced, then\n"
       "by the margins (the largest multiple still balanced, summed), then leftover wrench over the weight, then as\n"
       "above; lift: by the capacity along +z first, the largest multiple of the weight balanced, to 1%, at most\n"
       "1024):\n";
  t << "object    weight N  qs six  qs lift   #GA six  %GA six   #GA lift  %GA lift\n";
  double sum_l6 = 0, sum_ll = 0;
  int with_l6 = 0, with_ll = 0;
  std::array<int, 4> c6{}, cl{};  // label held & MuJoCo held, label & not, no label & held, neither
  for (const std::string& name : names) {
    std::vector<std::pair<Row*, Loaded>> g;
    for (auto& r : rows)
      if (r.object == name && r.touched) g.emplace_back(&r, loaded_verdict(r.q.closing, weights[name]));
    int qs6 = 0, qsl = 0;
    for (const auto& [r, l] : g) {
      const bool six = l.count == 6, lift = l.held[kLift];
      qs6 += six, qsl += lift;
      ++c6[(six ? 0 : 2) + (r->r.held ? 0 : 1)];
      ++cl[(lift ? 0 : 2) + (held_lift(r->r) ? 0 : 1)];
    }
    auto total = [](const Loaded& l) {
      double x = 0;
      for (double u : l.unbalance) x += u;
      return x;
    };
    auto by_six = [&](const std::pair<Row*, Loaded>& a, const std::pair<Row*, Loaded>& b) {
      if (a.second.count != b.second.count) return a.second.count > b.second.count;
      if (a.second.margins != b.second.margins) return a.second.margins > b.second.margins;
      if (total(a.second) != total(b.second)) return total(a.second) < total(b.second);
      return better(*a.first, *b.first);
    };
    auto by_lift = [&](const std::pair<Row*, Loaded>& a, const std::pair<Row*, Loaded>& b) {
      if (a.second.lift_capacity != b.second.lift_capacity) return a.second.lift_capacity > b.second.lift_capacity;
      if (a.second.unbalance[kLift] != b.second.unbalance[kLift]) return a.second.unbalance[kLift] < b.second.unbalance[kLift];
      if (a.second.margin[kLift] != b.second.margin[kLift]) return a.second.margin[kLift] > b.second.margin[kLift];
      return by_six(a, b);
    };
    auto pick = [&](auto order, bool Row::*flag, bool lift) {
      std::sort(g.begin(), g.end(), order);
      int n = 0, held = 0;
      for (auto& [r, l] : g) {
        if (n >= o.top || !sim::is_stable(r->q.closing.status)) break;
        r->*flag = true;
        ++n;
        held += lift ? held_lift(r->r) : r->r.held;
      }
      return std::make_pair(n, held);
    };
    const auto [n6, h6] = pick(by_six, &Row::top_loaded_six, false);
    const auto [nl, hl] = pick(by_lift, &Row::top_loaded_lift, true);
    const double p6 = n6 ? 100.0 * h6 / n6 : 0.0, pl = nl ? 100.0 * hl / nl : 0.0;
    if (n6) sum_l6 += p6, ++with_l6;
    if (nl) sum_ll += pl, ++with_ll;
    std::snprintf(line, sizeof line, "%-9s %8.3f %7d %8d %9d %7.0f%% %10d %8.0f%%\n", name.c_str(), weights[name], qs6, qsl,
                  n6, p6, nl, pl);
    nlohmann::ordered_json& jl = per_object[name]["loaded"];
    jl["weight"] = weights[name];
    jl["balanced_six"] = qs6;
    jl["balanced_lift"] = qsl;
    jl["top_six"] = n6;
    jl["top_six_held"] = h6;
    jl["top_lift"] = nl;
    jl["top_lift_held"] = hl;
    t << line;
  }
  std::snprintf(line, sizeof line, "mean                                         %7.0f%%            %8.0f%%\n",
                with_l6 ? sum_l6 / with_l6 : 0.0, with_ll ? sum_ll / with_ll : 0.0);
  t << line;
  summary("six", "stable grasps balancing the weight in all six", c6[0], c6[1], c6[2], c6[3]);
  summary("lift", "stable grasps balancing it along +z", cl[0], cl[1], cl[2], cl[3]);
  // The lift in MuJoCo against the margin along +z (the largest multiple of
  // the weight the stable grasp still balances): how much the margin tells.
  std::map<double, std::array<int, 2>> by_margin;  // margin -> lifted, not
  for (const Row& r : rows)
    if (r.touched && sim::is_stable(r.q.closing.status))
      ++by_margin[loaded_verdict(r.q.closing, weights[r.object]).margin[kLift]][held_lift(r.r) ? 0 : 1];
  t << "lift in MuJoCo of the stable grasps by their margin along +z:";
  nlohmann::ordered_json lift_by_margin = nlohmann::ordered_json::array();
  for (const auto& [margin, c] : by_margin) {
    lift_by_margin.push_back({{"margin", margin}, {"lifted", c[0]}, {"stable", c[0] + c[1]}});
    std::snprintf(line, sizeof line, "  x%g: %d of %d (%.0f%%)", margin, c[0], c[0] + c[1], 100.0 * c[0] / (c[0] + c[1]));
    t << line;
  }
  t << "\n";

  // CSV, one row per candidate.
  std::ostringstream csv;
  csv << "object,index,touched,quasistatic,final_unbalance,epsilon," << (o.timings ? "approach_seconds,quasistatic_seconds," : "") << "top,loaded_directions,"
         "loaded_lift_unbalance,loaded_lift_margin,lift_capacity,top_loaded_six,top_loaded_lift,mujoco,held,"
         "held_lift,directions_held,held_directions,contacts,contact_normal_force,release_displacement,max_displacement,"
         "max_drift_velocity,"
      << (o.timings ? "mujoco_seconds," : "") << "object_pose\n";
  for (const Row& r : rows) {
    double maxd = 0, maxv = 0;
    std::string dirs;
    for (const auto& d : r.r.directions)
      if (d.held) dirs += axis_label(d.direction);
    for (const auto& d : r.r.directions) {
      maxd = std::max(maxd, d.max_displacement);
      if (d.held) maxv = std::max(maxv, d.drift_velocity);
    }
    csv << r.object << "," << r.q.start.index << "," << (r.touched ? 1 : 0) << ","
        << (r.q.miss ? "miss" : sim::to_string(r.q.closing.status)) << "," << num(r.q.closing.final_unbalance) << ","
        << num(r.q.closing.epsilon) << "," << (o.timings ? num(r.approach_seconds) + "," + num(r.q.seconds) + "," : "") << (r.top ? 1 : 0) << ",";
    const Loaded l = loaded_verdict(r.q.closing, weights[r.object]);
    for (int k = 0; k < 6; ++k)
      if (l.held[static_cast<std::size_t>(k)]) csv << axis_label(gravity_direction(k));
    csv << "," << num(l.unbalance[kLift]) << "," << num(l.margin[kLift]) << "," << num(l.lift_capacity) << ","
        << (r.top_loaded_six ? 1 : 0) << "," << (r.top_loaded_lift ? 1 : 0) << ","
        << (r.touched ? r.r.outcome : "") << "," << (r.touched ? (r.r.held ? "1" : "0") : "") << ","
        << (r.touched ? (held_lift(r.r) ? "1" : "0") : "") << ","
        << (r.touched ? std::to_string(r.r.directions_held) : "") << "," << dirs << "," << (r.touched ? std::to_string(r.r.contacts) : "")
        << "," << (r.touched ? num(r.r.contact_normal_force) : "") << ","
        << (r.touched ? num(r.r.release_displacement) : "") << "," << (r.touched ? num(maxd) : "") << ","
        << (r.touched ? num(maxv) : "") << "," << (o.timings ? (r.touched ? num(r.r.seconds) : "") + "," : "") << "\""
        << pose_text(r.q.object_pose) << "\"\n";
  }
  if (!o.csv.empty()) plan.put(o.csv, csv.str());
  if (!o.json.empty()) {
    nlohmann::ordered_json j;
    j["design"] = m.name;
    j["candidates_per_object"] = o.count;
    j["density"] = o.density;
    j["top"] = o.top;
    for (const std::string& name : names) {
      j["objects"][name] = per_object[name];
      j["objects"][name]["convex_pieces"] = pieces[name];
      j["objects"][name]["weight"] = weights[name];
      if (o.timings) {
        j["objects"][name]["approach_seconds"] = ap_time[name];
        j["objects"][name]["quasistatic_seconds"] = qs_time[name];
        j["objects"][name]["mujoco_seconds"] = mj_time[name];
      }
    }
    j["lift_by_margin"] = lift_by_margin;
    if (o.timings) j["table"] = t.str();  // the text holds the times
    plan.put(o.json, io::shortest_json_numbers(j.dump(2)) + "\n");
  }
  plan.publish();
  if (!o.quiet) {
    std::cout << t.str();
    for (const std::string& name : names)
      std::cout << name << ": quasistatic " << num(qs_time[name]) << " s, MuJoCo " << num(mj_time[name]) << " s wall ("
                << o.threads << " thread(s)), " << pieces[name] << " convex pieces\n";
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
