// Interactive grasp planning (thesis ch. 5): an operator's stream of wrist poses
// and (optionally) eigengrasp amplitudes with confidences drives the search,
// which runs in two stages (§5.3.3): simulated annealing in the calling
// thread over the cone parameterization [|l|, theta, phi, amplitudes]
// (ConeSearch, §5.3.1) from the current wrist pose, restarted every
// `restart_every` iterations (2,000), each run's best distinct pre-grasps
// queued; closing and form-closure tests of the queued pre-grasps on worker
// threads, the current approach's first (a backlog from a wrist pose the
// operator has left waits). Amplitude targets bias the neighbour generation ((5.5)-(5.6),
// Annealer::set_target).
//
// The replay is deterministic: stream time advances with the iterations
// (`iterations_per_second`), so a stream sample applies at a fixed iteration
// and the queued pre-grasps, their closings and the pool do not depend on
// the machine or the thread count. Wall-clock times are measured beside
// (what a live operator would wait), never used to decide anything.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "lib/planner/annealing.hpp"
#include "lib/planner/grasp_planner.hpp"

namespace eigenhand::planner {

struct OperatorSample {
  double time = 0.0;                                   // s from the stream's start
  Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity();  // palm frame in the object's frame
  std::vector<std::optional<Target>> amplitudes;       // per eigengrasp: a target with confidence, or none
  int line = 0;
};

struct OperatorStream {
  std::string file;
  std::vector<OperatorSample> samples;  // time non-decreasing
};

// Reads an operator stream CSV:
//     time,x,y,z,rx,ry,rz[,NAME,sigma_NAME]...
// one header line naming the columns (the pose columns first, in that order:
// the wrist as in `plan --csv`, position m and rotation vector rad), then
// one row per sample; for any of the space's eigengrasps NAME a column with
// its amplitude and one with its confidence sigma in [0, 1] (both or
// neither; an empty pair in a row: no target then). '#' lines and blank
// lines are skipped. Times non-decreasing from 0. Throws io::InputError
// (file, line, what) on anything else.
OperatorStream read_operator_stream(const std::string& path, const EigengraspSpace& space);

struct InteractiveSettings {
  PlannerSettings planner;       // its cone is used (set by default), its annealing's iterations are ignored
  double iterations_per_second = 5000;  // stream time of one iteration in the replay: 1 / this
  double duration = -1;          // s of stream to replay; < 0: the last sample's time + 2 s
  int candidates_per_run = 3;    // best distinct pre-grasps of each run queued for closing
  InteractiveSettings() {
    planner.cone = ConeSearch{};
    planner.annealing.restart_every = 2000;  // thesis §5.3.3
    planner.annealing.best_count = 20;
  }
};

struct InteractiveCandidate {
  int run = 0;              // annealing run (restart period), from 0
  long iteration = 0;       // when it was queued (the run's end)
  double stream_time = 0;   // iteration / iterations_per_second
  int sample = 0;           // the stream sample in force then
  double queued_wall = 0, closed_wall = 0;  // s since the replay started (measured, not deterministic)
  PlannedGrasp grasp;
};

struct InteractiveResult {
  std::vector<InteractiveCandidate> candidates;  // in queue order
  int form_closed = 0;
  int repeats = 0;  // runs' best pre-grasps not queued: the same palm pose and posture as one queued before
  AnnealCounters counters;
  long iterations = 0;
  double wall_seconds = 0;
  // Each stream sample that moved the wrist (a new approach), and the first:
  // when it applied, and the first form-closed candidate queued under it
  // (before the next move), or -1.
  struct Approach {
    int sample = 0;
    long iteration = 0;
    double stream_time = 0, wall = 0;  // wall: measured
    int first_form_closed = -1;        // index into candidates
  };
  std::vector<Approach> approaches;
};

// Replays `stream` (settings.duration s of it) for one hand and object;
// `threads` workers close the queued pre-grasps (at least 1). `object_name`
// labels the pool grasps (ids OBJECT-interactive-RUN-K).
InteractiveResult plan_interactive(const model::HandModel& model, const EigengraspFile& eigengrasps,
                                   const sim::HandGeometry& hand, const geometry::Mesh& object,
                                   const std::string& object_name, const OperatorStream& stream,
                                   const InteractiveSettings& settings, const sim::ClosingSettings& closing, int threads);

}  // namespace eigenhand::planner
