// geometry::NearestPointTree against hand-derived distances and, bit for bit
// (distance, nearest point, triangle), against MeshQuery::nearest, the plain
// search it must reproduce: seeded random points far from, near, on and
// inside the shipped objects, shared vertices and edges (ties between
// triangles), with no hint, wrong hints and the previous answer as hint, and
// meshes with degenerate triangles.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "lib/geometry/contact_patch.hpp"
#include "lib/geometry/mesh.hpp"
#include "lib/geometry/mesh_query.hpp"
#include "lib/geometry/nearest_point_tree.hpp"
#include "tests/support/fixtures.hpp"

namespace eigenhand::geometry {
namespace {

Mesh mesh_of(std::vector<Eigen::Vector3d> v, std::vector<Eigen::Vector3i> t) {
  Eigen::MatrixX3d vm(static_cast<Eigen::Index>(v.size()), 3);
  Eigen::MatrixX3i tm(static_cast<Eigen::Index>(t.size()), 3);
  for (std::size_t i = 0; i < v.size(); ++i) vm.row(static_cast<Eigen::Index>(i)) = v[i].transpose();
  for (std::size_t i = 0; i < t.size(); ++i) tm.row(static_cast<Eigen::Index>(i)) = t[i].transpose();
  return make_mesh(vm, tm);
}

// The answer of the plain search and of the tree for p, with the same hint:
// the same distance and nearest point, bit for bit, and the same triangle,
// or else one of the same distance with a lower index (a tie that the plain
// search's plane test can skip when p lies on the surface: its margin is
// relative to a best distance of zero). Returns the plain answer's triangle.
int expect_same(const Mesh& m, const MeshQuery& plain, const NearestPointTree& tree, const Eigen::Vector3d& p, int hint,
                const std::string& what) {
  Eigen::Vector3d qa, qb;
  int ta = -7, tb = -7;
  const double da = plain.nearest(p, &qa, &ta, hint), db = tree.nearest(p, &qb, &tb, hint);
  // (A hint at a degenerate triangle can give both NaN: the plain search's
  // closest point on a collinear triangle; then both keep it.)
  auto same = [](double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); };
  EXPECT_TRUE(same(da, db)) << what << ": " << da << " vs " << db;
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(same(qa[k], qb[k])) << what << ": coordinate " << k;
  if (ta != tb) {
    EXPECT_LT(tb, ta) << what;
    const Eigen::Vector3d q = closest_point_on_triangle(p, m.vertices.row(m.triangles(tb, 0)).transpose(),
                                                        m.vertices.row(m.triangles(tb, 1)).transpose(),
                                                        m.vertices.row(m.triangles(tb, 2)).transpose());
    EXPECT_EQ((q - p).squaredNorm(), (qa - p).squaredNorm()) << what << ": triangle " << tb << " is no tie of " << ta;
  }
  return ta;
}

TEST(NearestPointTree, HandDerivedDistancesToOneTriangle) {
  // The triangle (0,0,0), (1,0,0), (0,1,0) in the plane z = 0.
  const Mesh m = mesh_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}});
  const NearestPointTree tree(m);
  Eigen::Vector3d q;
  int t = -1;
  // Above the interior: straight down, distance 2.
  EXPECT_DOUBLE_EQ(tree.nearest({0.3, 0.2, 2}, &q, &t), 2.0);
  EXPECT_EQ(t, 0);
  EXPECT_NEAR((q - Eigen::Vector3d(0.3, 0.2, 0)).norm(), 0.0, 1e-15);
  // Beyond the vertex (1,0,0) along +x: distance 2 to that vertex.
  EXPECT_DOUBLE_EQ(tree.nearest({3, -1e-3, 0}, &q), std::hypot(2.0, 1e-3));
  EXPECT_EQ(q, Eigen::Vector3d(1, 0, 0));
  // Beyond the hypotenuse x + y = 1 at height 1: the foot on it at (0.5, 0.5, 0),
  // distance sqrt(0.3^2 + 0.3^2 + 1).
  EXPECT_NEAR(tree.nearest({0.8, 0.8, 1}, &q), std::sqrt(1.18), 1e-15);
  EXPECT_NEAR((q - Eigen::Vector3d(0.5, 0.5, 0)).norm(), 0.0, 1e-15);
}

TEST(NearestPointTree, SameAnswersAsThePlainSearchOnTheShippedObjects) {
  for (const char* name : {"airplane", "box", "cylinder", "flask", "glass", "mug", "phone", "sphere"}) {
    const Mesh m = load_mesh(test::data(std::string("pools/objects/") + name + ".obj"));
    const MeshQuery plain(m);
    const NearestPointTree tree(m);
    ASSERT_EQ(tree.triangle_count(), m.triangle_count());
    std::mt19937_64 rng(20261224);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::uniform_int_distribution<int> any(0, m.triangle_count() - 1);
    const Eigen::Vector3d lo = plain.lower(), hi = plain.upper(), mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    const double size = (hi - lo).maxCoeff();
    int previous = -1;
    for (int i = 0; i < 2000; ++i) {
      Eigen::Vector3d p;
      switch (i % 4) {
        case 0:  // anywhere within the planner's reach of the object (up to 2 sizes out)
          p = mid + (half + Eigen::Vector3d::Constant(2 * size)).cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
          break;
        case 1: {  // near the surface: a random surface point moved up to 1 mm
          const int t = any(rng);
          const Eigen::Vector3d a = m.vertices.row(m.triangles(t, 0)).transpose(), b = m.vertices.row(m.triangles(t, 1)).transpose(),
                                c = m.vertices.row(m.triangles(t, 2)).transpose();
          const double s = 0.5 * (u(rng) + 1), r = 0.5 * (u(rng) + 1) * (1 - s);
          p = a + s * (b - a) + r * (c - a) + 1e-3 * Eigen::Vector3d(u(rng), u(rng), u(rng));
          break;
        }
        case 2: {  // on a vertex or an edge's midpoint, or just off one: triangles tie
          const int t = any(rng);
          const Eigen::Vector3d a = m.vertices.row(m.triangles(t, 0)).transpose(), b = m.vertices.row(m.triangles(t, 1)).transpose();
          p = (i % 8 == 2 ? a : Eigen::Vector3d(0.5 * (a + b))) + (i % 16 < 8 ? 0.0 : 1e-4) * Eigen::Vector3d(u(rng), u(rng), u(rng));
          break;
        }
        default:  // inside the object's box (inside the solid or in a cavity)
          p = mid + half.cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
      }
      const std::string what = std::string(name) + " point " + std::to_string(i);
      expect_same(m, plain, tree, p, -1, what + " (no hint)");
      expect_same(m, plain, tree, p, any(rng), what + " (a random hint)");
      previous = expect_same(m, plain, tree, p, previous, what + " (the previous answer as hint)");
    }
  }
}

TEST(NearestPointTree, DegenerateTrianglesAndSmallMeshes) {
  // A square of two triangles, a zero-area triangle (a repeated corner), a
  // collinear one and a sliver across it, and one far triangle: each answer
  // as the plain search's.
  const Mesh m = mesh_of({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 0.5}, {2, 2, 2}, {3, 3, 3},
                          {0, 0, 1}, {1, 1, 1.000001}, {0.5, 0.5, 1}, {5, 0, 0}, {5, 1, 0}, {5, 0, 1}},
                         {{0, 1, 2}, {0, 2, 3}, {4, 4, 1}, {4, 5, 6}, {7, 8, 9}, {10, 11, 12}});
  const MeshQuery plain(m);
  const NearestPointTree tree(m);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 6.0);
  for (int i = 0; i < 4000; ++i)
    expect_same(m, plain, tree, Eigen::Vector3d(u(rng), u(rng), u(rng)), i % 7 - 1, "point " + std::to_string(i));
  // One triangle: a tree of a single leaf.
  const Mesh one = mesh_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}});
  const MeshQuery plain_one(one);
  const NearestPointTree tree_one(one);
  for (int i = 0; i < 200; ++i) expect_same(one, plain_one, tree_one, Eigen::Vector3d(u(rng), u(rng), u(rng)), -1, "one");
  EXPECT_THROW(NearestPointTree(mesh_of({{0, 0, 0}}, {})), std::invalid_argument);
}

}  // namespace
}  // namespace eigenhand::geometry
