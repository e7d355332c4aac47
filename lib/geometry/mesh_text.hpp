// Text helpers shared by the mesh readers (OBJ, ASCII PLY): a token as a
// message can show it, and a line cut into words.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace eigenhand::geometry::mesh_text {

// A token as it can be shown in a message: at most 24 characters, bytes
// outside printable ASCII as \xNN.
inline std::string shown(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size() && i < 24; ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    }
  }
  if (s.size() > 24) out += "...";
  return out;
}

// The words of a line, split at any of `blanks` (OBJ: space and tab, its
// lines' carriage returns already cut; PLY: a carriage return too).
inline std::vector<std::string_view> split_words(std::string_view line, std::string_view blanks) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  const auto blank = [&](char c) { return blanks.find(c) != std::string_view::npos; };
  while (i < line.size()) {
    while (i < line.size() && blank(line[i])) ++i;
    const std::size_t j = i;
    while (i < line.size() && !blank(line[i])) ++i;
    if (i > j) words.push_back(line.substr(j, i - j));
  }
  return words;
}

}  // namespace eigenhand::geometry::mesh_text
