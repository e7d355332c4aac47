#include "lib/render/glyph_outlines.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace eigenhand::render {

struct GlyphOutlines::Face {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~Face() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
};

GlyphOutlines::GlyphOutlines(const std::string& font_file) : face_(std::make_unique<Face>()) {
  if (FT_Init_FreeType(&face_->library)) throw std::runtime_error("FreeType did not start");
  if (FT_New_Face(face_->library, font_file.c_str(), 0, &face_->face)) throw std::runtime_error("cannot read the font " + font_file);
  if (!FT_IS_SCALABLE(face_->face)) throw std::runtime_error("the font " + font_file + " has no outlines");
  units_per_em_ = face_->face->units_per_EM;
}

GlyphOutlines::~GlyphOutlines() = default;

namespace {

struct Builder {
  std::vector<std::pair<Eigen::Vector2d, std::vector<std::tuple<int, Eigen::Vector2d, Eigen::Vector2d, Eigen::Vector2d>>>> contours;
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
};

Eigen::Vector2d vec(const FT_Vector* v) { return {static_cast<double>(v->x), static_cast<double>(v->y)}; }

int move_to(const FT_Vector* to, void* user) {
  auto* b = static_cast<Builder*>(user);
  b->at = vec(to);
  b->contours.push_back({b->at, {}});
  return 0;
}
int line_to(const FT_Vector* to, void* user) {
  auto* b = static_cast<Builder*>(user);
  b->contours.back().second.emplace_back(1, b->at, b->at, vec(to));
  b->at = vec(to);
  return 0;
}
int conic_to(const FT_Vector* control, const FT_Vector* to, void* user) {
  auto* b = static_cast<Builder*>(user);
  b->contours.back().second.emplace_back(2, vec(control), vec(control), vec(to));
  b->at = vec(to);
  return 0;
}
int cubic_to(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
  auto* b = static_cast<Builder*>(user);
  b->contours.back().second.emplace_back(3, vec(c1), vec(c2), vec(to));
  b->at = vec(to);
  return 0;
}

}  // namespace

const GlyphOutlines::Glyph& GlyphOutlines::glyph(char32_t code) {
  const auto found = glyphs_.find(code);
  if (found != glyphs_.end()) return found->second;
  Glyph g;
  const FT_UInt index = FT_Get_Char_Index(face_->face, code);  // 0, the face's "missing" box, when it has none
  if (!FT_Load_Glyph(face_->face, index, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP) &&
      face_->face->glyph->format == FT_GLYPH_FORMAT_OUTLINE) {
    g.advance = static_cast<double>(face_->face->glyph->metrics.horiAdvance);
    Builder b;
    FT_Outline_Funcs funcs{};
    funcs.move_to = move_to;
    funcs.line_to = line_to;
    funcs.conic_to = conic_to;
    funcs.cubic_to = cubic_to;
    FT_Outline_Decompose(&face_->face->glyph->outline, &funcs, &b);
    for (auto& [start, segs] : b.contours) {
      std::vector<Segment> out;
      for (const auto& [kind, c1, c2, to] : segs) out.push_back({kind, c1, c2, to});
      g.contours.emplace_back(start, std::move(out));
    }
  }
  return glyphs_.emplace(code, std::move(g)).first->second;
}

bool GlyphOutlines::has_glyph(char32_t code) const { return FT_Get_Char_Index(face_->face, code) != 0; }

double GlyphOutlines::advance(const std::string& text, double size) {
  double units = 0;
  for (const char32_t c : utf8_code_points(text)) units += glyph(c).advance;
  return units * size / units_per_em_;
}

std::vector<Contour> GlyphOutlines::contours(const std::string& text, double size, const Eigen::Affine2d& to_pixels, double tolerance) {
  const double s = size / units_per_em_;
  // Font units (y up) of a glyph at pen position `pen` to pixels; the scale of the map sets how finely curves are cut.
  const double pixel_scale = std::sqrt(std::abs(to_pixels.linear().determinant())) * s;
  std::vector<Contour> out;
  double pen = 0;
  for (const char32_t code : utf8_code_points(text)) {
    const Glyph& g = glyph(code);
    const auto map = [&](const Eigen::Vector2d& p) { return Eigen::Vector2d(to_pixels * Eigen::Vector2d(pen + s * p.x(), -s * p.y())); };
    for (const auto& [start, segs] : g.contours) {
      Contour c{map(start)};
      Eigen::Vector2d from = start;
      for (const Segment& seg : segs) {
        if (seg.kind == 1) {
          c.push_back(map(seg.to));
        } else {
          // Pieces enough that the chords stay within the tolerance: a curve's deviation from a chord of
          // parameter step h is at most |B''| h^2 / 8, |B''| bounded by the control polygon's second differences.
          const Eigen::Vector2d d1 = from - 2 * seg.c1 + seg.c2, d2 = seg.c1 - 2 * seg.c2 + seg.to;
          const double bend = (seg.kind == 2 ? 2.0 * (from - 2 * seg.c1 + seg.to).norm() : 6.0 * std::max(d1.norm(), d2.norm())) * pixel_scale;
          const int n = static_cast<int>(std::fmin(std::fmax(std::ceil(std::sqrt(bend / (8.0 * tolerance))), 1.0), 64.0));
          for (int k = 1; k <= n; ++k) {
            const double t = static_cast<double>(k) / n, u = 1 - t;
            const Eigen::Vector2d p = seg.kind == 2 ? Eigen::Vector2d(u * u * from + 2 * u * t * seg.c1 + t * t * seg.to)
                                                    : Eigen::Vector2d(u * u * u * from + 3 * u * u * t * seg.c1 + 3 * u * t * t * seg.c2 + t * t * t * seg.to);
            c.push_back(map(p));
          }
        }
        from = seg.to;
      }
      if (c.size() >= 3) out.push_back(std::move(c));
    }
    pen += s * g.advance;
  }
  return out;
}

std::u32string utf8_code_points(const std::string& text) {
  std::u32string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto b = static_cast<unsigned char>(text[i]);
    const int extra = b >= 0xF0 ? 3 : b >= 0xE0 ? 2 : b >= 0xC0 ? 1 : 0;
    char32_t c = extra == 0 ? b : extra == 1 ? (b & 0x1F) : extra == 2 ? (b & 0x0F) : (b & 0x07);
    bool ok = i + static_cast<std::size_t>(extra) < text.size() + (extra ? 0 : 1);
    for (int k = 1; ok && k <= extra; ++k) {
      const auto n = static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]);
      ok = (n & 0xC0) == 0x80;
      c = (c << 6) | (n & 0x3F);
    }
    if (!ok) c = b, i += 1;
    else i += static_cast<std::size_t>(extra) + 1;
    out.push_back(c);
  }
  return out;
}

}  // namespace eigenhand::render
