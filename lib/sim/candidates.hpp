// Candidate grasps after the thesis (§6.3.2, Figure 6.2): the hand approaches
// along each axis of the object's bounding box, in both directions, with its
// closing axis aligned with each of the two other axes, from offsets spread
// over the face it approaches (a Halton sequence, so any count is evenly
// spread and reproducible). It advances until a link comes within two contact
// tolerances of the object (rigid translation by conservative advancement, so
// nothing ever intersects), then closes (lib/sim/closing.hpp). Starting just
// outside the tolerance means every contact comes from finger motion; the
// palm takes part only through contacts the closing makes.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lib/sim/closing.hpp"

namespace eigenhand::sim {

struct CandidateSettings {
  int count = 400;
  // Hand-frame axes: the approach (from the palm toward the fingertips) and
  // the closing axis (along which fingers oppose). Unset: inferred from the
  // links' geometry at rest (see infer_hand_axes).
  std::optional<Eigen::Vector3d> approach, closing_axis;
  double margin = 0.01;  // m between the hand's front and the box face at the start
  int threads = 1;
  ClosingSettings closing;
  // The approach starts each link from a lower bound on its distance (the
  // gap between its placed bounds and the object's) and measures only the
  // links that come to hold the least bound, and of those only the ones not
  // shown farther than a link measured already (geometry::farther_than, a
  // yes/no search): the same approach (each step is the exact least
  // distance), with fewer and cheaper distance queries. Off: every link is
  // measured at the start and whenever it holds the least bound (the plain
  // path, which tests compare with).
  bool approach_bounds = true;
  bool IsValid(std::string* why) const;
};

struct HandAxes {
  Eigen::Vector3d approach, closing;  // unit, orthogonal, hand (base) frame
  double reach = 0;                   // farthest extent of the links along approach at rest, m
};
// approach: the coordinate axis nearest to the mean of the finger links'
// vertices at rest (palm excluded); closing: of the two other axes, the one
// along which the finger links' centres spread most.
HandAxes infer_hand_axes(const model::HandModel& m, const std::vector<double>& values, const HandGeometry& hand,
                         const CandidateSettings& s);

// The links' poses at the rest posture (the springs' rest clamped to the
// joint limits), where every approach starts.
std::vector<Eigen::Isometry3d> rest_poses(const model::HandModel& m, const std::vector<double>& values);

struct CandidatePose {
  int index = 0;
  int axis = 0, sign = 1, roll = 0;  // approach along sign * box axis `axis`; closing axis = the roll-th other axis
  double u = 0, v = 0;               // offset on the face, in half-extents of the two other axes, [-1, 1]
  Eigen::Isometry3d object_pose =
      Eigen::Isometry3d::Identity();  // object in the hand's base frame, before the approach
};
// The count starting poses (deterministic).
std::vector<CandidatePose> candidate_poses(const geometry::Mesh& object, const HandAxes& axes,
                                           const CandidateSettings& s);

struct CandidateResult {
  CandidatePose start;
  bool miss = false;                                              // the hand passed the object without coming near it
  double advance = 0;                                             // m travelled along the approach
  Eigen::Isometry3d object_pose = Eigen::Isometry3d::Identity();  // at the start of closing
  Eigen::Vector3d object_origin = Eigen::Vector3d::Zero();        // bounding-box centre, base frame
  ClosingResult closing;
  double seconds = 0;  // approach + closing
};

// The approach alone: the hand, at rest, moves along its approach axis until
// a link comes within two contact tolerances of the object (or passes it).
struct Approach {
  bool miss = false;
  double advance = 0;
  Eigen::Isometry3d object_pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d object_origin = Eigen::Vector3d::Zero();
  double seconds = 0;  // wall time of this approach (approach_candidates measures it)
  int distance_queries = 0;  // link-object distances measured
  int farther_checks = 0;    // links shown farther than one measured (geometry::farther_than), not measured
};
Approach approach_candidate(const model::HandModel& m, const std::vector<double>& values, const HandGeometry& hand,
                            const geometry::CollisionMesh& object, const HandAxes& axes, const CandidatePose& start,
                            const CandidateSettings& s);

// What the approach depends on besides the object, the start and the
// settings: the links' poses at rest, their meshes and the hand's axes. Two
// hands (e.g. two cells of a sweep over ratios that leave the rest posture
// alone) with the same fingerprint approach every object identically, so
// one's approaches serve the other. FNV-1a over the exact bits.
std::uint64_t approach_fingerprint(const model::HandModel& m, const std::vector<double>& values,
                                   const HandGeometry& hand, const HandAxes& axes);

// The closing after a given approach (from approach_candidate, possibly of a
// hand with the same approach_fingerprint): run_candidate without its approach.
CandidateResult close_candidate(const model::HandModel& m, const std::vector<double>& values, const HandGeometry& hand,
                                const geometry::CollisionMesh& object, const CandidatePose& start,
                                const Approach& approach, const CandidateSettings& s);

// The same closing with the closing's model built once for the design and
// s.closing (ClosingModel(m, values, hand, s.closing)) and `data` reused
// run after run (one per thread): the same result, without rebuilding the
// model and the closing's buffers for every candidate.
CandidateResult close_candidate(const ClosingModel& closing, ClosingData& data, const geometry::CollisionMesh& object,
                                const CandidatePose& start, const Approach& approach);

// approach_candidate, then close_candidate.
CandidateResult run_candidate(const model::HandModel& m, const std::vector<double>& values, const HandGeometry& hand,
                              const geometry::CollisionMesh& object, const HandAxes& axes, const CandidatePose& start,
                              const CandidateSettings& s);

// The hand touched the object (the thesis' #G counts these): it came near it
// and the closing made at least one contact.
bool touched(const CandidateResult& r);

// All candidates, on s.threads threads; results in pose order whatever the
// thread count. `progress(done, total)` is called from the calling thread.
// `approaches`, if given, are those of a hand with the same
// approach_fingerprint (one per candidate, in pose order): only the closings
// are run.
std::vector<CandidateResult> run_candidates(const model::HandModel& m, const std::vector<double>& values,
                                            const HandGeometry& hand, const geometry::CollisionMesh& object,
                                            const CandidateSettings& s,
                                            const std::function<void(std::size_t, std::size_t)>& progress = {},
                                            const std::vector<Approach>* approaches = nullptr);

// The approaches of all candidates (pose order), on s.threads threads.
std::vector<Approach> approach_candidates(const model::HandModel& m, const std::vector<double>& values,
                                          const HandGeometry& hand, const geometry::CollisionMesh& object,
                                          const CandidateSettings& s);

}  // namespace eigenhand::sim
