// Design objectives beyond squares (lib/design/design_objectives.hpp) and the
// optimize pipeline's counts (lib/design/optimize_pipeline.hpp): the norms
// objective against a closed form, reweighting against its own first round,
// weights against duplicated grasps, and the warning when the optimum holds
// fewer grasps than the baseline.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <string>

#include "lib/design/design_objectives.hpp"
#include "lib/design/optimize_pipeline.hpp"
#include "lib/design/optimize_report.hpp"
#include "lib/io/input_error.hpp"
#include "lib/model/design_loader.hpp"
#include "tests/support/temp_files.hpp"

namespace {

using namespace eigenhand;
using namespace eigenhand::design;

const std::string kData = EIGENHAND_DATA_DIR;

// Two grasps, one parameter p in [-10, 10]. Grasp j's force weight x_j is
// pinned to 1 (A x = 1), so its residual is r_j = 1 - b_j p - a_j:
//   grasp 0: b = 2, a = -1  ->  r_0 = 2 (1 - p)    (zero at p = 1)
//   grasp 1: b = 1, a =  2  ->  r_1 = -(p + 1)     (zero at p = -1)
// Squares: 4 (1 - p)^2 + (p + 1)^2 is least at p = 0.6 (8 (p - 1) + 2 (p + 1) = 0).
// Norms: 2 |1 - p| + |p + 1| is least at p = 1 (slope -3 left of 1, +3 right
// of it): grasp 0 exactly balanced, grasp 1 left at residual 2.
DesignProblem two_grasp_problem() {
  DesignProblem pr;
  const double b[2] = {2.0, 1.0}, a[2] = {-1.0, 2.0};
  for (int j = 0; j < 2; ++j) {
    solvers::QpBlock blk;
    blk.Aeq = Eigen::MatrixXd::Ones(1, 1);
    blk.beq = Eigen::VectorXd::Ones(1);
    blk.M = Eigen::MatrixXd::Ones(1, 1);
    blk.B = Eigen::MatrixXd::Constant(1, 1, b[j]);
    blk.a = Eigen::VectorXd::Constant(1, a[j]);
    pr.qp.blocks.push_back(blk);
    pr.grasp_of_block.push_back(j);
    pr.block_weight.push_back(1.0);
    pr.block_cols.emplace_back(j, 1);
    pr.block_rows.emplace_back(2 * j, 2);
  }
  pr.qp.p_lower = Eigen::VectorXd::Constant(1, -10.0);
  pr.qp.p_upper = Eigen::VectorXd::Constant(1, 10.0);
  pr.qp.C.resize(0, 1);
  pr.qp.d.resize(0);
  pr.p_scale = Eigen::VectorXd::Ones(1);
  pr.torque_scale = 1.0;
  return pr;
}

TEST(DesignObjectives, NormsMatchesTheClosedFormOnTwoGrasps) {
  const DesignProblem pr = two_grasp_problem();
  for (const solvers::Backend backend : {solvers::Backend::ipm, solvers::Backend::ipopt}) {
    SCOPED_TRACE(to_string(backend));
    const DesignSolution sq = solve_design(pr, backend);
    ASSERT_EQ(sq.solver.status, solvers::QpStatus::optimal);
    EXPECT_NEAR(sq.p[0], 0.6, 1e-6);
    const ObjectiveRound n = solve_norms(pr, backend, ObjectiveSettings{});
    ASSERT_EQ(n.solution.solver.status, solvers::QpStatus::optimal) << n.solution.solver.message;
    // eps = 1e-4: the smoothed optimum sits within a few eps of p = 1.
    EXPECT_NEAR(n.solution.p[0], 1.0, 1e-3);
    EXPECT_LT(n.solution.grasp_residual[0], 2e-3);
    EXPECT_NEAR(n.solution.grasp_residual[1], 2.0, 2e-3);
    // Within the stated gap of the norms optimum 2: n * eps, plus the stop.
    EXPECT_LE(n.sum_of_norms, 2.0 + 2 * 1e-4 + 1e-3);
    EXPECT_GE(n.sum_of_norms, 2.0 - 1e-9);
    EXPECT_GT(n.steps, 1);
  }
}

TEST(DesignObjectives, WeightsEqualDuplicatedGrasps) {
  DesignProblem pr = two_grasp_problem();
  // Grasp 1 counted three times: squares 4 (1 - p)^2 + 3 (p + 1)^2, least at p = (8 - 6) / 14 = 1/7.
  const DesignSolution w = solve_design(reweighted_problem(pr, {1.0, 3.0}), solvers::Backend::ipm);
  ASSERT_EQ(w.solver.status, solvers::QpStatus::optimal);
  EXPECT_NEAR(w.p[0], 1.0 / 7.0, 1e-7);
  // Residuals come back unweighted.
  EXPECT_NEAR(w.grasp_residual[1], 1.0 + 1.0 / 7.0, 1e-6);
  DesignProblem dup = pr;
  dup.qp.blocks.push_back(pr.qp.blocks[1]);
  dup.qp.blocks.push_back(pr.qp.blocks[1]);
  dup.grasp_of_block = {0, 1, 2, 3};
  dup.block_weight = {1, 1, 1, 1};
  dup.block_cols = {{0, 1}, {1, 1}, {2, 1}, {3, 1}};
  dup.block_rows = {{0, 2}, {2, 2}, {4, 2}, {6, 2}};
  const DesignSolution d = solve_design(dup, solvers::Backend::ipm);
  EXPECT_NEAR(d.p[0], w.p[0], 1e-8);
  EXPECT_NEAR(d.objective, w.objective, 1e-8);
}

// The shipped gripper and household pool, the main job's settings.
OptimizeSpec household_spec(test::TempDir& dir, const std::string& extra) {
  const std::string file = dir.write("spec.yaml", "format: eigenhand-optimize/1\ndesign: " + kData + "/designs/gripper2f\n" + extra +
                                                      "transpose: true\nbackend: ipm\noutput: out\n");
  return load_optimize_spec(file);
}

TEST(OptimizePipeline, ReweightedNeverHoldsFewerThanItsFirstRound) {
  test::TempDir dir;
  const OptimizeSpec spec = household_spec(dir, "pool: " + kData + "/pools/household-2f.yaml\nobjective: reweighted\nrounds: 3\n");
  const model::HandModel m = model::load_design(spec.design);
  const OptimizeOutcome o = optimize(spec, m);
  ASSERT_TRUE(o.solved());
  ASSERT_EQ(o.rounds.size(), 3u);
  ASSERT_EQ(o.round_counts.size(), 3u);
  int best = -1;
  for (const auto& c : o.round_counts) best = std::max(best, c[kAtActuatorForce].stable);
  EXPECT_EQ(primary_stable(o, kOptimized), best);
  EXPECT_GE(primary_stable(o, kOptimized), o.round_counts[0][kAtActuatorForce].stable);
  // Round 0 is the squares optimum itself.
  OptimizeSpec squares = spec;
  squares.objective = DesignObjective::squares;
  const OptimizeOutcome s = optimize(squares, m);
  EXPECT_EQ(o.round_counts[0][kAtActuatorForce].stable, primary_stable(s, kOptimized));
  EXPECT_EQ(o.round_counts[0][kTensionFree].stable, s.verdicts[kOptimized][kTensionFree].total.stable);
}

// A baseline that holds more grasps than the squares optimum: the optimum of
// the mug, mango, grapefruit and orange grasps alone (from `eigenhand
// optimize` on that sub-pool), judged on the whole household pool. It holds
// 16 at the actuator force, the whole pool's squares optimum 10.
TEST(OptimizePipeline, WarnsWhenTheOptimumHoldsFewerThanTheBaseline) {
  test::TempDir dir;
  const OptimizeSpec spec = household_spec(
      dir, "pool: " + kData +
               "/pools/household-2f.yaml\nbaseline: {l_left_1: 0.002707650038, l_left_2: 0.0008544645545, l_left_3: 0.000324921126, "
               "l_right_1: 0.002707650035, l_right_2: 0.0008544645505, l_right_3: 0.0003249211152, k_left_1: 0.001000000006, "
               "k_left_2: 0.001413072878, k_left_3: 0.001917278693, k_right_1: 0.001000000006, k_right_2: 0.001413072881, "
               "k_right_3: 0.001917278692}\n");
  const OptimizeOutcome o = optimize(spec, model::load_design(spec.design));
  ASSERT_TRUE(o.solved());
  EXPECT_GT(o.verdicts[kBaseline][kAtActuatorForce].total.stable, o.verdicts[kOptimized][kAtActuatorForce].total.stable);
  ASSERT_FALSE(o.warnings.empty());
  bool at_force = false;
  for (const std::string& w : o.warnings) at_force |= w.find("holds fewer grasps than the baseline at the actuator force") != std::string::npos;
  EXPECT_TRUE(at_force) << o.warnings[0];
  // And none on the main job, whose baseline holds nothing.
  const OptimizeSpec main = household_spec(dir, "pool: " + kData + "/pools/household-2f.yaml\n");
  const OptimizeOutcome h = optimize(main, model::load_design(main.design));
  EXPECT_TRUE(h.warnings.empty()) << h.warnings[0];
  EXPECT_EQ(h.verdicts[kBaseline][kAtActuatorForce].total.stable, 0);
  EXPECT_GT(h.verdicts[kOptimized][kAtActuatorForce].total.stable, 0);
}

// pools: with integer weights is the same optimization as one pool with each
// grasp repeated (new ids), and object_weights multiplies in.
TEST(OptimizePipeline, PoolWeightsEqualRepeatedGrasps) {
  test::TempDir dir;
  const std::string basics = test::read_text(kData + "/pools/gripper2f-basics.yaml");
  // The basics pool twice over, the second copy's ids renamed.
  const auto at = basics.find("grasps:\n");
  ASSERT_NE(at, std::string::npos);
  const std::string body = basics.substr(at + 8);
  const std::string twice = basics + std::regex_replace(body, std::regex("- id: "), "- id: again-");
  const std::string dup = dir.write("twice.yaml", twice);
  const OptimizeSpec weighted = household_spec(dir, "pools:\n  - {pool: " + kData + "/pools/gripper2f-basics.yaml, weight: 2}\n");
  const OptimizeSpec repeated = household_spec(dir, "pool: " + dup + "\n");
  const model::HandModel m = model::load_design(weighted.design);
  const OptimizeOutcome a = optimize(weighted, m), b = optimize(repeated, m);
  ASSERT_TRUE(a.solved());
  ASSERT_TRUE(b.solved());
  ASSERT_EQ(a.solution.p.size(), b.solution.p.size());
  for (Eigen::Index k = 0; k < a.solution.p.size(); ++k)
    EXPECT_NEAR(a.solution.p[k] / a.problem.p_scale[k], b.solution.p[k] / b.problem.p_scale[k], 1e-6) << k;
  EXPECT_NEAR(a.solution.objective, b.solution.objective, 1e-8 * std::max(1.0, b.solution.objective));
  // An object weight of 2 on every object is the pool weight 2.
  std::string objects;
  for (const auto& g : a.pool.grasps)
    if (objects.find(" " + g.object + ":") == std::string::npos) objects += " " + g.object + ": 2,";
  objects.pop_back();
  const OptimizeSpec by_object = household_spec(dir, "pool: " + kData + "/pools/gripper2f-basics.yaml\nobject_weights: {" + objects + "}\n");
  const OptimizeOutcome c = optimize(by_object, m);
  for (Eigen::Index k = 0; k < a.solution.p.size(); ++k) EXPECT_NEAR(c.solution.p[k], a.solution.p[k], 1e-12) << k;
}

}  // namespace

// A pool whose joint sits on its limit with no stop stated: the loader's
// warning (file and line) leads optimize's warnings, which params.yaml and
// params.json list.
TEST(OptimizePipeline, ThePoolsWarningsLeadTheWarnings) {
  test::TempDir dir;
  std::string pool = test::read_text(kData + "/pools/household-2f.yaml");
  const std::string stop = "    stops: {left_3: upper, right_3: upper}\n";
  const auto at = pool.find(stop);
  ASSERT_NE(at, std::string::npos);
  const long line = std::count(pool.begin(), pool.begin() + static_cast<long>(at), '\n');  // the joints line above it
  pool.erase(at, stop.size());
  const std::string file = dir.write("pool.yaml", pool);
  const OptimizeSpec spec = household_spec(dir, "pool: " + file + "\n");
  const OptimizeOutcome o = optimize(spec, model::load_design(spec.design));
  ASSERT_TRUE(o.solved());
  ASSERT_EQ(o.pool_warnings.size(), 2u);
  ASSERT_GE(o.warnings.size(), 2u);
  EXPECT_EQ(o.warnings[0], o.pool_warnings[0]);
  EXPECT_EQ(o.warnings[0].rfind(file + ":" + std::to_string(line) + ": ", 0), 0u) << o.warnings[0];
  EXPECT_NE(o.warnings[0].find("joint 'left_3' sits at its upper limit 1.3 with no stop stated"), std::string::npos) << o.warnings[0];
  EXPECT_NE(render_params_yaml(o).find("  - \"" + o.warnings[0] + "\"\n"), std::string::npos);
  EXPECT_NE(render_params_json(o).find(o.warnings[1]), std::string::npos);
}

// grasp_force: {per_weight: K} gives grasp j the total normal force K m_j g:
// with every object of mass m it is the problem with grasp_force K m g; a
// grasp without object_mass keeps the design's force, with a warning.
TEST(OptimizePipeline, GraspForceFromTheObjectsWeight) {
  test::TempDir dir;
  const std::string basics = test::read_text(kData + "/pools/gripper2f-basics.yaml");
  const std::string with_mass = std::regex_replace(basics, std::regex("(\n    object_origin: [^\n]*\n)"), "$1    object_mass: 0.02\n");
  ASSERT_NE(with_mass, basics);
  const std::string pool = dir.write("mass.yaml", with_mass);
  const std::string design = "format: eigenhand-optimize/1\ndesign: " + kData + "/designs/gripper2f\npool: " + pool +
                             "\nbackend: ipm\noutput: out\n";
  const OptimizeSpec by_weight = load_optimize_spec(dir.write("w.yaml", design + "grasp_force: {per_weight: 0.5}\n"));
  const OptimizeSpec fixed = load_optimize_spec(dir.write("f.yaml", design + "grasp_force: 0.0980665\n"));  // 0.5 * 0.02 kg * g
  const model::HandModel m = model::load_design(by_weight.design);
  const OptimizeOutcome a = optimize(by_weight, m), b = optimize(fixed, m);
  ASSERT_TRUE(a.solved() && b.solved());
  ASSERT_EQ(a.spec.grasp_forces.size(), a.pool.grasps.size());
  for (double f : a.spec.grasp_forces) EXPECT_NEAR(f, 0.0980665, 1e-15);
  EXPECT_NEAR(a.solution.objective, b.solution.objective, 1e-12 * b.solution.objective);
  EXPECT_LT((a.solution.p - b.solution.p).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NE(render_params_yaml(a).find("grasp_force_per_weight: 0.5"), std::string::npos);
  EXPECT_TRUE(a.pool_warnings.empty());

  // One grasp without its mass: the design's 0.1 N for it, and a warning.
  const auto first = with_mass.find("    object_mass: 0.02\n");
  std::string one_missing = with_mass;
  one_missing.erase(first, std::string("    object_mass: 0.02\n").size());
  const std::string pool2 = dir.write("mass2.yaml", one_missing);
  const OptimizeSpec spec2 = load_optimize_spec(dir.write(
      "w2.yaml", "format: eigenhand-optimize/1\ndesign: " + kData + "/designs/gripper2f\npool: " + pool2 +
                     "\nbackend: ipm\noutput: out\ngrasp_force: {per_weight: 0.5}\n"));
  const OptimizeOutcome c = optimize(spec2, m);
  ASSERT_TRUE(c.solved());
  EXPECT_DOUBLE_EQ(c.spec.grasp_forces[0], m.grasp_force);
  EXPECT_NEAR(c.spec.grasp_forces[1], 0.0980665, 1e-15);
  ASSERT_FALSE(c.warnings.empty());
  EXPECT_EQ(c.warnings[0], "1 of 15 grasps give no object_mass: their total normal force is the design's grasp_force, 0.1 N");

  // The key's range, at its line.
  try {
    load_optimize_spec(dir.write("bad.yaml", design + "grasp_force: {per_weight: -1}\n"));
    ADD_FAILURE() << "a negative per_weight was accepted";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:6:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("must be in (0, 1000], got -1"), std::string::npos) << e.what();
  }
}
