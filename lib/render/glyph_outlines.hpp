// Text as contours for the coverage rasterizer: the glyph outlines of one
// TrueType face (FreeType, unhinted, in font units, read once per glyph and
// kept), flattened at the size they are drawn, laid out along the baseline by
// their advances (no kerning: the pictures use a monospace face). Unhinted, as
// librsvg draws text, so that the same text lands on the same pixels.
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "lib/render/coverage_raster.hpp"

namespace eigenhand::render {

class GlyphOutlines {
 public:
  // Throws std::runtime_error naming the file if FreeType cannot open it.
  explicit GlyphOutlines(const std::string& font_file);
  ~GlyphOutlines();
  GlyphOutlines(const GlyphOutlines&) = delete;
  GlyphOutlines& operator=(const GlyphOutlines&) = delete;

  // Whether the face has a glyph for the code point (else it would draw its "missing" box).
  bool has_glyph(char32_t code) const;
  // The advance of UTF-8 `text` at `size` px per em.
  double advance(const std::string& text, double size);
  // The contours of `text` at `size` px per em, its baseline starting at the origin along +x (y down),
  // mapped by `to_pixels`; curves flattened to within `tolerance` px.
  std::vector<Contour> contours(const std::string& text, double size, const Eigen::Affine2d& to_pixels, double tolerance);

 private:
  // One glyph in font units, y up: each contour as a list of segments (a line has a control point equal to its
  // start; conics are TrueType's quadratics, cubics are split into two points of control).
  struct Segment {
    int kind;  // 1 line, 2 quadratic, 3 cubic
    Eigen::Vector2d c1, c2, to;
  };
  struct Glyph {
    std::vector<std::pair<Eigen::Vector2d, std::vector<Segment>>> contours;  // start, segments
    double advance = 0;  // font units
  };
  const Glyph& glyph(char32_t code);

  struct Face;
  std::unique_ptr<Face> face_;
  std::map<char32_t, Glyph> glyphs_;
  double units_per_em_ = 2048;
};

// The code points of UTF-8 text (an invalid byte stands for itself).
std::u32string utf8_code_points(const std::string& text);

}  // namespace eigenhand::render
