#include "lib/render/svg_painter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace eigenhand::render {
namespace {

struct Triangle {
  Eigen::Vector2d p[3];
  double depth;
  std::string colour;
};

std::string shade(const std::string& hex, double intensity) {
  unsigned r = 0, g = 0, b = 0;
  std::sscanf(hex.c_str(), "#%02x%02x%02x", &r, &g, &b);
  const auto c = [&](unsigned v) { return static_cast<unsigned>(std::lround(std::clamp(v * intensity, 0.0, 255.0))); };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c(r), c(g), c(b));
  return buf;
}

// Six times the signed volume the faces enclose: positive for a closed mesh wound counter-clockwise seen
// from outside, whose faces turned away from the viewer are hidden by those facing it.
double signed_volume6(const SceneMesh& m) {
  double v = 0.0;
  for (Eigen::Index f = 0; f < m.faces.rows(); ++f) {
    const Eigen::Vector3d a = m.vertices.row(m.faces(f, 0)).transpose(), b = m.vertices.row(m.faces(f, 1)).transpose(),
                          c = m.vertices.row(m.faces(f, 2)).transpose();
    v += a.dot(b.cross(c));
  }
  return v;
}

void collect(std::vector<Triangle>& out, const SceneMesh& mesh, const Eigen::Isometry3d& pose, const Eigen::Matrix3d& R,
             double s, const std::string& colour, const PaintStyle& style) {
  const Eigen::Vector3d light = style.light.normalized();
  // Back faces are left out of outward-wound meshes only: a mesh of another winding, or an open one, shows both sides.
  const bool cull = signed_volume6(mesh) > 0;
  std::vector<Eigen::Vector3d> view(static_cast<std::size_t>(mesh.vertices.rows()));
  for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i)
    view[static_cast<std::size_t>(i)] = R * (pose * Eigen::Vector3d(mesh.vertices.row(i).transpose()));
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f) {
    const Eigen::Vector3d& a = view[static_cast<std::size_t>(mesh.faces(f, 0))];
    const Eigen::Vector3d& b = view[static_cast<std::size_t>(mesh.faces(f, 1))];
    const Eigen::Vector3d& c = view[static_cast<std::size_t>(mesh.faces(f, 2))];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double area_px = 0.5 * std::abs(n.z()) * s * s;
    if (!(area_px > 1e-4) || !(n.norm() > 0)) continue;  // seen edge on: covers nothing
    if (cull && n.z() < 0) continue;
    Triangle t;
    t.p[0] = Eigen::Vector2d(s * a.x(), -s * a.y());
    t.p[1] = Eigen::Vector2d(s * b.x(), -s * b.y());
    t.p[2] = Eigen::Vector2d(s * c.x(), -s * c.y());
    t.depth = (a.z() + b.z() + c.z()) / 3.0;
    t.colour = shade(colour, style.ambient + (1.0 - style.ambient) * std::abs(n.normalized().dot(light)));
    out.push_back(std::move(t));
  }
}

// Convex hull of 2-D points (Andrew's monotone chain), counter-clockwise.
std::vector<Eigen::Vector2d> hull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  const auto cross = [](const auto& o, const auto& a, const auto& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

Eigen::Vector2d direction(const Eigen::Matrix3d& R, const Eigen::Vector3d& d) {
  const Eigen::Vector3d v = R * d;
  return Eigen::Vector2d(v.x(), -v.y());
}

}  // namespace

Eigen::Vector2d to_canvas(const Eigen::Matrix3d& R, const Eigen::Vector3d& p, double pixels_per_metre) {
  const Eigen::Vector3d v = R * p;
  return Eigen::Vector2d(pixels_per_metre * v.x(), -pixels_per_metre * v.y());
}

std::string status_colour(const std::string& status) {
  if (status == "stable") return "#2e7d32";
  if (status == "unbalanced" || status == "closing_unbalanced" || status == "low_epsilon") return "#ef6c00";
  if (status == "slip" || status == "closing_slip") return "#c62828";
  if (status == "solver_failure") return "#6a1b9a";
  return "#7a7a7a";
}

Box2 geometry_extent(const Scene& scene, const SceneGrasp& g, View view) {
  const Eigen::Matrix3d R = view_rotation(view);
  Box2 b;
  const auto add = [&](const SceneMesh& m, const Eigen::Isometry3d& T) {
    for (Eigen::Index i = 0; i < m.vertices.rows(); ++i) b.add(to_canvas(R, T * Eigen::Vector3d(m.vertices.row(i).transpose()), 1.0));
  };
  for (std::size_t l = 0; l < scene.links.size() && l < g.link_poses.size(); ++l) add(scene.links[l], g.link_poses[l]);
  if (g.object >= 0 && static_cast<std::size_t>(g.object) < scene.objects.size())
    add(scene.objects[static_cast<std::size_t>(g.object)], g.object_pose);
  return b;
}

void paint_grasp(SvgCanvas& canvas, const Scene& scene, const SceneGrasp& g, View view, double s, const PaintStyle& style) {
  const Eigen::Matrix3d R = view_rotation(view);
  std::vector<Triangle> tris;
  for (std::size_t l = 0; l < scene.links.size() && l < g.link_poses.size(); ++l)
    collect(tris, scene.links[l], g.link_poses[l], R, s, l == 0 ? style.palm_colour : style.link_colour, style);
  if (g.object >= 0 && static_cast<std::size_t>(g.object) < scene.objects.size())
    collect(tris, scene.objects[static_cast<std::size_t>(g.object)], g.object_pose, R, s, style.object_colour, style);
  std::stable_sort(tris.begin(), tris.end(), [](const Triangle& a, const Triangle& b) { return a.depth < b.depth; });
  // Each triangle is outlined in its own colour (the group's stroke width), which hides the seams between them.
  SvgCanvas faces(canvas.decimals());
  for (const Triangle& t : tris) faces.polygon(t.p, 3, t.colour, 1.0, t.colour, 0.0);
  Box2 covered = faces.bounds();
  if (!covered.empty()) covered.add(covered.lo, 0.4), covered.add(covered.hi, 0.4);  // half the stroke
  canvas.raw("<g stroke-width=\"0.8\" stroke-linejoin=\"round\">\n" + faces.body() + "</g>\n", covered);
  if (!style.contacts) return;

  const double L = style.normal_px;
  for (const SceneContact& c : g.contacts) {
    const Eigen::Vector2d p = to_canvas(R, c.point, s);
    std::vector<Eigen::Vector2d> fan{p};
    for (const auto& e : c.cone) fan.push_back(p + L * direction(R, e));
    const auto h = hull(fan);
    if (h.size() >= 3) canvas.polygon(h.data(), static_cast<int>(h.size()), style.cone_colour, style.cone_opacity);
    for (std::size_t k = 1; k < fan.size(); ++k) canvas.line(p, fan[k], style.cone_colour, 0.6 * style.line_px, 0.9);
    canvas.line(p, p + L * direction(R, c.normal), style.normal_colour, style.line_px);
  }
  for (const SceneContact& c : g.contacts) {
    if (!c.force || !c.force->allFinite()) continue;
    const Eigen::Vector2d p = to_canvas(R, c.point, s);
    canvas.arrow(p, p + s * scene.force_scale * direction(R, *c.force), style.force_colour, 1.3 * style.line_px, style.head_px);
  }
  for (const SceneContact& c : g.contacts)
    canvas.circle(to_canvas(R, c.point, s), style.point_px, style.point_colour, "#ffffff", 0.8);
  if (g.status == "unbalanced" && g.wrench && g.wrench->force.allFinite()) {
    const Eigen::Vector2d o = to_canvas(R, g.object_pose.translation(), s);
    canvas.arrow(o, o + s * scene.force_scale * direction(R, g.wrench->force), style.wrench_colour, 1.6 * style.line_px,
                 style.head_px);
    canvas.circle(o, style.point_px, style.wrench_colour);
  }
}

}  // namespace eigenhand::render
