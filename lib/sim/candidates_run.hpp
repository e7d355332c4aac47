// `eigenhand candidates` as a library call: the candidate grasps of each
// object (lib/sim/candidates.hpp) closed, counted per object in the form of
// the thesis' Table 6.1 (#G, %G, time), and rendered as the candidate CSV,
// the per-object table and one eigenhand-pool/1 pool text per object.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lib/model/hand_model.hpp"
#include "lib/sim/candidates.hpp"
#include "lib/sim/candidates_report.hpp"
#include "lib/sim/object_mesh.hpp"

namespace eigenhand::sim {

struct CandidatesRequest {
  std::vector<std::string> object_files;  // object meshes, in report order
  ObjectMeshOptions object;
  CandidateSettings settings;
  std::string command;  // the command line each pool's header names
  // A ranking of each object's stable candidates (candidates_report.hpp,
  // rank_candidates): when set, or when top > 0 (then by epsilon), each pool
  // holds the ranked candidates best first, at most `top` of them (0: all
  // stable ones), and the table a line per object naming its best. Unset
  // with top 0: the pool holds every touched candidate in pose order.
  std::optional<RankBy> rank_by;
  int top = 0;
  // Called from the calling thread: an object's closings begin, progress
  // (done, total) within it, and they end.
  std::function<void(std::size_t object)> object_begin, object_end;
  std::function<void(std::size_t, std::size_t)> progress;
};

struct ObjectCandidates {
  std::string name;  // the mesh file's name without its extension
  std::string file;
  std::vector<CandidateResult> results;  // pose order
  std::vector<double> stiffness;         // per result: candidate_stiffness, N/m (NaN: none)
  std::vector<std::size_t> ranked;       // the stable results, best first (by epsilon unless rank_by says otherwise)
  int miss = 0, touched = 0, stable = 0;
  double seconds = 0;     // wall time of the object's candidates
  std::string pool_text;  // the touched candidates as a pool; empty when none touched
};

struct CandidatesOutcome {
  std::vector<ObjectCandidates> objects;  // request order
  std::string table;  // header lines and one row per object
  std::string csv;    // every candidate, misses included
};

// Throws io::InputError for an object mesh that cannot be read or is
// refused, std::invalid_argument for invalid settings (before any closing).
CandidatesOutcome run_candidate_grasps(const model::HandModel& m, const CandidatesRequest& r);

}  // namespace eigenhand::sim
