// Bad user input: a file, a line and what is wrong. Thrown at the API
// boundary (loaders); the CLI prints what() as `FILE:LINE: reason` and exits 2.
#pragma once

#include <stdexcept>
#include <string>

namespace eigenhand::io {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, const std::string& reason)
      : std::runtime_error(format(file, line, reason)), file_(std::move(file)), line_(line), reason_(reason) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }  // 1-based; 0 when the whole file is meant
  const std::string& reason() const { return reason_; }

 private:
  static std::string format(const std::string& file, int line, const std::string& reason) {
    return line > 0 ? file + ":" + std::to_string(line) + ": " + reason : file + ": " + reason;
  }
  std::string file_;
  int line_;
  std::string reason_;
};

}  // namespace eigenhand::io
