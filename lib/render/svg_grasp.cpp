#include "lib/render/svg_grasp.hpp"

#include <algorithm>
#include <array>

#include "lib/render/svg_legend.hpp"

namespace eigenhand::render {
namespace {

std::string view_title(View v) {
  switch (v) {
    case View::front: return "front (x right, y up)";
    case View::side: return "side (-z right, y up)";
    case View::top: return "top (x right, -z up)";
    case View::iso: return "isometric (from +x+y+z)";
  }
  return "";
}

}  // namespace

double picture_scale(const Scene& scene, const std::vector<const SceneGrasp*>& grasps, const PictureStyle& style) {
  if (style.pixels_per_metre) return *style.pixels_per_metre;
  double extent = 0.0;
  for (const SceneGrasp* g : grasps)
    for (const View v : kAllViews) {
      const Box2 b = geometry_extent(scene, *g, v);
      extent = std::max({extent, b.width(), b.height()});
    }
  return extent > 0 ? style.panel_px / extent : 1000.0;
}

std::vector<std::string> frames_svg(const Scene& scene, const std::vector<SceneGrasp>& frames,
                                    const std::vector<std::string>& captions, const PictureStyle& style) {
  std::vector<const SceneGrasp*> all;
  for (const auto& f : frames) all.push_back(&f);
  const double s = picture_scale(scene, all, style);
  const double font = style.font_size, pad = style.padding;

  // Paint every frame's views first: the layout is the union of what they cover.
  std::vector<std::array<SvgCanvas, 4>> views(frames.size(),
                                              {SvgCanvas(style.decimals), SvgCanvas(style.decimals),
                                               SvgCanvas(style.decimals), SvgCanvas(style.decimals)});
  std::array<Box2, 4> covers;
  for (std::size_t f = 0; f < frames.size(); ++f)
    for (std::size_t v = 0; v < 4; ++v) {
      paint_grasp(views[f][v], scene, frames[f], kAllViews[v], s, style.paint);
      covers[v].add(views[f][v].bounds());
    }
  for (std::size_t v = 0; v < 4; ++v)
    if (covers[v].empty()) covers[v].add(Eigen::Vector2d::Zero());
  // Panels: the title line, then the drawing; columns and rows as wide and high as their largest panel.
  const double title_h = 1.6 * font;
  std::array<double, 2> col_w{0, 0}, row_h{0, 0};
  for (std::size_t v = 0; v < 4; ++v) {
    const double w = std::max(covers[v].width(), text_width(view_title(kAllViews[v]), font)) + 2 * pad;
    const double h = covers[v].height() + title_h + 2 * pad;
    col_w[v % 2] = std::max(col_w[v % 2], w);
    row_h[v / 2] = std::max(row_h[v / 2], h);
  }
  const double grid_w = col_w[0] + col_w[1], grid_h = row_h[0] + row_h[1];

  std::vector<std::string> out;
  std::vector<SvgCanvas> pictures;
  Box2 all_bounds;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    SvgCanvas c(style.decimals);
    for (std::size_t v = 0; v < 4; ++v) {
      const Eigen::Vector2d corner(style.margin + (v % 2 ? col_w[0] : 0.0), style.margin + (v / 2 ? row_h[0] : 0.0));
      c.rect(corner, (v % 2 ? col_w[1] : col_w[0]), (v / 2 ? row_h[1] : row_h[0]), "#fbfbfb", "#d0d0d0", 1.0);
      c.text(corner + Eigen::Vector2d(pad, pad + font), view_title(kAllViews[v]), font, "#4a4a4a");
      // The drawing centred in its panel below the title.
      const double cell_w = (v % 2 ? col_w[1] : col_w[0]), cell_h = (v / 2 ? row_h[1] : row_h[0]) - title_h;
      const Eigen::Vector2d centre = corner + Eigen::Vector2d(cell_w / 2, title_h + cell_h / 2);
      const Eigen::Vector2d shift = centre - 0.5 * (covers[v].lo + covers[v].hi);
      Box2 moved;
      moved.add(views[f][v].bounds().lo + shift);
      moved.add(views[f][v].bounds().hi + shift);
      c.raw("<g class=\"view\" data-view=\"" + std::string(to_string(kAllViews[v])) + "\" transform=\"translate(" +
                c.num(shift.x()) + " " + c.num(shift.y()) + ")\">\n" + views[f][v].body() + "</g>\n",
            views[f][v].bounds().empty() ? Box2{} : moved);
    }
    std::vector<std::string> extra;
    if (f < captions.size() && !captions[f].empty()) extra.push_back(captions[f]);
    draw_legend(c, Eigen::Vector2d(style.margin + grid_w + 2 * pad, style.margin + pad), scene, frames[f], s,
                style.paint, font, extra);
    all_bounds.add(c.bounds());
    pictures.push_back(std::move(c));
  }
  all_bounds.add(Eigen::Vector2d(style.margin + grid_w, style.margin + grid_h));
  const double W = std::max(0.0, all_bounds.hi.x()) + style.margin, H = std::max(0.0, all_bounds.hi.y()) + style.margin;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    std::string doc = svg_document(W, H, pictures[f].body(), "eigenhand grasp " + frames[f].id);
    // The scale, for readers of the file (tests, viewers).
    doc.insert(doc.find("<svg ") + 5, "data-pixels-per-metre=\"" + svg_number(s, 9) + "\" ");
    out.push_back(std::move(doc));
  }
  return out;
}

std::string grasp_svg(const Scene& scene, std::size_t index, const PictureStyle& style) {
  return frames_svg(scene, {scene.grasps.at(index)}, {}, style).front();
}

}  // namespace eigenhand::render
