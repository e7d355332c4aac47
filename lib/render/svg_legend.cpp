#include "lib/render/svg_legend.hpp"

#include <cmath>

#include "lib/io/number_format.hpp"

namespace eigenhand::render {

std::pair<std::string, std::string> number_label(const std::string& key) {
  static const std::pair<const char*, const char*> units[] = {{"_Nm", "N m"}, {"_N", "N"}, {"_m", "m"}, {"_rad", "rad"},
                                                              {"_s", "s"}};
  std::string name = key, unit;
  for (const auto& [suffix, u] : units) {
    const std::string sfx = suffix;
    if (name.size() > sfx.size() && name.compare(name.size() - sfx.size(), sfx.size(), sfx) == 0) {
      name.resize(name.size() - sfx.size());
      unit = u;
      break;
    }
  }
  for (char& c : name)
    if (c == '_') c = ' ';
  return {name, unit};
}

std::string legend_number(double v) { return std::isfinite(v) ? io::format_significant(v, 4) : "none"; }

double bar_force(double force_scale, double pixels_per_metre) {
  const double px_per_newton = force_scale * pixels_per_metre;
  if (!(px_per_newton > 0) || !std::isfinite(px_per_newton)) return 1.0;
  const double target = 100.0 / px_per_newton;  // the force of the longest bar
  const double decade = std::pow(10.0, std::floor(std::log10(target)));
  for (const double m : {5.0, 2.0, 1.0})
    if (m * decade * px_per_newton >= 40.0 && m * decade <= target * (1 + 1e-12)) return m * decade;
  return decade;
}

void draw_legend(SvgCanvas& c, const Eigen::Vector2d& at, const Scene& scene, const SceneGrasp& g, double s,
                 const PaintStyle& style, double font, const std::vector<std::string>& extra) {
  const double line = 1.45 * font;
  Eigen::Vector2d p = at + Eigen::Vector2d(0, font);
  c.text(p, "grasp " + g.id, 1.1 * font, "black", false, true);
  p.y() += line * 1.1;
  c.text(p, "status: " + g.status, font, status_colour(g.status), false, true);
  p.y() += line;
  bool has_epsilon = false;
  for (const auto& [key, value] : g.numbers) {
    const auto [name, unit] = number_label(key);
    has_epsilon = has_epsilon || key == "epsilon";
    c.text(p, name + ": " + legend_number(value) + (unit.empty() || !std::isfinite(value) ? "" : " " + unit), font);
    p.y() += line;
  }
  if (!has_epsilon) {
    c.text(p, "epsilon: not computed", font);
    p.y() += line;
  }
  for (const auto& e : extra) {
    c.text(p, e, font);
    p.y() += line;
  }
  // The force scale and a bar of a round force.
  p.y() += 0.4 * line;
  c.text(p, "forces: " + legend_number(scene.force_scale) + " m per N", font);
  p.y() += 0.8 * line;
  const double F = bar_force(scene.force_scale, s);
  const double len = F * scene.force_scale * s;
  c.arrow(p, p + Eigen::Vector2d(len, 0), style.force_colour, 1.3 * style.line_px, style.head_px);
  c.text(p + Eigen::Vector2d(len + 6, 0.35 * font), legend_number(F) + " N", font);
  p.y() += line;
  // Colour key.
  p.y() += 0.4 * line;
  const auto swatch = [&](const std::string& colour, const std::string& label, bool bar) {
    if (bar)
      c.line(p + Eigen::Vector2d(0, -0.35 * font), p + Eigen::Vector2d(1.6 * font, -0.35 * font), colour, 2.5);
    else
      c.rect(p + Eigen::Vector2d(0, -0.8 * font), 1.6 * font, 0.8 * font, colour, "#5a5a5a", 0.5);
    c.text(p + Eigen::Vector2d(2.1 * font, 0), label, font);
    p.y() += line;
  };
  swatch(style.palm_colour, "palm", false);
  swatch(style.link_colour, "links", false);
  if (g.object >= 0) swatch(style.object_colour, "object", false);
  if (!g.contacts.empty()) {
    swatch(style.cone_colour, "friction cone", false);
    swatch(style.normal_colour, "contact normal", true);
    swatch(style.force_colour, "contact force", true);
  }
  if (g.status == "unbalanced" && g.wrench) swatch(style.wrench_colour, "net force on object", true);
}

}  // namespace eigenhand::render
