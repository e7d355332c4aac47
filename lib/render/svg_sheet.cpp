#include "lib/render/svg_sheet.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "lib/render/svg_legend.hpp"

namespace eigenhand::render {

std::string contact_sheet_svg(const Scene& scene, const std::string& title, const SheetStyle& style) {
  const std::size_t n = scene.grasps.size();
  const int columns = style.columns > 0 ? style.columns
                                        : std::clamp(static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))), 1, 10);
  const int rows = static_cast<int>((n + static_cast<std::size_t>(columns) - 1) / static_cast<std::size_t>(columns));
  const double font = style.font_size, inner = 6.0;

  // One scale for every cell: the cell's drawing area over the largest extent of any grasp.
  double extent = 0.0;
  for (const auto& g : scene.grasps) {
    const Box2 b = geometry_extent(scene, g, style.view);
    extent = std::max({extent, b.width(), b.height()});
  }
  // Contact overlays reach beyond the geometry by about a normal's length; leave room for it.
  const double drawing = std::max(10.0, style.cell_px - 2 * style.paint.normal_px);
  const double s = extent > 0 ? drawing / extent : 1000.0;

  SvgCanvas c(style.decimals);
  // Header: title, then the count of each status (in the order of first appearance).
  std::vector<std::string> order;
  std::map<std::string, int> counts;
  for (const auto& g : scene.grasps)
    if (counts[g.status]++ == 0) order.push_back(g.status);
  Eigen::Vector2d p(style.margin, style.margin + 1.3 * font);
  c.text(p, title + ": " + std::to_string(n) + (n == 1 ? " grasp" : " grasps"), 1.3 * font, "black", false, true);
  p.y() += 1.8 * font;
  for (const auto& st : order) {
    const std::string label = st + " " + std::to_string(counts[st]);
    c.rect(p + Eigen::Vector2d(0, -0.8 * font), 0.9 * font, 0.9 * font, "#ffffff", status_colour(st), 2.0);
    c.text(p + Eigen::Vector2d(1.4 * font, 0), label, font, status_colour(st), false, true);
    p.x() += 1.4 * font + text_width(label, font) * 1.1 + 1.5 * font;
  }
  p.x() = style.margin;
  p.y() += 1.2 * font;
  c.text(p, "view: " + std::string(to_string(style.view)) + "; forces " + legend_number(scene.force_scale) + " m per N", font,
         "#4a4a4a");
  const double top = p.y() + 1.2 * font;

  const double label_h = 2 * 1.35 * font + inner;
  const double cell_w = style.cell_px + 2 * inner, cell_h = style.cell_px + 2 * inner + label_h;
  for (std::size_t k = 0; k < n; ++k) {
    const SceneGrasp& g = scene.grasps[k];
    const int col = static_cast<int>(k % static_cast<std::size_t>(columns)), row = static_cast<int>(k / static_cast<std::size_t>(columns));
    const Eigen::Vector2d corner(style.margin + col * (cell_w + style.gap), top + row * (cell_h + style.gap));
    SvgCanvas cell(style.decimals);
    paint_grasp(cell, scene, g, style.view, s, style.paint);
    const Box2 b = geometry_extent(scene, g, style.view);
    // Centre the geometry (not the overlays) in the drawing area.
    const Eigen::Vector2d mid = b.empty() ? Eigen::Vector2d::Zero() : Eigen::Vector2d(s * 0.5 * (b.lo + b.hi));
    const Eigen::Vector2d shift = corner + Eigen::Vector2d(cell_w / 2, inner + style.cell_px / 2) - mid;
    const std::string colour = status_colour(g.status);
    c.rect(corner, cell_w, cell_h, "#fbfbfb", colour, 2.5);
    // Overlays that reach past the cell are clipped to it, so that cells never overlap.
    const std::string clip = "clip-" + std::to_string(k);
    std::string group = "<clipPath id=\"" + clip + "\"><rect x=\"" + c.num(corner.x()) + "\" y=\"" + c.num(corner.y()) +
                        "\" width=\"" + c.num(cell_w) + "\" height=\"" + c.num(cell_h - label_h) + "\"/></clipPath>\n";
    group += "<g class=\"cell\" data-id=\"" + xml_escape(g.id) + "\" data-status=\"" + xml_escape(g.status) +
             "\" clip-path=\"url(#" + clip + ")\"><g transform=\"translate(" + c.num(shift.x()) + " " + c.num(shift.y()) +
             ")\">\n" + cell.body() + "</g></g>\n";
    c.raw(group, Box2{});
    // Labels: the id (shrunk to fit the cell), then status and epsilon.
    const double id_font = std::min(font, 0.92 * cell_w / std::max(1.0, text_width(g.id, 1.0)));
    c.text(corner + Eigen::Vector2d(cell_w / 2, cell_h - label_h + 1.2 * font), g.id, id_font, "black", true, true);
    std::string line2 = g.status;
    for (const auto& [key, value] : g.numbers)
      if (key == "epsilon") line2 += ", eps " + legend_number(value);
    const double l2_font = std::min(font * 0.95, 0.92 * cell_w / std::max(1.0, text_width(line2, 1.0)));
    c.text(corner + Eigen::Vector2d(cell_w / 2, cell_h - label_h + 2.45 * font), line2, l2_font, colour, true);
  }
  Box2 all = c.bounds();
  all.add(Eigen::Vector2d(style.margin + columns * cell_w + (columns - 1) * style.gap, top + rows * cell_h + std::max(0, rows - 1) * style.gap));
  return svg_document(all.hi.x() + style.margin, all.hi.y() + style.margin, c.body(), "eigenhand contact sheet: " + title);
}

}  // namespace eigenhand::render
