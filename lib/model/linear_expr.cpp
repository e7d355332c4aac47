#include "lib/model/linear_expr.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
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

bool parse(const std::string& text, const std::map<std::string, int>& parameter_index, const std::vector<double>* values,
           const std::vector<bool>* free, LinearExpr* out, std::string* why) {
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
    // A term: factor ('*' factor)*, each factor a number or a parameter name.
    double coef = sign;
    std::vector<int> names;
    bool after_star = false;
    for (;;) {
      skip_space(text, i);
      if (i < text.size() && (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.')) {
        double v = 0;
        const std::size_t start = i;
        if (!read_number(text, i, &v)) {
          *why = "bad number in '" + text + "'";
          return false;
        }
        if (!std::isfinite(v)) {  // strtod reads 1e400 as inf
          *why = "number '" + text.substr(start, i - start) + "' in '" + text + "' is not finite (beyond double precision)";
          return false;
        }
        coef *= v;
      } else {
        const std::size_t start = i;
        while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_')) ++i;
        if (i == start) {
          *why = std::string(after_star ? "expected a number or a parameter name after '*'"
                                        : "expected a number or a parameter name") +
                 " in '" + text + "'";
          return false;
        }
        const std::string name = text.substr(start, i - start);
        const auto it = parameter_index.find(name);
        if (it == parameter_index.end()) {
          std::string lower = name;
          for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
          if (lower == "nan" || lower == "inf" || lower == "infinity")
            *why = "'" + name + "' in '" + text + "' is not a finite number";
          else
            *why = "unknown parameter '" + name + "'";
          return false;
        }
        names.push_back(it->second);
      }
      skip_space(text, i);
      if (i < text.size() && text[i] == '*') {
        ++i;
        after_star = true;
        continue;
      }
      break;
    }
    auto is_free = [&](int p) { return free == nullptr || (*free)[static_cast<std::size_t>(p)]; };
    auto name_of = [&](int p) {
      for (const auto& [n, k] : parameter_index)
        if (k == p) return n;
      return std::string("?");
    };
    if (names.empty()) {
      e.constant += coef;
    } else if (names.size() == 1) {
      e.terms.emplace_back(names[0], coef);  // a lone name stays a term, free or not
    } else {
      int free_factor = -1;
      for (int p : names) {
        if (!is_free(p)) continue;
        if (free_factor >= 0) {
          *why = "product of two free parameters '" + name_of(free_factor) + "' and '" + name_of(p) + "' in '" + text +
                 "' (at most one factor of a product may be free, so that the expression stays linear)";
          return false;
        }
        free_factor = p;
      }
      for (int p : names) {
        if (p == free_factor) continue;
        coef *= (*values)[static_cast<std::size_t>(p)];
        if (std::find(e.folded.begin(), e.folded.end(), p) == e.folded.end()) e.folded.push_back(p);
      }
      if (free_factor >= 0) e.terms.emplace_back(free_factor, coef);
      else e.constant += coef;
    }
  }
  // Products of large factors can overflow even when each factor is finite.
  bool finite = std::isfinite(e.constant);
  for (const auto& [p, c] : e.terms) finite = finite && std::isfinite(c);
  if (!finite) {
    *why = "'" + text + "' overflows (a coefficient is not finite)";
    return false;
  }
  *out = e;
  return true;
}

}  // namespace

bool parse_linear_expr(const std::string& text, const std::map<std::string, int>& parameter_index,
                       const std::vector<double>& values, const std::vector<bool>& free, LinearExpr* out,
                       std::string* why) {
  return parse(text, parameter_index, &values, &free, out, why);
}

bool parse_linear_expr(const std::string& text, const std::map<std::string, int>& parameter_index, LinearExpr* out,
                       std::string* why) {
  return parse(text, parameter_index, nullptr, nullptr, out, why);
}

}  // namespace eigenhand::model
