// Oriented-box overlap tests (geometry/oriented_box.hpp) and the planner's
// box-against-object query (MeshQuery::touches_box), each checked on seeded
// random cases against FCL's triangle-mesh collision, the library they stand
// in for. FCL intersects surfaces, the box tests solids: the two may differ
// only where one body lies wholly inside the other, and the checks allow
// exactly that.
#include <gtest/gtest.h>

#include "lib/geometry/collision.hpp"
#include "lib/geometry/mesh.hpp"
#include "lib/geometry/oriented_box.hpp"
#include "lib/geometry/primitives.hpp"
#include "lib/geometry/mesh_query.hpp"
#include "lib/planner/random.hpp"
#include "tests/support/fixtures.hpp"

using namespace eigenhand;

namespace {

Eigen::Isometry3d random_pose(planner::Random& rng, double spread) {
  const Eigen::Quaterniond q(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = q.normalized().toRotationMatrix();
  t.translation() << rng.uniform(-spread, spread), rng.uniform(-spread, spread), rng.uniform(-spread, spread);
  return t;
}

geometry::Mesh moved(const geometry::Mesh& m, const Eigen::Isometry3d& t) {
  Eigen::MatrixX3d v = m.vertices;
  for (Eigen::Index i = 0; i < v.rows(); ++i) v.row(i) = (t * Eigen::Vector3d(v.row(i).transpose())).transpose();
  return geometry::make_mesh(v, m.triangles);
}

bool inside_box(const geometry::OrientedBox& b, const Eigen::Vector3d& p) {
  return ((b.axes.transpose() * (p - b.centre)).cwiseAbs() - b.half).maxCoeff() <= 0;
}

}  // namespace

TEST(OrientedBox, RecognizesABoxMeshInAnyPose) {
  planner::Random rng(3);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d size(rng.uniform(0.001, 0.1), rng.uniform(0.001, 0.1), rng.uniform(0.001, 0.1));
    const Eigen::Isometry3d t = random_pose(rng, 0.1);
    const auto b = geometry::box_of(moved(geometry::box_mesh(size), t));
    ASSERT_TRUE(b) << i;
    EXPECT_LT((b->centre - t.translation()).norm(), 1e-14) << i;
    EXPECT_LT((b->axes.transpose() * b->axes - Eigen::Matrix3d::Identity()).norm(), 1e-12) << i;
    EXPECT_NEAR(b->axes.determinant(), 1.0, 1e-12);
    // The half extents are the sizes' halves, in some order along the axes.
    Eigen::Vector3d h = b->half, s = 0.5 * size;
    std::sort(h.data(), h.data() + 3);
    std::sort(s.data(), s.data() + 3);
    EXPECT_LT((h - s).norm(), 1e-14) << i;
    // Each corner of the mesh is a corner of the box.
    const geometry::Mesh m = moved(geometry::box_mesh(size), t);
    for (int v = 0; v < 8; ++v) {
      const Eigen::Vector3d local = b->axes.transpose() * (m.vertices.row(v).transpose() - b->centre);
      EXPECT_LT((local.cwiseAbs() - b->half).norm(), 1e-14);
    }
  }
}

TEST(OrientedBox, RefusesWhatIsNotABox) {
  const geometry::Mesh box = geometry::box_mesh(Eigen::Vector3d(0.02, 0.03, 0.04));
  EXPECT_TRUE(geometry::box_of(box));
  EXPECT_FALSE(geometry::box_of(geometry::cylinder_mesh(0.01, 0.03, 16)));
  EXPECT_FALSE(geometry::box_of(geometry::box_mesh(Eigen::Vector3d(0.02, 0.0, 0.04))));  // flat
  geometry::Mesh skewed = box;  // one corner moved: a hexahedron, not a box
  skewed.vertices(7, 0) += 0.001;
  EXPECT_FALSE(geometry::box_of(skewed));
  geometry::Mesh sheared = box;  // a parallelepiped: the edges are not orthogonal
  for (int v = 0; v < 8; ++v) sheared.vertices(v, 0) += 0.3 * sheared.vertices(v, 2);
  EXPECT_FALSE(geometry::box_of(sheared));
  geometry::Mesh open = box;  // one face's triangles laid on another face: not the box's surface
  open.triangles.row(1) = open.triangles.row(2);
  EXPECT_FALSE(geometry::box_of(open));
}

TEST(OrientedBox, TriangleOverlapAgreesWithFcl) {
  planner::Random rng(11);
  int both = 0, neither = 0, contained = 0;
  for (int i = 0; i < 4000; ++i) {
    const Eigen::Vector3d size(rng.uniform(0.005, 0.05), rng.uniform(0.005, 0.05), rng.uniform(0.005, 0.05));
    const Eigen::Isometry3d pose = random_pose(rng, 0.01);
    const geometry::Mesh box_mesh = moved(geometry::box_mesh(size), pose);
    const auto box = geometry::box_of(box_mesh);
    ASSERT_TRUE(box);
    // Triangles of all sizes around the box: small ones often inside it.
    const double r = rng.uniform(0.002, 0.06);
    const Eigen::Vector3d m(rng.uniform(-0.04, 0.04), rng.uniform(-0.04, 0.04), rng.uniform(-0.04, 0.04));
    Eigen::MatrixX3d v(3, 3);
    for (int k = 0; k < 3; ++k) v.row(k) << m.x() + rng.uniform(-r, r), m.y() + rng.uniform(-r, r), m.z() + rng.uniform(-r, r);
    Eigen::MatrixX3i t(1, 3);
    t << 0, 1, 2;
    const geometry::Mesh tri = geometry::make_mesh(v, t);
    const bool ours = geometry::overlaps(*box, v.row(0).transpose(), v.row(1).transpose(), v.row(2).transpose());
    const bool fcl = geometry::collides(geometry::CollisionMesh(box_mesh), Eigen::Isometry3d::Identity(),
                                        geometry::CollisionMesh(tri), Eigen::Isometry3d::Identity());
    const bool within = inside_box(*box, v.row(0).transpose()) && inside_box(*box, v.row(1).transpose()) &&
                        inside_box(*box, v.row(2).transpose());
    if (within) {
      EXPECT_TRUE(ours) << i;
      EXPECT_FALSE(fcl) << i;
      ++contained;
    } else {
      EXPECT_EQ(ours, fcl) << i;
      (ours ? both : neither)++;
    }
  }
  // The cases are mixed enough to mean something.
  EXPECT_GT(both, 300);
  EXPECT_GT(neither, 300);
  EXPECT_GT(contained, 10);
}

TEST(OrientedBox, DegenerateTrianglesAreSegmentsAndPoints) {
  geometry::OrientedBox b;
  b.half << 0.01, 0.02, 0.03;
  const Eigen::Vector3d p(0.0, 0.0, 0.05), q(0.0, 0.0, -0.05), off(0.02, 0.0, 0.0);
  EXPECT_TRUE(geometry::overlaps(b, p, q, q));              // a segment through the box
  EXPECT_FALSE(geometry::overlaps(b, p + off, q + off, q + off));  // beside it
  EXPECT_TRUE(geometry::overlaps(b, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()));
  EXPECT_FALSE(geometry::overlaps(b, p, p, p));
  // Touching counts as overlap: a triangle on the face z = 0.03.
  EXPECT_TRUE(geometry::overlaps(b, Eigen::Vector3d(0, 0, 0.03), Eigen::Vector3d(1, 0, 0.03), Eigen::Vector3d(0, 1, 0.03)));
}

TEST(OrientedBox, BoxOverlapAgreesWithFcl) {
  planner::Random rng(13);
  int both = 0, neither = 0, contained = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d sa(rng.uniform(0.005, 0.05), rng.uniform(0.005, 0.05), rng.uniform(0.005, 0.05));
    const Eigen::Vector3d sb(rng.uniform(0.002, 0.05), rng.uniform(0.002, 0.05), rng.uniform(0.002, 0.05));
    const geometry::Mesh ma = moved(geometry::box_mesh(sa), random_pose(rng, 0.01));
    const geometry::Mesh mb = moved(geometry::box_mesh(sb), random_pose(rng, 0.04));
    const auto a = geometry::box_of(ma), b = geometry::box_of(mb);
    ASSERT_TRUE(a && b);
    const bool ours = geometry::overlaps(*a, *b);
    EXPECT_EQ(ours, geometry::overlaps(*b, *a)) << i;  // symmetric
    const bool fcl = geometry::collides(geometry::CollisionMesh(ma), Eigen::Isometry3d::Identity(),
                                        geometry::CollisionMesh(mb), Eigen::Isometry3d::Identity());
    bool b_in_a = true, a_in_b = true;
    for (int v = 0; v < 8; ++v) {
      b_in_a = b_in_a && inside_box(*a, mb.vertices.row(v).transpose());
      a_in_b = a_in_b && inside_box(*b, ma.vertices.row(v).transpose());
    }
    if (b_in_a || a_in_b) {
      EXPECT_TRUE(ours) << i;
      EXPECT_FALSE(fcl) << i;
      ++contained;
    } else {
      EXPECT_EQ(ours, fcl) << i;
      (ours ? both : neither)++;
    }
    // The conservative test against an axis-aligned box never misses an
    // overlap: b's axis-aligned bounds hold b.
    const Eigen::Vector3d lo = mb.vertices.colwise().minCoeff().transpose(), hi = mb.vertices.colwise().maxCoeff().transpose();
    if (ours) EXPECT_TRUE(geometry::may_overlap(*a, lo, hi)) << i;
    geometry::OrientedBox aligned;
    aligned.centre = 0.5 * (lo + hi);
    aligned.half = 0.5 * (hi - lo);
    if (!geometry::may_overlap(*a, lo, hi)) EXPECT_FALSE(geometry::overlaps(*a, aligned)) << i;
  }
  EXPECT_GT(both, 300);
  EXPECT_GT(neither, 300);
  EXPECT_GT(contained, 0);
  // One box turned inside another: the solids overlap, the surfaces do not.
  geometry::OrientedBox big, small;
  big.half << 0.03, 0.03, 0.03;
  small.half << 0.01, 0.005, 0.002;
  small.axes = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  small.centre << 0.005, -0.004, 0.01;
  EXPECT_TRUE(geometry::overlaps(big, small));
  EXPECT_TRUE(geometry::overlaps(small, big));
}

TEST(MeshQuery, TouchesBoxAgreesWithFcl) {
  // Boxes the size of finger links around the glass and the mug (a handle:
  // a non-convex solid), in random poses.
  for (const char* name : {"pools/objects/glass.obj", "pools/objects/mug.obj"}) {
    const geometry::Mesh object = geometry::load_mesh(test::data(name));
    const geometry::MeshQuery query(object);
    const geometry::CollisionMesh fcl_object(object);
    const Eigen::Vector3d centre = 0.5 * (query.lower() + query.upper());
    planner::Random rng(17);
    int both = 0, neither = 0;
    for (int i = 0; i < 1500; ++i) {
      const Eigen::Vector3d size(rng.uniform(0.005, 0.03), rng.uniform(0.01, 0.05), rng.uniform(0.005, 0.03));
      Eigen::Isometry3d pose = random_pose(rng, 0.07);
      pose.translation() += centre;
      const geometry::Mesh link = geometry::box_mesh(size);
      const auto box = geometry::box_of(link);
      ASSERT_TRUE(box);
      const bool ours = query.touches_box(geometry::transformed(*box, pose));
      const bool fcl = geometry::collides(geometry::CollisionMesh(link), pose, fcl_object, Eigen::Isometry3d::Identity());
      bool holds_triangle = false;  // a whole triangle inside the box: FCL sees no crossing
      const geometry::OrientedBox placed = geometry::transformed(*box, pose);
      for (int t = 0; t < object.triangle_count() && !holds_triangle; ++t)
        holds_triangle = inside_box(placed, object.vertices.row(object.triangles(t, 0)).transpose()) &&
                         inside_box(placed, object.vertices.row(object.triangles(t, 1)).transpose()) &&
                         inside_box(placed, object.vertices.row(object.triangles(t, 2)).transpose());
      if (holds_triangle && !fcl) {
        EXPECT_TRUE(ours) << name << " " << i;
        continue;
      }
      EXPECT_EQ(ours, fcl) << name << " " << i;
      (ours ? both : neither)++;
    }
    EXPECT_GT(both, 200) << name;
    EXPECT_GT(neither, 200) << name;
  }
}
