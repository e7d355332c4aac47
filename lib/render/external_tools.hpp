// The programs that turn SVG into raster pictures, when the machine has
// them: rsvg-convert (librsvg) for PNG, ImageMagick's convert for an
// animated GIF of PNG frames. They run without a shell on files in a fresh
// private folder that is removed afterwards; the caller gets the bytes and
// writes them with the rest of its outputs.
#pragma once

#include <string>
#include <vector>

namespace eigenhand::render {

// The program's path found on $PATH, or "" when it is not there.
std::string find_program(const std::string& name);

// PNG bytes of an SVG document, through `rsvg_convert` (a path from
// find_program). Throws std::runtime_error with the tool's complaint if it fails.
std::string svg_to_png(const std::string& rsvg_convert, const std::string& svg);

// An animated GIF (looping, `delay_cs` hundredths of a second per frame, the
// last frame held `hold_cs`) of PNG frames, through `convert`.
std::string pngs_to_gif(const std::string& convert, const std::vector<std::string>& pngs, int delay_cs, int hold_cs);

}  // namespace eigenhand::render
