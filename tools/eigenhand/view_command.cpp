// eigenhand view: one self-contained HTML page (lib/render/view_page) that shows grasps in 3-D:
// a pool's grasps judged as `analyze` judges them, a closing of `simulate`, or a scene file.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "lib/model/link_shapes.hpp"
#include "lib/io/input_error.hpp"
#include "lib/io/output_plan.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/render/closing_scene.hpp"
#include "lib/render/pool_scene.hpp"
#include "lib/render/scene_check.hpp"
#include "lib/render/scene_json.hpp"
#include "lib/render/simulate_json.hpp"
#include "lib/render/trace_csv.hpp"
#include "lib/render/view_page.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/closing_options.hpp"
#include "tools/eigenhand/commands.hpp"
#include "tools/eigenhand/option_checks.hpp"

namespace eigenhand::cli {
namespace {

struct ViewOptions {
  std::string design = data_path("designs/gripper2f");
  std::vector<std::string> package_path;
  std::string pool;                // --pool: its grasps, analysed
  std::vector<std::string> grasp;  // --grasp ID (repeatable): only these
  double tendon_force = -1;
  std::string backend = "active_set";
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool no_geometry_check = false;
  std::string simulate_json, trace, object;  // a closing: simulate's --json and --trace, the object mesh
  double friction = 0.5;                     // of the closing's contacts (simulate's default)
  std::string scene;  // --scene: a scene document written elsewhere
  std::string out, title;
  bool quiet = false;
};

std::string read_input(const std::string& path, const std::string& flag) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw io::InputError(path, 0, flag + ": cannot read the file (check the path)");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The indices of the grasps named by --grasp, in the order given; every grasp when none is.
std::vector<std::size_t> chosen_grasps(const pool::Pool& p, const std::vector<std::string>& ids) {
  std::vector<std::size_t> out;
  if (ids.empty())
    for (std::size_t i = 0; i < p.grasps.size(); ++i) out.push_back(i);
  for (const auto& id : ids) out.push_back(render::grasp_index(p, id));
  return out;
}

analysis::EquilibriumSettings equilibrium_settings(const ViewOptions& o) {
  analysis::EquilibriumSettings e;
  if (o.tendon_force >= 0) e.tendon_force = o.tendon_force;
  e.backend = o.backend == "ipopt" ? solvers::Backend::ipopt : solvers::Backend::active_set;
  return e;
}

// A pool's grasps as analyze judges them (same settings, same order), as a scene document.
std::string pool_scene_json(const ViewOptions& o, io::OutputPlan& plan) {
  const model::HandModel m = load_hand(o.design, {}, o.package_path);
  plan_design_inputs(plan, o.design, m);
  plan.input("--pool", o.pool);
  plan.file("-o", o.out);
  const pool::Pool p = load_command_pool(o.pool, m, o.no_geometry_check);
  const std::vector<std::size_t> chosen = chosen_grasps(p, o.grasp);
  render::PoolSceneSettings s;
  s.equilibrium = equilibrium_settings(o);
  s.threads = o.threads;
  return render::scene_json(render::pool_scene(m, model::load_link_meshes(m), p, chosen, s));
}

// The object mesh of a closing: --object, else the path simulate was given, as given (from the
// folder simulate ran in) or from the JSON's folder.
std::string closing_object(const ViewOptions& o, const render::SimulatedGrasp& c) {
  if (!o.object.empty()) return o.object;
  namespace fs = std::filesystem;
  const fs::path beside = fs::path(o.simulate_json).parent_path() / c.object_mesh;
  for (const fs::path& p : {fs::path(c.object_mesh), beside})
    if (std::error_code ec; fs::is_regular_file(p, ec)) return p.string();
  throw io::InputError(o.simulate_json, 0,
                       "object: " + c.object_mesh + " is not found, as given nor beside the file (give --object MESH)");
}

// A closing of simulate (its --json, and --trace when given), as a scene document.
std::string closing_scene_json(const ViewOptions& o, io::OutputPlan& plan) {
  const model::HandModel m = load_hand(o.design, {}, o.package_path);
  plan_design_inputs(plan, o.design, m);
  plan.input("--simulate-json", o.simulate_json);
  plan.input("--trace", o.trace);
  plan.file("-o", o.out);
  render::SimulatedContactDefaults d;
  d.friction = o.friction;
  const render::SimulatedGrasp c = render::read_simulate_json(o.simulate_json, m, d);
  const std::vector<render::TraceRow> trace = o.trace.empty() ? std::vector<render::TraceRow>{}
                                                              : render::read_trace_csv(o.trace, m);
  const std::string mesh = closing_object(o, c);
  plan.input("--object", mesh);
  // As simulate's final QP: the tendons at the design's actuator force, unless --tendon-force says otherwise.
  analysis::EquilibriumSettings e = equilibrium_settings(o);
  if (!e.tendon_force && !m.actuators.empty()) e.tendon_force = m.actuators[0].force;
  // Only drawn, never queried: an open mesh is shown as it is.
  return render::scene_json(render::closing_scene(m, model::load_link_meshes(m), load_object(mesh, true),
                                                  object_name(mesh), c, trace, e));
}

int run_view(const ViewOptions& o) {
  if (int(!o.scene.empty()) + int(!o.pool.empty()) + int(!o.simulate_json.empty()) != 1)
    throw std::invalid_argument("give one of --pool (with --design), --simulate-json (with --design) and --scene");
  if (o.pool.empty() && !o.grasp.empty()) throw std::invalid_argument("--grasp goes with --pool");
  if (o.simulate_json.empty() && (!o.trace.empty() || !o.object.empty()))
    throw std::invalid_argument("--trace and --object go with --simulate-json");
  io::OutputPlan plan("view");
  std::string scene, title = o.title;
  if (!o.scene.empty()) {
    plan.input("--scene", o.scene);
    plan.file("-o", o.out);
    scene = read_input(o.scene, "--scene");
    if (title.empty()) title = "eigenhand view: " + o.scene;
  } else if (!o.pool.empty()) {
    scene = pool_scene_json(o, plan);
    if (title.empty()) title = "eigenhand view: " + o.pool;
  } else {
    scene = closing_scene_json(o, plan);
    if (title.empty()) title = "eigenhand view: " + o.simulate_json;
  }
  // Also a scene built here is checked: the page must never open on one it cannot draw.
  render::check_scene(scene, !o.scene.empty() ? o.scene : "(scene of " + (o.pool.empty() ? o.simulate_json : o.pool) + ")");
  const auto assets = render::load_view_assets(data_path("tools/view"), render::find_three_dir(render::default_three_dirs()));
  plan.put(o.out, render::view_page(scene, title, assets));
  plan.publish();
  if (!o.quiet) std::cout << "wrote " << o.out << "\n";
  return kOk;
}

}  // namespace

Runner add_view_command(CLI::App& app) {
  auto o = std::make_shared<ViewOptions>();
  app.description(
      "Write one self-contained HTML page (three.js inlined, no network) that shows grasps in 3-D: the hand, the\n"
      "object, contacts, normals, friction cones and forces, a list of the grasps and their closing (docs/viewer.md).\n"
      "--pool: every grasp (or --grasp ID) solved as `analyze` solves it; --simulate-json (and --trace): a closing of\n"
      "`simulate`, its steps on a slider; --scene: an eigenhand-scene/1 file.\n"
      "Exit 0 on success, 2 on bad input, 1 when three.js (Debian's libjs-three) is missing.");
  app.add_option("--design", o->design, "design folder or YAML file")->capture_default_str();
  add_package_path_flag(app, o->package_path);
  app.add_option("--pool", o->pool, "grasp pool (eigenhand-pool/1): its grasps, analysed");
  app.add_option("--grasp", o->grasp, "only the grasp with this id (repeat for more), in the order given");
  app.add_option("--tendon-force", o->tendon_force,
                 "fix every tendon tension to F newtons, as analyze (default: free; for --simulate-json the design's "
                 "actuator force, as simulate's final QP)")
      ->check(finite_in(0, 1e4, "N"));
  app.add_option("--backend", o->backend, "QP solver: active_set (fast) or ipopt (reference)")
      ->check(CLI::IsMember({"active_set", "ipopt"}))
      ->capture_default_str();
  app.add_option("--threads", o->threads, "worker threads")->check(finite_in(1, 1024, ""))->capture_default_str();
  add_no_geometry_check_flag(app, o->no_geometry_check);
  app.add_option("--simulate-json", o->simulate_json, "a closing: the --json of eigenhand simulate (with its --design)");
  app.add_option("--trace", o->trace, "the closing's --trace CSV of eigenhand simulate: its steps, on a slider");
  app.add_option("--object", o->object, "the closing's object mesh (default: the one the JSON names)");
  app.add_option("--friction", o->friction, "friction coefficient of the closing's cones (simulate's --friction)")
      ->check(finite_in(0, 10, ""))
      ->capture_default_str();
  app.add_option("--scene", o->scene, "a scene document (eigenhand-scene/1 JSON) to show");
  app.add_option("-o,--output", o->out, "the HTML page to write")->required();
  app.add_option("--title", o->title, "the page's title (default: names the inputs)");
  app.add_flag("--quiet,-q", o->quiet, "print nothing");
  return [o] { return run_view(*o); };
}

}  // namespace eigenhand::cli
