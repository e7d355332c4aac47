// The approach from lower bounds (CandidateSettings::approach_bounds: each
// link starts from the gap between its placed bounds and the object's, only
// links that come to hold the least bound are measured, and of those not
// the ones shown farther than a link measured already) against the plain
// approach (every link measured at the start and whenever it holds the
// least bound): on the shipped sdm4f and gripper2f hands and four shipped
// objects, every candidate's approach ends at the same object pose, advance
// and miss verdict, bit for bit, with fewer distances measured; and the
// bound is one: never above the measured distance at the start.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "lib/geometry/mesh.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/model/kinematics.hpp"
#include "lib/model/link_shapes.hpp"
#include "lib/sim/candidates.hpp"

namespace eigenhand::sim {
namespace {

TEST(ApproachBounds, SameApproachesAsMeasuringEveryLinkAtTheStart) {
  int compared = 0, misses = 0;
  long bounded_queries = 0, plain_queries = 0, checks = 0;
  for (const char* design : {"sdm4f", "gripper2f"}) {
    const model::HandModel m = model::load_design(std::string(EIGENHAND_DATA_DIR "/designs/") + design);
    const HandGeometry hand = make_hand_geometry(m, model::load_link_meshes(m));
    const std::vector<double> values = m.parameter_values();
    for (const char* object : {"mug", "glass", "phone", "airplane"}) {
      const geometry::CollisionMesh mesh{
          geometry::load_mesh(std::string(EIGENHAND_DATA_DIR "/pools/objects/") + object + ".obj")};
      CandidateSettings bounded, plain;
      bounded.count = plain.count = 36;
      plain.approach_bounds = false;
      const HandAxes axes = infer_hand_axes(m, values, hand, bounded);
      for (const CandidatePose& c : candidate_poses(mesh.mesh(), axes, bounded)) {
        const Approach a = approach_candidate(m, values, hand, mesh, axes, c, bounded);
        const Approach b = approach_candidate(m, values, hand, mesh, axes, c, plain);
        EXPECT_EQ(a.miss, b.miss) << design << " " << object << " " << c.index;
        EXPECT_EQ(a.advance, b.advance) << design << " " << object << " " << c.index;
        EXPECT_EQ(a.object_pose.matrix(), b.object_pose.matrix()) << design << " " << object << " " << c.index;
        EXPECT_EQ(a.object_origin, b.object_origin) << design << " " << object << " " << c.index;
        ++compared;
        misses += b.miss;
        bounded_queries += a.distance_queries;
        plain_queries += b.distance_queries;
        checks += a.farther_checks;
        EXPECT_EQ(b.farther_checks, 0);
      }
    }
  }
  EXPECT_EQ(compared, 2 * 4 * 36);
  EXPECT_LT(misses, compared / 2);  // most approaches reach the object (else little is compared)
  // Not vacuous: the shortcuts are taken (on this data, about half the
  // plain path's distances are measured).
  EXPECT_GT(checks, compared);
  EXPECT_LT(bounded_queries, plain_queries * 3 / 4);
  std::printf("approaches %d: distances %ld bounded (%ld shown farther), %ld plain\n", compared, bounded_queries, checks,
              plain_queries);
}

// The start bound of each link never exceeds its measured distance, and it
// is not vacuous: for the sdm4f hand at its start poses on the mug, some
// links' bounds exceed the least measured distance (those links are then
// never measured at the start).
TEST(ApproachBounds, StartBoundIsBelowTheMeasuredDistance) {
  const model::HandModel m = model::load_design(EIGENHAND_DATA_DIR "/designs/sdm4f");
  const HandGeometry hand = make_hand_geometry(m, model::load_link_meshes(m));
  const std::vector<double> values = m.parameter_values();
  const geometry::CollisionMesh mesh{geometry::load_mesh(EIGENHAND_DATA_DIR "/pools/objects/mug.obj")};
  CandidateSettings s;
  s.count = 24;
  const HandAxes axes = infer_hand_axes(m, values, hand, s);
  const std::vector<Eigen::Isometry3d> poses = rest_poses(m, values);
  int skipped = 0;
  for (const CandidatePose& c : candidate_poses(mesh.mesh(), axes, s)) {
    double least = std::numeric_limits<double>::infinity();
    std::vector<double> lower;
    for (std::size_t l = 0; l < m.links.size(); ++l) {
      if (hand.links[l].empty()) continue;
      const geometry::Proximity p = geometry::proximity(hand.links[l], poses[l], mesh, c.object_pose);
      // The gap between the link's placed bounds and the object's, as the approach forms it.
      const Eigen::Isometry3d a_in_b = c.object_pose.inverse() * poses[l];
      const Eigen::Vector3d ctr = a_in_b * (0.5 * (hand.links[l].lower() + hand.links[l].upper())),
                            h = a_in_b.linear().cwiseAbs() * (0.5 * (hand.links[l].upper() - hand.links[l].lower()));
      const double gap = (mesh.lower() - (ctr + h)).cwiseMax((ctr - h) - mesh.upper()).cwiseMax(0.0).norm();
      ASSERT_FALSE(p.colliding);
      EXPECT_LE(gap, p.distance + 1e-15) << "candidate " << c.index << " link " << l;
      lower.push_back(gap);
      least = std::min(least, p.distance);
    }
    for (const double g : lower) skipped += g > least;
  }
  EXPECT_GT(skipped, 24);  // more than one link per start, on average
}

}  // namespace
}  // namespace eigenhand::sim
