// Output files appear whole or not at all: content goes to a temporary file
// in the same folder, is flushed, and is renamed over the target.
#pragma once

#include <string>

namespace eigenhand::io {

// Throws std::runtime_error naming the file if it cannot be written.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace eigenhand::io
