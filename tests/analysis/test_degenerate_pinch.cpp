// The per-grasp analysis of a pinch whose QP has a degenerate vertex:
// examples/hands/duo2f at an optimum of `optimize --objective norms` on its
// planar pool, grasp soap-01 of that pool.
// Its exact balance (an LP over the same QP, tests/solvers/data/
// pinch_qp_55.txt): tendon 1.22766030968 N, each normal force
// 0.061841070778 N. The verdict is stable whichever backend answers; the
// active set answers it itself.
#include <gtest/gtest.h>

#include "lib/analysis/equilibrium.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/pool/pool.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;

namespace {

constexpr char kPool[] = R"(format: eigenhand-pool/1
design: duo2f
friction_edges: 8
grasps:
  - id: soap-01
    object: soap
    joints: {left_1: 0.13648100613057623, left_2: 0.0, right_1: 0.13648100613057623, right_2: 0.0}
    object_origin: [0.0, 0.05, 0.0]
    contacts:
      - {link: left_2, position: [0.006, 0.009550398823172025, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.009550398823172025, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
)";

analysis::EquilibriumResult analyze(solvers::Backend backend) {
  const model::HandModel m = model::load_design(test::data("examples/hands/duo2f"),
                                                {{"l_1", 0.00280317681734},
                                                 {"l_2", 0.000439575431128},
                                                 {"k_1", 0.001},
                                                 {"k_2", 0.00199604371004}});
  test::TempDir dir;
  const pool::Pool p = pool::load_pool(dir.write("pool.yaml", kPool), m);
  blocks::GraspBlocks b;
  blocks::build_grasp_blocks(m, model::resolve_actuation(m, m.parameter_values()), p.grasps.at(0), p.friction_edges, b);
  analysis::EquilibriumSettings s;
  s.backend = backend;
  return analysis::analyze_equilibrium(m, b, s);
}

void expect_balanced(const analysis::EquilibriumResult& r) {
  ASSERT_EQ(r.status, analysis::GraspStatus::stable) << r.message;
  ASSERT_EQ(r.normal_forces.size(), 2);
  EXPECT_NEAR(r.tendon_forces[0], 1.22766030968, 1e-6);
  EXPECT_NEAR(r.normal_forces[0], 0.061841070778, 1e-7);
  EXPECT_NEAR(r.normal_forces[1], 0.061841070778, 1e-7);
  // stable_tolerance 1e-6 of the 0.124 N total: the balance is far inside it.
  EXPECT_LE(r.unbalanced, 1e-3 * 1e-6 * r.total_normal_force);
}

}  // namespace

TEST(DegeneratePinch, StableByTheActiveSetItself) {
  const auto r = analyze(solvers::Backend::active_set);
  expect_balanced(r);
  EXPECT_EQ(r.backend, "active_set");  // once "active_set>ipopt", unbalanced 6.5e-3 N
  EXPECT_TRUE(r.fallback.empty()) << r.fallback;
}

TEST(DegeneratePinch, StableByIpopt) { expect_balanced(analyze(solvers::Backend::ipopt)); }
