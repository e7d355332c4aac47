// The contact region's pruned sampling (PatchSettings::pruned: each sample of
// a link edge tested only against the object triangles near that edge, up
// to the first within the band) against the plain one (every sample against
// every triangle near the link), and the object triangles near the link
// found through the object's tree (PatchSettings::tree,
// MeshQuery::triangles_near) against screening every triangle: box links
// placed touching the shipped mug and glass (flat on a face, or tilted onto
// an edge or a corner; the object at the identity or moved with the link)
// give the same points, bit for bit; the tree's triangles hold every
// triangle whose placed bounds meet the box, and far fewer than all.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "lib/geometry/collision.hpp"
#include "lib/geometry/contact_patch.hpp"
#include "lib/geometry/mesh.hpp"
#include "lib/geometry/primitives.hpp"

namespace eigenhand::geometry {
namespace {

// A link-sized box resting on the object near the centroid of triangle t:
// its face against the triangle's plane at `gap`, tilted by `tilt` (rad)
// about a random axis in that plane, spun about the normal.
Eigen::Isometry3d box_on_triangle(const Mesh& m, int t, const Eigen::Vector3d& half, double gap, double tilt,
                                  std::mt19937& rng) {
  const Eigen::Vector3d a = m.vertices.row(m.triangles(t, 0)).transpose(), b = m.vertices.row(m.triangles(t, 1)).transpose(),
                        c = m.vertices.row(m.triangles(t, 2)).transpose();
  const Eigen::Vector3d n = (b - a).cross(c - a).normalized();  // outward
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
  const double phi = u(rng);
  const Eigen::Vector3d tilt_axis = std::cos(phi) * t1 + std::sin(phi) * t2;
  Eigen::Matrix3d R;  // box z against -n, then spun and tilted
  R.col(2) = n;
  R.col(0) = t1;
  R.col(1) = t2;
  R = Eigen::AngleAxisd(tilt, tilt_axis).toRotationMatrix() * R * Eigen::AngleAxisd(u(rng), Eigen::Vector3d::UnitZ());
  // Lowest point of the tilted box along n at the centroid plus the gap.
  const double reach = (R.transpose() * n).cwiseAbs().dot(half);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = R;
  pose.translation() = (a + b + c) / 3.0 + (reach + gap) * n;
  return pose;
}

// Box links placed touching the shipped mug and glass, each compared
// under settings `x` and `y`; with `moved`, link and object both moved by
// one random rigid motion (the same contact in another frame). Returns the
// contacts compared and, of those, the regions of several points.
std::pair<int, int> compare_patches(const PatchSettings& x_settings, const PatchSettings& y_settings, bool moved) {
  std::mt19937 rng(7);
  int multi = 0, checked = 0;
  for (const char* file : {EIGENHAND_DATA_DIR "/pools/objects/mug.obj", EIGENHAND_DATA_DIR "/pools/objects/glass.obj"}) {
    const CollisionMesh object{load_mesh(file)};
    const Mesh& m = object.mesh();
    const Eigen::Vector3d half(0.012, 0.008, 0.004);
    const CollisionMesh link{box_mesh(2 * half)};
    std::uniform_int_distribution<int> pick(0, m.triangle_count() - 1);
    std::uniform_real_distribution<double> gap(0.0, 1e-4), u(-1.0, 1.0);
    for (int k = 0; k < 150; ++k) {
      const int t = pick(rng);
      const double tilt = k % 3 == 0 ? 0.0 : (k % 3 == 1 ? 0.05 : 0.6);
      Eigen::Isometry3d pose_a = box_on_triangle(m, t, half, gap(rng), tilt, rng);
      Eigen::Isometry3d pose_b = Eigen::Isometry3d::Identity();
      if (moved) {
        Eigen::Isometry3d g = Eigen::Isometry3d::Identity();
        g.linear() = Eigen::AngleAxisd(3 * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
        g.translation() = 0.2 * Eigen::Vector3d(u(rng), u(rng), u(rng));
        pose_a = g * pose_a;
        pose_b = g;
      }
      const Proximity p = proximity(link, pose_a, object, pose_b);
      if (p.colliding || p.distance > 2e-4) continue;  // the box reached into a concave part: not a contact
      const Eigen::Vector3d normal = (p.point_b - p.point_a).norm() > 1e-12 ? Eigen::Vector3d((p.point_b - p.point_a).normalized())
                                                                            : Eigen::Vector3d(-(pose_a.linear().col(2)));
      const std::vector<Eigen::Vector3d> x = contact_patch(link, pose_a, object, pose_b, p, normal, x_settings);
      const std::vector<Eigen::Vector3d> y = contact_patch(link, pose_a, object, pose_b, p, normal, y_settings);
      EXPECT_EQ(x.size(), y.size()) << file << " triangle " << t;
      if (x.size() != y.size()) continue;
      for (std::size_t i = 0; i < x.size(); ++i) EXPECT_EQ(x[i], y[i]) << file << " triangle " << t << " point " << i;
      ++checked;
      multi += x.size() > 1;
    }
  }
  return {checked, multi};
}

TEST(ContactPatchPruned, SamePointsAsTheScanOnShippedObjects) {
  PatchSettings pruned, scan;
  pruned.band = scan.band = 2e-4;
  scan.pruned = false;
  const auto [checked, multi] = compare_patches(pruned, scan, false);
  // Enough contacts, and regions of several points among them (else the
  // comparison would only see the seed point).
  EXPECT_GE(checked, 60) << multi;
  EXPECT_GE(multi, 20) << checked;
}

TEST(ContactPatchPruned, ObjectTreeGivesThePointsOfScreeningEveryTriangle) {
  PatchSettings tree, every;
  tree.band = every.band = 2e-4;
  every.tree = false;
  for (const bool moved : {false, true}) {
    const auto [checked, multi] = compare_patches(tree, every, moved);
    EXPECT_GE(checked, 60) << multi;
    EXPECT_GE(multi, 20) << checked;
  }
}

// MeshQuery::triangles_near against the brute-force screen: every triangle
// whose bounds, placed by the pose, meet the box is returned (each once),
// and a box of link size near the surface gets a small part of the mesh.
TEST(ContactPatchPruned, TrianglesNearHoldsEveryTriangleWhosePlacedBoundsMeetTheBox) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const CollisionMesh object{load_mesh(EIGENHAND_DATA_DIR "/pools/objects/mug.obj")};
  const Mesh& m = object.mesh();
  std::uniform_int_distribution<int> pick(0, m.triangle_count() - 1);
  long returned = 0, total = 0;
  int nonempty = 0;
  for (int k = 0; k < 200; ++k) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(3 * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    pose.translation() = 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    // A 2 x 1.6 x 0.8 cm box about a vertex of a random triangle (placed).
    const Eigen::Vector3d centre = pose * Eigen::Vector3d(m.vertices.row(m.triangles(pick(rng), 0)).transpose()) +
                                   0.005 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d half(0.01, 0.008, 0.004), lo = centre - half, hi = centre + half;
    std::vector<int> near;
    object.query()->triangles_near(pose, lo, hi, 1e-9, near);
    std::vector<char> in(static_cast<std::size_t>(m.triangle_count()), 0);
    for (const int t : near) {
      ASSERT_TRUE(t >= 0 && t < m.triangle_count());
      EXPECT_FALSE(in[static_cast<std::size_t>(t)]) << "triangle " << t << " twice";
      in[static_cast<std::size_t>(t)] = 1;
    }
    for (int t = 0; t < m.triangle_count(); ++t) {
      Eigen::Vector3d tlo = pose * Eigen::Vector3d(m.vertices.row(m.triangles(t, 0)).transpose()), thi = tlo;
      for (int j = 1; j < 3; ++j) {
        const Eigen::Vector3d v = pose * Eigen::Vector3d(m.vertices.row(m.triangles(t, j)).transpose());
        tlo = tlo.cwiseMin(v);
        thi = thi.cwiseMax(v);
      }
      const bool meets = !(tlo.array() > hi.array()).any() && !(thi.array() < lo.array()).any();
      if (meets) EXPECT_TRUE(in[static_cast<std::size_t>(t)]) << "pose " << k << " misses triangle " << t;
    }
    returned += static_cast<long>(near.size());
    total += m.triangle_count();
    nonempty += !near.empty();
  }
  EXPECT_GE(nonempty, 150);
  EXPECT_LT(returned * 20, total) << "the tree should return under 5% of the triangles";
}

}  // namespace
}  // namespace eigenhand::geometry
