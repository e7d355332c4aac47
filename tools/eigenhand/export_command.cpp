// eigenhand export mjcf: a design (shipped or optimized, with --set
// overrides) and optionally an object at a pose, or at the start of a
// candidate's closing, as a MuJoCo model (lib/validate/mjcf_export.hpp).
#include <filesystem>
#include <iostream>
#include <memory>

#include "lib/model/link_shapes.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/io/output_plan.hpp"
#include "lib/validate/mjcf_export.hpp"
#include "lib/validate/placement.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/option_checks.hpp"
#include "tools/eigenhand/closing_options.hpp"
#include "tools/eigenhand/commands.hpp"

namespace eigenhand::cli {
namespace {
namespace fs = std::filesystem;

struct ExportOptions {
  ClosingOptions common;
  std::string object, output;
  std::vector<double> position, rpy, gravity;
  int candidate = -1, count = 400;
  double density = 500.0;
  bool inline_meshes = false, quiet = false;
};

int run_export(const ExportOptions& o) {
  if (o.output.empty()) throw std::invalid_argument("give -o OUT.xml");
  if (o.candidate >= 0 && (!o.position.empty() || !o.rpy.empty()))
    throw std::invalid_argument("give --candidate or --position/--rpy, not both");
  if (o.object.empty() && (o.candidate >= 0 || !o.position.empty() || !o.rpy.empty()))
    throw std::invalid_argument("--position, --rpy and --candidate need --object");
  const model::HandModel m = load_hand(o.common.design, parse_overrides(o.common.set), o.common.package_path);
  io::OutputPlan plan("export mjcf");
  plan_design_inputs(plan, o.common.design, m);
  plan.input("--object", o.object);
  plan.file("--output", o.output);
  const std::vector<double> values = m.parameter_values();
  validate::MjcfSettings ms;
  validate::apply_closing_contacts(o.common.closing, ms);
  if (!o.gravity.empty()) ms.gravity = Eigen::Vector3d(o.gravity[0], o.gravity[1], o.gravity[2]);
  if (!o.inline_meshes) ms.mesh_file_prefix = fs::path(o.output).stem().string() + ".meshes/";
  std::string why;
  if (!ms.IsValid(&why)) throw std::invalid_argument(why);

  std::unique_ptr<validate::MjcfObject> object;
  std::string note;
  if (!o.object.empty()) {
    object = std::make_unique<validate::MjcfObject>();
    object->mesh = load_object(o.object, o.common.allow_open_mesh, o.common.units.metres());
    object->density = o.density;
    if (o.candidate >= 0) {
      const sim::HandGeometry hand = sim::make_hand_geometry(m, model::load_link_meshes(m));
      const geometry::CollisionMesh cm(object->mesh);
      sim::CandidateSettings s;
      s.count = o.count;
      s.closing = o.common.closing;
      if (!s.IsValid(&why)) throw std::invalid_argument(why);
      const sim::CandidateResult r = validate::quasistatic_candidate(m, values, hand, cm, s, o.candidate);
      object->pose = r.object_pose;
      note = "candidate " + std::to_string(o.candidate) + " of " + std::to_string(o.count) + ": quasistatic outcome " +
             (r.miss ? std::string("miss") : std::string(sim::to_string(r.closing.status)));
    } else {
      object->pose = validate::pose_from_xyz_rpy(o.position, o.rpy);
    }
  }
  const validate::MjcfExport e = validate::export_mjcf(m, values, object.get(), ms);
  validate::stage_mjcf(plan, e, o.output, ms.mesh_file_prefix);
  plan.publish();
  if (!o.quiet) {
    std::cout << "wrote " << o.output;
    if (!e.files.empty()) std::cout << " and " << e.files.size() << " mesh file(s) in " << ms.mesh_file_prefix;
    std::cout << "\n";
    std::cout << "design " << m.name << ": " << m.links.size() << " bodies, " << m.dofs() << " joints, "
              << m.tendons.size() << " tendon(s); contacts " << e.contact_model << ", friction " << num(ms.friction);
    if (e.contact_model == "soft") std::cout << ", torsion " << num(ms.torsion) << " m";
    std::cout << "\n";
    if (e.has_object) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%d convex piece(s) (hull excess %.1f%% of its volume), mass %.4g kg at %g kg/m^3",
                    e.object_pieces, 100 * e.object_excess, e.object_mass, o.density);
      std::cout << "object " << o.object << ": " << buf << ", pose " << pose_text(object->pose) << "\n";
    }
    if (!note.empty()) std::cout << note << "\n";
  }
  return kOk;
}

}  // namespace

Runner add_export_command(CLI::App& app) {
  app.require_subcommand(1, 1);
  CLI::App* mj = app.add_subcommand("mjcf", "A design (and an object) as a MuJoCo model (MJCF, MuJoCo 2.2)");
  auto o = std::make_shared<ExportOptions>();
  mj->description(
      "A design as a MuJoCo model: bodies and hinge/slide joints from its URDF, joint stiffness and rest angles\n"
      "(stiffness, springref), limits, collision boxes/cylinders/spheres (or convex pieces of link meshes), each\n"
      "tendon as a fixed tendon over its pulleys (coef = radius) and/or a spatial tendon through sites at its\n"
      "routing points, one motor per tendon (gear = its ratio; all motors of an actuator take its tension),\n"
      "contacts with the closing's friction (soft: condim 4, torsion e_z; elliptic cones), and optionally the\n"
      "object (--object) as a free body in convex pieces, with mass and inertia from its mesh at --density.\n"
      "Place it with --position/--rpy (hand base frame) or at the start of candidate K's closing (--candidate K\n"
      "-n N, as `eigenhand candidates` numbers them). Meshes go to OUT.meshes/ next to OUT.xml (OBJ), or inline\n"
      "with --inline-meshes. Gravity is off unless --gravity. Every file is written atomically.");
  add_closing_flags(*mj, o->common);
  mj->add_option("--object", o->object, "object mesh (OBJ, OFF, STL, PLY; metres unless --mesh-units/--mesh-scale)");
  mj->add_option("--position", o->position, "object position in the hand's base frame, x y z (m)")->check(finite_in(-10, 10, "m"))->expected(3);
  mj->add_option("--rpy", o->rpy, "object orientation, roll pitch yaw (rad, about fixed x, y, z)")->check(finite_in(-10, 10, "rad"))->expected(3);
  mj->add_option("--candidate", o->candidate, "place the object where candidate K (0-based) starts closing")->check(finite_in(0, 99999, ""));
  mj->add_option("-n,--count", o->count, "number of candidate starts --candidate refers to")->check(finite_in(1, 100000, ""))->capture_default_str();
  mj->add_option("--density", o->density, "object density, kg/m^3")->check(finite_above(0, 1e5, "kg/m^3"))->capture_default_str();
  mj->add_option("--gravity", o->gravity, "gravity in the hand's base frame, x y z (m/s^2; default off)")->check(finite_in(-1e3, 1e3, "m/s^2"))->expected(3);
  mj->add_flag("--inline-meshes", o->inline_meshes, "write mesh vertices into the MJCF (one self-contained file)");
  mj->add_option("-o,--output", o->output, "MJCF file to write")->required();
  mj->add_flag("--quiet,-q", o->quiet, "no summary");
  return [o, mj]() -> int {
    if (mj->parsed()) return run_export(*o);
    return kBadInput;
  };
}

}  // namespace eigenhand::cli
