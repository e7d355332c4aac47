// Each command registers its flags on a CLI11 subcommand and returns the
// function that runs it once the command line is parsed.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace eigenhand::cli {

using Runner = std::function<int()>;
Runner add_analyze_command(CLI::App& app);
Runner add_bench_command(CLI::App& app);
Runner add_pool_command(CLI::App& app);
Runner add_optimize_command(CLI::App& app);
Runner add_contact_command(CLI::App& app);
Runner add_quality_command(CLI::App& app);
Runner add_stiffness_command(CLI::App& app);
Runner add_simulate_command(CLI::App& app);
Runner add_candidates_command(CLI::App& app);
Runner add_sweep_command(CLI::App& app);
Runner add_eigengrasps_command(CLI::App& app);
Runner add_plan_command(CLI::App& app);
Runner add_export_command(CLI::App& app);
Runner add_validate_command(CLI::App& app);
Runner add_render_command(CLI::App& app);
Runner add_view_command(CLI::App& app);  // tools/eigenhand/view_command.cpp

}  // namespace eigenhand::cli
