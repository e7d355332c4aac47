// eigenhand optimize SPEC.yaml: the global design QP over a pool (thesis
// §6.4.2-6.4.3) and the export of the optimized gripper.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include "lib/design/design_writer.hpp"
#include "lib/design/optimize_report.hpp"
#include "lib/io/atomic_file.hpp"
#include "lib/io/input_error.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/pool/transpose.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/commands.hpp"

namespace eigenhand::cli {
namespace {
namespace fs = std::filesystem;

struct OptimizeOptions {
  std::string spec = data_path("examples/gripper2f-household.yaml");
  std::string design, pool, output, backend;
  bool transpose = false, no_transpose = false, strict = false, no_plot = false, quiet = false;
};

// Replaces `folder` by the fully written `staging` folder in one rename (the
// previous result, if any, is removed only once the new one is complete).
void publish_folder(const fs::path& staging, const fs::path& folder) {
  const fs::path old = folder.string() + ".old";
  fs::remove_all(old);
  if (fs::exists(folder)) fs::rename(folder, old);
  fs::rename(staging, folder);
  fs::remove_all(old);
}

int run_optimize(const OptimizeOptions& o) {
  design::OptimizeSpec spec = design::load_optimize_spec(o.spec);
  if (!o.design.empty()) spec.design = o.design;
  if (!o.pool.empty()) spec.pool = o.pool;
  if (!o.output.empty()) spec.output = o.output;
  if (!o.backend.empty()) spec.backend = o.backend == "ipm" ? design::DesignBackend::ipm : design::DesignBackend::ipopt;
  if (o.transpose) spec.transpose = true;
  if (o.no_transpose) spec.transpose = false;
  if (o.strict) spec.strict = true;

  const model::HandModel m = model::load_design(spec.design);
  pool::Pool p = pool::load_pool(spec.pool, m);
  if (spec.transpose) {  // the thesis' pool went from 70 to 140 grasps this way
    const pool::TransposeMap map = pool::transpose_map(m);
    const std::size_t n = p.grasps.size();
    for (std::size_t i = 0; i < n; ++i) p.grasps.push_back(pool::transpose_grasp(map, p.grasps[i]));
  }
  const design::DesignSpec ds = design::resolve_design_spec(spec, m);
  const std::vector<double> base = design::baseline_values(spec, m);

  design::DesignProblem problem;
  try {
    problem = design::build_design_problem(m, p, ds);
  } catch (const std::invalid_argument& e) {
    throw io::InputError(spec.file, 0, e.what());
  }
  if (!o.quiet)
    std::cerr << "optimize: " << problem.qp.blocks.size() << " grasps (" << problem.excluded.size() << " left out), "
              << ds.free.size() << " free parameters, backend " << design::to_string(spec.backend) << "\n";
  const design::DesignSolution sol = design::solve_design(problem, spec.backend);
  if (sol.solver.status != solvers::QpStatus::optimal) {
    std::cerr << "optimize: the solver did not reach an optimum: " << solvers::to_string(sol.solver.status) << " ("
              << sol.solver.message << "); nothing written\n";
    return kInternal;
  }
  design::OptimizeOutcome out;
  out.model = &m;
  out.pool = &p;
  out.spec = &ds;
  out.problem = &problem;
  out.solution = &sol;
  out.backend = design::to_string(spec.backend);
  out.baseline_p.resize(static_cast<Eigen::Index>(ds.free.size()));
  for (std::size_t k = 0; k < ds.free.size(); ++k) out.baseline_p[static_cast<Eigen::Index>(k)] = base[static_cast<std::size_t>(ds.free[k])];
  out.baseline_residual = design::fixed_design_residuals(problem, out.baseline_p);
  out.optimized_residual = design::fixed_design_residuals(problem, sol.p);

  std::vector<double> values = m.parameter_values();
  for (std::size_t k = 0; k < ds.free.size(); ++k) values[static_cast<std::size_t>(ds.free[k])] = sol.p[static_cast<Eigen::Index>(k)];

  // Everything goes to a staging folder first; the output folder appears whole.
  const fs::path folder(spec.output);
  if (folder.has_parent_path()) fs::create_directories(folder.parent_path());
  std::string tmpl = folder.string() + ".tmpXXXXXX";
  if (!mkdtemp(tmpl.data())) throw std::runtime_error(folder.string() + ": cannot create a staging folder");
  const fs::path staging(tmpl);
  // mkdtemp makes it 0700; the published folder is readable like the files in it (0644, io::write_file_atomically).
  fs::permissions(staging, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read |
                               fs::perms::others_exec);
  try {
    io::write_file_atomically((staging / "params.yaml").string(), design::render_params_yaml(out));
    io::write_file_atomically((staging / "params.json").string(), design::render_params_json(out));
    io::write_file_atomically((staging / "per_grasp.csv").string(), design::render_per_grasp_csv(out));
    fs::create_directories(staging / m.name);
    design::write_design_folder(m, values,
                                "# " + m.name + " with parameters from eigenhand optimize " + fs::path(spec.file).filename().string() + "\n",
                                (staging / m.name).string());
    if (!o.no_plot) {
      const std::string cmd = "/usr/bin/python3 '" + data_path("tools/plot_per_grasp.py") + "' '" +
                              (staging / "per_grasp.csv").string() + "' '" + (staging / "per_grasp").string() + "'";
      if (std::system(cmd.c_str()) != 0) throw std::runtime_error("plotting failed (is python3-matplotlib installed? see tools/setup.sh)");
    }
    publish_folder(staging, folder);
  } catch (...) {
    fs::remove_all(staging);
    throw;
  }
  if (!o.quiet) std::cout << design::render_params_yaml(out) << "written to " << folder.string() << "/\n";
  return kOk;
}

}  // namespace

Runner add_optimize_command(CLI::App& app) {
  auto o = std::make_shared<OptimizeOptions>();
  app.description(
      "Global design optimization (thesis §6.4.2): tendon routes and joint stiffnesses that bring a whole pool closest to\n"
      "equilibrium, in one convex QP (a provable global optimum). Writes params.yaml/.json, per_grasp.csv, per_grasp.png/.svg\n"
      "and an optimized design folder that 'eigenhand analyze --design' loads. Flags override the spec.");
  app.add_option("spec", o->spec, "optimize spec (eigenhand-optimize/1)")->capture_default_str();
  app.add_option("--design", o->design, "design folder or YAML");
  app.add_option("--pool", o->pool, "grasp pool");
  app.add_option("--output,-o", o->output, "output folder");
  app.add_option("--backend", o->backend, "ipopt (reference) or ipm (structure-exploiting)")->check(CLI::IsMember({"ipopt", "ipm"}));
  app.add_flag("--transpose", o->transpose, "add each grasp's transpose (fingers swapped)");
  app.add_flag("--no-transpose", o->no_transpose, "do not add transposes");
  app.add_flag("--strict", o->strict, "stop at the first grasp that is not form-closed");
  app.add_flag("--no-plot", o->no_plot, "skip per_grasp.png/.svg");
  app.add_flag("--quiet,-q", o->quiet, "print nothing on success");
  return [o] { return run_optimize(*o); };
}

}  // namespace eigenhand::cli
