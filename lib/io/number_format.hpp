// How every report writes a number: printf's %g with a fixed number of
// significant digits, so that files are short, diff well and are identical
// for identical input (whatever the thread count or the machine).
#pragma once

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

}  // namespace eigenhand::io
