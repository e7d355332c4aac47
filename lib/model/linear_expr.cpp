#include "lib/model/linear_expr.hpp"

#include <cctype>
#include <cstdlib>

namespace eigenhand::model {
namespace {

bool read_number(const std::string& s, std::size_t& i, double* v) {
  const char* begin = s.c_str() + i;
  char* end = nullptr;
  *v = std::strtod(begin, &end);
  if (end == begin) return false;
  i += static_cast<std::size_t>(end - begin);
  return true;
}

void skip_space(const std::string& s, std::size_t& i) {
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
}

}  // namespace

bool parse_linear_expr(const std::string& text, const std::map<std::string, int>& parameter_index, LinearExpr* out,
                       std::string* why) {
  LinearExpr e;
  std::size_t i = 0;
  bool first = true;
  skip_space(text, i);
  if (i == text.size()) {
    *why = "empty expression";
    return false;
  }
  while (i < text.size()) {
    double sign = 1.0;
    skip_space(text, i);
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) {
      sign = text[i] == '-' ? -1.0 : 1.0;
      ++i;
      skip_space(text, i);
    } else if (!first) {
      *why = "expected '+' or '-' at position " + std::to_string(i + 1) + " of '" + text + "'";
      return false;
    }
    first = false;
    double coef = 1.0;
    bool have_number = false;
    if (i < text.size() && (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.')) {
      if (!read_number(text, i, &coef)) {
        *why = "bad number in '" + text + "'";
        return false;
      }
      have_number = true;
      skip_space(text, i);
      if (i < text.size() && text[i] == '*') {
        ++i;
        skip_space(text, i);
      } else {
        e.constant += sign * coef;
        continue;
      }
    }
    const std::size_t start = i;
    while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_')) ++i;
    if (i == start) {
      *why = std::string(have_number ? "expected a parameter name after '*'" : "expected a number or a parameter name") +
             " in '" + text + "'";
      return false;
    }
    const std::string name = text.substr(start, i - start);
    const auto it = parameter_index.find(name);
    if (it == parameter_index.end()) {
      *why = "unknown parameter '" + name + "'";
      return false;
    }
    e.terms.emplace_back(it->second, sign * coef);
    skip_space(text, i);
  }
  *out = e;
  return true;
}

}  // namespace eigenhand::model
