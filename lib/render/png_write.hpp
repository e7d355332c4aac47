// PNG bytes of an 8-bit RGBA picture, written with zlib: RGB when every
// pixel is opaque (as rsvg-convert writes our pictures), RGBA otherwise; each
// row filtered with the "up" predictor, deflated at zlib's fastest level, no
// time stamp or other metadata, so that the same picture gives the same
// bytes.
//
// A picture may be encoded in bands of rows, each on its own thread: each
// band is a piece of the one deflate stream (the pieces end on a full flush,
// the last one ends the stream) and the checksum is combined from the
// bands'. How a picture is cut into bands changes the bytes (each band starts
// its dictionary afresh), the thread count does not.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace eigenhand::render {

// `rgba` holds width x height pixels, row by row. Throws std::runtime_error if zlib fails.
std::string png_bytes(const std::vector<std::uint8_t>& rgba, int width, int height);

struct PngBand {
  std::string deflated;  // the band's piece of the deflate stream
  std::uint32_t adler = 1;  // the Adler-32 of its filtered rows
  std::size_t raw_size = 0;  // their bytes
};

// One band: `rows` rows of RGBA from `rgba`, `channels` 3 or 4 of each pixel kept, `above` the RGBA row just
// above the band (nullptr for the first band), `last` whether it ends the picture.
PngBand png_band(const std::uint8_t* rgba, int width, int rows, int channels, const std::uint8_t* above, bool last);
// The PNG file of the bands in order.
std::string png_from_bands(int width, int height, int channels, const std::vector<PngBand>& bands);

}  // namespace eigenhand::render
