// eigenhand render: pictures of grasps. One grasp in four views with its
// contacts, cones and forces; a contact sheet of a pool; the frames and an
// animation of a closing; the scene as JSON for viewers (lib/render).
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "lib/io/output_plan.hpp"
#include "lib/render/external_tools.hpp"
#include "lib/render/png_maker.hpp"
#include "lib/render/render_run.hpp"
#include "lib/render/scene_json.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/closing_options.hpp"
#include "tools/eigenhand/commands.hpp"
#include "tools/eigenhand/option_checks.hpp"

namespace eigenhand::cli {
namespace {

struct RenderOptions {
  std::string design = data_path("designs/gripper2f");
  std::vector<std::string> package_path;
  std::string pool, grasp, simulate_json, plan_csv, trace, object, output, scene_json;
  int row = 0;
  ObjectUnits units;
  bool rest = false, png = false, no_animation = false, no_geometry_check = false, allow_open_mesh = false;
  double tendon_force = -1, friction = 0.5;
  int columns = 0, frames = 40;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string view = "iso";
};

int run_render(const RenderOptions& o) {
  if (o.output.size() < 5 || o.output.compare(o.output.size() - 4, 4, ".svg") != 0)
    throw std::invalid_argument("-o: '" + o.output + "' must end in .svg (PNG and GIF files are written beside it)");
  const int sources = !o.pool.empty() + !o.simulate_json.empty() + !o.plan_csv.empty() + o.rest;
  if (sources != 1) throw std::invalid_argument("give one of --pool, --simulate-json, --plan-csv or --rest");
  if (!o.grasp.empty() && o.pool.empty()) throw std::invalid_argument("--grasp needs --pool");

  const model::HandModel m = load_hand(o.design, {}, o.package_path);
  io::OutputPlan plan("render");
  plan_design_inputs(plan, o.design, m);
  plan.input("--pool", o.pool);
  plan.input("--simulate-json", o.simulate_json);
  plan.input("--plan-csv", o.plan_csv);
  plan.input("--trace", o.trace);
  plan.input("--object", o.object);
  plan.file("-o", o.output);
  plan.file("--scene-json", o.scene_json);
  const bool animate = !o.trace.empty() && !o.no_animation;
  const std::string convert = animate ? render::find_program("convert") : "";
  const std::string stem = render::render_stem(o.output);
  if (o.png) plan.file("--png", stem + ".png");

  render::RenderRequest r;
  r.pool = o.pool, r.grasp = o.grasp, r.simulate_json = o.simulate_json, r.plan_csv = o.plan_csv;
  r.row = o.row, r.rest = o.rest, r.trace = o.trace, r.frames = o.frames;
  r.object_file = o.object;
  r.object = object_mesh_options(o.allow_open_mesh, o.units.metres());
  r.check_geometry = !o.no_geometry_check;
  if (o.tendon_force >= 0) r.tendon_force = o.tendon_force;
  r.friction = o.friction, r.columns = o.columns, r.view = o.view, r.threads = o.threads, r.output = o.output;
  const render::RenderOutcome out = render::run_render(m, r);
  for (const auto& w : out.warnings) std::cerr << "warning: " << w << "\n";
  if (!out.object_file.empty()) plan.input("--object", out.object_file);
  for (const auto& f : out.frame_files) plan.file("frames", f);
  for (const auto& [path, content] : out.svgs) plan.put(path, content);
  if (!o.scene_json.empty()) plan.put(o.scene_json, render::scene_json(out.scene));

  // PNG drawn in the process; rsvg-convert only for what the built-in rasterizer does not cover (contact sheets).
  render::PngMaker pictures(o.threads);
  if (o.png) {
    const std::optional<std::string> png = pictures.png(out.svgs.back().second);
    if (png) plan.put(stem + ".png", *png);
    else std::cerr << "render: rsvg-convert not found on PATH: no PNG written (install librsvg2-bin)\n";
  }
  if (animate) {
    std::vector<std::string> pngs;
    for (std::size_t k = 0; k + 1 < out.svgs.size() && !convert.empty(); ++k) {
      std::optional<std::string> png = pictures.png(out.svgs[k].second);
      if (!png) break;
      pngs.push_back(std::move(*png));
    }
    if (convert.empty() || pngs.size() + 1 < out.svgs.size()) {
      std::cerr << "render: " << (convert.empty() ? "convert (ImageMagick)" : "rsvg-convert")
                << " not found on PATH: frames written as SVG, no animation (install imagemagick and librsvg2-bin)\n";
    } else {
      plan.file("animation", stem + ".gif");
      plan.put(stem + ".gif", render::pngs_to_gif(convert, pngs, 8, 150));
    }
  }
  if (const std::string note = pictures.take_note(); !note.empty()) std::cerr << "render: " << note << "\n";
  plan.publish();
  return kOk;
}

}  // namespace

Runner add_render_command(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  app.description(
      "Pictures of grasps as SVG: front, side, top and isometric views of the hand (its URDF collision shapes) and\n"
      "the object, with contact points, normals, friction cones and contact forces to a stated scale, and a legend\n"
      "(id, status, epsilon, unbalanced wrench). Forces and status come from the per-grasp equilibrium (thesis §6.3),\n"
      "epsilon from the grasp wrench space (§2.1.3).\n"
      "  --pool P --grasp ID -o G.svg     one grasp (--grasp omitted with --trace: the pool's first)\n"
      "  --pool P -o SHEET.svg            a contact sheet: every grasp, framed in its status' colour\n"
      "  --simulate-json F -o G.svg       the outcome of `simulate --json` (its object mesh unless --object)\n"
      "  --plan-csv F --row K -o G.svg    a grasp `plan --csv` found (posture and object; no contact points)\n"
      "  --rest -o HAND.svg               the hand at rest (every joint at 0)\n"
      "  --trace T.csv (from `simulate --trace`) adds frames OUT-0000.svg ... and OUT.gif (needs ImageMagick's\n"
      "  convert; without it only the SVG frames are written, and a message says so).\n"
      "The same input gives the same bytes. Exit 0 on success, 2 on bad input.");
  app.add_option("--design", o->design, "design folder or YAML file")->capture_default_str();
  add_package_path_flag(app, o->package_path);
  app.add_option("--pool", o->pool, "grasp pool (eigenhand-pool/1)");
  app.add_option("--grasp", o->grasp, "id of the pool's grasp to draw (default: a contact sheet of them all)");
  app.add_option("--simulate-json", o->simulate_json, "draw the outcome `eigenhand simulate --json` wrote");
  app.add_option("--plan-csv", o->plan_csv, "draw a row of the CSV `eigenhand plan --csv` wrote (posture and object pose)");
  app.add_option("--row", o->row, "the --plan-csv row to draw, 0 = the first")->check(finite_in(0, 1e7, ""))->capture_default_str();
  app.add_flag("--rest", o->rest, "draw the hand at rest, with no grasp");
  app.add_option("--object", o->object, "object mesh to draw, at each grasp's object_origin (pools name none)");
  add_object_units_flags(app, o->units);
  add_allow_open_mesh_flag(app, o->allow_open_mesh);
  app.add_option("--trace", o->trace, "posture trace CSV of a closing (`simulate --trace`): frames and an animation");
  app.add_option("--frames", o->frames, "at most this many frames of the trace (evenly spaced, first and last kept)")
      ->check(finite_in(2, 1000, ""))->capture_default_str();
  app.add_flag("--no-animation", o->no_animation, "with --trace: the SVG frames only, no GIF");
  app.add_option("-o,--output", o->output, "the SVG to write (PNG, frames and GIF go beside it)")->required();
  app.add_option("--scene-json", o->scene_json, "also write the scene as JSON (eigenhand-scene/1, docs/rendering.md)");
  app.add_flag("--png", o->png, "also write OUT.png (drawn in the process; a contact sheet through rsvg-convert, when it is installed)");
  app.add_option("--tendon-force", o->tendon_force,
                 "fix every tendon tension to F newtons (default: tensions are unknowns; for --simulate-json the design's "
                 "actuator force, as simulate's final QP)")
      ->check(finite_in(0, 1e4, "N"));
  app.add_option("--friction", o->friction, "friction of the contacts of a --simulate-json outcome (it records none)")
      ->check(finite_in(0, 10, ""))->capture_default_str();
  app.add_option("--columns", o->columns, "cells per row of a contact sheet (default: about the square root of the count)")
      ->check(finite_in(1, 100, ""));
  app.add_option("--view", o->view, "the view of a contact sheet's cells")
      ->check(CLI::IsMember({"front", "side", "top", "iso"}))
      ->capture_default_str();
  app.add_option("--threads", o->threads, "worker threads for a contact sheet's analyses")->check(finite_in(1, 1024, ""))->capture_default_str();
  add_no_geometry_check_flag(app, o->no_geometry_check);
  return [o] { return run_render(*o); };
}

}  // namespace eigenhand::cli
