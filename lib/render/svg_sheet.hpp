// A contact sheet of a pool: one cell per grasp in pool order, rows of
// `columns` cells, each an isometric picture (contacts, cones and forces as
// in svg_painter.hpp) at one scale for all, framed in its status' colour,
// with the grasp's id, status and epsilon under it; a header with the pool's
// name and the count of each status. Each cell is a group
// <g class="cell" data-id="ID" data-status="STATUS">.
#pragma once

#include <string>

#include "lib/render/scene.hpp"
#include "lib/render/svg_painter.hpp"

namespace eigenhand::render {

struct SheetStyle {
  int columns = 0;          // 0: ceil(sqrt(n)), at most 10
  double cell_px = 170;     // drawing area of a cell (square), px
  int decimals = 1;
  double margin = 16, gap = 10, font_size = 11;
  View view = View::iso;
  PaintStyle paint = [] {
    PaintStyle p;
    p.normal_px = 10, p.point_px = 1.8, p.line_px = 1.0, p.head_px = 4.5;
    return p;
  }();
};

std::string contact_sheet_svg(const Scene& scene, const std::string& title, const SheetStyle& style = {});

}  // namespace eigenhand::render
