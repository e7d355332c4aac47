// Design sweeps (thesis §6.4.1, Figure 6.4): for every cell of a grid of design
// parameters (e.g. torque ratio x stiffness ratio), reload the design with
// the cell's values, re-run the closing analysis of every candidate grasp of
// every object (both the pre-contact posture and the forces depend on the
// parameters) and count the stable grasps per object.
//
// Each candidate's approach (the hand at rest moving in until it nearly
// touches) is computed once and shared by every cell whose hand is the same
// at rest (sim::approach_fingerprint: rest link poses, link meshes, axes), so
// a sweep over ratios that leave the rest posture alone approaches once.
//
// Work is shared by threads candidate by candidate, and by processes (MPI
// ranks, or any runs given a rank) cell by cell. Each finished cell is saved
// at once as one small file in the checkpoint folder (written whole or not at
// all), so a sweep stopped at any moment resumes without redoing finished
// cells; the files carry a fingerprint of the spec, the design and the
// meshes, and a file of another sweep is never reused. Results depend only on
// the inputs: identical for any thread or process count.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "lib/geometry/mesh.hpp"
#include "lib/sweep/sweep_spec.hpp"

namespace eigenhand::sweep {

struct ObjectCounts {
  int candidates = 0;       // analysed
  int touched = 0;          // the hand touched the object (thesis' #G counts these)
  int stable = 0;           // closing status stable
  int solver_failures = 0;  // closings that ended in solver_failure (counted, not stable)
};

struct CellResult {
  int cell = -1;
  std::vector<double> values;  // one per axis
  bool ok = false;
  std::string message;               // why a cell failed; notes otherwise
  std::vector<ObjectCounts> objects;  // spec order
};

struct SweepSettings {
  int threads = 1;
  int rank = 0, ranks = 1;     // this process computes the cells with cell % ranks == rank
  std::string checkpoint_dir;  // "": keep nothing on disk
  // Called from the calling thread, about 5 times a second: candidates done
  // and to do in this process (resumed cells excluded).
  std::function<void(std::size_t, std::size_t)> progress;
};

struct SweepRun {
  std::vector<CellResult> cells;  // this process's cells, in cell order
  int resumed = 0;                // cells read back from the checkpoint
  int computed = 0;
};

// Meshes in spec.objects order. Throws io::InputError for a grid parameter
// the design does not have; a cell whose values the design refuses (out of
// bounds) is a failed cell.
SweepRun run_sweep(const SweepSpec& spec, const std::vector<geometry::Mesh>& meshes, const SweepSettings& settings);

// Fingerprint of a sweep's inputs (the spec's data but its search: and
// output: sections, every file of the design's folder, the meshes' vertices
// and triangles), as 16 hex digits.
std::string sweep_fingerprint(const SweepSpec& spec, const std::vector<geometry::Mesh>& meshes);

// The checkpoint file of one cell, and reading one back (false if missing,
// malformed, or of another fingerprint).
std::string cell_file(const std::string& dir, int cell);
bool read_cell(const std::string& path, const std::string& fingerprint, const SweepSpec& spec, CellResult& out);

// Removes the checkpoint files ("<prefix>NNNNNN.txt") of folder `dir`, and
// nothing else (a missing folder is no error).
void remove_checkpoints(const std::string& dir, const std::string& prefix);

}  // namespace eigenhand::sweep
