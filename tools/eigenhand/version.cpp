#include "tools/eigenhand/version.hpp"

#include <mujoco/mujoco.h>
#include <nlopt.h>

#include "solvers/solver_versions.hpp"

extern "C" {
extern const char qh_version[];  // libqhull_r's version string
}

namespace eigenhand::cli {

std::string version_text() {
  int major = 0, minor = 0, bugfix = 0;
  nlopt_version(&major, &minor, &bugfix);
  return std::string("eigenhand ") + EIGENHAND_VERSION + " (" + EIGENHAND_GIT_DESCRIBE + ", " + EIGENHAND_BUILD_TYPE + " build)\n" +
         "libraries: " + solvers::solver_versions() + ", NLopt " + std::to_string(major) + "." + std::to_string(minor) + "." +
         std::to_string(bugfix) + ", Qhull " + qh_version + ", MuJoCo " + mj_versionString();
}

}  // namespace eigenhand::cli
