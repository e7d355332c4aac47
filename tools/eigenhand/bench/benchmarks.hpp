// The `eigenhand bench` benchmarks, one file each in this folder: each
// registers its flags on its subcommand and returns the function that runs
// it. Benchmarks report figures; they assert nothing.
#pragma once

#include <CLI/CLI.hpp>

#include "tools/eigenhand/commands.hpp"

namespace eigenhand::cli {

Runner add_bench_analyze_flags(CLI::App& app);      // analyze.cpp
Runner add_bench_optimize_flags(CLI::App& app);     // optimize.cpp
Runner add_bench_candidates_flags(CLI::App& app);   // candidates.cpp
Runner add_bench_anneal_flags(CLI::App& app);       // anneal.cpp
Runner add_bench_interactive_flags(CLI::App& app);  // interactive.cpp
Runner add_bench_validate_flags(CLI::App& app);     // validate.cpp
Runner add_bench_pool_load_flags(CLI::App& app);    // pool_load.cpp

}  // namespace eigenhand::cli
