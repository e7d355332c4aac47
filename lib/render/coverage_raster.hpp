// An RGBA picture that regions are painted into with exact area
// anti-aliasing: each pixel gets the fraction of its square the region
// covers (the signed area its boundary sweeps, accumulated along the row),
// then the colour is composited over what is there ("source over",
// premultiplied, in the picture's own sRGB values as cairo does).
//
// A region is a set of closed contours in pixel coordinates (y down) under
// the non-zero rule; contours of one orientation add up and the coverage is
// clamped at 1, so that a stroke given as overlapping pieces (segments, round
// joins) paints each pixel once, and a contour of the other orientation cuts
// a hole (a ring, the inside of a glyph's "o").
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace eigenhand::render {

using Contour = std::vector<Eigen::Vector2d>;

struct Colour {
  double r = 0, g = 0, b = 0, a = 1;  // each 0..1, not premultiplied
};

class CoveragePicture {
 public:
  // Fully transparent; its rows are those from `first_row` on of a picture `width` wide (a band of it: regions are
  // given in the whole picture's coordinates and painted where they meet the band).
  CoveragePicture(int width, int height, int first_row = 0);
  int width() const { return width_; }
  int height() const { return height_; }

  // Paints `colour` where the contours cover (non-zero rule, coverage clamped at 1).
  void fill(const std::vector<Contour>& contours, const Colour& colour);

  // Row-major 8-bit RGBA, not premultiplied (as PNG stores it).
  std::vector<std::uint8_t> rgba() const;

 private:
  void add_edge(Eigen::Vector2d a, Eigen::Vector2d b, int w, int h);

  int width_, height_, first_row_;
  std::vector<float> pixels_;  // premultiplied RGBA, 0..1
  std::vector<float> cells_;   // the accumulation buffer of one fill, (w + 2) x h of its box
  int cells_stride_ = 0;
};

// The contour of a circle, enough sides that it is within `tolerance` px of the circle;
// counter-clockwise on screen when `reverse`, else clockwise.
Contour circle_contour(const Eigen::Vector2d& centre, double radius, double tolerance, bool reverse = false);
// Twice the signed area (positive: clockwise on screen, y down).
double signed_area2(const Contour& c);

}  // namespace eigenhand::render
