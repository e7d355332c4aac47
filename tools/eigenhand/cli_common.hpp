// Pieces every eigenhand command shares: exit codes, default data paths,
// error reporting, a progress line on stderr.
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <functional>
#include <string>
#include <vector>

namespace eigenhand::cli {

enum ExitCode { kOk = 0, kInternal = 1, kBadInput = 2 };

// Shipped data: designs/, pools/ of the source tree this binary was built from.
std::string data_path(const std::string& relative);

// The p-quantile of v by nearest rank (the benchmarks' medians; 0 if empty).
double percentile(std::vector<double> v, double p);

// NaN is never a meaningful value, but CLI11 reads "nan" as a double and lets
// it through range checks (comparisons with NaN are false). Returns
// kBadInput, with a message naming the argument, if any command-line word (or
// the value of a --flag=value word) spells NaN; kOk otherwise.
int refuse_nan_arguments(int argc, char** argv);

// An object's name in reports: its mesh file's name without the extension.
std::string object_name(const std::string& mesh_path);

// Runs `body`, turning io::InputError (and std::invalid_argument) into a
// message on stderr and exit code 2, any other exception into exit code 1.
int guarded(const std::function<int()>& body);

// "\r[analyze] 120/140 (86%) ETA 0.2s" on stderr when it is a terminal,
// at most ten times a second; silent otherwise or when quiet.
class Progress {
 public:
  Progress(std::string label, bool quiet);
  void update(std::size_t done, std::size_t total);
  void finish();

 private:
  std::string label_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace eigenhand::cli
