// How every report writes a number, the one place for number-to-text: printf's
// %g with a fixed number of significant digits (format_significant), so that
// files are short, diff well and are identical for identical input (whatever
// the thread count or the machine); fixed digits after the point for tables
// (format_fixed); and the shortest text that reads back exactly, for files
// that must round-trip and values quoted as given (format_exact,
// format_shortest, format_round_trip). NaN is "nan" and infinities "inf",
// "-inf" in all of them.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

namespace eigenhand::io {

inline std::string format_significant(double v, int digits = 9) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

// The shortest decimal text that reads back to exactly v, the sign of zero
// included ("-0"; std::to_chars): messages that quote a value as it was
// given, and JSON numbers read back bit for bit.
inline std::string format_exact(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// format_exact with -0 written as "0": for files that must round-trip
// (sweep checkpoints, tidy CSVs).
inline std::string format_shortest(double v) { return format_exact(v == 0.0 ? 0.0 : v); }

// Fixed digits after the point (printf's %.*f): table columns and
// percentages, where equal widths matter more than round-tripping.
inline std::string format_fixed(double v, int digits) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[352];  // %f of the largest double is 309 digits
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// format_shortest, kept a float to the eye ("1" -> "1.0"): how pools, specs
// and CSVs write a value that must read back exactly.
inline std::string format_round_trip(double v) {
  std::string s = format_shortest(v);
  if (std::isfinite(v) && s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

}  // namespace eigenhand::io
