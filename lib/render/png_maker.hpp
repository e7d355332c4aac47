// PNG pictures of SVG documents for the commands that write them: drawn in
// the process (render::rasterize_svg) when the document stays in its subset
// and the font is installed, else through rsvg-convert when it is on PATH.
// One object serves a run's pictures (a trace's frames): the fonts are opened
// once, rsvg-convert looked up once.
#pragma once

#include <optional>
#include <string>

#include "lib/render/svg_raster.hpp"

namespace eigenhand::render {

class PngMaker {
 public:
  // `threads`: how many the built-in rasterizer may use (the bytes do not depend on it).
  explicit PngMaker(int threads = 1, std::string font_folder = "/usr/share/fonts/truetype/dejavu")
      : fonts_(std::move(font_folder)), threads_(threads) {}

  // The PNG bytes, or nullopt when the document needs rsvg-convert and it is not installed. Throws
  // std::runtime_error if rsvg-convert fails.
  std::optional<std::string> png(const std::string& svg);
  // A line for the user, once, when a picture had to go to rsvg-convert because a font is missing ("" otherwise).
  std::string take_note();
  // Whether png() can give a picture of any document (the built-in rasterizer or rsvg-convert).
  bool rsvg_available();

 private:
  SvgFonts fonts_;
  int threads_;
  std::optional<std::string> rsvg_;  // its path once looked up ("" when absent)
  std::string note_;
  bool noted_ = false;
};

}  // namespace eigenhand::render
