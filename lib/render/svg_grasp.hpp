// A picture of one grasp: the front, side, top and isometric views (2 x 2,
// svg_view.hpp) at one scale, and the legend (svg_legend.hpp) on the right.
// The view box holds every drawn element (text measured conservatively,
// svg_canvas.hpp) plus margins. Equal inputs give equal bytes.
//
// Each view is a group <g class="view" data-view="NAME" transform="translate(X Y)">
// whose elements place a base-frame point p at (s u, -s v) (svg_painter.hpp),
// s = the picture's pixels per metre, also written on the <svg> element as
// data-pixels-per-metre.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lib/render/scene.hpp"
#include "lib/render/svg_painter.hpp"

namespace eigenhand::render {

struct PictureStyle {
  double panel_px = 300;                    // the largest geometry extent over the views, px (sets the scale)
  std::optional<double> pixels_per_metre;   // instead of panel_px
  int decimals = 2;                         // digits after the point of every coordinate
  double margin = 16, padding = 12, font_size = 13;
  PaintStyle paint;
};

// The scale panel_px gives for these grasps: panel_px over the largest
// extent, over every view and grasp, of the links and objects.
double picture_scale(const Scene& scene, const std::vector<const SceneGrasp*>& grasps, const PictureStyle& style);

// The picture of scene.grasps[index].
std::string grasp_svg(const Scene& scene, std::size_t index, const PictureStyle& style = {});

// Frames of one grasp (its trace, say) in one layout: the same scale, panel
// sizes and view box for all, so that they animate without jumps; `captions`
// (one per frame, may be empty) go in the legend.
std::vector<std::string> frames_svg(const Scene& scene, const std::vector<SceneGrasp>& frames,
                                    const std::vector<std::string>& captions, const PictureStyle& style = {});

}  // namespace eigenhand::render
