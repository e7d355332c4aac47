// The interior point (the optimize pipeline's default backend) against Ipopt
// (the reference) on every shipped pool the design tests use (the basics pool
// with and without transposes, the household pool with them, as the main job
// runs it): the same optimum (objective
// 1e-8 relative, parameters 1e-7 of their bound magnitude), the same active
// bounds and the same per-grasp verdict counts for the baseline and the
// optimized design in both tension modes.
#include <gtest/gtest.h>

#include <string>

#include "lib/design/optimize_pipeline.hpp"
#include "lib/model/design_loader.hpp"
#include "tests/support/temp_files.hpp"

namespace eigenhand::design {
namespace {

const std::string kData = EIGENHAND_DATA_DIR;

OptimizeOutcome run(test::TempDir& dir, const std::string& pool, bool transpose, const std::string& objective,
                    const std::string& backend) {
  const std::string file = dir.write(backend + ".yaml", "format: eigenhand-optimize/1\ndesign: " + kData +
                                                            "/designs/gripper2f\npool: " + kData + "/" + pool +
                                                            "\ntranspose: " + (transpose ? "true" : "false") +
                                                            "\nobjective: " + objective + "\nbackend: " + backend +
                                                            "\noutput: out\n");
  const OptimizeSpec spec = load_optimize_spec(file);
  return optimize(spec, model::load_design(spec.design));
}

void expect_same(const std::string& pool, bool transpose, const std::string& objective) {
  SCOPED_TRACE(pool + (transpose ? " with transposes, " : ", ") + objective);
  test::TempDir dir;
  const OptimizeOutcome ipm = run(dir, pool, transpose, objective, "ipm");
  const OptimizeOutcome ref = run(dir, pool, transpose, objective, "ipopt");
  ASSERT_TRUE(ipm.solved()) << ipm.solution.solver.message;
  ASSERT_TRUE(ref.solved()) << ref.solution.solver.message;
  EXPECT_EQ(ipm.solution.solver.backend, "ipm");
  EXPECT_EQ(ref.solution.solver.backend, "ipopt");
  EXPECT_EQ(ipm.problem.qp.blocks.size(), ref.problem.qp.blocks.size());
  EXPECT_NEAR(ipm.solution.objective, ref.solution.objective, 1e-8 * ref.solution.objective);
  ASSERT_EQ(ipm.solution.p.size(), ref.solution.p.size());
  for (Eigen::Index k = 0; k < ref.solution.p.size(); ++k)
    EXPECT_NEAR(ipm.solution.p[k], ref.solution.p[k], 1e-7 * ref.problem.p_scale[k]) << "parameter " << k;
  EXPECT_EQ(ipm.solution.active, ref.solution.active);
  ASSERT_EQ(ipm.rounds.size(), ref.rounds.size());
  EXPECT_EQ(ipm.chosen_round, ref.chosen_round);
  for (const VerdictDesign d : {kBaseline, kOptimized})
    for (const VerdictMode m : {kTensionFree, kAtActuatorForce}) {
      const StatusCounts &a = ipm.verdicts[d][m].total, &b = ref.verdicts[d][m].total;
      EXPECT_EQ(ipm.verdicts[d][m].ran, ref.verdicts[d][m].ran);
      EXPECT_EQ(a.stable, b.stable) << "design " << d << ", mode " << m;
      EXPECT_EQ(a.unbalanced, b.unbalanced) << "design " << d << ", mode " << m;
      EXPECT_EQ(a.slip, b.slip) << "design " << d << ", mode " << m;
      EXPECT_EQ(a.failed, b.failed) << "design " << d << ", mode " << m;
      EXPECT_EQ(ipm.verdicts[d][m].status, ref.verdicts[d][m].status) << "design " << d << ", mode " << m;
    }
}

TEST(IpmMatchesIpopt, BasicsPool) {
  expect_same("pools/gripper2f-basics.yaml", false, "squares");
  expect_same("pools/gripper2f-basics.yaml", true, "squares");
}

TEST(IpmMatchesIpopt, HouseholdPoolWithTransposes) { expect_same("pools/household-2f.yaml", true, "squares"); }

}  // namespace
}  // namespace eigenhand::design
