// The CLI's modules (MPI, and the backends of cmake/backends.cmake), found
// beside the binary or in ../lib/eigenhand (install_paths.hpp) and loaded
// with dlopen; each failure is a std::runtime_error naming the module.
#pragma once

#include <string>

namespace eigenhand::cli {

struct LoadedModule {
  void* handle = nullptr;
  std::string path;
};

// Loads `file` (flags for dlopen, RTLD_NOW | RTLD_LOCAL and more); `library`
// names it in messages. Never unloaded: what it made is freed by its code.
LoadedModule load_module(const std::string& file, const std::string& library, int flags);
// The address of `symbol` in the module; throws if it lacks it.
void* module_symbol(const LoadedModule& m, const std::string& library, const char* symbol);

}  // namespace eigenhand::cli
