// The contact region's pruned sampling (PatchSettings::pruned: each sample of
// a link edge tested only against the object triangles near that edge, up
// to the first within the band) against the plain one (every sample against
// every triangle near the link): box links placed touching the shipped mug
// and glass (flat on a face, or tilted onto an edge or a corner) give the
// same points, bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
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

TEST(ContactPatchPruned, SamePointsAsTheScanOnShippedObjects) {
  std::mt19937 rng(7);
  int multi = 0, checked = 0;
  for (const char* file : {EIGENHAND_DATA_DIR "/pools/objects/mug.obj", EIGENHAND_DATA_DIR "/pools/objects/glass.obj"}) {
    const CollisionMesh object{load_mesh(file)};
    const Mesh& m = object.mesh();
    const Eigen::Vector3d half(0.012, 0.008, 0.004);
    const CollisionMesh link{box_mesh(2 * half)};
    std::uniform_int_distribution<int> pick(0, m.triangle_count() - 1);
    std::uniform_real_distribution<double> gap(0.0, 1e-4);
    for (int k = 0; k < 150; ++k) {
      const int t = pick(rng);
      const double tilt = k % 3 == 0 ? 0.0 : (k % 3 == 1 ? 0.05 : 0.6);
      const Eigen::Isometry3d pose_a = box_on_triangle(m, t, half, gap(rng), tilt, rng);
      const Eigen::Isometry3d pose_b = Eigen::Isometry3d::Identity();
      const Proximity p = proximity(link, pose_a, object, pose_b);
      if (p.colliding || p.distance > 2e-4) continue;  // the box reached into a concave part: not a contact
      const Eigen::Vector3d normal = (p.point_b - p.point_a).norm() > 1e-12 ? Eigen::Vector3d((p.point_b - p.point_a).normalized())
                                                                            : Eigen::Vector3d(-(pose_a.linear().col(2)));
      PatchSettings pruned, scan;
      pruned.band = scan.band = 2e-4;
      scan.pruned = false;
      const std::vector<Eigen::Vector3d> x = contact_patch(link, pose_a, object, pose_b, p, normal, pruned);
      const std::vector<Eigen::Vector3d> y = contact_patch(link, pose_a, object, pose_b, p, normal, scan);
      ASSERT_EQ(x.size(), y.size()) << file << " triangle " << t;
      for (std::size_t i = 0; i < x.size(); ++i) EXPECT_EQ(x[i], y[i]) << file << " triangle " << t << " point " << i;
      ++checked;
      multi += x.size() > 1;
    }
  }
  // Enough contacts, and regions of several points among them (else the
  // comparison would only see the seed point).
  EXPECT_GE(checked, 60) << multi;
  EXPECT_GE(multi, 20) << checked;
}

}  // namespace
}  // namespace eigenhand::geometry
