// Reproducible random numbers for the planner: std::mt19937_64 with our own
// uniform and normal transforms (the standard library's distributions are
// implementation-defined, so the same seed could give other numbers with
// another library).
#pragma once

#include <cstdint>
#include <random>

namespace eigenhand::planner {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform();                    // [0, 1), 53 random bits
  double uniform(double a, double b);  // [a, b)
  double normal();                     // standard normal (Box-Muller, both values used)
  std::mt19937_64& engine() { return engine_; }

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace eigenhand::planner
