// The legend beside a grasp picture: the grasp's id and status, its numbers
// at 4 significant digits with their units, the force scale with a bar of a
// round force drawn to it, and the colour key.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "lib/render/scene.hpp"
#include "lib/render/svg_canvas.hpp"
#include "lib/render/svg_painter.hpp"

namespace eigenhand::render {

// "epsilon" -> ("epsilon", ""); "unbalanced_N" -> ("unbalanced", "N"); "joint_residual_Nm" -> ("joint residual", "N m").
std::pair<std::string, std::string> number_label(const std::string& key);
// %.4g, or "none" for a non-finite value.
std::string legend_number(double v);

// A force that a bar of 40 to 100 px shows at `force_scale` m/N and `pixels_per_metre`: 1, 2 or 5 times a power of ten, N.
double bar_force(double force_scale, double pixels_per_metre);

// Draws the legend with its top-left corner at `at`; `extra` lines come after the numbers.
void draw_legend(SvgCanvas& canvas, const Eigen::Vector2d& at, const Scene& scene, const SceneGrasp& g,
                 double pixels_per_metre, const PaintStyle& style, double font_size,
                 const std::vector<std::string>& extra = {});

}  // namespace eigenhand::render
