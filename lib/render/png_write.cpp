#include "lib/render/png_write.hpp"

#include <zlib.h>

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

std::string png_bytes(const std::vector<std::uint8_t>& rgba, int width, int height) {
  const std::size_t w = static_cast<std::size_t>(width), h = static_cast<std::size_t>(height);
  if (rgba.size() != w * h * 4 || width <= 0 || height <= 0) throw std::runtime_error("png: the pixels do not match the size");
  bool opaque = true;
  for (std::size_t i = 3; i < rgba.size() && opaque; i += 4) opaque = rgba[i] == 255;
  const std::size_t channels = opaque ? 3 : 4, row = w * channels;
  // The filtered rows: a filter byte (2, "up": each byte minus the one above) and the row.
  std::vector<std::uint8_t> raw((row + 1) * h), previous(row, 0), current(row);
  for (std::size_t y = 0; y < h; ++y) {
    const std::uint8_t* src = &rgba[y * w * 4];
    for (std::size_t x = 0; x < w; ++x)
      for (std::size_t c = 0; c < channels; ++c) current[x * channels + c] = src[x * 4 + c];
    std::uint8_t* dst = &raw[y * (row + 1)];
    dst[0] = 2;
    for (std::size_t i = 0; i < row; ++i) dst[i + 1] = static_cast<std::uint8_t>(current[i] - previous[i]);
    previous.swap(current);
  }
  uLongf packed_size = compressBound(static_cast<uLong>(raw.size()));
  std::string packed(packed_size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(packed.data()), &packed_size, raw.data(), static_cast<uLong>(raw.size()), 6) != Z_OK)
    throw std::runtime_error("png: zlib failed");
  packed.resize(packed_size);

  std::string out("\x89PNG\r\n\x1a\n", 8), header;
  put32(header, static_cast<std::uint32_t>(width));
  put32(header, static_cast<std::uint32_t>(height));
  header += std::string{8, static_cast<char>(opaque ? 2 : 6), 0, 0, 0};  // bit depth, colour type, deflate, filters, no interlace
  chunk(out, "IHDR", header);
  chunk(out, "IDAT", packed);
  chunk(out, "IEND", "");
  return out;
}

}  // namespace eigenhand::render
