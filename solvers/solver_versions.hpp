// The versions of the numerical libraries the solvers were built against,
// for `eigenhand --version` and bug reports.
#pragma once

#include <string>

namespace eigenhand::solvers {

// "Eigen 3.4.0, Ipopt 3.11.9"
std::string solver_versions();

}  // namespace eigenhand::solvers
