// eigenhand sweep SPEC.yaml: the design-parameter grid sweep of thesis §6.4.1
// (lib/sweep), with checkpoints, threads and MPI ranks; writes sweep.csv,
// sweep.json and contour plots (tools/plot-sweep) into the output folder.
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "lib/io/output_plan.hpp"
#include "lib/io/run_cleanup.hpp"
#include "lib/io/input_error.hpp"
#include "lib/sweep/sweep_run.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/closing_options.hpp"
#include "tools/eigenhand/commands.hpp"
#include "tools/eigenhand/mpi_session.hpp"

namespace eigenhand::cli {
namespace {
namespace fs = std::filesystem;

struct SweepOptions {
  std::string spec = data_path("examples/sweep-sdm4f.yaml");
  std::string output;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool fresh = false, no_plots = false, quiet = false, no_search = false, force = false, allow_open_mesh = false;
  std::vector<std::string> package_path;  // --package-path
  ObjectUnits units;                      // --mesh-units/--mesh-scale: every object's, over the spec's units:
};

// The message and exit code of a failure, as guarded() gives them (every
// process reports its own).
int failure_code(std::exception_ptr e, std::string& message) {
  try {
    std::rethrow_exception(e);
  } catch (const io::InputError& x) {
    message = x.what();
    return kBadInput;
  } catch (const std::invalid_argument& x) {
    message = std::string("error: ") + x.what();
    return kBadInput;
  } catch (const std::exception& x) {
    message = std::string("internal error: ") + x.what();
    return kInternal;
  }
}

int run_sweep_command(const SweepOptions& o) {
  MpiSession mpi;
  const bool lead = mpi.rank() == 0;
  sweep::SweepSpec spec;
  std::string out;
  try {
    spec = sweep::load_sweep_spec(o.spec);
    spec.package_path = o.package_path;
    if (!o.units.units.empty() || o.units.scale > 0)
      for (auto& ob : spec.objects) ob.scale = o.units.metres();
    out = o.output.empty() ? spec.output : o.output;
    if (out.empty()) throw std::invalid_argument("give an output folder (-o, or output: in the spec)");
  } catch (const io::InputError& e) {
    if (lead) std::cerr << e.what() << "\n";
    return kBadInput;
  } catch (const std::invalid_argument& e) {
    if (lead) std::cerr << "error: " << e.what() << "\n";
    return kBadInput;
  }
  const sweep::SweepFiles f = sweep::sweep_files(out);
  const bool search = spec.search && !o.no_search;
  // Every process reports its own failure; all stop if any failed.
  int code = kOk;
  auto settle = [&](std::exception_ptr e) {
    if (e) {
      std::string message;
      code = failure_code(e, message);
      std::cerr << message << "\n";
    }
    code = mpi.max_over_ranks(code);
    return code == kOk && lead;
  };
  // The output folder is the sweep's own: new, empty, or holding only what
  // sweeps write (a stopped sweep resumes from its checkpoints in it).
  io::OutputPlan plan("sweep", o.force);
  try {
    plan.input("spec", o.spec);
    plan.input("design", spec.design);
    for (const auto& ob : spec.objects) plan.input("object", ob.mesh);
    plan.working_folder("--output", out, sweep::sweep_folder_entries());
    plan.file("sweep.csv", f.csv);
    plan.file("sweep.json", f.json);
    if (search) {
      plan.file("search.csv", f.search_csv);
      plan.file("search.json", f.search_json);
    }
  } catch (const std::exception&) {
    settle(std::current_exception());
    return code;
  }
  sweep::SweepRunOptions so;
  so.spec_file = o.spec;
  so.output = out;
  so.threads = o.threads;
  so.fresh = o.fresh;
  so.search = !o.no_search;
  so.allow_open_mesh = o.allow_open_mesh;
  so.warn = [](const std::string& w) { std::cerr << "warning: " << w << "\n"; };
  so.processes = {mpi.rank(), mpi.size(), mpi.active(), [&] { mpi.barrier(); }, settle};
  Progress progress("sweep", o.quiet || !lead);
  so.progress = [&](std::size_t d, std::size_t t) { progress.update(d, t); };
  so.progress_done = [&] { progress.finish(); };
  if (!o.quiet) so.report = [](const std::string& text) { std::cout << text << std::flush; };
  const sweep::SweepOutcome r = sweep::run(spec, so);
  if (!r.gathered) return code;

  plan.put(f.csv, sweep::sweep_csv(spec, r.cells, r.summary));
  plan.put(f.json, sweep::sweep_json(spec, r.cells, r.summary));
  std::string wrote = "wrote " + f.csv + "\nwrote " + f.json + "\n";
  if (r.search) {
    plan.put(f.search_csv, sweep::search_csv(spec, *r.search));
    plan.put(f.search_json, sweep::search_json(spec, *r.search, r.summary));
    wrote += "wrote " + f.search_csv + "\nwrote " + f.search_json + "\n";
  }
  plan.publish();
  if (!o.quiet) std::cout << wrote;
  if (!o.no_plots && spec.axes.size() >= 1) {
    fs::create_directories(f.plots);
    std::cout << std::flush;
    if (io::run_child({"/usr/bin/python3", data_path("tools/plot-sweep"), f.csv, (fs::path(f.plots) / "sweep").string()},
                      o.quiet) != 0) {
      std::cerr << "plotting failed (is python3-matplotlib installed? see tools/setup.sh); the CSV and JSON are "
                   "written\n";
      return kInternal;
    }
  }
  return kOk;
}

}  // namespace

Runner add_sweep_command(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  app.description(
      "Design sweep (thesis §6.4.1, Figure 6.4): for every cell of the spec's grid of design parameters (e.g. torque\n"
      "ratio x stiffness ratio), reload the design with the cell's values and re-run the closing analysis of every\n"
      "candidate grasp of every object; count the stable grasps per object, normalize each object by its best cell\n"
      "and average over objects. Writes OUT/sweep.csv (one row per cell and object, then the cell's average; failed\n"
      "cells are rows with status failed), OUT/sweep.json (best cell overall and per object) and contour plots\n"
      "OUT/plots/sweep-*.png|svg (tools/plot-sweep re-plots from the CSV). Every finished cell is saved at once in\n"
      "OUT/cells/: a sweep stopped at any point (Ctrl-C, kill) resumes where it stopped when run again.\n"
      "Deterministic: identical files for any --threads, and under MPI (mpirun -np N eigenhand sweep SPEC) for any\n"
      "number of ranks, which share the cells. With a search: section, an NLopt search (DIRECT-L or CRS2, then BOBYQA\n"
      "or COBYLA) over the parameters follows on rank 0, normalized by the grid's best; OUT/search.csv lists every\n"
      "evaluation, OUT/search.json its best beside the grid's. Exit 0, 2 on bad input, 1 on an internal failure.");
  app.add_option("spec", o->spec, "sweep spec (eigenhand-sweep/1 YAML)")->capture_default_str();
  app.add_option("-o,--output", o->output, "output folder (default: the spec's output)");
  app.add_option("--threads", o->threads, "worker threads per process")->check(CLI::Range(1, 1024))->capture_default_str();
  add_allow_open_mesh_flag(app, o->allow_open_mesh);
  add_package_path_flag(app, o->package_path);
  add_object_units_flags(app, o->units);
  app.add_flag("--fresh", o->fresh, "discard the checkpoint of an earlier run and start over");
  app.add_flag("--no-plots", o->no_plots, "write the CSV and JSON only");
  app.add_flag("--no-search", o->no_search, "skip the spec's continuous search (search:)");
  app.add_flag("--force", o->force, "use an output folder that holds other files too (they are kept)");
  app.add_flag("--quiet,-q", o->quiet, "no progress, no summary");
  return [o] { return run_sweep_command(*o); };
}

}  // namespace eigenhand::cli
