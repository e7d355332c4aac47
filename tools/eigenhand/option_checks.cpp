#include "tools/eigenhand/option_checks.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace eigenhand::cli {
namespace {

// The number `text` spells, or NaN if it is not one whole number (strtod maps
// an overflow such as 1e309 to inf, which every check below refuses).
double option_number(const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0') return std::nan("");
  return v;
}

std::string option_range_text(char open, double lo, double hi, const std::string& unit) {
  std::ostringstream s;
  s << open << lo << ", " << hi << "]" << (unit.empty() ? "" : " " + unit);
  return s.str();
}

CLI::Validator option_range_check(bool open_below, double lo, double hi, const std::string& unit) {
  const std::string range = option_range_text(open_below ? '(' : '[', lo, hi, unit);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        const double v = option_number(text);
        const bool ok = std::isfinite(v) && (open_below ? v > lo : v >= lo) && v <= hi;
        return ok ? std::string() : "must be a finite number in " + range + ", got '" + text + "'";
      },
      range);
}

bool is_numeric_option_type(const std::string& type_name) {
  for (const char* t : {"FLOAT", "INT", "UINT", "NUMBER"})
    if (type_name.rfind(t, 0) == 0) return true;
  return false;
}

}  // namespace

CLI::Validator finite_in(double lo, double hi, const std::string& unit) { return option_range_check(false, lo, hi, unit); }

CLI::Validator finite_above(double lo, double hi, const std::string& unit) { return option_range_check(true, lo, hi, unit); }

void require_finite_numbers(CLI::App& app) {
  // An empty description keeps --help's type names as they are.
  const CLI::Validator finite(
      [](std::string& text) -> std::string {
        return std::isfinite(option_number(text)) ? std::string() : "must be a finite number, got '" + text + "'";
      },
      "");
  for (CLI::Option* opt : app.get_options())
    if (opt->get_expected_max() > 0 && is_numeric_option_type(opt->get_type_name())) opt->check(finite);
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) require_finite_numbers(*sub);
}

}  // namespace eigenhand::cli
