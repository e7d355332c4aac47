// The box-link distance's shortcuts against the plain path, bit for bit:
// box_triangle_distance (feature pairs left out on the gaps between their
// bounds) against box_triangle_distance_unpruned (every pair measured), and
// MeshQuery::nearest_to_box (its tree, its triangle bounds, the search
// started without a hint) against the least distance over every triangle
// of the shipped objects in index order.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "lib/geometry/box_triangle_distance.hpp"
#include "lib/geometry/mesh.hpp"
#include "lib/geometry/mesh_query.hpp"
#include "tests/support/fixtures.hpp"

namespace eigenhand::geometry {
namespace {

bool same(const BoxTriangleDistance& x, const BoxTriangleDistance& y) {
  if (x.overlapping || y.overlapping) return x.overlapping == y.overlapping;
  return x.beyond == y.beyond && x.distance == y.distance && x.on_box == y.on_box && x.on_triangle == y.on_triangle;
}

OrientedBox random_box(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), size(0.002, 0.03);
  OrientedBox b;
  b.half << size(rng), size(rng), size(rng);
  b.axes = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
  b.centre << 0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng);
  return b;
}

// A box-frame point near the box: within `reach` of its surface, on any side.
Eigen::Vector3d near_box(std::mt19937_64& rng, const OrientedBox& b, double reach) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), r(0.0, 1.0);
  Eigen::Vector3d p(u(rng) * b.half.x(), u(rng) * b.half.y(), u(rng) * b.half.z());
  const int k = static_cast<int>(r(rng) * 3) % 3;
  p[k] = (u(rng) > 0 ? 1 : -1) * (b.half[k] + reach * r(rng));
  return b.centre + b.axes * p;
}

// Triangles of every kind near random boxes: small ones and ones larger than
// the box, in one region and across several, parallel to a face (ties
// between the face's corners and edges), fans about one vertex (the same
// nearest vertex in several triangles), slivers, segments and points.
TEST(BoxTriangleDistancePruned, LeavingPairsOutNeverChangesTheAnswer) {
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> u(-1.0, 1.0), r(0.0, 1.0);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  int measured = 0, beyond_seen = 0;
  for (int i = 0; i < 4000; ++i) {
    const OrientedBox b = random_box(rng);
    const double scale = (i % 3 == 0 ? 0.003 : i % 3 == 1 ? 0.02 : 0.1) * (0.2 + r(rng));
    const Eigen::Vector3d a = near_box(rng, b, 0.01);
    Eigen::Vector3d p = a + scale * Eigen::Vector3d(u(rng), u(rng), u(rng)),
                    q = a + scale * Eigen::Vector3d(u(rng), u(rng), u(rng));
    switch (i % 7) {
      case 0: {  // parallel to the box's face k, just beyond it
        const int k = i / 7 % 3;
        const Eigen::Vector3d n = b.axes.col(k);
        p -= n * n.dot(p - a);
        q -= n * n.dot(q - a);
        break;
      }
      case 1: q = a + 0.5 * (p - a) + 1e-9 * Eigen::Vector3d(u(rng), u(rng), u(rng)); break;  // a sliver
      case 2: q = p; break;  // a segment
      case 3: p = q = a; break;  // a point
      default: break;
    }
    // A fan of triangles about a: each has a as a corner.
    for (int turn = 0; turn < 3; ++turn) {
      const Eigen::Vector3d tri[3] = {turn == 0 ? a : turn == 1 ? p : q, turn == 0 ? p : turn == 1 ? q : a,
                                      turn == 0 ? q : turn == 1 ? a : p};
      const BoxTriangleDistance plain = box_triangle_distance_unpruned(b, tri[0], tri[1], tri[2]);
      ASSERT_TRUE(same(box_triangle_distance(b, tri[0], tri[1], tri[2]), plain)) << i << " " << turn;
      if (plain.overlapping) continue;
      ++measured;
      // The search's bounds: below, at and above the distance. Marked
      // beyond (by either path): a lower bound above the bound, at most the
      // distance; otherwise the exact answer; never marked when the bound
      // is the search's band above the distance.
      for (const double beyond : {0.5 * plain.distance, plain.distance, plain.distance * (1 + 1e-12) + 1e-15,
                                  2 * plain.distance + 1e-3, kInf}) {
        const bool within = beyond >= plain.distance * (1 + 1e-12) + 1e-15;
        for (const bool pruned : {true, false}) {
          const BoxTriangleDistance x = pruned ? box_triangle_distance(b, tri[0], tri[1], tri[2], beyond)
                                               : box_triangle_distance_unpruned(b, tri[0], tri[1], tri[2], beyond);
          if (x.beyond) {
            ASSERT_FALSE(within) << i << " " << turn << " " << pruned;
            beyond_seen += pruned;
            ASSERT_GT(x.distance, beyond) << i << " " << turn << " " << pruned;
            ASSERT_LE(x.distance, plain.distance * (1 + 1e-12) + 1e-15) << i << " " << turn << " " << pruned;
          } else {
            ASSERT_TRUE(same(x, plain)) << i << " " << turn << " " << pruned << " " << beyond;
          }
        }
      }
    }
  }
  EXPECT_GT(measured, 4000);
  EXPECT_GT(beyond_seen, 1000);
}

// Box at `gap` from the surface point on triangle t of m (along its normal),
// in a random orientation: the closing's queries, links just off the object.
OrientedBox box_off_surface(std::mt19937_64& rng, const Mesh& m, int t, double gap) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), r(0.0, 1.0);
  OrientedBox b = random_box(rng);
  const Eigen::Vector3d a = m.vertices.row(m.triangles(t, 0)).transpose(), p = m.vertices.row(m.triangles(t, 1)).transpose(),
                        q = m.vertices.row(m.triangles(t, 2)).transpose();
  double s = r(rng), w = r(rng);
  if (s + w > 1) s = 1 - s, w = 1 - w;
  const Eigen::Vector3d n = (p - a).cross(q - a).normalized();
  const double support = (b.axes.transpose() * n).cwiseAbs().dot(b.half);
  b.centre = a + s * (p - a) + w * (q - a) + (support + gap) * n;
  return b;
}

TEST(BoxProximityPruned, NearestToBoxIsTheLeastOverEveryTriangle) {
  std::mt19937_64 rng(43);
  std::uniform_real_distribution<double> r(0.0, 1.0);
  for (const char* name : {"pools/objects/mug.obj", "pools/objects/phone.obj", "pools/objects/airplane.obj",
                           "pools/objects/glass.obj"}) {
    const Mesh m = load_mesh(test::data(name));
    const MeshQuery query(m);
    const int n = m.triangle_count();
    int apart = 0, touching = 0;
    for (int i = 0; i < 50; ++i) {
      // Mostly just off the surface (0 to 3 mm), some anywhere around it.
      OrientedBox b = box_off_surface(rng, m, static_cast<int>(r(rng) * n) % n, i % 5 == 4 ? -0.002 : 0.003 * r(rng));
      // The plain path: every triangle in index order, the first least.
      bool colliding = false;
      BoxTriangleDistance best;
      best.distance = std::numeric_limits<double>::infinity();
      int best_t = -1;
      for (int t = 0; t < n && !colliding; ++t) {
        const BoxTriangleDistance d = box_triangle_distance_unpruned(
            b, m.vertices.row(m.triangles(t, 0)).transpose(), m.vertices.row(m.triangles(t, 1)).transpose(),
            m.vertices.row(m.triangles(t, 2)).transpose());
        if (d.overlapping) colliding = true;
        else if (d.distance < best.distance) best = d, best_t = t;
      }
      (colliding ? touching : apart) += 1;
      for (const int hint : {-1, best_t, static_cast<int>(r(rng) * n) % n}) {
        const MeshQuery::BoxNearest got = query.nearest_to_box(b, hint);
        ASSERT_EQ(got.colliding, colliding) << name << " " << i << " hint " << hint;
        if (colliding) continue;
        EXPECT_EQ(got.distance, best.distance) << name << " " << i << " hint " << hint;
        EXPECT_EQ(got.triangle, best_t) << name << " " << i << " hint " << hint;
        EXPECT_EQ(got.on_box, best.on_box) << name << " " << i << " hint " << hint;
        EXPECT_EQ(got.on_surface, best.on_triangle) << name << " " << i << " hint " << hint;
      }
    }
    EXPECT_GT(apart, 15) << name;
    EXPECT_GT(touching, 3) << name;
  }
}

// MeshQuery::box_beyond, the approach's yes/no question, against the
// distance nearest_to_box measures: never yes unless the distance exceeds
// the limit, always yes once it exceeds it by more than the stated margin
// (1e-9 relative plus 1e-12 m), never yes for a box meeting the surface;
// on shipped objects in metres and on one in millimetres (distances a
// thousand times larger: the margin is relative).
TEST(BoxProximityPruned, BoxBeyondAnswersAsTheDistanceDoes) {
  std::mt19937_64 rng(47);
  std::uniform_real_distribution<double> r(0.0, 1.0);
  int yes = 0, no = 0;
  for (const double unit : {1.0, 1000.0}) {
    for (const char* name : {"pools/objects/mug.obj", "pools/objects/phone.obj", "pools/objects/glass.obj"}) {
      const Mesh metres = load_mesh(test::data(name));
      Mesh m = metres;
      m.vertices *= unit;
      const MeshQuery query(m);
      const int n = m.triangle_count();
      for (int i = 0; i < 60; ++i) {
        // Placed in metres, then scaled with the mesh.
        OrientedBox b = box_off_surface(rng, metres, static_cast<int>(r(rng) * n) % n,
                                        i % 6 == 5 ? -0.002 : i % 6 == 4 ? 0.03 * r(rng) : 0.003 * r(rng));
        b.half *= unit;
        b.centre *= unit;
        const MeshQuery::BoxNearest d = query.nearest_to_box(b);
        if (d.colliding) {
          for (const double limit : {0.0, 1e-3 * unit, 0.1 * unit}) {
            EXPECT_FALSE(query.box_beyond(b, limit)) << name << " " << i << " limit " << limit;
            ++no;
          }
          continue;
        }
        const double D = d.distance;
        for (const double limit : {0.0, 0.5 * D, 0.999 * D, D * (1 - 1e-6), D * (1 - 1e-12), D, D * (1 + 1e-6), 2 * D}) {
          const bool got = query.box_beyond(b, limit);
          if (got) EXPECT_GT(D, limit) << name << " " << i << " limit " << limit;
          const double margin = std::abs(limit) * 1e-9 + 1e-12;
          if (D > (limit + margin) * (1 + 1e-12) + 1e-15) EXPECT_TRUE(got) << name << " " << i << " limit " << limit;
          if (limit >= D) EXPECT_FALSE(got) << name << " " << i << " limit " << limit;
          (got ? yes : no) += 1;
        }
      }
    }
  }
  EXPECT_GT(yes, 500);
  EXPECT_GT(no, 500);
}

}  // namespace
}  // namespace eigenhand::geometry
