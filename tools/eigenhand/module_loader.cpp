#include "tools/eigenhand/module_loader.hpp"

#include <dlfcn.h>

#include <stdexcept>

#include "tools/eigenhand/install_paths.hpp"

namespace eigenhand::cli {

LoadedModule load_module(const std::string& file, const std::string& library, int flags) {
  LoadedModule m;
  m.path = installed_module(file).string();
  if (m.path.empty())
    throw std::runtime_error("cannot find the " + library + " module " + file + " beside eigenhand (" + executable_dir().string() +
                             ") or in ../lib/eigenhand (reinstall eigenhand)");
  m.handle = dlopen(m.path.c_str(), flags);
  if (!m.handle) throw std::runtime_error("cannot load the " + library + " module " + m.path + ": " + dlerror());
  return m;
}

void* module_symbol(const LoadedModule& m, const std::string& library, const char* symbol) {
  void* s = dlsym(m.handle, symbol);
  if (!s) throw std::runtime_error("the " + library + " module " + m.path + " lacks " + symbol);
  return s;
}

}  // namespace eigenhand::cli
