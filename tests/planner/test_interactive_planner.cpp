// The interactive planner (thesis ch. 5, lib/planner/interactive_planner.hpp):
// the cone parameterization, the operator stream reader's errors, a still
// wrist that yields form-closed grasps, determinism whatever the thread
// count, sigma = 1 targets that pin an amplitude, and a moved wrist that
// starts a new approach.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/geometry/mesh.hpp"
#include "lib/model/link_shapes.hpp"
#include "lib/io/input_error.hpp"
#include "lib/planner/interactive_planner.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;

namespace {

struct Interactive {
  const model::HandModel& m = test::gripper2f();
  planner::EigengraspFile eg = planner::load_eigengrasps(test::data("designs/gripper2f"), m);
  sim::HandGeometry hand = sim::make_hand_geometry(m, model::load_link_meshes(m));
  geometry::Mesh cylinder = geometry::load_mesh(test::data("pools/objects/cylinder.obj"));
};

const Interactive& setup() {
  static const Interactive s;
  return s;
}

// gripper2f's fingers point along its palm's +y: the wrist 9 cm from the
// cylinder's axis, facing it.
const char* kStill = "time,x,y,z,rx,ry,rz\n0,0,-0.09,0,0,0,0\n";

planner::InteractiveSettings quick() {
  planner::InteractiveSettings s;
  s.planner.cone->approach = Eigen::Vector3d::UnitY();
  s.planner.annealing.restart_every = 1000;
  s.duration = 0.8;  // 4,000 iterations at 5,000 per second: four runs
  return s;
}

std::string reason_of(const std::string& text) {
  test::TempDir dir;
  try {
    planner::read_operator_stream(dir.write("s.csv", text), setup().eg.space);
  } catch (const io::InputError& e) {
    return std::to_string(e.line()) + ": " + e.reason();
  }
  return "";
}

}  // namespace

TEST(InteractivePlanner, ConeStatesMoveAlongTheTiltedApproach) {
  planner::PlannerSettings ps;
  ps.cone = planner::ConeSearch{Eigen::Vector3d(0, 2, 0), 0.1, 0.5};
  planner::EigengraspProblem p(setup().m, setup().eg, setup().hand, setup().cylinder, ps);
  ASSERT_EQ(p.variables(), 5);
  EXPECT_EQ(p.lower().head<3>(), Eigen::Vector3d(0, 0, -M_PI));
  EXPECT_EQ(p.upper().head<3>(), Eigen::Vector3d(0.1, 0.5, M_PI));
  Eigen::Isometry3d w = Eigen::Isometry3d::Identity();
  w.translation() << 0.01, -0.09, 0.02;
  w.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  p.set_wrist(w);
  Eigen::VectorXd x(5);
  x << 0.04, 0.0, 1.0, 0.0, 0.0;  // straight along l: 4 cm along the wrist's +y
  Eigen::Isometry3d t = p.hand_in_object(x);
  EXPECT_TRUE(t.translation().isApprox(w * Eigen::Vector3d(0, 0.04, 0), 1e-14));
  EXPECT_TRUE(t.linear().isApprox(w.linear(), 1e-14));
  x << 0.04, 0.5, 0.7, 0.0, 0.0;  // tilted by theta = 0.5: the palm turns with the ray, |l| kept
  t = p.hand_in_object(x);
  const Eigen::Vector3d d = w.linear().transpose() * (t.translation() - w.translation());
  EXPECT_NEAR(d.norm(), 0.04, 1e-14);
  EXPECT_NEAR(std::acos(d.normalized().y()), 0.5, 1e-12);
  EXPECT_TRUE((w.linear().transpose() * t.linear() * Eigen::Vector3d::UnitY()).isApprox(d.normalized(), 1e-12));
}

TEST(InteractivePlanner, StreamErrorsNameTheLineAndField) {
  EXPECT_EQ(reason_of(""), "0: empty file: expected the header time,x,y,z,rx,ry,rz[,NAME,sigma_NAME...]");
  EXPECT_EQ(reason_of("time,x,y,z,rx,ry\n").substr(0, 30), "1: header: column 7 must be 'r");
  EXPECT_EQ(reason_of("time,x,y,z,rx,ry,rz,flexion\n0,0,0,0,0,0,0,0\n"),
            "1: header: eigengrasp 'flexion' needs both its amplitude column and sigma_flexion");
  EXPECT_EQ(reason_of("time,x,y,z,rx,ry,rz,grip,sigma_grip\n"), "1: header: column 'grip' names no eigengrasp of the subspace");
  EXPECT_EQ(reason_of("time,x,y,z,rx,ry,rz\n0,0,0,0,0,0,0\n1,0,nan,0,0,0,0\n"), "3: y: not a finite number: 'nan'");
  EXPECT_EQ(reason_of("time,x,y,z,rx,ry,rz\n1,0,0,0,0,0,0\n0.5,0,0,0,0,0,0\n"),
            "3: time: 0.5 comes before the previous sample's");
  EXPECT_EQ(reason_of("time,x,y,z,rx,ry,rz,flexion,sigma_flexion\n0,0,0,0,0,0,0,2.5,0.5\n"),
            "2: flexion: 2.5 lies outside the eigengrasp's amplitudes [-0.6, 1.0]");
  EXPECT_EQ(reason_of("time,x,y,z,rx,ry,rz,flexion,sigma_flexion\n0,0,0,0,0,0,0,0.5,\n"),
            "2: eigengrasp 'flexion': give its amplitude and sigma together, or neither");
  EXPECT_EQ(reason_of("time,x,y,z,rx,ry,rz,flexion,sigma_flexion\n0,0,0,0,0,0,0,0.5,1.5\n"),
            "2: sigma_flexion: a confidence lies in [0, 1], got 1.5");
  EXPECT_EQ(reason_of("time,x,y,z,rx,ry,rz\n"), "1: no samples after the header");
  EXPECT_EQ(reason_of(kStill), "");
}

TEST(InteractivePlanner, AStillWristYieldsFormClosedGraspsTheSameOnAnyThreadCount) {
  test::TempDir dir;
  const planner::OperatorStream stream = planner::read_operator_stream(dir.write("s.csv", kStill), setup().eg.space);
  const Interactive& s = setup();
  const planner::InteractiveResult a = planner::plan_interactive(s.m, s.eg, s.hand, s.cylinder, "cylinder", stream, quick(), {}, 1);
  const planner::InteractiveResult b = planner::plan_interactive(s.m, s.eg, s.hand, s.cylinder, "cylinder", stream, quick(), {}, 2);
  EXPECT_EQ(a.iterations, 4000);
  ASSERT_GE(a.candidates.size() + static_cast<std::size_t>(a.repeats), 4u);  // at least one per run
  EXPECT_EQ(a.repeats, b.repeats);
  EXPECT_GT(a.repeats, 0) << "the still wrist makes runs end on a state queued before";
  // A repeat of a queued pre-grasp is not queued again.
  for (std::size_t i = 0; i < a.candidates.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_FALSE(a.candidates[i].grasp.hand_in_object.matrix() == a.candidates[j].grasp.hand_in_object.matrix() &&
                   a.candidates[i].grasp.pregrasp == a.candidates[j].grasp.pregrasp)
          << i << " repeats " << j;
  EXPECT_GT(a.form_closed, 0);
  ASSERT_EQ(a.approaches.size(), 1u);
  ASSERT_GE(a.approaches[0].first_form_closed, 0);
  const planner::InteractiveCandidate& first = a.candidates[static_cast<std::size_t>(a.approaches[0].first_form_closed)];
  EXPECT_EQ(first.iteration % 1000, 0);
  EXPECT_NEAR(first.stream_time, static_cast<double>(first.iteration) / 5000.0, 1e-15);
  ASSERT_EQ(a.candidates.size(), b.candidates.size());
  for (std::size_t i = 0; i < a.candidates.size(); ++i) {
    EXPECT_EQ(a.candidates[i].grasp.state, b.candidates[i].grasp.state) << i;
    EXPECT_EQ(a.candidates[i].grasp.form_closed, b.candidates[i].grasp.form_closed) << i;
    EXPECT_EQ(a.candidates[i].grasp.gws.epsilon, b.candidates[i].grasp.gws.epsilon) << i;
    EXPECT_EQ(a.candidates[i].grasp.grasp.id, "cylinder-interactive-r" + std::to_string(a.candidates[i].run) + "-" +
                                                  std::to_string(a.candidates[i].grasp.rank));
  }
}

TEST(InteractivePlanner, FullConfidencePinsTheAmplitudeAndAMovedWristIsANewApproach) {
  test::TempDir dir;
  // sigma = 1 on flexion: every jump lands on -0.2 (the first at the latest),
  // so every run's states hold it exactly. At 0.4 s the wrist moves 1 cm.
  const planner::OperatorStream stream = planner::read_operator_stream(
      dir.write("s.csv",
                "time,x,y,z,rx,ry,rz,flexion,sigma_flexion\n0,0,-0.09,0,0,0,0,-0.2,1\n0.4,0.01,-0.09,0,0,0,0,-0.2,1\n"),
      setup().eg.space);
  const Interactive& s = setup();
  const planner::InteractiveResult r = planner::plan_interactive(s.m, s.eg, s.hand, s.cylinder, "cylinder", stream, quick(), {}, 2);
  ASSERT_FALSE(r.candidates.empty());
  for (const auto& c : r.candidates) EXPECT_EQ(c.grasp.amplitudes[0], -0.2) << c.run;
  ASSERT_EQ(r.approaches.size(), 2u);
  EXPECT_EQ(r.approaches[1].sample, 1);
  EXPECT_EQ(r.approaches[1].iteration, 1999);  // the first iteration whose stream time reaches 0.4 s is 2000
  // The run the move cut short was queued under the old wrist, at iteration 1999.
  bool cut = false;
  for (const auto& c : r.candidates) cut |= c.iteration == 1999 && c.sample == 0;
  EXPECT_TRUE(cut);
}
