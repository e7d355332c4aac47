// A value in a design file that may depend on design parameters: a number,
// a parameter name, or a sum of terms such as "-0.03 + l_left_1",
// "r + 0.5*d" or "0.5*a_prox*torque_ratio". Each term is a product of
// numbers and parameter names in which at most one factor is a free
// parameter: the fixed factors are folded into the coefficient with their
// values when the design loads, so the expression stays linear in the free
// parameters, in the way the global design QP (thesis App. B) needs. A lone
// fixed parameter name ("r") stays a term of its own (it is not folded).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace eigenhand::model {

struct LinearExpr {
  double constant = 0.0;
  std::vector<std::pair<int, double>> terms;  // (parameter index, coefficient)
  std::vector<int> folded;  // fixed parameters whose load-time values were folded into a product

  static LinearExpr number(double v) { return LinearExpr{v, {}, {}}; }
  double evaluate(const std::vector<double>& parameter_values) const {
    double v = constant;
    for (const auto& [i, c] : terms) v += c * parameter_values[static_cast<std::size_t>(i)];
    return v;
  }
};

// Parses `text`; names resolve through `parameter_index` (name -> index),
// `values` and `free` (both by index) say how a product is folded: a fixed
// factor contributes its value to the coefficient (and is listed in
// out->folded), and a product of two free parameters is an error naming both.
// Returns false with `why` set on a syntax error, an unknown name or such a
// product.
bool parse_linear_expr(const std::string& text, const std::map<std::string, int>& parameter_index,
                       const std::vector<double>& values, const std::vector<bool>& free, LinearExpr* out,
                       std::string* why);

// As above with every parameter free: a product may hold at most one name.
bool parse_linear_expr(const std::string& text, const std::map<std::string, int>& parameter_index, LinearExpr* out,
                       std::string* why);

}  // namespace eigenhand::model
