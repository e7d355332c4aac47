// eigenhand render: pictures of grasps. One grasp in four views with its
// contacts, cones and forces; a contact sheet of a pool; the frames and an
// animation of a closing; the scene as JSON for viewers (lib/render).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "lib/model/link_shapes.hpp"
#include "lib/io/input_error.hpp"
#include "lib/io/output_plan.hpp"
#include "lib/pool/pool.hpp"
#include "lib/render/external_tools.hpp"
#include "lib/render/picture_analysis.hpp"
#include "lib/render/plan_csv.hpp"
#include "lib/render/pool_scene.hpp"
#include "lib/render/scene_json.hpp"
#include "lib/render/simulate_json.hpp"
#include "lib/render/svg_legend.hpp"
#include "lib/render/svg_grasp.hpp"
#include "lib/render/svg_sheet.hpp"
#include "lib/render/trace_csv.hpp"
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

std::string render_stem(const std::string& svg_path) { return svg_path.substr(0, svg_path.size() - 4); }

std::string render_frame_name(const std::string& svg_path, std::size_t k) {
  char n[16];
  std::snprintf(n, sizeof n, "-%04zu.svg", k);
  return render_stem(svg_path) + n;
}

int run_render(const RenderOptions& o) {
  if (o.output.size() < 5 || o.output.compare(o.output.size() - 4, 4, ".svg") != 0)
    throw std::invalid_argument("-o: '" + o.output + "' must end in .svg (PNG and GIF files are written beside it)");
  const int sources = !o.pool.empty() + !o.simulate_json.empty() + !o.plan_csv.empty() + o.rest;
  if (sources != 1) throw std::invalid_argument("give one of --pool, --simulate-json, --plan-csv or --rest");
  if (!o.grasp.empty() && o.pool.empty()) throw std::invalid_argument("--grasp needs --pool");
  const bool sheet = !o.pool.empty() && o.grasp.empty() && o.trace.empty();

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
  bool rsvg_needed = o.png;
  const bool animate = !o.trace.empty() && !o.no_animation;
  if (animate) rsvg_needed = true;
  const std::string convert = animate ? render::find_program("convert") : "";
  const std::string rsvg = rsvg_needed ? render::find_program("rsvg-convert") : "";
  if (o.png) plan.file("--png", render_stem(o.output) + ".png");

  const std::vector<geometry::Mesh> link_meshes = model::load_link_meshes(m);
  analysis::EquilibriumSettings eq;
  if (o.tendon_force >= 0) eq.tendon_force = o.tendon_force;

  render::Scene scene;
  std::string title;
  std::vector<std::string> extra;  // legend lines
  std::optional<geometry::Mesh> object;
  std::string object_file = o.object;
  if (!o.simulate_json.empty()) {
    render::SimulatedContactDefaults d;
    d.friction = o.friction;
    const render::SimulatedGrasp sg = render::read_simulate_json(o.simulate_json, m, d);
    if (object_file.empty()) object_file = sg.object_mesh;
    if (!object_file.empty()) plan.input("--object", object_file);
    if (!object_file.empty()) object = load_object(object_file, o.allow_open_mesh, o.units.metres());
    scene.links = render::scene_links(m, link_meshes);
    // As simulate's final QP: the tendons at the design's actuator force, unless --tendon-force says otherwise.
    if (!eq.tendon_force && !m.actuators.empty()) eq.tendon_force = m.actuators[0].force;
    render::SceneGrasp g = render::analysed_scene_grasp(m, sg.grasp, 8, eq);
    g.object_pose = sg.object_pose;
    if (object) {
      scene.objects.push_back(render::scene_mesh("object", *object));
      g.object = 0;
    }
    g.numbers.emplace_back("closing_epsilon", sg.epsilon.value_or(std::nan("")));
    extra.push_back("closing outcome: " + sg.outcome);
    scene.grasps.push_back(std::move(g));
    scene.force_scale = render::choose_force_scale(scene);
    title = "simulate";
  } else if (!o.plan_csv.empty()) {
    const render::PlannedGrasp pg = render::read_plan_csv(o.plan_csv, m, o.row);
    if (!object_file.empty()) object = load_object(object_file, o.allow_open_mesh, o.units.metres());
    scene.links = render::scene_links(m, link_meshes);
    render::GraspFindings f;
    f.status = pg.status;
    f.epsilon = pg.epsilon;
    render::SceneGrasp g = render::scene_grasp(m, pg.grasp, 8, blocks::GraspBlocks{}, f);
    g.object_pose = pg.object_pose;
    if (pg.quality) g.numbers.emplace_back("quality", *pg.quality);
    if (object) {
      scene.objects.push_back(render::scene_mesh("object", *object));
      g.object = 0;
    }
    extra.push_back("planned (no contact points recorded)");
    scene.grasps.push_back(std::move(g));
    title = "plan";
  } else if (o.rest) {
    scene.links = render::scene_links(m, link_meshes);
    scene.grasps.push_back(render::rest_scene_grasp(m));
    title = m.name;
  } else {
    pool::PoolLoadOptions load;
    load.check_geometry = !o.no_geometry_check;
    const pool::Pool p = pool::load_pool(o.pool, m, load);
    for (const auto& w : p.warnings) std::cerr << "warning: " << w << "\n";
    if (p.grasps.empty()) throw io::InputError(o.pool, 0, "grasps: the pool has none to draw");
    if (!object_file.empty()) object = load_object(object_file, o.allow_open_mesh, o.units.metres());
    render::PoolSceneSettings s;
    s.equilibrium = eq;
    s.object = object ? &*object : nullptr;
    s.object_name = "object";
    s.threads = o.threads;
    std::vector<std::size_t> which;
    if (sheet)
      for (std::size_t k = 0; k < p.grasps.size(); ++k) which.push_back(k);
    else
      which.push_back(o.grasp.empty() ? 0 : render::grasp_index(p, o.grasp));
    scene = render::pool_scene(m, link_meshes, p, which, s);
    title = std::filesystem::path(o.pool).filename().string();
  }

  // The closing, when a trace is given: frames, then the final grasp.
  std::vector<render::SceneGrasp> frames;
  if (!o.trace.empty()) {
    const auto rows = render::thin_trace(render::read_trace_csv(o.trace, m), static_cast<std::size_t>(o.frames));
    frames = render::closing_frames(m, scene.grasps[0], rows);
    for (std::size_t k = 0; k + 1 < frames.size(); ++k)
      scene.grasps[0].trace.push_back({rows[k].actuation, frames[k].link_poses});
  }

  std::vector<std::pair<std::string, std::string>> svgs;  // path, content
  if (sheet) {
    svgs.emplace_back(o.output, render::contact_sheet_svg(scene, title, [&] {
                        render::SheetStyle st;
                        st.columns = o.columns;
                        for (const render::View v : render::kAllViews)
                          if (o.view == (v == render::View::iso ? "iso" : render::to_string(v))) st.view = v;
                        return st;
                      }()));
  } else if (!frames.empty()) {
    std::vector<std::string> captions;
    for (std::size_t k = 0; k + 1 < frames.size(); ++k)
      captions.push_back("closing: s = " + render::legend_number(scene.grasps[0].trace[k].t));
    captions.push_back("closing: final grasp");
    for (auto& c : captions)
      for (const auto& e : extra) c += "; " + e;
    const auto pictures = render::frames_svg(scene, frames, captions);
    for (std::size_t k = 0; k < pictures.size(); ++k) {
      plan.file("frames", render_frame_name(o.output, k));
      svgs.emplace_back(render_frame_name(o.output, k), pictures[k]);
    }
    svgs.emplace_back(o.output, pictures.back());
  } else {
    render::PictureStyle st;
    svgs.emplace_back(o.output, render::frames_svg(scene, scene.grasps, {extra.empty() ? "" : extra[0]}, st).front());
  }
  for (const auto& [path, content] : svgs) plan.put(path, content);
  if (!o.scene_json.empty()) plan.put(o.scene_json, render::scene_json(scene));

  if (o.png) {
    if (rsvg.empty()) {
      std::cerr << "render: rsvg-convert not found on PATH: no PNG written (install librsvg2-bin)\n";
    } else {
      plan.put(render_stem(o.output) + ".png", render::svg_to_png(rsvg, svgs.back().second));
    }
  }
  if (animate) {
    if (rsvg.empty() || convert.empty()) {
      std::cerr << "render: " << (rsvg.empty() ? "rsvg-convert" : "convert (ImageMagick)")
                << " not found on PATH: frames written as SVG, no animation (install librsvg2-bin and imagemagick)\n";
    } else {
      std::vector<std::string> pngs;
      for (std::size_t k = 0; k + 1 < svgs.size(); ++k) pngs.push_back(render::svg_to_png(rsvg, svgs[k].second));
      plan.file("animation", render_stem(o.output) + ".gif");
      plan.put(render_stem(o.output) + ".gif", render::pngs_to_gif(convert, pngs, 8, 150));
    }
  }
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
      "  --trace T.csv (from `simulate --trace`) adds frames OUT-0000.svg ... and OUT.gif (needs rsvg-convert and\n"
      "  ImageMagick's convert; without them only the SVG frames are written, and a message says so).\n"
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
  app.add_flag("--png", o->png, "also write OUT.png through rsvg-convert (when it is installed)");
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
