// Candidate starts and approaches (lib/sim/candidates) on a box, against a
// table of the twelve approach groups and the Halton offsets written out
// here, and against the approach distance worked out from the axis-aligned
// extents of gripper2f's box links at rest (every link and the object stay
// axis-aligned in the object frame, so the gap along the approach is the
// distance between facing box faces whose shadows on the face overlap).
#include <gtest/gtest.h>

#include <array>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "lib/model/link_shapes.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/model/kinematics.hpp"
#include "lib/sim/candidates.hpp"

namespace eigenhand::sim {
namespace {

struct BoxGripper {
  model::HandModel m = model::load_design(EIGENHAND_DATA_DIR "/designs/gripper2f/gripper2f.yaml");
  HandGeometry hand = make_hand_geometry(m, model::load_link_meshes(m));
};

// Box of every link at rest (q = 0: the springs' rest of gripper2f) in the
// object frame, for the hand placed at `object_pose` (object in hand frame).
struct Extent {
  Eigen::Vector3d lo, hi;
};
std::vector<Extent> link_extents(const BoxGripper& g, const Eigen::Isometry3d& object_pose) {
  std::vector<Eigen::Isometry3d> poses;
  model::forward_kinematics(g.m, Eigen::VectorXd::Zero(g.m.dofs()), poses);
  const Eigen::Isometry3d to_object = object_pose.inverse();
  std::vector<Extent> out;
  for (std::size_t l = 0; l < g.m.links.size(); ++l) {
    Extent e{Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()),
             Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity())};
    const geometry::Mesh& mesh = g.hand.links[l].mesh();
    for (int i = 0; i < mesh.vertex_count(); ++i) {
      const Eigen::Vector3d v = to_object * (poses[l] * Eigen::Vector3d(mesh.vertices.row(i).transpose()));
      e.lo = e.lo.cwiseMin(v), e.hi = e.hi.cwiseMax(v);
    }
    out.push_back(e);
  }
  return out;
}

// Gap along d = sign * e_axis from the links to the box [-half, half]: per
// link, the distance from its front face to the box's near face when their
// shadows across d overlap (with area), else none. The smallest, and which
// link has it (-1: none, the hand passes the object).
std::pair<double, int> analytic_gap(const std::vector<Extent>& links, const Eigen::Vector3d& half, int axis, int sign) {
  double best = std::numeric_limits<double>::infinity();
  int which = -1;
  for (std::size_t l = 0; l < links.size(); ++l) {
    const Extent& e = links[l];
    bool overlap = true;
    for (int k = 0; k < 3; ++k) {
      if (k == axis) continue;
      // Keep clear of shadows that only touch: the answer would hinge on rounding.
      EXPECT_GT(std::min(std::abs(e.lo[k] - half[k]), std::abs(e.hi[k] + half[k])), 1e-6) << "link " << l;
      overlap = overlap && e.lo[k] < half[k] && e.hi[k] > -half[k];
    }
    if (!overlap) continue;
    const double front = sign > 0 ? e.hi[axis] : -e.lo[axis];  // link's farthest point along d
    const double gap = -half[axis] - front;                     // the near face is at -half along d
    if (gap < best) best = gap, which = static_cast<int>(l);
  }
  return {best, which};
}

// The first 36 starts on a 60 x 30 x 90 mm box: the twelve groups in turn
// (axis, direction, roll) and, within a group, the Halton points of bases 2
// and 3 at k = 1, 2, 3 mapped to [-1, 1]; the hand's approach along the
// group's direction, its closing axis along the roll-th other axis (the lower
// index first), its origin offset by (u, v) half-extents across the face and
// its front `margin` before the face. The approach ends with a finger link
// between one and two contact tolerances of the object (the palm within one),
// nothing intersecting; a hand offset past the face misses.
TEST(Candidates, StartsFollowTheTwelveGroupsAndHaltonOffsetsAndApproachesStopAtTheGap) {
  BoxGripper g;
  const Eigen::Vector3d size(0.06, 0.03, 0.09), half = 0.5 * size;
  const geometry::CollisionMesh box(geometry::box_mesh(size));
  CandidateSettings s;
  s.count = 36;
  const HandAxes axes = infer_hand_axes(g.m, g.m.parameter_values(), g.hand, s);
  // gripper2f: fingers along +y, opposing along x; fingertips 80 + 36 mm out.
  EXPECT_EQ(axes.approach, Eigen::Vector3d::UnitY());
  EXPECT_EQ(axes.closing, Eigen::Vector3d::UnitX());
  EXPECT_NEAR(axes.reach, 0.116, 1e-12);
  const std::vector<CandidatePose> starts = candidate_poses(box.mesh(), axes, s);
  ASSERT_EQ(starts.size(), 36u);
  // (axis, sign, roll) of the twelve groups.
  const std::array<std::array<int, 3>, 12> groups{{{0, 1, 0}, {0, 1, 1}, {0, -1, 0}, {0, -1, 1},
                                                   {1, 1, 0}, {1, 1, 1}, {1, -1, 0}, {1, -1, 1},
                                                   {2, 1, 0}, {2, 1, 1}, {2, -1, 0}, {2, -1, 1}}};
  // Halton radical inverses at k = 1, 2, 3: base 2 gives 1/2, 1/4, 3/4; base 3 gives 1/3, 2/3, 1/9.
  const double h2[3] = {0.5, 0.25, 0.75}, h3[3] = {1.0 / 3, 2.0 / 3, 1.0 / 9};
  const double tol = s.closing.contact_tolerance;
  int by_fingers = 0, by_palm = 0;
  double finger_min = 1e9, finger_max = 0, palm_min = 1e9, palm_max = 0;  // what is left, in tolerances
  for (int i = 0; i < 36; ++i) {
    const CandidatePose& c = starts[static_cast<std::size_t>(i)];
    SCOPED_TRACE(::testing::Message() << "start " << i);
    const auto [axis, sign, roll] = groups[static_cast<std::size_t>(i % 12)];
    EXPECT_EQ(c.index, i);
    EXPECT_EQ(c.axis, axis);
    EXPECT_EQ(c.sign, sign);
    EXPECT_EQ(c.roll, roll);
    EXPECT_DOUBLE_EQ(c.u, 2 * h2[i / 12] - 1);
    EXPECT_DOUBLE_EQ(c.v, 2 * h3[i / 12] - 1);
    const int ja = axis == 0 ? 1 : 0, ka = axis == 2 ? 1 : 2;  // the other two axes, lower first
    const Eigen::Vector3d d = sign * Eigen::Vector3d::Unit(axis);
    const Eigen::Isometry3d hand = c.object_pose.inverse();  // hand in the object frame
    EXPECT_LT((hand.linear() * axes.approach - d).norm(), 1e-15);
    EXPECT_LT((hand.linear() * axes.closing - Eigen::Vector3d::Unit(roll == 0 ? ja : ka)).norm(), 1e-15);
    EXPECT_NEAR(hand.translation()[ja], c.u * half[ja], 1e-15);
    EXPECT_NEAR(hand.translation()[ka], c.v * half[ka], 1e-15);
    // The hand's front is `margin` before the face.
    const std::vector<Extent> ext = link_extents(g, c.object_pose);
    double front = -std::numeric_limits<double>::infinity();
    for (const Extent& e : ext) front = std::max(front, sign > 0 ? e.hi[axis] : -e.lo[axis]);
    EXPECT_NEAR(front, -half[axis] - s.margin, 1e-12);

    const auto [gap, first] = analytic_gap(ext, half, axis, sign);
    ASSERT_GE(first, 0) << "the table's starts all face the box";
    const Approach a = approach_candidate(g.m, g.m.parameter_values(), g.hand, box, axes, c, s);
    ASSERT_FALSE(a.miss);
    const double left = gap - a.advance;  // what remains between the first link and the box
    if (first == 0) {
      ++by_palm;
      palm_min = std::min(palm_min, left / tol), palm_max = std::max(palm_max, left / tol);
      EXPECT_GT(left, 0.0);
      EXPECT_LE(left, tol);
    } else {
      ++by_fingers;
      finger_min = std::min(finger_min, left / tol), finger_max = std::max(finger_max, left / tol);
      EXPECT_GT(left, tol);
      EXPECT_LE(left, 2 * tol);
    }
    // The object moved by -advance along the approach, in the hand frame.
    EXPECT_LT((a.object_pose.translation() - (c.object_pose.translation() - a.advance * axes.approach)).norm(), 1e-12);
    EXPECT_LT((a.object_pose.linear() - c.object_pose.linear()).norm(), 1e-15);
    // Nothing intersects the object, and only the first link is this near.
    std::vector<Eigen::Isometry3d> poses;
    model::forward_kinematics(g.m, Eigen::VectorXd::Zero(g.m.dofs()), poses);
    for (std::size_t l = 0; l < g.m.links.size(); ++l) {
      const geometry::Proximity p = geometry::proximity(g.hand.links[l], poses[l], box, a.object_pose);
      EXPECT_FALSE(p.colliding) << g.m.links[l].name;
      EXPECT_GT(p.distance, 0.0) << g.m.links[l].name;
    }
  }
  // This box is narrower (30 mm) than the span between the fingers' inner
  // faces (48 mm) along y, so some approaches meet it with the palm.
  EXPECT_GT(by_fingers, 0);
  EXPECT_GT(by_palm, 0);
  std::printf("[ measured ] %d approaches end on a finger link (%.3f..%.3f tolerances left), %d on the palm (%.3f..%.3f)\n",
              by_fingers, finger_min, finger_max, by_palm, palm_min, palm_max);

  // A start moved across the face by more than the box and the hand together:
  // nothing ever faces the box, the approach goes past it and misses.
  CandidatePose past = starts[0];
  past.object_pose = past.object_pose * Eigen::Translation3d(0, 0.2, 0);
  ASSERT_LT(analytic_gap(link_extents(g, past.object_pose), half, past.axis, past.sign).second, 0);
  const Approach miss = approach_candidate(g.m, g.m.parameter_values(), g.hand, box, axes, past, s);
  EXPECT_TRUE(miss.miss);
  const CandidateResult r = run_candidate(g.m, g.m.parameter_values(), g.hand, box, axes, past, s);
  EXPECT_TRUE(r.miss);
  EXPECT_FALSE(touched(r));
}

}  // namespace
}  // namespace eigenhand::sim
