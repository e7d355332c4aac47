// The shipped test-object meshes (pools/objects/, made by
// tools/objects/make_objects.py), as loaded through
// geometry::load_mesh: closed, oriented 2-manifolds wound outward, each shell a
// topological sphere, bounding boxes of the documented sizes centred at the
// origin (pools/objects/README.md), primitive volumes within the derived
// discretization bounds, and the cylinder alike in OBJ, OFF, STL and PLY.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "lib/geometry/mesh.hpp"

using namespace eigenhand;

namespace {

std::string object_file(const std::string& name) { return std::string(EIGENHAND_DATA_DIR) + "/pools/objects/" + name; }

// The documented objects (pools/objects/README.md): bounding-box size in
// metres and number of closed shells.
struct ObjectSpec {
  const char* name;
  Eigen::Vector3d size;
  int shells;
};
const std::vector<ObjectSpec>& objects() {
  static const std::vector<ObjectSpec> specs = {
      {"glass", {0.070, 0.070, 0.120}, 1},   {"flask", {0.090, 0.090, 0.150}, 1},
      {"mug", {0.110, 0.080, 0.095}, 2},     {"phone", {0.070, 0.145, 0.008}, 1},
      {"airplane", {0.200, 0.180, 0.054}, 4}, {"cylinder", {0.070, 0.070, 0.120}, 1},
      {"box", {0.060, 0.080, 0.100}, 1},     {"sphere", {0.080, 0.080, 0.080}, 1},
  };
  return specs;
}

geometry::Mesh load(const std::string& name) { return geometry::load_mesh(object_file(name + ".obj")); }

// Signed volume of a set of triangles (divergence theorem): positive for a
// closed surface wound counter-clockwise seen from outside.
double signed_volume(const geometry::Mesh& m, const std::vector<int>& tris) {
  double v = 0;
  for (const int t : tris) {
    const Eigen::Vector3d a = m.vertices.row(m.triangles(t, 0)), b = m.vertices.row(m.triangles(t, 1)),
                          c = m.vertices.row(m.triangles(t, 2));
    v += a.dot(b.cross(c));
  }
  return v / 6.0;
}

std::vector<int> all_triangles(const geometry::Mesh& m) {
  std::vector<int> t(static_cast<std::size_t>(m.triangle_count()));
  std::iota(t.begin(), t.end(), 0);
  return t;
}

double volume(const geometry::Mesh& m) { return signed_volume(m, all_triangles(m)); }

// Connected components of the triangles (sharing a vertex connects).
std::vector<std::vector<int>> shells(const geometry::Mesh& m) {
  std::vector<int> parent(static_cast<std::size_t>(m.vertex_count()));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (int t = 0; t < m.triangle_count(); ++t)
    for (int j = 1; j < 3; ++j) parent[find(m.triangles(t, j))] = find(m.triangles(t, 0));
  std::map<int, std::vector<int>> by_root;
  for (int t = 0; t < m.triangle_count(); ++t) by_root[find(m.triangles(t, 0))].push_back(t);
  std::vector<std::vector<int>> out;
  for (auto& [root, tris] : by_root) out.push_back(std::move(tris));
  return out;
}

}  // namespace

TEST(object_meshes, EveryEdgeIsSharedByTwoTrianglesWithOppositeOrientation) {
  for (const ObjectSpec& spec : objects()) {
    SCOPED_TRACE(spec.name);
    const geometry::Mesh m = load(spec.name);
    // Each directed edge once, and its reverse once: closed, oriented, 2-manifold
    // along edges (per shell too, since a directed edge belongs to one triangle).
    std::map<std::pair<int, int>, int> directed;
    for (int t = 0; t < m.triangle_count(); ++t)
      for (int j = 0; j < 3; ++j) ++directed[{m.triangles(t, j), m.triangles(t, (j + 1) % 3)}];
    int bad = 0;
    for (const auto& [e, count] : directed) {
      const auto rev = directed.find({e.second, e.first});
      if (count != 1 || rev == directed.end() || rev->second != 1) ++bad;
    }
    EXPECT_EQ(bad, 0);
    EXPECT_EQ(directed.size(), static_cast<std::size_t>(3 * m.triangle_count()));
    // Manifold at vertices too: the triangles around each vertex form one fan
    // (one cycle of edges), not two cones touching at a point.
    std::map<int, std::map<int, int>> next_around;  // vertex -> (edge start -> edge end) of its link
    for (int t = 0; t < m.triangle_count(); ++t)
      for (int j = 0; j < 3; ++j) next_around[m.triangles(t, j)][m.triangles(t, (j + 1) % 3)] = m.triangles(t, (j + 2) % 3);
    int pinched = 0;
    for (const auto& [v, link] : next_around) {
      int steps = 1;
      for (int w = link.begin()->second; w != link.begin()->first && steps <= static_cast<int>(link.size()); ++steps) {
        const auto it = link.find(w);
        if (it == link.end()) break;
        w = it->second;
      }
      if (steps != static_cast<int>(link.size())) ++pinched;
    }
    EXPECT_EQ(pinched, 0);
    EXPECT_EQ(static_cast<int>(next_around.size()), m.vertex_count());  // no unused vertex
  }
}

TEST(object_meshes, EveryShellIsASphereWoundOutward) {
  for (const ObjectSpec& spec : objects()) {
    SCOPED_TRACE(spec.name);
    const geometry::Mesh m = load(spec.name);
    const auto parts = shells(m);
    EXPECT_EQ(static_cast<int>(parts.size()), spec.shells);
    for (const auto& tris : parts) {
      std::set<int> verts;
      std::set<std::pair<int, int>> edges;
      for (const int t : tris)
        for (int j = 0; j < 3; ++j) {
          const int a = m.triangles(t, j), b = m.triangles(t, (j + 1) % 3);
          verts.insert(a);
          edges.insert({std::min(a, b), std::max(a, b)});
        }
      const long euler = static_cast<long>(verts.size()) - static_cast<long>(edges.size()) + static_cast<long>(tris.size());
      EXPECT_EQ(euler, 2);  // genus 0
      EXPECT_GT(signed_volume(m, tris), 0.0);
    }
    EXPECT_GT(volume(m), 0.0);
  }
}

TEST(object_meshes, BoundingBoxesAreTheDocumentedSizesCentredAtTheOrigin) {
  for (const ObjectSpec& spec : objects()) {
    SCOPED_TRACE(spec.name);
    const geometry::Mesh m = load(spec.name);
    const Eigen::Vector3d lo = m.vertices.colwise().minCoeff().transpose();
    const Eigen::Vector3d hi = m.vertices.colwise().maxCoeff().transpose();
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(hi[a] - lo[a], spec.size[a], 1e-6) << "axis " << a;
      EXPECT_NEAR(0.5 * (hi[a] + lo[a]), 0.0, 1e-6) << "axis " << a;
    }
  }
}

TEST(object_meshes, TriangleCountsAreModerate) {
  int total = 0;
  for (const ObjectSpec& spec : objects()) {
    SCOPED_TRACE(spec.name);
    const geometry::Mesh m = load(spec.name);
    EXPECT_GE(m.triangle_count(), 300);
    EXPECT_LE(m.triangle_count(), 5000);
    total += m.triangle_count();
  }
  EXPECT_LE(total, 25000);
}

// A prism over the regular N-gon inscribed in the circle of radius r has the
// polygon's area (N/2) r^2 sin(2 pi/N): the volume ratio to the cylinder is
// sin(2 pi/N) / (2 pi/N), below 1 and above 1 - (2 pi/N)^2 / 6.
TEST(object_meshes, CylinderVolumeWithinTheInscribedPolygonBound) {
  const double r = 0.035, h = 0.120;
  const int sides = 64;  // pools/objects/README.md
  const double exact = M_PI * r * r * h;
  const double x = 2 * M_PI / sides, ratio = std::sin(x) / x;
  const double v = volume(load("cylinder"));
  // float32 coordinates (6e-8 relative each) move the volume by < 1e-6 relative.
  EXPECT_NEAR(v, ratio * exact, 1e-6 * exact);
  EXPECT_LE(v, exact);
  EXPECT_GE(v / exact, 1 - x * x / 6 - 1e-6);
  EXPECT_LT(1 - ratio, 1.7e-3);  // the stated bound: within 0.17% of the cylinder
}

TEST(object_meshes, BoxVolumeIsExact) {
  const double exact = 0.060 * 0.080 * 0.100;
  EXPECT_NEAR(volume(load("box")), exact, 1e-6 * exact);
}

// UV sphere with N sectors and M stacks, vertices on the sphere: each band is a
// frustum of a regular N-gonal pyramid (rings of circumradius r sin(phi_i) at
// z = -r cos(phi_i), phi_i = pi i/M), so its volume is sum h/3 (A_i + A_i+1 +
// sqrt(A_i A_i+1)) with A = (N/2) rho^2 sin(2 pi/N). The polyhedron is convex
// and inscribed, and every face plane is at least r cos(pi/N) cos(pi/(2M)) from
// the centre, so it lies between the balls of that radius and of r.
TEST(object_meshes, SphereVolumeWithinTheInscribedPolyhedronBound) {
  const double r = 0.040;
  const int sectors = 48, stacks = 24;  // pools/objects/README.md
  const double exact = 4.0 / 3.0 * M_PI * r * r * r;
  double frusta = 0;
  for (int i = 0; i < stacks; ++i) {
    const double p0 = M_PI * i / stacks, p1 = M_PI * (i + 1) / stacks;
    const double a0 = 0.5 * sectors * std::pow(r * std::sin(p0), 2) * std::sin(2 * M_PI / sectors);
    const double a1 = 0.5 * sectors * std::pow(r * std::sin(p1), 2) * std::sin(2 * M_PI / sectors);
    frusta += r * (std::cos(p0) - std::cos(p1)) / 3 * (a0 + a1 + std::sqrt(a0 * a1));
  }
  const double rho = r * std::cos(M_PI / sectors) * std::cos(M_PI / (2 * stacks));
  const double v = volume(load("sphere"));
  EXPECT_NEAR(v, frusta, 1e-6 * exact);
  EXPECT_LE(v, exact);
  EXPECT_GE(v, 4.0 / 3.0 * M_PI * rho * rho * rho);
  EXPECT_GT(std::pow(rho / r, 3), 0.987);  // the stated bound: within 1.3% of the ball
}

TEST(object_meshes, CylinderLoadsAlikeFromObjOffStlPly) {
  using P = std::array<double, 3>;
  auto sorted_vertices = [](const geometry::Mesh& m) {
    std::vector<P> out;
    for (int v = 0; v < m.vertex_count(); ++v) out.push_back({m.vertices(v, 0), m.vertices(v, 1), m.vertices(v, 2)});
    std::sort(out.begin(), out.end());
    return out;
  };
  // Each triangle as its positions, rotated (winding kept) to start at the smallest.
  auto canonical = [](const geometry::Mesh& m) {
    std::vector<std::array<P, 3>> out;
    for (int t = 0; t < m.triangle_count(); ++t) {
      std::array<P, 3> tri;
      for (int j = 0; j < 3; ++j)
        tri[j] = {m.vertices(m.triangles(t, j), 0), m.vertices(m.triangles(t, j), 1), m.vertices(m.triangles(t, j), 2)};
      std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
      out.push_back(tri);
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  const geometry::Mesh obj = geometry::load_mesh(object_file("cylinder.obj"));
  const auto vertices = sorted_vertices(obj);
  const auto surface = canonical(obj);
  const double v_obj = volume(obj);
  for (const char* file : {"cylinder.off", "cylinder.stl", "cylinder.ply"}) {
    SCOPED_TRACE(file);
    const geometry::Mesh m = geometry::load_mesh(object_file(file));
    EXPECT_EQ(m.vertex_count(), obj.vertex_count());  // STL's per-face copies welded back
    EXPECT_EQ(m.triangle_count(), obj.triangle_count());
    const auto got = sorted_vertices(m);
    ASSERT_EQ(got.size(), vertices.size());
    double worst = 0;
    for (std::size_t i = 0; i < got.size(); ++i)
      for (int a = 0; a < 3; ++a) worst = std::max(worst, std::abs(got[i][a] - vertices[i][a]));
    EXPECT_LE(worst, 1e-12);
    EXPECT_EQ(canonical(m), surface);  // the same triangles, winding included
    EXPECT_NEAR(volume(m), v_obj, 1e-9 * v_obj);
  }
}
