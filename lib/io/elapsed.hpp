// Wall time since a steady-clock instant, in seconds: how the pipelines time
// their phases (rounds.csv, validate --table).
#pragma once

#include <chrono>

namespace eigenhand::io {

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace eigenhand::io
