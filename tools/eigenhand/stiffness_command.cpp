// eigenhand stiffness: grasp stiffness, compliance, controllable internal
// forces and manipulability of every stable grasp of a pool (lib/stiffness).
#include <iostream>
#include <memory>
#include <thread>

#include "lib/io/output_plan.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/stiffness/stiffness_report.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/commands.hpp"
#include "tools/eigenhand/option_checks.hpp"

namespace eigenhand::cli {
namespace {

struct StiffnessOptions {
  std::string design = data_path("designs/gripper2f");
  std::vector<std::string> package_path;
  std::string pool = data_path("pools/gripper2f-basics.yaml");
  std::string grasp;
  double contact_stiffness = 1000.0;  // N/m
  bool contact_model_stiffness = false;
  double tangential_ratio = 1.0;
  std::string tendon = "constant";
  double tendon_stiffness = -1;  // N/m
  double tendon_force = -1;      // N; default: the tensions are unknowns of the equilibrium QP
  bool no_geometric_terms = false;
  std::string json, csv;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool quiet = false;
  bool no_geometry_check = false;
};

int run_stiffness(const StiffnessOptions& o) {
  if (o.tendon == "locked" && o.tendon_stiffness <= 0)
    throw std::invalid_argument("--tendon locked needs --tendon-stiffness N/m (the tendon's stiffness, > 0)");
  if (o.tendon != "locked" && o.tendon_stiffness >= 0)
    throw std::invalid_argument("--tendon-stiffness applies to --tendon locked only");
  const model::HandModel m = load_hand(o.design, {}, o.package_path);
  io::OutputPlan plan("stiffness");
  plan_design_inputs(plan, o.design, m);
  plan.input("--pool", o.pool);
  plan.file("--json", o.json);
  plan.file("--csv", o.csv);
  pool::Pool p = load_command_pool(o.pool, m, o.no_geometry_check);
  if (!o.grasp.empty()) {
    std::vector<pool::Grasp> keep;
    for (const auto& g : p.grasps)
      if (g.id == o.grasp) keep.push_back(g);
    if (keep.empty()) throw io::InputError(o.pool, 0, "--grasp: no grasp with id '" + o.grasp + "' (give an id the pool has)");
    p.grasps = keep;
  }

  stiffness::PoolStiffnessSettings s;
  s.threads = o.threads;
  const double force = o.tendon_force;
  if (force >= 0) s.equilibrium.tendon_force = force;
  s.contact.source = o.contact_model_stiffness ? stiffness::ContactStiffnessSettings::Source::soft_model
                                               : stiffness::ContactStiffnessSettings::Source::given;
  s.contact.normal = o.contact_stiffness;
  s.contact.tangential_ratio = o.tangential_ratio;
  s.stiffness.tendon = o.tendon == "locked" ? stiffness::TendonModel::locked : stiffness::TendonModel::constant_force;
  s.stiffness.tendon_stiffness = o.tendon == "locked" ? o.tendon_stiffness : 0.0;
  s.stiffness.geometric_terms = !o.no_geometric_terms;
  const std::vector<stiffness::GraspStiffnessResult> r = stiffness::pool_stiffness(m, p, s);

  const stiffness::StiffnessReportContext ctx = stiffness::stiffness_report_context(
      m.name, m.design_file, o.pool, s.contact, s.stiffness,
      force >= 0 ? std::optional<double>(force) : std::optional<double>());
  const std::string json = o.json.empty() ? "" : stiffness::render_stiffness_json(ctx, p, r);
  const std::string csv = o.csv.empty() ? "" : stiffness::render_stiffness_csv(p, r);
  if (!o.json.empty()) plan.put(o.json, json);
  if (!o.csv.empty()) plan.put(o.csv, csv);
  plan.publish();
  if (!o.quiet) std::cout << stiffness::render_stiffness_table(ctx, p, r);
  for (const auto& e : r)
    if (e.equilibrium.status == analysis::GraspStatus::solver_failure) return kInternal;
  return kOk;
}

}  // namespace

Runner add_stiffness_command(CLI::App& app) {
  auto o = std::make_shared<StiffnessOptions>();
  app.description(
      "Grasp stiffness of every stable grasp of a pool (docs/stiffness.md), after Malvezzi & Prattichizzo (2014):\n"
      "K (6x6, object twist -> wrench about the grasp's object_origin, base frame, SI: N/m, N, N m/rad) from the\n"
      "contacts' springs, the joints' springs, the tendon (constant tension, or locked with a stiffness) and the\n"
      "geometric terms of the Jacobians' and grasp map's variation under the equilibrium's forces; its compliance,\n"
      "the internal forces and rigid-body motions the actuation controls, the manipulability ellipsoids, and the\n"
      "largest wrench along each axis before a contact slips (linear prediction). The equilibrium is the per-grasp\n"
      "QP's (thesis §6.3, as 'eigenhand analyze': tensions free unless --tendon-force fixes them); grasps it does\n"
      "not find stable are listed without K (there is no equilibrium to linearize about). Table: min eig = smallest eigenvalue of K in the metric (f, tau/rho) per\n"
      "(v, rho w), N/m (rho: the grasp's object_radius or the design's length_scale); slip in N and N m.\n"
      "Exit 0 on success, 2 on bad input (FILE:LINE: reason, nothing written), 1 if a solver failed.");
  app.add_option("--design", o->design, "design folder or YAML file")->capture_default_str();
  add_package_path_flag(app, o->package_path);
  app.add_option("--pool", o->pool, "grasp pool (eigenhand-pool/1)")->capture_default_str();
  app.add_option("--grasp", o->grasp, "only the grasp with this id");
  CLI::Option* given = app.add_option("--contact-stiffness", o->contact_stiffness, "normal stiffness of every contact, N/m")
                           ->check(finite_above(0, 1e9, "N/m"))
                           ->capture_default_str();
  app.add_flag("--contact-model-stiffness", o->contact_model_stiffness,
               "normal stiffness of each contact from its soft_model (Hertz or Winkler): dP/d(approach) at the\n"
               "equilibrium's normal force, N/m (every contact needs a soft_model)")
      ->excludes(given);
  app.add_option("--tangential-ratio", o->tangential_ratio, "tangential over normal contact stiffness (the torsional one is k_t e_z^2)")
      ->check(finite_in(0, 1e3, ""))
      ->capture_default_str();
  app.add_option("--tendon", o->tendon, "constant: the actuator holds the tension; locked: it holds its position and the tendon stretches")
      ->check(CLI::IsMember({"constant", "locked"}))
      ->capture_default_str();
  app.add_option("--tendon-stiffness", o->tendon_stiffness, "the tendon's stiffness with --tendon locked, N/m")
      ->check(finite_above(0, 1e9, "N/m"));
  app.add_option("--tendon-force", o->tendon_force, "fix every tendon tension of the equilibrium to F newtons (default: tensions are unknowns)")
      ->check(finite_in(0, 1e4, "N"));
  app.add_flag("--no-geometric-terms", o->no_geometric_terms, "leave out the Jacobians', grasp map's and tendon's variation under load");
  app.add_option("--json", o->json, "write K, eigenvalues, bases, compliance and ellipsoids as JSON to FILE");
  app.add_option("--csv", o->csv, "write one row per grasp as CSV to FILE");
  app.add_option("--threads", o->threads, "worker threads")->check(finite_in(1, 1024, ""))->capture_default_str();
  add_no_geometry_check_flag(app, o->no_geometry_check);
  app.add_flag("--quiet,-q", o->quiet, "no table");
  return [o] { return run_stiffness(*o); };
}

}  // namespace eigenhand::cli
