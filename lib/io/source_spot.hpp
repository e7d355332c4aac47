// Where a value stood in an input file (file, line, path such as
// grasps[3].contacts[0].soft_model), kept so that a check made after the
// file's tree is gone still reports FILE:LINE: path: reason, as
// io::Node::fail does.
#pragma once

#include <string>

#include "lib/io/input_error.hpp"

namespace eigenhand::io {

struct SourceSpot {
  std::string file;
  int line = 0;
  std::string path;

  [[noreturn]] void fail(const std::string& reason) const {
    throw InputError(file, line, (path.empty() ? std::string() : path + ": ") + reason);
  }
};

}  // namespace eigenhand::io
