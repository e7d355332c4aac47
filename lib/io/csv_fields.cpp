#include "lib/io/csv_fields.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace eigenhand::io {

std::string csv_trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> csv_split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(csv_trim(field));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

bool csv_number(const std::string& s, double* v) {
  if (s.empty()) return false;
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (*b == '+') ++b;  // from_chars takes no leading '+'
  const auto r = std::from_chars(b, e, *v);
  return r.ec == std::errc() && r.ptr == e && std::isfinite(*v);
}

}  // namespace eigenhand::io
