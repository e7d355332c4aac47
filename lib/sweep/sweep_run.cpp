#include "lib/sweep/sweep_run.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "lib/io/elapsed.hpp"
#include "lib/sim/object_mesh.hpp"

namespace eigenhand::sweep {
namespace fs = std::filesystem;
namespace {

std::vector<geometry::Mesh> load_meshes(const SweepSpec& spec, const SweepRunOptions& o) {
  std::vector<geometry::Mesh> meshes;
  sim::ObjectMeshOptions mo;
  mo.allow_open = o.allow_open_mesh;
  mo.warn = o.warn;
  for (const auto& ob : spec.objects) {
    mo.scale = ob.scale;
    meshes.push_back(sim::load_object_mesh(ob.mesh, mo));
  }
  return meshes;
}

// This process's cells, checkpointed as they finish.
SweepRun run_share(const SweepSpec& spec, const std::vector<geometry::Mesh>& meshes, const SweepFiles& f,
                   const SweepRunOptions& o) {
  const SweepProcesses& p = o.processes;
  if (o.fresh && p.rank == 0) {
    // Only the checkpoints' own files: nothing else in the folder is touched.
    remove_checkpoints(f.cells, "cell-");
    remove_checkpoints(f.search_checkpoint, "evaluation-");
  }
  if (p.barrier) p.barrier();
  SweepSettings st;
  st.threads = o.threads;
  st.rank = p.rank;
  st.ranks = p.ranks;
  st.checkpoint_dir = f.cells;
  st.progress = o.progress;
  if (p.rank == 0 && o.report) o.report(sweep_start_text(spec, o.spec_file, o.threads, p.launched ? p.ranks : 0));
  const auto t0 = std::chrono::steady_clock::now();
  SweepRun run = run_sweep(spec, meshes, st);
  if (o.progress_done) o.progress_done();
  if (p.rank == 0 && o.report) o.report(sweep_share_text(run, f.cells, io::seconds_since(t0)));
  return run;
}

// Every cell, from the checkpoint folder (the other processes' too).
std::vector<CellResult> gather_cells(const SweepSpec& spec, const std::vector<geometry::Mesh>& meshes,
                                     const SweepFiles& f) {
  const std::string fingerprint = sweep_fingerprint(spec, meshes);
  std::vector<CellResult> cells(static_cast<std::size_t>(spec.cells()));
  for (int c = 0; c < spec.cells(); ++c)
    if (!read_cell(cell_file(f.cells, c), fingerprint, spec, cells[static_cast<std::size_t>(c)]))
      throw std::runtime_error("cell " + std::to_string(c) + " is missing from " + f.cells);
  return cells;
}

// The continuous search, normalized per object by the grid's best cell.
SearchResult run_search(const SweepSpec& spec, const std::vector<geometry::Mesh>& meshes, const SweepOutcome& grid,
                        const SweepFiles& f, const SweepRunOptions& o) {
  std::vector<int> reference(spec.objects.size(), 0);
  for (std::size_t k = 0; k < spec.objects.size(); ++k)
    if (grid.summary.best_per_object[k] >= 0)
      reference[k] = grid.cells[static_cast<std::size_t>(grid.summary.best_per_object[k])].objects[k].stable;
  SearchSettings ss = *spec.search;
  ss.threads = o.threads;
  ss.checkpoint_dir = f.search_checkpoint;
  return search_design(spec, meshes, reference, ss, [&](const SearchEvaluation& e) {
    if (o.report) o.report(search_evaluation_text(e));
  });
}

}  // namespace

SweepFiles sweep_files(const std::string& output) {
  const fs::path out(output);
  return {(out / "sweep.csv").string(),   (out / "sweep.json").string(),        (out / "search.csv").string(),
          (out / "search.json").string(), (out / "cells").string(), (out / "search-checkpoint").string(),
          (out / "plots").string()};
}

std::vector<std::string> sweep_folder_entries() {
  return {"sweep.csv", "sweep.json", "search.csv", "search.json", "cells/", "search-checkpoint/", "plots/"};
}

SweepOutcome run(const SweepSpec& spec, const SweepRunOptions& o) {
  const SweepFiles f = sweep_files(o.output);
  SweepOutcome out;
  std::vector<geometry::Mesh> meshes;
  std::exception_ptr failure;
  try {
    meshes = load_meshes(spec, o);
    const SweepRun share = run_share(spec, meshes, f, o);
    out.computed = share.computed;
    out.resumed = share.resumed;
  } catch (...) {
    failure = std::current_exception();
  }
  if (o.processes.settle) {
    if (!o.processes.settle(failure)) return out;
  } else {
    if (failure) std::rethrow_exception(failure);
    if (o.processes.rank != 0) return out;
  }
  out.gathered = true;
  out.cells = gather_cells(spec, meshes, f);
  out.summary = summarize(spec, out.cells);
  if (o.report) o.report(sweep_summary_text(spec, out.cells, out.summary));
  if (spec.search && o.search) {
    out.search = run_search(spec, meshes, out, f, o);
    if (o.report) o.report(search_summary_text(*out.search, out.summary));
  }
  return out;
}

}  // namespace eigenhand::sweep
