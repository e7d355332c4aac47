#include "solvers/solver_versions.hpp"

#include <IpoptConfig.h>

#include <Eigen/Core>

namespace eigenhand::solvers {

std::string solver_versions() {
  return "Eigen " + std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
         std::to_string(EIGEN_MINOR_VERSION) + ", Ipopt " + IPOPT_VERSION;
}

}  // namespace eigenhand::solvers
