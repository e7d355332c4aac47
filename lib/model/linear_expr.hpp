// A value in a design file that may depend on design parameters: a number,
// a parameter name, or a linear combination such as "-0.03 + l_left_1" or
// "r + 0.5*d". Linear on purpose: tendon offsets then enter joint torques in
// the way the global design QP (seed App. B) needs.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace eigenhand::model {

struct LinearExpr {
  double constant = 0.0;
  std::vector<std::pair<int, double>> terms;  // (parameter index, coefficient)

  static LinearExpr number(double v) { return LinearExpr{v, {}}; }
  double evaluate(const std::vector<double>& parameter_values) const {
    double v = constant;
    for (const auto& [i, c] : terms) v += c * parameter_values[static_cast<std::size_t>(i)];
    return v;
  }
};

// Parses `text`; names resolve through `parameter_index` (name -> index).
// Returns false with `why` set on a syntax error or an unknown name.
bool parse_linear_expr(const std::string& text, const std::map<std::string, int>& parameter_index, LinearExpr* out,
                       std::string* why);

}  // namespace eigenhand::model
