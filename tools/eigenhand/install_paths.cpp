#include "tools/eigenhand/install_paths.hpp"

#include <cstdlib>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace eigenhand::cli {
namespace fs = std::filesystem;

const char* const kNoDataDir = "(no data folder found: set EIGENHAND_DATA_DIR)";

fs::path executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::canonical("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the running executable (/proc/self/exe): " + ec.message());
  return exe.parent_path();
}

const fs::path& data_dir() {
  static const fs::path dir = [] {
    std::error_code ec;
    // Named by the user: taken as it is (a wrong one then shows in the
    // messages of the files not found under it).
    if (const char* env = std::getenv("EIGENHAND_DATA_DIR"); env && *env) {
      const fs::path d(env);
      return fs::exists(d, ec) ? fs::canonical(d, ec) : d;
    }
    fs::path exe;
    try {
      exe = executable_dir();
    } catch (const std::exception&) {
      return fs::path(kNoDataDir);
    }
    for (const fs::path& d : {exe / "share" / "eigenhand", exe.parent_path() / "share" / "eigenhand"})
      if (fs::is_directory(d / "designs", ec)) return fs::canonical(d, ec);
    return fs::path(kNoDataDir);
  }();
  return dir;
}

fs::path installed_module(const std::string& file_name) {
  const fs::path exe = executable_dir();
  for (const fs::path& d : {exe, exe.parent_path() / "lib" / "eigenhand"}) {
    std::error_code ec;
    if (fs::is_regular_file(d / file_name, ec)) return d / file_name;
  }
  return {};
}

}  // namespace eigenhand::cli
