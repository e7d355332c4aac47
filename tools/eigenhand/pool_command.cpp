// eigenhand pool build-planar: a grasp pool from planar objects, by closing
// the fingers of a planar hand on each placement (lib/pool/planar_builder),
// keeping the form-closed grasps (lib/analysis/form_closure).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>

#include "lib/analysis/form_closure.hpp"
#include "lib/grasp/grasp_blocks.hpp"
#include "lib/io/atomic_file.hpp"
#include "lib/io/number_format.hpp"
#include "lib/io/output_plan.hpp"
#include "lib/io/input_error.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/pool/planar_builder.hpp"
#include "lib/pool/pool_writer.hpp"
#include "lib/pool/transpose.hpp"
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

std::string describe(const pool::PlanarGrasp& g) {
  std::string s = g.pinch ? "fingertip pinch" : "envelope";
  s += g.palm ? ", palm contact" : ", no palm contact";
  s += ", " + std::to_string(g.grasp.contacts.size()) + " contacts";
  return s;
}

std::string residual_text(double r) {
  if (r < 1e-12) return "< 1e-12";  // rounding noise: not worth printing digits that vary by platform
  return io::format_significant(r, 3);
}

int run_build_planar(const BuildPlanarOptions& o) {
  const model::HandModel m = load_hand(o.design, {}, o.package_path);
  io::OutputPlan plan("pool build-planar");
  plan_design_inputs(plan, o.design, m);
  plan.input("--objects", o.objects);
  plan.file("--output", o.output);
  const pool::PlanarObjects objects = pool::load_planar_objects(o.objects);
  const std::vector<pool::PlanarGrasp> built = pool::build_planar_grasps(m, objects);
  const pool::TransposeMap tmap = o.transpose ? pool::transpose_map(m) : pool::TransposeMap{};

  const model::ResolvedActuation act = model::resolve_actuation(m, m.parameter_values());
  grasp::GraspBlocks blocks;
  pool::Pool out;
  out.file = o.output;
  out.design = m.name;
  out.friction_edges = o.friction_edges;
  pool::PoolWriteOptions wo;
  std::ostringstream rejected, open;
  int n_rejected = 0, n_open = 0, n_pinch = 0, n_envelope = 0, n_palm = 0;
  for (const pool::PlanarGrasp& g : built) {
    const std::string where = objects.file + ":" + std::to_string(g.line) + ": " + g.grasp.id;
    if (!g.closed) {
      ++n_rejected;
      rejected << "  " << where << ": " << g.reason << "\n";
      continue;
    }
    grasp::build_grasp_blocks(m, act, g.grasp, o.friction_edges, blocks);
    double residual = 0;
    const bool closed = analysis::equilibrium_feasible(m, blocks, &residual);
    if (!closed) {
      ++n_open;
      open << "  " << where << ": " << describe(g) << "; least ||W G y|| with sum(nu) = 1 is " << residual_text(residual) << "\n";
      if (!o.keep_all) continue;
    }
    (g.pinch ? n_pinch : n_envelope) += 1;
    n_palm += g.palm;
    out.grasps.push_back(g.grasp);
    wo.grasp_comments.push_back(g.grasp.id + ": " + describe(g) + "; " + (closed ? "form-closed" : "NOT form-closed") +
                                " (residual " + residual_text(residual) + "); placement " + objects.file + ":" +
                                std::to_string(g.line));
  }
  const std::size_t n_kept = out.grasps.size();
  int n_transposed_open = 0;
  if (o.transpose) {
    std::set<std::string> ids;
    for (const auto& g : out.grasps) ids.insert(g.id);
    for (std::size_t i = 0; i < n_kept; ++i) {
      pool::Grasp t = pool::transpose_grasp(tmap, out.grasps[i]);
      if (!ids.insert(t.id).second)
        throw io::InputError(objects.file, out.grasps[i].line, "the transpose of '" + out.grasps[i].id + "' would reuse the id '" + t.id + "'");
      grasp::build_grasp_blocks(m, act, t, o.friction_edges, blocks);
      double residual = 0;
      if (!analysis::equilibrium_feasible(m, blocks, &residual)) ++n_transposed_open;
      wo.grasp_comments.push_back(t.id + ": transpose of " + out.grasps[i].id + " (residual " + residual_text(residual) + ")");
      out.grasps.push_back(std::move(t));
    }
  }

  std::ostringstream report;
  report << "pool build-planar: " << built.size() << " placements of " << objects.objects.size() << " objects in " << objects.file
         << "\n";
  report << "closings rejected (dropped): " << n_rejected << "\n" << rejected.str();
  report << "not form-closed (" << (o.keep_all ? "kept, --keep-all" : "dropped") << "): " << n_open << "\n" << open.str();
  report << "kept: " << n_kept << " grasps (" << n_pinch << " fingertip pinches, " << n_envelope << " envelopes; " << n_palm
         << " with palm contact)\n";
  if (o.transpose)
    report << "transposes added: " << n_kept << " (" << n_transposed_open << " of them not form-closed), " << out.grasps.size()
           << " grasps in all\n";

  if (out.grasps.empty()) {
    std::cerr << report.str();
    throw io::InputError(objects.file, 0, "no grasp left to write; nothing written");
  }

  wo.header = "GENERATED FILE, do not edit by hand: made by\n"
              "    eigenhand pool build-planar --design " + o.design + " --objects " + o.objects + " -o " + o.output +
              (o.transpose ? " --transpose" : "") + (o.keep_all ? " --keep-all" : "") + "\n" +
              "from the planar objects in " + o.objects + " (deterministic: the same input gives the same bytes).\n" +
              "Each grasp closes the fingers link by link on one placement (lib/pool/planar_builder.hpp);\n" +
              "positions and normals are in the frame of the contact's link, object_origin is the object's\n" +
              "centre in the base frame. " + std::to_string(n_kept) + " grasps" +
              (o.keep_all ? "" : ", all form-closed (lib/analysis/form_closure.hpp)") +
              (o.transpose ? ", plus their transposes" : "") + ".";
  const std::string text = pool::render_pool(out, m, wo);
  // The file must read back as it was meant (anything else is our bug): checked on a temporary copy beside it.
  const std::string check = io::write_temporary(io::resolve_output_path(o.output), text);
  try {
    pool::PoolLoadOptions load;
    load.check_geometry = !o.no_geometry_check;
    const pool::Pool back = pool::load_pool(check, m, load);
    if (back.grasps.size() != out.grasps.size()) throw std::runtime_error("grasp count differs");
  } catch (const std::exception& e) {
    io::remove_temporary(check);
    throw std::runtime_error(std::string("the pool would not read back (nothing written): ") + e.what());
  }
  io::remove_temporary(check);
  plan.put(o.output, text);
  plan.publish();
  if (!o.quiet) std::cout << report.str() << "wrote " << o.output << " (" << out.grasps.size() << " grasps)\n";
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
