// What `eigenhand --version` prints: the version, the source it was built
// from (git describe at configure time), the build type and the versions of
// the libraries that decide its numbers.
#pragma once

#include <string>

namespace eigenhand::cli {

std::string version_text();

}  // namespace eigenhand::cli
