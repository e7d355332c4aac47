// eigenhand bench candidates: time per candidate grasp analysis (approach +
// quasistatic closing, thesis Algorithm 2) on the SDM hand and the shipped
// objects, and candidates analysed per second on 1..N threads. The thesis
// reports 100-200 ms for a stable grasp (§6.3.2). A benchmark, not a test.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "tools/eigenhand/closing_options.hpp"

namespace eigenhand::cli {

struct BenchCandidatesOptions {
  ClosingOptions common;
  std::vector<std::string> objects;  // empty: the five thesis objects in pools/objects
  int count = 100;                   // candidates per object
  std::vector<int> threads = {1, 2};
};

void add_bench_candidates_flags(CLI::App& app, BenchCandidatesOptions& o);
int run_bench_candidates(const BenchCandidatesOptions& o);

}  // namespace eigenhand::cli
