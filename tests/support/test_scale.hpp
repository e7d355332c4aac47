// EIGENHAND_TEST_SCALE, a number in (0, 1] (default 1): below 1 the heaviest
// tests run on smaller inputs. tools/ci/sanitize.sh sets 0.25, since ASan and
// UBSan make every run several times slower. Only sizes shrink (pools,
// repetitions, kill counts, sample counts); every check still runs.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace eigenhand::test {

inline double test_scale() {
  const char* s = std::getenv("EIGENHAND_TEST_SCALE");
  if (!s || !*s) return 1.0;
  char* end = nullptr;
  const double v = std::strtod(s, &end);
  if (end == s || *end != '\0' || !(v > 0 && v <= 1))
    throw std::invalid_argument(std::string("EIGENHAND_TEST_SCALE must be a number in (0, 1], got '") + s + "'");
  return v;
}

// n scaled, rounded, and at least `at_least`.
inline int scaled(int n, int at_least = 1) {
  return std::max(at_least, static_cast<int>(std::lround(n * test_scale())));
}

inline bool full_scale() { return test_scale() == 1.0; }

}  // namespace eigenhand::test
