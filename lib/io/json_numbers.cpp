#include "lib/io/json_numbers.hpp"

#include <charconv>
#include <cstdlib>

namespace eigenhand::io {

std::string shortest_json_numbers(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  bool in_string = false;
  for (std::size_t i = 0; i < json.size();) {
    const char c = json[i];
    if (in_string) {
      out += c;
      if (c == '\\' && i + 1 < json.size()) {
        out += json[i + 1];
        i += 2;
        continue;
      }
      if (c == '"') in_string = false;
      ++i;
      continue;
    }
    if (c == '"') {
      in_string = true;
      out += c;
      ++i;
      continue;
    }
    if (c == '-' || (c >= '0' && c <= '9')) {
      std::size_t j = i;
      bool real = false;
      while (j < json.size() && (json[j] == '-' || json[j] == '+' || json[j] == '.' || json[j] == 'e' || json[j] == 'E' ||
                                 (json[j] >= '0' && json[j] <= '9'))) {
        real |= json[j] == '.' || json[j] == 'e' || json[j] == 'E';
        ++j;
      }
      const std::string token = json.substr(i, j - i);
      if (!real) {
        out += token;
      } else {
        const double v = std::strtod(token.c_str(), nullptr);
        char buf[64];
        const auto r = std::to_chars(buf, buf + sizeof buf, v);
        std::string s(buf, r.ptr);
        if (s.find_first_of(".eEn") == std::string::npos) {  // an integral value: it stays a float
          if (s.size() <= 15) {
            s += ".0";
          } else {  // 7726498281734390000 -> 7.72649828173439e+18
            const auto e = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
            s.assign(buf, e.ptr);
          }
        }
        out += s;
      }
      i = j;
      continue;
    }
    out += c;
    ++i;
  }
  return out;
}

}  // namespace eigenhand::io
