// eigenhand: design and analysis of underactuated compliant hands.
// Exit codes: 0 success, 2 bad input (file, flag or value), 1 internal failure.
#include <iostream>
#include <map>

#include "lib/io/run_cleanup.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/commands.hpp"
#include "tools/eigenhand/version.hpp"
#include "tools/eigenhand/option_checks.hpp"

int main(int argc, char** argv) {
  // Before any thread starts: a stop signal removes the run's staged outputs and its child processes.
  eigenhand::io::install_signal_cleanup();
  CLI::App app{"eigenhand: quasistatic analysis and design optimization of underactuated, compliant robotic hands.\n"
               "Run 'eigenhand COMMAND --help' for the flags of a command."};
  app.require_subcommand(0, 1);
  app.fallthrough();  // --progress may follow the command
  app.set_version_flag("--version", [] { return eigenhand::cli::version_text(); }, "print the version, the build and its libraries' versions");
  std::string progress = "auto";
  app.add_option("--progress", progress, "progress on stderr: auto (a bar on a terminal, else a line every 5 s), bar, lines or none")
      ->check(CLI::IsMember({"auto", "bar", "lines", "none"}))
      ->capture_default_str();
  std::map<CLI::App*, eigenhand::cli::Runner> runners;
  CLI::App* analyze = app.add_subcommand("analyze", "Which grasps of a pool this hand holds (per-grasp equilibrium QP, thesis §6.3)");
  runners[analyze] = eigenhand::cli::add_analyze_command(*analyze);
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks on the shipped data (not tests); see 'bench --help'");
  runners[bench] = eigenhand::cli::add_bench_command(*bench);
  CLI::App* optimize = app.add_subcommand("optimize", "Global design optimization of tendon routes and stiffnesses over a pool (thesis §6.4.2)");
  runners[optimize] = eigenhand::cli::add_optimize_command(*optimize);
  if (CLI::App* pool = app.add_subcommand("pool", "Build grasp pools (build-planar: close the fingers on planar objects); see 'pool --help'")) runners[pool] = eigenhand::cli::add_pool_command(*pool);
  if (CLI::App* quality = app.add_subcommand("quality", "Grasp wrench space epsilon and volume of every grasp of a pool (thesis §2.1.3); prune below an epsilon")) runners[quality] = eigenhand::cli::add_quality_command(*quality);
  if (CLI::App* stiffness = app.add_subcommand("stiffness", "Grasp stiffness, compliance, controllable internal forces and manipulability of the stable grasps of a pool")) runners[stiffness] = eigenhand::cli::add_stiffness_command(*stiffness);
  if (CLI::App* simulate = app.add_subcommand("simulate", "Close the hand on an object quasistatically (thesis Algorithm 2); dump the posture trace")) runners[simulate] = eigenhand::cli::add_simulate_command(*simulate);
  if (CLI::App* candidates = app.add_subcommand("candidates", "Candidate grasps of objects (thesis Figure 6.2), each closed and judged; pools + Table 6.1")) runners[candidates] = eigenhand::cli::add_candidates_command(*candidates);
  if (CLI::App* sweep = app.add_subcommand("sweep", "Design sweep over a grid of design parameters, every candidate re-closed (thesis §6.4.1, Fig. 6.4)")) runners[sweep] = eigenhand::cli::add_sweep_command(*sweep);
  if (CLI::App* exp = app.add_subcommand("export", "Export a design (and an object) to other tools' formats; 'export mjcf': MuJoCo")) runners[exp] = eigenhand::cli::add_export_command(*exp);
  if (CLI::App* validate = app.add_subcommand("validate", "Dynamic validation in MuJoCo of quasistatic verdicts: one grasp, or --table (thesis Table 6.1)")) runners[validate] = eigenhand::cli::add_validate_command(*validate);
  if (CLI::App* eg = app.add_subcommand("eigengrasps", "Eigengrasp subspaces (thesis ch. 3): 'eigengrasps fit' = PCA of recorded postures")) runners[eg] = eigenhand::cli::add_eigengrasps_command(*eg);
  if (CLI::App* plan = app.add_subcommand("plan", "Eigengrasp grasp planning (thesis ch. 4): annealing over palm pose + amplitudes, close the best, pool the form-closed")) runners[plan] = eigenhand::cli::add_plan_command(*plan);
  if (CLI::App* render = app.add_subcommand("render", "Pictures of grasps (SVG, PNG): four views with contacts, cones and forces; contact sheets of pools; closings")) runners[render] = eigenhand::cli::add_render_command(*render);
  if (CLI::App* view = app.add_subcommand("view", "An interactive 3-D HTML page of grasps (three.js inlined): hand, object, contacts, cones, forces, closing")) runners[view] = eigenhand::cli::add_view_command(*view);
  if (CLI::App* contact = app.add_subcommand("contact", "Soft-finger torsion e_z of a contact from curvatures and materials (thesis ch. 7.3, App. C)")) runners[contact] = eigenhand::cli::add_contact_command(*contact);
  eigenhand::cli::require_finite_numbers(app);  // after every command registered its options
  eigenhand::cli::show_shipped_defaults(app);
  eigenhand::cli::add_help_examples(app);
  if (eigenhand::cli::refuse_nan_arguments(argc, argv) != eigenhand::cli::kOk) return eigenhand::cli::kBadInput;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : eigenhand::cli::kBadInput;
  }
  eigenhand::cli::set_progress_mode(eigenhand::cli::progress_mode_from_string(progress));
  for (const auto& [sub, run] : runners)
    if (sub->parsed()) return eigenhand::cli::guarded(run);
  std::cout << app.help();
  return 0;
}
