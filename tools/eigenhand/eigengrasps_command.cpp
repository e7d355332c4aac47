// eigenhand eigengrasps fit POSTURES.csv [--design D] [-k K] [-o OUT.yaml]:
// eigengrasps by PCA of recorded postures (lib/planner/posture_pca.hpp),
// reporting the variance each component explains.
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "lib/io/number_format.hpp"
#include "lib/io/output_plan.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/planner/posture_pca.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/option_checks.hpp"
#include "tools/eigenhand/commands.hpp"

namespace eigenhand::cli {
namespace {

struct FitOptions {
  std::string postures;
  std::string design = data_path("designs/gripper2f");
  std::vector<std::string> package_path;  // --package-path
  int k = 2;
  std::string output;
  bool quiet = false;
};

std::string percent(double f) { return io::format_fixed(100.0 * f, 4) + "%"; }

int run_fit(const FitOptions& o) {
  const model::HandModel m = load_hand(o.design, {}, o.package_path);
  io::OutputPlan plan("eigengrasps fit");
  plan_design_inputs(plan, o.design, m);
  plan.input("postures", o.postures);
  plan.file("--output", o.output);
  const planner::PostureTable t = planner::read_postures_csv(o.postures, m);
  if (o.k < 1 || o.k > m.dofs())
    throw std::invalid_argument("-k must lie in [1, " + std::to_string(m.dofs()) + "] (design '" + m.name + "' has " +
                                std::to_string(m.dofs()) + " joints)");
  const planner::PcaFit f = planner::fit_eigengrasps(t.postures, o.k, m);

  std::ostringstream report;
  report << "eigengrasps fit: " << f.samples << " postures of design " << m.name << " (" << m.dofs() << " joints) from "
         << o.postures << "\n";
  report << "component  variance [rad^2]   explained   cumulative\n";
  double cumulative = 0;
  for (int i = 0; i < m.dofs(); ++i) {
    const double share = f.eigenvalues[i] / f.total_variance;
    cumulative += share;
    char line[128];
    std::snprintf(line, sizeof line, "%s%-8d %17.6e %11s %12s\n", i < o.k ? "*" : " ", i + 1, f.eigenvalues[i],
                  percent(share).c_str(), percent(cumulative).c_str());
    report << line;
  }
  double kept = 0;
  for (int i = 0; i < o.k; ++i) kept += f.eigenvalues[i] / f.total_variance;
  report << "(* kept: " << o.k << " eigengrasps explain " << percent(kept) << " of the variance)\n";

  if (!o.output.empty()) {
    std::ostringstream header;
    header << "GENERATED FILE: made by\n"
           << "    eigenhand eigengrasps fit " << o.postures << " --design " << o.design << " -k " << o.k << " -o "
           << o.output << "\n"
           << "principal components of " << f.samples << " postures (origin: their mean; amplitude limits: the\n"
           << "range of their amplitudes). Variance explained:";
    for (int i = 0; i < o.k; ++i) header << " pc" << i + 1 << " " << percent(f.eigengrasps.variance[static_cast<std::size_t>(i)]);
    header << ".";
    plan.put(o.output, planner::render_eigengrasps(f.eigengrasps, m, header.str()));
    plan.publish();
    report << "wrote " << o.output << "\n";
  }
  if (!o.quiet) std::cout << report.str();
  return kOk;
}

}  // namespace

Runner add_eigengrasps_command(CLI::App& app) {
  app.description(
      "Eigengrasp subspaces (thesis ch. 3). 'fit': principal components of recorded postures as eigengrasps.");
  app.require_subcommand(1);
  CLI::App* fit = app.add_subcommand(
      "fit",
      "PCA of recorded postures (a CSV with a header naming one column per joint of the design, one posture per row,\n"
      "radians): prints the variance each component explains and, with -o, writes the k leading components as an\n"
      "eigengrasp file (eigenhand-eigengrasps/1: origin = the mean posture, amplitude limits = the recorded range).\n"
      "Exit 0 on success, 2 on bad input (FILE:LINE: reason, nothing written).");
  auto o = std::make_shared<FitOptions>();
  fit->add_option("postures", o->postures, "posture CSV")->required();
  fit->add_option("--design", o->design, "design folder or YAML file (joint names and limits)")->capture_default_str();
  add_package_path_flag(*fit, o->package_path);
  fit->add_option("-k", o->k, "number of eigengrasps to keep")->check(finite_in(1, 1000, ""))->capture_default_str();
  fit->add_option("-o,--output", o->output, "eigengrasp file to write");
  fit->add_flag("--quiet,-q", o->quiet, "no report");
  return [o, fit]() -> int {
    if (fit->parsed()) return run_fit(*o);
    return kBadInput;
  };
}

}  // namespace eigenhand::cli
