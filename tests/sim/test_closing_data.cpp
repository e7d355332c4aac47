// The closing as phases over a read-only ClosingModel and a per-run
// ClosingData (lib/sim/closing.hpp): the closings of the shipped sdm4f on the
// shipped mug give the outcomes that `eigenhand candidates -n 40` wrote before
// the closing was split into phases (numbers below copied from that CSV), and
// one ClosingData run after run gives, bit for bit, the results of fresh ones
// (so does run_candidates, which builds one ClosingModel and one ClosingData
// per thread); the final smallest distance, which reuses the distances
// measured at the final posture, is the one measured afresh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "lib/geometry/mesh.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/model/kinematics.hpp"
#include "lib/model/link_shapes.hpp"
#include "lib/sim/candidates.hpp"
#include "lib/sim/closing.hpp"

namespace eigenhand::sim {
namespace {

struct MugCandidates {
  model::HandModel m = model::load_design(EIGENHAND_DATA_DIR "/designs/sdm4f");
  HandGeometry hand = make_hand_geometry(m, model::load_link_meshes(m));
  std::vector<double> values = m.parameter_values();
  geometry::CollisionMesh object{geometry::load_mesh(EIGENHAND_DATA_DIR "/pools/objects/mug.obj")};
  CandidateSettings settings = [] {
    CandidateSettings s;
    s.count = 40;
    return s;
  }();
};

// Equal to the last bit, NaN equal to NaN.
void expect_same(double a, double b, const char* what) {
  if (std::isnan(a) || std::isnan(b)) {
    EXPECT_TRUE(std::isnan(a) && std::isnan(b)) << what << ": " << a << " vs " << b;
    return;
  }
  EXPECT_EQ(a, b) << what;
}

void expect_same_closing(const ClosingResult& a, const ClosingResult& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.message, b.message);
  EXPECT_EQ(a.q, b.q);
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (std::size_t i = 0; i < a.contacts.size(); ++i) {
    EXPECT_EQ(a.contacts[i].link, b.contacts[i].link);
    EXPECT_EQ(a.contacts[i].position, b.contacts[i].position);
    EXPECT_EQ(a.contacts[i].normal, b.contacts[i].normal);
    EXPECT_EQ(a.contacts[i].torsion, b.contacts[i].torsion);
  }
  EXPECT_EQ(a.stopped, b.stopped);
  EXPECT_EQ(a.stops, b.stops);
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].actuation, b.events[i].actuation);
    EXPECT_EQ(a.events[i].link, b.events[i].link);
    EXPECT_EQ(a.events[i].point, b.events[i].point);
    EXPECT_EQ(a.events[i].qp, b.events[i].qp);
    expect_same(a.events[i].unbalance, b.events[i].unbalance, "event unbalance");
  }
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.distance_queries, b.distance_queries);
  ASSERT_EQ(a.trace.size(), b.trace.size());
  for (std::size_t i = 0; i < a.trace.size(); ++i) {
    EXPECT_EQ(a.trace[i].actuation, b.trace[i].actuation);
    EXPECT_EQ(a.trace[i].q, b.trace[i].q);
  }
  expect_same(a.actuation, b.actuation, "actuation");
  expect_same(a.max_unbalance, b.max_unbalance, "max_unbalance");
  expect_same(a.final_unbalance, b.final_unbalance, "final_unbalance");
  expect_same(a.epsilon, b.epsilon, "epsilon");
  expect_same(a.min_distance, b.min_distance, "min_distance");
  EXPECT_EQ(a.final_qp.status, b.final_qp.status);
  EXPECT_EQ(a.final_qp.y, b.final_qp.y);
}

// Every candidate closed the plain way: its own ClosingModel and a fresh
// ClosingData (close_candidate with the design and settings).
std::vector<CandidateResult> fresh_candidates(const MugCandidates& c) {
  const HandAxes axes = infer_hand_axes(c.m, c.values, c.hand, c.settings);
  std::vector<CandidateResult> out;
  for (const CandidatePose& start : candidate_poses(c.object.mesh(), axes, c.settings))
    out.push_back(close_candidate(c.m, c.values, c.hand, c.object, start,
                                  approach_candidate(c.m, c.values, c.hand, c.object, axes, start, c.settings), c.settings));
  return out;
}

TEST(ClosingPhases, MugCandidatesCloseAsBeforeTheSplit) {
  MugCandidates c;
  const std::vector<CandidateResult> r = run_candidates(c.m, c.values, c.hand, c.object, c.settings);
  ASSERT_EQ(r.size(), 40u);
  // index, outcome, contacts, epsilon, actuation: rows 0-3 of the CSV.
  struct Row {
    int index;
    ClosingStatus status;
    std::size_t contacts;
    double epsilon, actuation;
  };
  const double nan = std::nan("");
  for (const Row& row : {Row{0, ClosingStatus::stable, 17, 0.24929827675835886, 0.22891422012522927},
                         Row{1, ClosingStatus::slip, 2, nan, 1.0},
                         Row{2, ClosingStatus::stable, 21, 0.3580587589004389, 0.1388148882354565},
                         Row{3, ClosingStatus::slip, 2, nan, 1.0}}) {
    const ClosingResult& k = r[static_cast<std::size_t>(row.index)].closing;
    SCOPED_TRACE(row.index);
    EXPECT_EQ(k.status, row.status) << to_string(k.status) << " " << k.message;
    EXPECT_EQ(k.contacts.size(), row.contacts);
    expect_same(k.epsilon, row.epsilon, "epsilon");
    expect_same(k.actuation, row.actuation, "actuation");
  }
}

TEST(ClosingPhases, ReusedDataGivesTheResultsOfFreshRuns) {
  MugCandidates c;
  c.settings.count = 8;
  c.settings.closing.trace = true;
  const std::vector<CandidateResult> fresh = fresh_candidates(c);
  const ClosingModel model(c.m, c.values, c.hand, c.settings.closing);
  ASSERT_TRUE(model.invalid.empty()) << model.invalid;
  ClosingData data;
  int closed = 0, stable = 0;
  // Forward, then backward: each run starts from what the one before left.
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < fresh.size(); ++i) order.push_back(i);
  for (std::size_t i = fresh.size(); i-- > 0;) order.push_back(i);
  for (const std::size_t i : order) {
    if (fresh[i].miss) continue;
    SCOPED_TRACE(i);
    const ClosingResult again = simulate_closing(model, ClosingObject{c.object, fresh[i].object_pose, fresh[i].object_origin}, data);
    expect_same_closing(again, fresh[i].closing);
    ASSERT_EQ(again.trace.size(), fresh[i].closing.trace.size());
    ++closed;
    stable += again.status == ClosingStatus::stable;
  }
  // The runs differ from each other (else reuse would be untested).
  EXPECT_GE(closed, 8);
  EXPECT_GT(stable, 0);
  EXPECT_LT(stable, closed);
}

TEST(ClosingPhases, RunCandidatesOnTwoThreadsGivesTheFreshResults) {
  MugCandidates c;
  c.settings.count = 24;
  c.settings.threads = 2;
  const std::vector<CandidateResult> fresh = fresh_candidates(c);
  const std::vector<CandidateResult> shared = run_candidates(c.m, c.values, c.hand, c.object, c.settings);
  ASSERT_EQ(shared.size(), fresh.size());
  int closed = 0, stable = 0;
  for (std::size_t i = 0; i < fresh.size(); ++i) {
    SCOPED_TRACE(i);
    ASSERT_EQ(shared[i].miss, fresh[i].miss);
    EXPECT_EQ(shared[i].advance, fresh[i].advance);
    if (fresh[i].miss) continue;
    expect_same_closing(shared[i].closing, fresh[i].closing);
    ++closed;
    stable += shared[i].closing.status == ClosingStatus::stable;
  }
  EXPECT_GE(closed, 20);
  EXPECT_GT(stable, 0);
  EXPECT_LT(stable, closed);
}

// The closing's least link-object distance at the end (measured only for
// links that can hold it: see end_state) against every link measured anew.
TEST(ClosingPhases, FinalSmallestDistanceIsMeasuredAfresh) {
  MugCandidates c;
  c.settings.count = 48;
  int touching = 0;
  for (const CandidateResult& r : run_candidates(c.m, c.values, c.hand, c.object, c.settings)) {
    if (r.miss || r.closing.status == ClosingStatus::initial_collision) continue;
    std::vector<Eigen::Isometry3d> poses;
    model::forward_kinematics(c.m, r.closing.q, poses);
    double least = std::numeric_limits<double>::infinity();
    for (std::size_t l = 0; l < c.m.links.size(); ++l)
      if (!c.hand.links[l].empty())
        least = std::min(least, geometry::proximity(c.hand.links[l], poses[l], c.object, r.object_pose).distance);
    EXPECT_EQ(r.closing.min_distance, least) << r.start.index;
    touching += least <= c.settings.closing.contact_tolerance;
  }
  EXPECT_GT(touching, 4);  // links at rest on the object at the end: their distances were measured at contact
}

TEST(ClosingPhases, PostureSolvesInKeptBuffersMatchFreshOnes) {
  // Two designs in turn through one workspace (different sizes and tendon
  // Jacobians), several actuation levels and stopped joints: each answer
  // equals, bit for bit, the one solved in fresh buffers.
  const model::HandModel sdm = model::load_design(EIGENHAND_DATA_DIR "/designs/sdm4f");
  const model::HandModel grip = model::load_design(EIGENHAND_DATA_DIR "/designs/gripper2f/gripper2f.yaml");
  FreeEquilibriumWork work;
  int solved = 0, at_limit = 0;
  for (int round = 0; round < 3; ++round)
    for (const model::HandModel* m : {&sdm, &grip}) {
      const model::ResolvedActuation act = model::resolve_actuation(*m, m->parameter_values());
      for (const double s : {0.0, 0.3, 1.0}) {
        std::vector<char> fixed(static_cast<std::size_t>(m->dofs()), 0);
        if (round > 0) fixed[static_cast<std::size_t>(round % m->dofs())] = 1;
        Eigen::VectorXd q_fresh = act.rest, q_kept = act.rest;
        std::vector<int> lim_fresh, lim_kept;
        const bool ok_fresh = free_equilibrium(*m, act, s, fixed, q_fresh, 50, &lim_fresh);
        const bool ok_kept = free_equilibrium(*m, act, s, fixed, q_kept, 50, &lim_kept, work);
        EXPECT_EQ(ok_fresh, ok_kept);
        EXPECT_EQ(q_fresh, q_kept) << m->name << " s " << s;
        EXPECT_EQ(lim_fresh, lim_kept);
        solved += ok_kept;
        for (const int l : lim_kept) at_limit += l != 0;
      }
    }
  EXPECT_GE(solved, 12);  // (a few of these solves fail, fresh and kept alike: failures are compared too)
  EXPECT_GT(at_limit, 0);  // the limit logic ran too
}

// The posture solve's fast path for a constant tendon Jacobian (tendon
// torques formed once, the diagonal Newton Jacobian divided, no LU) against
// the plain path (every product formed, the LU solve), bit for bit: single
// solves of sdm4f (constant) and gripper2f at several actuation levels and
// stopped joints, from the rest and from a bent posture; then whole closings
// of mug and glass candidates, each with a ClosingData whose posture solves
// take the plain path.
TEST(ClosingPhases, PostureSolvesFastPathMatchesThePlainPath) {
  const model::HandModel sdm = model::load_design(EIGENHAND_DATA_DIR "/designs/sdm4f");
  const model::HandModel grip = model::load_design(EIGENHAND_DATA_DIR "/designs/gripper2f/gripper2f.yaml");
  FreeEquilibriumWork fast, plain;
  plain.plain = true;
  int solved = 0, diagonal = 0;
  for (const model::HandModel* m : {&sdm, &grip}) {
    const model::ResolvedActuation act = model::resolve_actuation(*m, m->parameter_values());
    for (int round = 0; round < 4; ++round)
      for (const double s : {0.0, 0.05, 0.3, 0.7, 1.0}) {
        std::vector<char> fixed(static_cast<std::size_t>(m->dofs()), 0);
        if (round > 1) fixed[static_cast<std::size_t>(round % m->dofs())] = 1;
        Eigen::VectorXd start = act.rest;
        if (round % 2) start += Eigen::VectorXd::Constant(m->dofs(), 0.3);
        Eigen::VectorXd q_fast = start, q_plain = start;
        std::vector<int> lim_fast, lim_plain;
        const bool ok_fast = free_equilibrium(*m, act, s, fixed, q_fast, 50, &lim_fast, fast);
        const bool ok_plain = free_equilibrium(*m, act, s, fixed, q_plain, 50, &lim_plain, plain);
        EXPECT_EQ(ok_fast, ok_plain);
        EXPECT_EQ(q_fast, q_plain) << m->name << " s " << s << " round " << round;
        EXPECT_EQ(lim_fast, lim_plain);
        EXPECT_FALSE(plain.diagonal);
        solved += ok_fast;
        diagonal += fast.diagonal;
      }
  }
  EXPECT_GE(solved, 30);
  EXPECT_GT(diagonal, 10);  // sdm4f's tendon runs over pulleys: the fast path ran

  MugCandidates c;
  c.settings.count = 12;
  c.settings.closing.trace = true;
  const ClosingModel model(c.m, c.values, c.hand, c.settings.closing);
  const HandAxes axes = infer_hand_axes(c.m, c.values, c.hand, c.settings);
  int closed = 0, stable = 0;
  for (const char* object : {"mug", "glass"}) {
    const geometry::CollisionMesh mesh{
        geometry::load_mesh(std::string(EIGENHAND_DATA_DIR "/pools/objects/") + object + ".obj")};
    ClosingData fast_data, plain_data;
    plain_data.newton.plain = true;
    for (const CandidatePose& start : candidate_poses(mesh.mesh(), axes, c.settings)) {
      const Approach a = approach_candidate(c.m, c.values, c.hand, mesh, axes, start, c.settings);
      if (a.miss) continue;
      SCOPED_TRACE(std::string(object) + " " + std::to_string(start.index));
      const ClosingObject ob{mesh, a.object_pose, a.object_origin};
      const ClosingResult x = simulate_closing(model, ob, fast_data);
      const ClosingResult y = simulate_closing(model, ob, plain_data);
      expect_same_closing(x, y);
      ++closed;
      stable += x.status == ClosingStatus::stable;
    }
  }
  EXPECT_GE(closed, 20);
  EXPECT_GT(stable, 0);
  EXPECT_LT(stable, closed);
}

TEST(ClosingPhases, AnInvalidModelSaysWhyAndRunsNothing) {
  MugCandidates c;
  ClosingSettings bad;
  bad.contact_tolerance = -1;
  const ClosingModel model(c.m, c.values, c.hand, bad);
  EXPECT_EQ(model.invalid, "settings: contact_tolerance must be > 0");
  ClosingData data;
  const ClosingResult r = simulate_closing(model, ClosingObject{c.object, Eigen::Isometry3d::Identity(), Eigen::Vector3d::Zero()}, data);
  EXPECT_EQ(r.status, ClosingStatus::solver_failure);
  EXPECT_EQ(r.message, "settings: contact_tolerance must be > 0");
  EXPECT_EQ(r.steps, 0);
  EXPECT_EQ(r.distance_queries, 0);
}

}  // namespace
}  // namespace eigenhand::sim
