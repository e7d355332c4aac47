// The closing's verdict on its final grasp and the pool analysis of the
// pool written from it (as `eigenhand candidates` writes it, through the
// writer and the loader) agree on every shipped object and every shipped
// hand: the stops the closing ended on, the joints it balances, the
// tolerance and the posture as written are the same on both sides.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "lib/analysis/pool_analysis.hpp"
#include "lib/geometry/mesh.hpp"
#include "lib/model/link_shapes.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/pool/pool_writer.hpp"
#include "lib/sim/candidates.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/temp_files.hpp"
#include "tests/support/test_scale.hpp"

using namespace eigenhand;

namespace {

// The closing's own verdict on its final QP, in the analysis's terms; none
// for a closing that ended before it (at a contact event, at a lower tension
// and over the joints stopped then: not the question a pool asks).
std::optional<analysis::GraspStatus> final_verdict(sim::ClosingStatus s) {
  switch (s) {
    case sim::ClosingStatus::stable:
    case sim::ClosingStatus::low_epsilon:
      return analysis::GraspStatus::stable;
    case sim::ClosingStatus::unbalanced:
      return analysis::GraspStatus::unbalanced;
    case sim::ClosingStatus::slip:
      return analysis::GraspStatus::slip;
    default:
      return std::nullopt;
  }
}

}  // namespace

TEST(ClosingPoolAgreement, EveryFinalVerdictIsWhatAnalyzeOfTheWrittenPoolSays) {
  std::vector<std::string> objects;
  for (const auto& e : std::filesystem::directory_iterator(test::data("pools/objects")))
    if (e.path().extension() == ".obj") objects.push_back(e.path().string());
  std::sort(objects.begin(), objects.end());
  ASSERT_GE(objects.size(), 8u);
  int compared = 0, with_stops = 0, stable = 0, unbalanced = 0, slip = 0;
  test::TempDir dir;
  for (const char* design : {"sdm4f", "barrett3f", "human20", "gripper2f"}) {
    SCOPED_TRACE(design);
    const model::HandModel m = model::load_design(test::data(std::string("designs/") + design));
    const std::vector<double> values = m.parameter_values();
    const sim::HandGeometry hand = sim::make_hand_geometry(m, model::load_link_meshes(m));
    sim::CandidateSettings s;
    s.count = test::scaled(6, 3);  // (3 under the sanitizers: still every kind of verdict)
    for (const std::string& file : objects) {
      SCOPED_TRACE(file);
      const geometry::CollisionMesh object(geometry::load_mesh(file));
      const auto results = sim::run_candidates(m, values, hand, object, s);
      pool::Pool p;
      p.design = m.name;
      p.friction_edges = s.closing.friction_edges;
      std::vector<analysis::GraspStatus> want;
      std::vector<double> want_unbalanced;
      for (const auto& r : results) {
        const auto v = sim::touched(r) ? final_verdict(r.closing.status) : std::nullopt;
        if (!v) continue;
        p.grasps.push_back(sim::closing_grasp(r.closing, r.object_origin, "g" + std::to_string(r.start.index), "object"));
        want.push_back(*v);
        want_unbalanced.push_back(r.closing.final_qp.unbalanced);
        with_stops += !r.closing.stops.empty();
      }
      if (p.grasps.empty()) continue;
      const std::string path = dir.file(std::string(design) + ".yaml");
      pool::write_pool(path, p, m);
      const pool::Pool back = pool::load_pool(path, m);
      EXPECT_TRUE(back.warnings.empty()) << back.warnings.front();  // every joint at a limit has its stop
      analysis::PoolAnalysisSettings as;
      as.equilibrium.tendon_force = m.actuators.at(0).force;
      const auto got = analysis::analyze_pool(m, back, as);
      for (std::size_t i = 0; i < got.size(); ++i) {
        ++compared;
        EXPECT_EQ(analysis::to_string(got[i].status), analysis::to_string(want[i])) << back.grasps[i].id;
        // The same QP from the same start: the same numbers.
        if (want[i] != analysis::GraspStatus::slip) EXPECT_EQ(got[i].unbalanced, want_unbalanced[i]) << back.grasps[i].id;
        stable += want[i] == analysis::GraspStatus::stable;
        unbalanced += want[i] == analysis::GraspStatus::unbalanced;
        slip += want[i] == analysis::GraspStatus::slip;
      }
    }
  }
  std::printf("compared %d final verdicts (%d stable, %d unbalanced, %d slip), %d with stops\n", compared, stable, unbalanced,
              slip, with_stops);
  // The check means something only with every kind of verdict and with stops.
  EXPECT_GE(compared, 40);
  EXPECT_GT(stable, 0);
  EXPECT_GT(unbalanced, 0);
  EXPECT_GT(slip, 0);
  EXPECT_GT(with_stops, 0);
}
