#include "lib/render/png_maker.hpp"

#include "lib/render/external_tools.hpp"

namespace eigenhand::render {

bool PngMaker::rsvg_available() {
  if (!rsvg_) rsvg_ = find_program("rsvg-convert");
  return !rsvg_->empty();
}

std::optional<std::string> PngMaker::png(const std::string& svg) {
  try {
    return rasterize_svg(svg, fonts_, threads_);
  } catch (const SvgNotCovered& e) {
    // Outside the subset (a clip path, another font, ...): rsvg-convert draws it.
    if (e.font_missing() && !noted_) {
      note_ = std::string(e.what()) + ": PNG pictures through rsvg-convert";
      noted_ = true;
    }
  }
  if (!rsvg_available()) return std::nullopt;
  return svg_to_png(*rsvg_, svg);
}

std::string PngMaker::take_note() {
  std::string n;
  n.swap(note_);
  return n;
}

}  // namespace eigenhand::render
