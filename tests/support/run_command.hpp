// Runs the real eigenhand binary (this tree's, tests/support/build_tree.hpp) with arguments and
// captures its exit code and combined output.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include "tests/support/build_tree.hpp"

namespace eigenhand::test {

struct CommandRun {
  int code = -1;
  std::string output;
};

// Runs `cmd` through the shell: its exit code (-1 if a signal ended it) and output.
inline CommandRun run_shell(const std::string& cmd) {
  CommandRun r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), p)) r.output.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline CommandRun run(const std::string& args) { return run_shell(std::string(eigenhand_binary()) + " " + args + " 2>&1"); }

// The same with the working folder `cwd`.
inline CommandRun run_in(const std::string& cwd, const std::string& args) {
  return run_shell("cd '" + cwd + "' && " + std::string(eigenhand_binary()) + " " + args + " 2>&1");
}

}  // namespace eigenhand::test
