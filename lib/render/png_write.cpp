#include "lib/render/png_write.hpp"

#include <zlib.h>

#include <algorithm>
#include <stdexcept>

namespace eigenhand::render {
namespace {

void put32(std::string& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<char>((v >> s) & 0xFF));
}

// A chunk: length, type, data, the CRC of type and data.
void chunk(std::string& out, const char type[5], const std::string& data) {
  put32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t at = out.size();
  out.append(type, 4);
  out += data;
  const uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(out.data() + at), static_cast<uInt>(out.size() - at));
  put32(out, static_cast<std::uint32_t>(crc));
}

}  // namespace

PngBand png_band(const std::uint8_t* rgba, int width, int rows, int channels, const std::uint8_t* above, bool last) {
  const std::size_t w = static_cast<std::size_t>(width), h = static_cast<std::size_t>(rows), c = static_cast<std::size_t>(channels);
  const std::size_t row = w * c;
  // The filtered rows: a filter byte (2, "up": each byte minus the one above) and the row.
  std::vector<std::uint8_t> raw((row + 1) * h);
  const auto pick = [&](const std::uint8_t* src, std::uint8_t* out) {
    if (c == 3)
      for (std::size_t x = 0; x < w; ++x) out[3 * x] = src[4 * x], out[3 * x + 1] = src[4 * x + 1], out[3 * x + 2] = src[4 * x + 2];
    else
      std::copy(src, src + row, out);
  };
  for (std::size_t y = 0; y < h; ++y) {
    raw[y * (row + 1)] = 2;
    pick(rgba + y * w * 4, &raw[y * (row + 1) + 1]);
  }
  // From the last row back, so that each row still sees the one above unfiltered.
  for (std::size_t y = h; y-- > 1;) {
    std::uint8_t* cur = &raw[y * (row + 1) + 1];
    const std::uint8_t* up = cur - (row + 1);
    for (std::size_t i = 0; i < row; ++i) cur[i] = static_cast<std::uint8_t>(cur[i] - up[i]);
  }
  if (above && h) {
    std::vector<std::uint8_t> prev(row);
    pick(above, prev.data());
    for (std::size_t i = 0; i < row; ++i) raw[1 + i] = static_cast<std::uint8_t>(raw[1 + i] - prev[i]);
  }
  // zlib's fastest level: a tenth bigger than its default (124 against 114 kB for optimize's plot, rsvg-convert's
  // is 121 kB) in less than half the time. A raw stream: the header and checksum are the file's, once.
  PngBand band;
  band.raw_size = raw.size();
  band.adler = static_cast<std::uint32_t>(adler32(1L, raw.data(), static_cast<uInt>(raw.size())));
  z_stream z{};
  if (deflateInit2(&z, 1, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) throw std::runtime_error("png: zlib failed");
  band.deflated.resize(deflateBound(&z, static_cast<uLong>(raw.size())) + 16);
  z.next_in = raw.data();
  z.avail_in = static_cast<uInt>(raw.size());
  z.next_out = reinterpret_cast<Bytef*>(band.deflated.data());
  z.avail_out = static_cast<uInt>(band.deflated.size());
  const int r = deflate(&z, last ? Z_FINISH : Z_FULL_FLUSH);
  const bool ok = last ? r == Z_STREAM_END : r == Z_OK && z.avail_in == 0 && z.avail_out > 0;
  band.deflated.resize(z.total_out);
  deflateEnd(&z);
  if (!ok) throw std::runtime_error("png: zlib failed");
  return band;
}

std::string png_from_bands(int width, int height, int channels, const std::vector<PngBand>& bands) {
  std::string data("\x78\x01", 2);  // zlib's header: deflate, 32 kB window, the fastest level
  uLong adler = 1;
  for (const PngBand& b : bands) {
    data += b.deflated;
    adler = adler32_combine(adler, b.adler, static_cast<z_off_t>(b.raw_size));
  }
  put32(data, static_cast<std::uint32_t>(adler));
  std::string out("\x89PNG\r\n\x1a\n", 8), header;
  put32(header, static_cast<std::uint32_t>(width));
  put32(header, static_cast<std::uint32_t>(height));
  header += std::string{8, static_cast<char>(channels == 3 ? 2 : 6), 0, 0, 0};  // bit depth, colour type, deflate, filters, no interlace
  chunk(out, "IHDR", header);
  chunk(out, "IDAT", data);
  chunk(out, "IEND", "");
  return out;
}

std::string png_bytes(const std::vector<std::uint8_t>& rgba, int width, int height) {
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (width <= 0 || height <= 0 || rgba.size() != pixels * 4) throw std::runtime_error("png: the pixels do not match the size");
  bool opaque = true;
  for (std::size_t i = 3; i < rgba.size() && opaque; i += 4) opaque = rgba[i] == 255;
  const int channels = opaque ? 3 : 4;
  return png_from_bands(width, height, channels, {png_band(rgba.data(), width, height, channels, nullptr, true)});
}

}  // namespace eigenhand::render
