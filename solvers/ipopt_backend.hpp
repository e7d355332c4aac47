// The calls into Ipopt, reached through one table of functions: in a program
// linked with eigenhand's libraries the table is Ipopt's own code
// (solvers/ipopt_backend.cpp, linked in); the eigenhand CLI loads that code
// as a module the first time it needs it instead (cmake/backends.cmake), so that a
// command that never asks Ipopt does not pay for loading Ipopt and MUMPS
// (about 4 ms of each start on the 2-core reference machine:
// docs/benchmarks.md). solve_qp_ipopt (ipopt_qp.hpp) is the interface.
#pragma once

#include <chrono>

#include "solvers/ipopt_qp.hpp"

namespace eigenhand::solvers {

struct IpoptBackend {
  // Ipopt's run on a checked QP (solve_qp_ipopt's checks passed, its lock
  // held): status, message, iterations, y and lambda; `started` counts
  // against settings.max_seconds for the retry without Mehrotra.
  QpResult (*solve)(const SparseQp& qp, const IpoptSettings& settings, std::chrono::steady_clock::time_point started);
};

// The table (linked in, or loaded on the first call: see above). Throws
// std::runtime_error when it is to be loaded and cannot be.
const IpoptBackend& ipopt_backend();

}  // namespace eigenhand::solvers
