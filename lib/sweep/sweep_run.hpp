// `eigenhand sweep` as a library call: the objects' meshes loaded, this
// process's share of the grid computed (lib/sweep/sweep.hpp, checkpointed in
// OUT/cells/), then on the first process every cell gathered back from the
// checkpoint folder (the other processes' too), summarized
// (lib/sweep/sweep_report.hpp), and the spec's continuous search run
// (lib/sweep/design_search.hpp, checkpointed in OUT/search-checkpoint/),
// normalized by the grid's best cell per object.
#pragma once

#include <exception>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lib/sweep/design_search.hpp"
#include "lib/sweep/sweep.hpp"
#include "lib/sweep/sweep_report.hpp"

namespace eigenhand::sweep {

// The files of a sweep's output folder.
struct SweepFiles {
  std::string csv, json, search_csv, search_json;  // OUT/sweep.csv, ... OUT/search.json
  std::string cells, search_checkpoint, plots;     // OUT/cells, OUT/search-checkpoint, OUT/plots
};
SweepFiles sweep_files(const std::string& output);
// The names a sweep writes into its folder (what else may be there is another's).
std::vector<std::string> sweep_folder_entries();

// The processes that share the grid (MPI ranks); one by default.
struct SweepProcesses {
  int rank = 0, ranks = 1;
  bool launched = false;             // several processes were started together (the report names their count)
  std::function<void()> barrier;     // every process waits for all; empty: nothing to wait for
  // Called on every process once its share is done, with its failure (null
  // if none); returns whether this process goes on to gather (the first
  // process, when no process failed). Empty: a failure is rethrown, and
  // only process 0 goes on.
  std::function<bool(std::exception_ptr)> settle;
};

struct SweepRunOptions {
  std::string spec_file;  // named in the report
  std::string output;     // the output folder
  int threads = 1;
  bool fresh = false;       // remove this folder's checkpoints first (process 0)
  bool search = true;       // run the spec's search: section, if it has one
  bool allow_open_mesh = false;
  std::function<void(const std::string&)> warn;  // mesh warnings, one line each
  SweepProcesses processes;
  // Progress of this process's share (candidates done, to do), and its end.
  std::function<void(std::size_t, std::size_t)> progress;
  std::function<void()> progress_done;
  // Report text as the run goes (process 0 only): the start, this
  // process's share, the grid's summary, each search evaluation, the
  // search's best. Empty: silent.
  std::function<void(const std::string&)> report;
};

struct SweepOutcome {
  bool gathered = false;  // false on processes that stop after their share
  std::vector<CellResult> cells;  // every cell of the grid, in cell order
  SweepSummary summary;
  std::optional<SearchResult> search;  // when the spec has one and options.search
  int computed = 0, resumed = 0;       // this process's share
};

// Throws io::InputError for unreadable or refused meshes and parameters the
// design does not have (through settle when given), std::runtime_error
// when a cell is missing from the checkpoint folder at the gathering.
SweepOutcome run(const SweepSpec& spec, const SweepRunOptions& options);

}  // namespace eigenhand::sweep
