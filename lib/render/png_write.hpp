// PNG bytes of an 8-bit RGBA picture, written with zlib: RGB when every
// pixel is opaque (as rsvg-convert writes our pictures), RGBA otherwise; each
// row filtered with the "up" predictor, no time stamp or other metadata, so
// that the same picture gives the same bytes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace eigenhand::render {

// `rgba` holds width x height pixels, row by row. Throws std::runtime_error if zlib fails.
std::string png_bytes(const std::vector<std::uint8_t>& rgba, int width, int height);

}  // namespace eigenhand::render
