// eigenhand pool build-planar: a grasp pool from planar objects, by closing
// the fingers of a planar hand on each placement (lib/pool/planar_builder),
// keeping the form-closed grasps (lib/analysis/form_closure).
#include <iostream>
#include <memory>

#include "lib/analysis/planar_pool_build.hpp"
#include "lib/io/output_plan.hpp"
#include "lib/model/design_loader.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/commands.hpp"

namespace eigenhand::cli {
namespace {

struct BuildPlanarOptions {
  std::string design = data_path("designs/gripper2f");
  std::vector<std::string> package_path;  // --package-path
  std::string objects, output;
  bool transpose = false, keep_all = false, quiet = false, no_geometry_check = false;
  int friction_edges = 8;
};

int run_build_planar(const BuildPlanarOptions& o) {
  const model::HandModel m = load_hand(o.design, {}, o.package_path);
  io::OutputPlan plan("pool build-planar");
  plan_design_inputs(plan, o.design, m);
  plan.input("--objects", o.objects);
  plan.file("--output", o.output);
  analysis::BuildPlanarRequest r;
  r.objects_file = o.objects;
  r.output = o.output;
  r.design_arg = o.design;
  r.transpose = o.transpose;
  r.keep_all = o.keep_all;
  r.check_geometry = !o.no_geometry_check;
  r.friction_edges = o.friction_edges;
  r.refused = [](const std::string& report) { std::cerr << report; };
  const analysis::BuildPlanarOutcome out = analysis::run_build_planar(m, r);
  plan.put(o.output, out.text);
  plan.publish();
  if (!o.quiet) std::cout << out.report << "wrote " << o.output << " (" << out.pool.grasps.size() << " grasps)\n";
  return kOk;
}

}  // namespace

Runner add_pool_command(CLI::App& app) {
  app.description("Grasp pools (format eigenhand-pool/1). Run 'eigenhand pool build-planar --help'.");
  app.require_subcommand(1, 1);
  auto o = std::make_shared<BuildPlanarOptions>();
  CLI::App* build = app.add_subcommand(
      "build-planar", "Build a pool by closing a planar hand's fingers on planar objects; keeps the form-closed grasps");
  build->footer(
      "Build a grasp pool for a planar hand (such as designs/gripper2f) from planar objects.\n"
      "For every placement of every object in the objects file (format eigenhand-objects/1, see\n"
      "lib/pool/planar_objects.hpp and pools/README.md) the fingers close link by link, the way an\n"
      "underactuated finger wraps: the proximal joint turns first carrying the whole finger; a link that\n"
      "touches the object stops its joint and those proximal to it, the joints beyond keep closing until\n"
      "their links touch too or reach their limit; a fingertip touch stops the finger. Touches are found by\n"
      "root finding on exact 2-D geometry (the outlines of the links' and the palm's URDF collision geometry in\n"
      "the plane z = 0, docs/conventions.md); contacts sit\n"
      "on the links' inner faces (two at the ends of a flush flat edge) and on the palm's top face where the\n"
      "object rests on it. A closing that touches with a link's tip or corner, misses with a finger, or makes\n"
      "the fingers collide is dropped, and so is every grasp that is not form-closed (no null object wrench\n"
      "with unit total normal force inside the friction cones); the report says which and why.\n"
      "The pool is written atomically. Exit 0 on success, 2 on bad input (FILE:LINE: reason, nothing\n"
      "written), 1 on an internal failure.");
  build->add_option("--design", o->design, "design folder or YAML file")->capture_default_str();
  add_package_path_flag(*build, o->package_path);
  build->add_option("--objects", o->objects, "planar objects file (eigenhand-objects/1)")->required();
  build->add_option("-o,--output", o->output, "pool file to write (eigenhand-pool/1)")->required();
  build->add_flag("--transpose", o->transpose,
                  "also add each kept grasp's transpose (hand turned 180 degrees about the wrist roll axis, id suffix -T)");
  build->add_flag("--keep-all", o->keep_all, "keep grasps that are not form-closed too (failed closings are always dropped)");
  build->add_option("--friction-edges", o->friction_edges, "friction edges k of the pool (and of the form-closure test)")
      ->check(CLI::Range(3, 64))
      ->capture_default_str();
  add_no_geometry_check_flag(*build, o->no_geometry_check);
  build->add_flag("--quiet,-q", o->quiet, "no report on stdout");
  return [o, build]() -> int {
    if (build->parsed()) return run_build_planar(*o);
    return kBadInput;
  };
}

}  // namespace eigenhand::cli
