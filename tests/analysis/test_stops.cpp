// Joint-limit stops in the per-grasp QP of a pool and in the design QP,
// against the hand-derived pinch of tests/support/stop_pinch.hpp.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/analysis/pool_analysis.hpp"
#include "lib/blocks/grasp_blocks.hpp"
#include "lib/design/design_problem.hpp"
#include "lib/io/input_error.hpp"
#include "lib/pool/transpose.hpp"
#include "tests/support/stop_pinch.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;

namespace {

pool::Pool load_text(const model::HandModel& m, const std::string& text) {
  test::TempDir dir;
  return pool::load_pool(dir.write("pinch.yaml", text), m);
}

analysis::EquilibriumResult analyze_one(const model::HandModel& m, const pool::Pool& p) {
  analysis::PoolAnalysisSettings s;
  s.equilibrium.tendon_force = 1.0;
  const auto r = analysis::analyze_pool(m, p, s);
  EXPECT_EQ(r.size(), 1u);
  return r.at(0);
}

void expect_rel(double got, double want, double rel) { EXPECT_NEAR(got, want, rel * std::abs(want)) << "want " << want; }

// The design's stiffnesses alone are free: at q = 0 the springs give no
// torque, so the design cannot change the torques and the optimum is the
// hand value.
design::DesignSpec stiffness_only(const model::HandModel& m) {
  design::DesignSpec s = design::default_design_spec(m);
  s.free.clear();
  for (std::size_t i = 0; i < m.parameters.size(); ++i)
    if (m.parameters[i].name.rfind("k_", 0) == 0) s.free.push_back(static_cast<int>(i));
  design::set_design_bounds(m, s);
  s.C.resize(0, static_cast<Eigen::Index>(s.free.size()));
  return s;
}

}  // namespace

TEST(StopPinch, PerGraspQpBalancesThroughTheStopsWithTheHandReaction) {
  const model::HandModel m = test::stop_pinch_model();
  const pool::Pool p = load_text(m, test::stop_pinch_pool());
  ASSERT_EQ(p.grasps[0].stops.size(), 2u);
  EXPECT_TRUE(p.warnings.empty());
  const auto r = analyze_one(m, p);
  ASSERT_EQ(r.status, analysis::GraspStatus::stable) << r.message;
  ASSERT_EQ(r.normal_forces.size(), 2);
  expect_rel(r.normal_forces[0], test::kPinchNormalForce, 1e-9);
  expect_rel(r.normal_forces[1], test::kPinchNormalForce, 1e-9);
  // y: generator weights, then (tensions fixed) one torque per stop.
  ASSERT_GE(r.y.size(), 2);
  expect_rel(r.y[r.y.size() - 2], test::kPinchStopTorque, 1e-9);
  expect_rel(r.y[r.y.size() - 1], test::kPinchStopTorque, 1e-9);
}

TEST(StopPinch, WithoutItsStopsTheSameGraspCannotBalanceAndTheLoaderSaysWhy) {
  const model::HandModel m = test::stop_pinch_model();
  const pool::Pool p = load_text(m, test::stop_pinch_pool(""));
  EXPECT_TRUE(p.grasps[0].stops.empty());  // none added silently
  ASSERT_EQ(p.warnings.size(), 2u);
  EXPECT_NE(p.warnings[0].find("pinch.yaml:6: "), std::string::npos) << p.warnings[0];
  EXPECT_NE(p.warnings[0].find("joint 'left_3' sits at its upper limit 0.0 with no stop stated: analysed as a free joint "
                               "(add `stops: {left_3: upper}` if it rests on the stop)"),
            std::string::npos)
      << p.warnings[0];
  EXPECT_NE(p.warnings[1].find("joint 'right_3'"), std::string::npos) << p.warnings[1];
  // The distal rows need 0.001 N m where the tendon gives 0.004: infeasible.
  EXPECT_EQ(analyze_one(m, p).status, analysis::GraspStatus::slip);
}

TEST(StopPinch, AStopOnTheWrongSideGivesNoHelp) {
  // The lower stop can only push toward increasing q: the distal joints need
  // the opposite, so the grasp stays infeasible (slip) as without a stop.
  const model::HandModel m = test::stop_pinch_model();
  const pool::Pool p = load_text(m, test::stop_pinch_pool(""));
  const auto act = model::resolve_actuation(m, m.parameter_values());
  blocks::GraspBlocks b;
  blocks::build_grasp_blocks(m, act, p.grasps[0], p.friction_edges, b);
  analysis::EquilibriumSettings s;
  s.tendon_force = 1.0;
  const int l3 = m.joints[static_cast<std::size_t>(m.joint_index("left_3"))].dof;
  const int r3 = m.joints[static_cast<std::size_t>(m.joint_index("right_3"))].dof;
  s.stops = {{l3, -1}, {r3, -1}};
  EXPECT_EQ(analysis::analyze_equilibrium(m, b, s).status, analysis::GraspStatus::slip);
  s.stops = {{l3, 1}, {r3, 1}};  // the right side, as a check of the fixture
  EXPECT_EQ(analysis::analyze_equilibrium(m, b, s).status, analysis::GraspStatus::stable);
  s.stops = {{l3, 1}, {r3, -1}};  // one finger helped only: still infeasible
  EXPECT_EQ(analysis::analyze_equilibrium(m, b, s).status, analysis::GraspStatus::slip);
}

TEST(StopPinch, DesignQpTakesTheStopTorqueAsItsOwnUnknown) {
  const model::HandModel m = test::stop_pinch_model();
  const design::DesignSpec spec = stiffness_only(m);
  ASSERT_EQ(spec.grasp_force, 0.1);  // two contacts at 0.05 N
  const pool::Pool with = load_text(m, test::stop_pinch_pool());
  const pool::Pool without = load_text(m, test::stop_pinch_pool(""));
  for (const auto backend : {solvers::Backend::ipm, solvers::Backend::ipopt}) {
    SCOPED_TRACE(solvers::to_string(backend));
    const design::DesignProblem pr = design::build_design_problem(m, with, spec);
    ASSERT_EQ(pr.block_stops, std::vector<Eigen::Index>{2});
    const design::DesignSolution s = design::solve_design(pr, backend);
    ASSERT_EQ(s.solver.status, solvers::QpStatus::optimal) << s.solver.message;
    ASSERT_EQ(s.stop_torque.size(), 1u);
    ASSERT_EQ(s.stop_torque[0].size(), 2);
    expect_rel(s.stop_torque[0][0], test::kPinchStopTorque, 1e-9);
    expect_rel(s.stop_torque[0][1], test::kPinchStopTorque, 1e-9);
    EXPECT_LE(s.objective, 1e-18);  // balanced exactly: (N m)^2
    // The fixed design's residual agrees (the same block with p fixed).
    EXPECT_LE(design::fixed_design_residuals(pr, s.p)[0], 1e-9);

    const design::DesignProblem pr0 = design::build_design_problem(m, without, spec);
    const design::DesignSolution s0 = design::solve_design(pr0, backend);
    ASSERT_EQ(s0.solver.status, solvers::QpStatus::optimal) << s0.solver.message;
    expect_rel(s0.objective, 2 * test::kPinchStopTorque * test::kPinchStopTorque, 1e-6);
    expect_rel(design::fixed_design_residuals(pr0, s0.p)[0], std::sqrt(2.0) * test::kPinchStopTorque, 1e-6);
  }
}

TEST(StopPinch, DesignQpWithStopsAgreesOnBothBackends) {
  // Every offset and stiffness free, a larger grasp force (the offsets reach
  // their bounds: the optimum leaves a residual), the pinch and its
  // transpose plus the grasp at another posture: ipm and Ipopt meet.
  const model::HandModel m = test::stop_pinch_model();
  pool::Pool p = load_text(m, test::stop_pinch_pool());
  pool::Grasp bent = p.grasps[0];
  bent.id = "bent";
  for (const char* name : {"left_1", "right_1"}) bent.q[m.joints[static_cast<std::size_t>(m.joint_index(name))].dof] = 0.2;
  p.grasps.push_back(bent);
  p.grasps.push_back(pool::transpose_grasp(m, p.grasps[0]));
  design::DesignSpec spec = design::default_design_spec(m);
  spec.grasp_force = 0.4;
  const design::DesignProblem pr = design::build_design_problem(m, p, spec);
  const auto ipm = design::solve_design(pr, solvers::Backend::ipm);
  const auto ipopt = design::solve_design(pr, solvers::Backend::ipopt);
  ASSERT_EQ(ipm.solver.status, solvers::QpStatus::optimal) << ipm.solver.message;
  ASSERT_EQ(ipopt.solver.status, solvers::QpStatus::optimal) << ipopt.solver.message;
  EXPECT_GT(ipopt.objective, 1e-8);
  EXPECT_NEAR(ipm.objective, ipopt.objective, 1e-6 * ipopt.objective);
  // And the stops carry torque at the optimum (else this would test nothing).
  EXPECT_GT(ipopt.stop_torque[0].maxCoeff(), 1e-4);
}
