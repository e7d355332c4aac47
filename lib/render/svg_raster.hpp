// PNG pictures of the SVG documents our own writers emit, drawn in the
// process: a parser for exactly that subset of SVG (svg with width, height and
// viewBox; g carrying fill, stroke and text settings and a transform; rect,
// circle, line, polygon, polyline; text with text-anchor, bold and rotate()),
// the coverage rasterizer (exact-area anti-aliasing) and glyph outlines from
// FreeType (DejaVu Sans Mono, the face the documents name first), encoded with
// zlib.
//
// Why our own: no library the project may use rasterizes vector drawings, and
// rsvg-convert, which does, is a child process whose start and generality
// (librsvg, cairo, pango, its PNG compression) cost about 80 ms for the
// optimizer's per-grasp plot, more than the optimization itself. The SVG stays
// the one source of truth of the drawing: the same text is written to the
// .svg file and read here. Anything outside the subset (another element or
// attribute, a font that is not installed, a character the face lacks) makes
// rasterize_svg throw SvgNotCovered, and the caller hands the document to
// rsvg-convert instead (render::PngMaker does).
#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>

namespace eigenhand::render {

class GlyphOutlines;

// What the built-in rasterizer does not draw; what() says what it met.
class SvgNotCovered : public std::runtime_error {
 public:
  explicit SvgNotCovered(const std::string& what, bool font_missing = false)
      : std::runtime_error(what), font_missing_(font_missing) {}
  bool font_missing() const { return font_missing_; }

 private:
  bool font_missing_;
};

// The faces text is drawn in (DejaVu Sans Mono regular and bold), opened on first use and kept.
class SvgFonts {
 public:
  explicit SvgFonts(std::string folder = "/usr/share/fonts/truetype/dejavu");
  ~SvgFonts();
  SvgFonts(const SvgFonts&) = delete;
  SvgFonts& operator=(const SvgFonts&) = delete;
  // Throws SvgNotCovered (font_missing) naming the file when it is not there.
  GlyphOutlines& face(bool bold);

 private:
  std::string folder_;
  std::unique_ptr<GlyphOutlines> faces_[2];
};

// PNG bytes of `svg` (its width x height pixels, as rsvg-convert makes them), bands of rows drawn and
// compressed on up to `threads` threads. Deterministic: the same document gives the same bytes, whatever the
// thread count. Throws SvgNotCovered when the document leaves the subset.
std::string rasterize_svg(const std::string& svg, SvgFonts& fonts, int threads = 1);

}  // namespace eigenhand::render
