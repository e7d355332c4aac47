#include "lib/render/render_run.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "lib/io/input_error.hpp"
#include "lib/model/link_shapes.hpp"
#include "lib/pool/pool.hpp"
#include "lib/render/picture_analysis.hpp"
#include "lib/render/plan_csv.hpp"
#include "lib/render/pool_scene.hpp"
#include "lib/render/simulate_json.hpp"
#include "lib/render/svg_grasp.hpp"
#include "lib/render/svg_legend.hpp"
#include "lib/render/svg_sheet.hpp"
#include "lib/render/trace_csv.hpp"

namespace eigenhand::render {
namespace {

// What one source gives: the scene, a title for a sheet, legend lines.
struct Drawn {
  Scene scene;
  std::string title;
  std::vector<std::string> extra;
};

void add_object(Drawn& d, SceneGrasp& g, const std::optional<geometry::Mesh>& object) {
  if (!object) return;
  d.scene.objects.push_back(scene_mesh("object", *object));
  g.object = 0;
}

Drawn from_simulate_json(const model::HandModel& m, const std::vector<geometry::Mesh>& links, const RenderRequest& r,
                         analysis::EquilibriumSettings eq, RenderOutcome& out) {
  SimulatedContactDefaults defaults;
  defaults.friction = r.friction;
  const SimulatedGrasp sg = read_simulate_json(r.simulate_json, m, defaults);
  if (out.object_file.empty()) out.object_file = sg.object_mesh;
  std::optional<geometry::Mesh> object;
  if (!out.object_file.empty()) object = sim::load_object_mesh(out.object_file, r.object);
  Drawn d;
  d.scene.links = scene_links(m, links);
  // As simulate's final QP: the tendons at the design's actuator force, unless the request says otherwise.
  if (!eq.tendon_force && !m.actuators.empty()) eq.tendon_force = m.actuators[0].force;
  SceneGrasp g = analysed_scene_grasp(m, sg.grasp, 8, eq);
  g.object_pose = sg.object_pose;
  add_object(d, g, object);
  g.numbers.emplace_back("closing_epsilon", sg.epsilon.value_or(std::nan("")));
  d.extra.push_back("closing outcome: " + sg.outcome);
  d.scene.grasps.push_back(std::move(g));
  d.scene.force_scale = choose_force_scale(d.scene);
  d.title = "simulate";
  return d;
}

Drawn from_plan_csv(const model::HandModel& m, const std::vector<geometry::Mesh>& links, const RenderRequest& r,
                    const std::optional<geometry::Mesh>& object) {
  const PlannedGrasp pg = read_plan_csv(r.plan_csv, m, r.row);
  Drawn d;
  d.scene.links = scene_links(m, links);
  GraspFindings f;
  f.status = pg.status;
  f.epsilon = pg.epsilon;
  SceneGrasp g = scene_grasp(m, pg.grasp, 8, blocks::GraspBlocks{}, f);
  g.object_pose = pg.object_pose;
  if (pg.quality) g.numbers.emplace_back("quality", *pg.quality);
  add_object(d, g, object);
  d.extra.push_back("planned (no contact points recorded)");
  d.scene.grasps.push_back(std::move(g));
  d.title = "plan";
  return d;
}

Drawn from_pool(const model::HandModel& m, const std::vector<geometry::Mesh>& links, const RenderRequest& r,
                const analysis::EquilibriumSettings& eq, const std::optional<geometry::Mesh>& object, bool sheet,
                RenderOutcome& out) {
  pool::PoolLoadOptions load;
  load.check_geometry = r.check_geometry;
  const pool::Pool p = pool::load_pool(r.pool, m, load);
  out.warnings = p.warnings;
  if (p.grasps.empty()) throw io::InputError(r.pool, 0, "grasps: the pool has none to draw");
  PoolSceneSettings s;
  s.equilibrium = eq;
  s.object = object ? &*object : nullptr;
  s.object_name = "object";
  s.threads = r.threads;
  std::vector<std::size_t> which;
  if (sheet)
    for (std::size_t k = 0; k < p.grasps.size(); ++k) which.push_back(k);
  else
    which.push_back(r.grasp.empty() ? 0 : grasp_index(p, r.grasp));
  Drawn d;
  d.scene = pool_scene(m, links, p, which, s);
  d.title = std::filesystem::path(r.pool).filename().string();
  return d;
}

// The closing of a trace: frames, then the final grasp, captioned.
void closing_pictures(const model::HandModel& m, const RenderRequest& r, Drawn& d, RenderOutcome& out) {
  const auto rows = thin_trace(read_trace_csv(r.trace, m), static_cast<std::size_t>(r.frames));
  const std::vector<SceneGrasp> frames = closing_frames(m, d.scene.grasps[0], rows);
  for (std::size_t k = 0; k + 1 < frames.size(); ++k) d.scene.grasps[0].trace.push_back({rows[k].actuation, frames[k].link_poses});
  std::vector<std::string> captions;
  for (std::size_t k = 0; k + 1 < frames.size(); ++k)
    captions.push_back("closing: s = " + legend_number(d.scene.grasps[0].trace[k].t));
  captions.push_back("closing: final grasp");
  for (auto& c : captions)
    for (const auto& e : d.extra) c += "; " + e;
  const auto pictures = frames_svg(d.scene, frames, captions);
  for (std::size_t k = 0; k < pictures.size(); ++k) {
    out.frame_files.push_back(render_frame_name(r.output, k));
    out.svgs.emplace_back(out.frame_files.back(), pictures[k]);
  }
  out.svgs.emplace_back(r.output, pictures.back());
}

SheetStyle sheet_style(const RenderRequest& r) {
  SheetStyle st;
  st.columns = r.columns;
  for (const View v : kAllViews)
    if (r.view == (v == View::iso ? "iso" : to_string(v))) st.view = v;
  return st;
}

}  // namespace

std::string render_stem(const std::string& svg_path) { return svg_path.substr(0, svg_path.size() - 4); }

std::string render_frame_name(const std::string& svg_path, std::size_t k) {
  std::string n = std::to_string(k);
  if (n.size() < 4) n.insert(0, 4 - n.size(), '0');
  return render_stem(svg_path) + "-" + n + ".svg";
}

RenderOutcome run_render(const model::HandModel& m, const RenderRequest& r) {
  const int sources = !r.pool.empty() + !r.simulate_json.empty() + !r.plan_csv.empty() + r.rest;
  if (sources != 1) throw std::invalid_argument("render: give exactly one source (a pool, a simulate JSON, a plan CSV or the rest posture)");
  const bool sheet = !r.pool.empty() && r.grasp.empty() && r.trace.empty();
  const std::vector<geometry::Mesh> links = model::load_link_meshes(m);
  analysis::EquilibriumSettings eq;
  if (r.tendon_force) eq.tendon_force = *r.tendon_force;

  RenderOutcome out;
  out.object_file = r.object_file;
  std::optional<geometry::Mesh> object;
  if (!out.object_file.empty() && r.simulate_json.empty()) object = sim::load_object_mesh(out.object_file, r.object);
  Drawn d;
  if (!r.simulate_json.empty()) {
    d = from_simulate_json(m, links, r, eq, out);
  } else if (!r.plan_csv.empty()) {
    d = from_plan_csv(m, links, r, object);
  } else if (r.rest) {
    d.scene.links = scene_links(m, links);
    d.scene.grasps.push_back(rest_scene_grasp(m));
    d.title = m.name;
  } else {
    d = from_pool(m, links, r, eq, object, sheet, out);
  }

  if (sheet) {
    out.svgs.emplace_back(r.output, contact_sheet_svg(d.scene, d.title, sheet_style(r)));
  } else if (!r.trace.empty()) {
    closing_pictures(m, r, d, out);
  } else {
    PictureStyle st;
    out.svgs.emplace_back(r.output, frames_svg(d.scene, d.scene.grasps, {d.extra.empty() ? "" : d.extra[0]}, st).front());
  }
  out.scene = std::move(d.scene);
  return out;
}

}  // namespace eigenhand::render
