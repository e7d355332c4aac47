// eigenhand sweep SPEC.yaml: the design-parameter grid sweep of thesis §6.4.1
// (lib/sweep), with checkpoints, threads and MPI ranks; writes sweep.csv,
// sweep.json and contour plots (tools/plot-sweep) into the output folder.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "lib/io/output_plan.hpp"
#include "lib/io/run_cleanup.hpp"
#include "lib/io/input_error.hpp"
#include "lib/sweep/sweep_report.hpp"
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

std::string cell_text(const sweep::SweepSpec& spec, int cell) {
  std::string t;
  const auto v = spec.cell_values(cell);
  for (std::size_t k = 0; k < v.size(); ++k) t += (k ? ", " : "") + spec.axes[k].parameter + " " + num(v[k]);
  return t;
}

int run_sweep_command(const SweepOptions& o) {
  MpiSession mpi;
  const bool lead = mpi.rank() == 0;
  int code = kOk;
  std::string failure;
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
  const std::string cells_dir = (fs::path(out) / "cells").string();
  const std::string search_dir = (fs::path(out) / "search-checkpoint").string();
  const std::string csv = (fs::path(out) / "sweep.csv").string(), json = (fs::path(out) / "sweep.json").string();
  const std::string scsv = (fs::path(out) / "search.csv").string(), sjson = (fs::path(out) / "search.json").string();
  // The output folder is the sweep's own: new, empty, or holding only what
  // sweeps write (a stopped sweep resumes from its checkpoints in it).
  io::OutputPlan plan("sweep", o.force);
  std::vector<geometry::Mesh> meshes;
  sweep::SweepRun run;
  try {
    plan.input("spec", o.spec);
    plan.input("design", spec.design);
    for (const auto& ob : spec.objects) plan.input("object", ob.mesh);
    plan.working_folder("--output", out,
                        {"sweep.csv", "sweep.json", "search.csv", "search.json", "cells/", "search-checkpoint/", "plots/"});
    plan.file("sweep.csv", csv);
    plan.file("sweep.json", json);
    if (spec.search && !o.no_search) {
      plan.file("search.csv", scsv);
      plan.file("search.json", sjson);
    }
    for (const auto& ob : spec.objects) meshes.push_back(load_object(ob.mesh, o.allow_open_mesh, ob.scale));
    if (o.fresh && lead) {
      // Only the checkpoints' own files: nothing else in the folder is touched.
      sweep::remove_checkpoints(cells_dir, "cell-");
      sweep::remove_checkpoints(search_dir, "evaluation-");
    }
    mpi.barrier();
    sweep::SweepSettings st;
    st.threads = o.threads;
    st.rank = mpi.rank();
    st.ranks = mpi.size();
    st.checkpoint_dir = cells_dir;
    Progress progress("sweep", o.quiet || !lead);
    st.progress = [&](std::size_t d, std::size_t t) { progress.update(d, t); };
    if (lead && !o.quiet) {
      int total = 0;
      for (const auto& ob : spec.objects) total += ob.count;
      std::cout << "sweep " << o.spec << ": " << spec.cells() << " cells x " << total << " candidates ("
                << spec.objects.size() << " objects), " << o.threads << " thread(s)"
                << (mpi.active() ? " x " + std::to_string(mpi.size()) + " ranks" : std::string()) << "\n";
    }
    const auto t0 = std::chrono::steady_clock::now();
    run = sweep::run_sweep(spec, meshes, st);
    progress.finish();
    if (lead && !o.quiet)
      std::printf("rank 0: %d cells computed, %d resumed from %s in %.1f s\n", run.computed, run.resumed,
                  cells_dir.c_str(), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  } catch (const io::InputError& e) {
    failure = e.what();
    code = kBadInput;
  } catch (const std::invalid_argument& e) {
    failure = std::string("error: ") + e.what();
    code = kBadInput;
  } catch (const std::exception& e) {
    failure = std::string("internal error: ") + e.what();
    code = kInternal;
  }
  if (!failure.empty()) std::cerr << failure << "\n";
  code = mpi.max_over_ranks(code);
  if (code != kOk || !lead) return code;

  // Rank 0 gathers every cell from the checkpoint folder (other ranks' too).
  const std::string fingerprint = sweep::sweep_fingerprint(spec, meshes);
  std::vector<sweep::CellResult> cells(static_cast<std::size_t>(spec.cells()));
  for (int c = 0; c < spec.cells(); ++c)
    if (!sweep::read_cell(sweep::cell_file(cells_dir, c), fingerprint, spec, cells[static_cast<std::size_t>(c)])) {
      std::cerr << "internal error: cell " << c << " is missing from " << cells_dir << "\n";
      return kInternal;
    }
  const sweep::SweepSummary s = sweep::summarize(spec, cells);
  plan.put(csv, sweep::sweep_csv(spec, cells, s));
  plan.put(json, sweep::sweep_json(spec, cells, s));
  if (!o.quiet) {
    std::cout << "cells: " << spec.cells() << ", failed: " << s.failed << "\n";
    if (s.best >= 0)
      std::cout << "best overall: cell " << s.best << " (" << cell_text(spec, s.best) << "), average normalized "
                << num(s.average[static_cast<std::size_t>(s.best)]) << "\n";
    for (std::size_t k = 0; k < spec.objects.size(); ++k) {
      const int c = s.best_per_object[k];
      if (c < 0) continue;
      std::cout << "best for " << spec.objects[k].name << ": cell " << c << " (" << cell_text(spec, c) << "), "
                << cells[static_cast<std::size_t>(c)].objects[k].stable << " stable of "
                << cells[static_cast<std::size_t>(c)].objects[k].candidates << "\n";
    }
  }
  std::string wrote = "wrote " + csv + "\nwrote " + json + "\n";
  if (!o.quiet && spec.axes.size() == 2 && spec.axes[0].parameter == "torque_ratio" &&
      spec.axes[1].parameter == "stiffness_ratio")
    std::cout << "the thesis' best (§6.4.1): torque_ratio 0.6, stiffness_ratio 0.3\n";
  if (spec.search && !o.no_search) {
    // The continuous search (rank 0 only), normalized by the grid's best.
    std::vector<int> reference(spec.objects.size(), 0);
    for (std::size_t k = 0; k < spec.objects.size(); ++k)
      if (s.best_per_object[k] >= 0) reference[k] = cells[static_cast<std::size_t>(s.best_per_object[k])].objects[k].stable;
    sweep::SearchSettings ss = *spec.search;
    ss.threads = o.threads;
    ss.checkpoint_dir = search_dir;
    const sweep::SearchResult r = sweep::search_design(spec, meshes, reference, ss, [&](const sweep::SearchEvaluation& e) {
      if (o.quiet) return;
      std::cout << "search " << e.stage << " #" << e.cell.cell << ":";
      for (double v : e.x) std::cout << " " << num(v);
      std::cout << "  objective " << num(e.objective) << ", average " << num(e.average) << "\n" << std::flush;
    });
    plan.put(scsv, sweep::search_csv(spec, r));
    plan.put(sjson, sweep::search_json(spec, r, s));
    if (!o.quiet && r.best_average >= 0) {
      const auto& b = r.evaluations[static_cast<std::size_t>(r.best_average)];
      std::cout << "search (" << r.message << "): best average " << num(b.average) << " at";
      for (std::size_t k = 0; k < b.x.size(); ++k) std::cout << " " << r.parameters[k] << " " << num(b.x[k]);
      if (s.best >= 0) std::cout << "; the grid's best cell: " << num(s.average[static_cast<std::size_t>(s.best)]);
      std::cout << "\n";
    }
    wrote += "wrote " + scsv + "\nwrote " + sjson + "\n";
  }
  plan.publish();
  if (!o.quiet) std::cout << wrote;
  if (!o.no_plots && spec.axes.size() >= 1) {
    const fs::path plots = fs::path(out) / "plots";
    fs::create_directories(plots);
    std::cout << std::flush;
    if (io::run_child({"/usr/bin/python3", data_path("tools/plot-sweep"), csv, (plots / "sweep").string()}, o.quiet) != 0) {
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
