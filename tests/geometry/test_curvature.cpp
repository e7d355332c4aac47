// Principal curvatures (lib/geometry/curvature.hpp) on synthetic meshes whose
// vertices lie exactly on spheres, cylinders and ellipsoids, for every
// method in the build: the Eigen quadric and, with EIGENHAND_HAVE_CGAL, CGAL
// jet fitting of degree 2 and 4.
//
// Noise-free: k1, k2 within 1 % (and directions). The error of a quadric on
// a patch of radius rho is a bias from the surface's quartic terms: on a
// sphere the fit returns k (1 + (rho k)^2 / 4), measured 0.58 % at
// rho = 0.15 R (degree-4 jets: 4e-5). On the ellipsoid the quartic terms are
// larger relative to k^3, so the patch is 0.08 / k1 there.
//
// Noise: independent N(0, sigma^2) on each vertex coordinate. For N vertices
// spread uniformly over a disc of radius rho, least squares on
// [x^2, y^2, xy, 1, x, y] gives var(A) = var(B) = 18 s^2, cov(A, B) = 6 s^2,
// var(C) = 24 s^2 with s = sigma / (sqrt(N) rho^2); k1,2 = -(A + B) +- sqrt((A - B)^2 + C^2)
// then has an RMS error of sqrt(48 + 2 * 24) s = 9.8 sigma / (sqrt(N) rho^2)
// about its noise-free value (the deviatoric part adds a Rayleigh-distributed
// term). The test checks that the measured RMS is that (measured ratio
// 0.95-1.05 with both quadric methods) and that no single error exceeds 5
// times it (measured: 2.4). A degree-4 jet spends its extra terms on the noise: 3.9 times the RMS.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "lib/geometry/curvature.hpp"
#include "tests/geometry/synthetic_meshes.hpp"
#include "tests/support/test_scale.hpp"
#ifdef EIGENHAND_HAVE_CGAL
#include "lib/geometry/curvature_cgal.hpp"
#endif

using namespace eigenhand;
using geometry::CurvatureMethod;
using geometry::CurvatureResult;
using geometry::CurvatureSettings;
using geometry::CurvatureStatus;

namespace {

struct Method {
  const char* name;
  CurvatureMethod method;
  int jet_degree;
};

std::vector<Method> methods() {
#ifdef EIGENHAND_HAVE_CGAL
  geometry::register_cgal_curvature();
  return {{"eigen", CurvatureMethod::eigen, 2}, {"cgal2", CurvatureMethod::cgal, 2}, {"cgal4", CurvatureMethod::cgal, 4}};
#else
  return {{"eigen", CurvatureMethod::eigen, 2}};
#endif
}

CurvatureResult fit(const geometry::Mesh& m, const Eigen::Vector3d& p, const Method& method, double radius) {
  CurvatureSettings s;
  s.method = method.method;
  s.jet_degree = method.jet_degree;
  s.radius = radius;
  CurvatureResult r = geometry::principal_curvatures(m, p, s);
  EXPECT_TRUE(r.ok()) << method.name << ": " << geometry::to_string(r.status) << ": " << r.message;
  return r;
}

Eigen::Vector3d random_unit(std::mt19937& rng) {
  std::normal_distribution<double> g;
  // One draw per statement: the order of a constructor's arguments is
  // unspecified (GCC right to left, clang left to right); this is GCC's.
  const double z = g(rng), y = g(rng), x = g(rng);
  return Eigen::Vector3d(x, y, z).normalized();
}

// Sample points per mesh: fewer under the sanitizers (EIGENHAND_TEST_SCALE),
// where each fit's scan of a 330,000-triangle mesh is ~100x slower.
const int samples8 = eigenhand::test::scaled(8, 2), samples16 = eigenhand::test::scaled(16, 4);

double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::min(1.0, std::abs(a.dot(b)))) * 180 / std::numbers::pi;
}

}  // namespace

TEST(Curvature, SpheresWithinOnePercent) {
  for (const Method& method : methods()) {
    double worst = 0;
    for (const double r : {0.01, 0.02, 0.05}) {
      const geometry::Mesh meshes[] = {test::ellipsoid_mesh(r, r, r, 5), test::latlong_sphere(r, 100, 200)};
      for (const auto& m : meshes) {
        std::mt19937 rng(11);
        for (int q = 0; q < samples8; ++q) {
          const Eigen::Vector3d u = random_unit(rng);
          const CurvatureResult c = fit(m, r * u, method, 0.15 * r);
          if (!c.ok()) continue;
          EXPECT_NEAR(c.k1, 1 / r, 0.01 / r) << method.name;
          EXPECT_NEAR(c.k2, 1 / r, 0.01 / r) << method.name;
          EXPECT_GE(c.k1, c.k2);
          EXPECT_GT(c.normal.dot(u), std::cos(0.2 * std::numbers::pi / 180)) << method.name;
          EXPECT_NEAR(c.d1.dot(c.normal), 0.0, 1e-12);
          EXPECT_NEAR(c.d1.cross(c.d2).dot(c.normal), 1.0, 1e-12);  // right-handed
          // Fit quality of the osculating quadric: the quartic term it misses, (rho^4 k^3 / 8) at most.
          EXPECT_LT(c.residual_std, std::pow(0.15 * r, 4) / (8 * r * r * r)) << method.name;
          // The patch is a spherical cap of radius rho, less the ring of triangles that straddle its edge.
          EXPECT_GT(c.patch_area, 0.6 * std::numbers::pi * std::pow(0.15 * r, 2));
          EXPECT_LT(c.patch_area, 1.01 * std::numbers::pi * std::pow(0.15 * r, 2));
          worst = std::max({worst, std::abs(c.k1 * r - 1), std::abs(c.k2 * r - 1)});
        }
      }
    }
    std::printf("[ measured ] sphere, patch 0.15 R, %s: worst relative error %.2e\n", method.name, worst);
  }
}

TEST(Curvature, CylindersWithinOnePercent) {
  for (const Method& method : methods()) {
    double worst1 = 0, worst2 = 0, worst_dir = 0;
    for (const double r : {0.01, 0.03}) {
      const geometry::Mesh m = test::cylinder_mesh(r, 6 * r, 256, 200);
      std::mt19937 rng(5);
      std::uniform_real_distribution<double> u(0, 1);
      for (int q = 0; q < samples8; ++q) {
        const double th = 2 * std::numbers::pi * u(rng), z = r * (2 + 2 * u(rng));  // away from the open ends
        const CurvatureResult c = fit(m, {r * std::cos(th), r * std::sin(th), z}, method, 0.15 * r);
        if (!c.ok()) continue;
        EXPECT_NEAR(c.k1, 1 / r, 0.01 / r) << method.name;
        EXPECT_NEAR(c.k2, 0.0, 0.01 / r) << method.name;
        // d1 runs around the cylinder, d2 along its axis.
        EXPECT_LT(angle_deg(c.d2, Eigen::Vector3d::UnitZ()), 0.1) << method.name;
        EXPECT_LT(angle_deg(c.normal, Eigen::Vector3d(std::cos(th), std::sin(th), 0)), 0.1) << method.name;
        worst1 = std::max(worst1, std::abs(c.k1 * r - 1));
        worst2 = std::max(worst2, std::abs(c.k2 * r));
        worst_dir = std::max(worst_dir, angle_deg(c.d2, Eigen::Vector3d::UnitZ()));
      }
    }
    std::printf("[ measured ] cylinder, patch 0.15 R, %s: |k1 R - 1| <= %.2e, |k2| R <= %.2e, axis %.3f deg\n", method.name,
                worst1, worst2, worst_dir);
  }
}

TEST(Curvature, EllipsoidWithinOnePercent) {
  const double a = 0.04, b = 0.03, c = 0.02;  // curvatures from 12.5 to 100 1/m
  const geometry::Mesh m = test::ellipsoid_mesh(a, b, c, 7);
  for (const Method& method : methods()) {
    double worst = 0, worst_dir = 0;
    std::mt19937 rng(3);
    for (int q = 0; q < samples16; ++q) {
      const Eigen::Vector3d p = test::ellipsoid_point(a, b, c, random_unit(rng));
      const test::ExactCurvature ex = test::ellipsoid_curvature(a, b, c, p);
      const CurvatureResult r = fit(m, p, method, 0.08 / ex.k1);
      if (!r.ok()) continue;
      EXPECT_NEAR(r.k1, ex.k1, 0.01 * ex.k1) << method.name;
      EXPECT_NEAR(r.k2, ex.k2, 0.01 * ex.k2) << method.name;
      EXPECT_GT(r.normal.dot(ex.normal), std::cos(0.2 * std::numbers::pi / 180));
      // Directions are defined where the curvatures differ; all sampled points have k2 < 0.8 k1.
      if (ex.k2 < 0.8 * ex.k1) {
        EXPECT_LT(angle_deg(r.d1, ex.d1), 1.0) << method.name;
        worst_dir = std::max(worst_dir, angle_deg(r.d1, ex.d1));
      }
      worst = std::max({worst, std::abs(r.k1 / ex.k1 - 1), std::abs(r.k2 / ex.k2 - 1)});
    }
    std::printf("[ measured ] ellipsoid, patch 0.08 / k1, %s: worst relative error %.2e, d1 within %.2f deg\n", method.name,
                worst, worst_dir);
  }
}

TEST(Curvature, GaussianNoiseWithinTheDerivedBound) {
  const double sigma = 1e-5;
  for (const Method& method : methods()) {
    double sum = 0, worst_ratio = 0, worst_rel = 0;
    int count = 0;
    for (const double r : {0.01, 0.02, 0.05}) {
      const geometry::Mesh clean = test::ellipsoid_mesh(r, r, r, 5);
      geometry::Mesh noisy = clean;
      test::add_noise(noisy, sigma, 42);
      std::mt19937 rng(3);
      for (int q = 0; q < samples16; ++q) {
        const Eigen::Vector3d p = r * random_unit(rng);
        const CurvatureResult c = fit(clean, p, method, 0.25 * r), n = fit(noisy, p, method, 0.25 * r);
        if (!c.ok() || !n.ok()) continue;
        const double rms = 9.8 * sigma / (std::sqrt(n.vertices_used) * n.patch_radius * n.patch_radius);
        for (const double e : {n.k1 - c.k1, n.k2 - c.k2}) {
          if (method.jet_degree == 2) {
            EXPECT_LT(std::abs(e), 5 * rms) << method.name << " R " << r;
          }
          sum += e * e / (rms * rms);
          worst_ratio = std::max(worst_ratio, std::abs(e) / rms);
          ++count;
        }
        worst_rel = std::max({worst_rel, std::abs(n.k1 * r - 1), std::abs(n.k2 * r - 1)});
        // The osculating quadric's residual measures the noise (sigma along
        // the normal); a degree-4 jet's noisier k1, k2 add to it.
        if (method.jet_degree == 2) {
          EXPECT_NEAR(n.residual_std, sigma, 0.15 * sigma) << method.name;
        }
      }
    }
    const double ratio = std::sqrt(sum / count);
    if (method.jet_degree == 2) {
      EXPECT_GT(ratio, 0.7) << method.name;
      EXPECT_LT(ratio, 1.3) << method.name;
    }
    std::printf("[ measured ] sphere + noise 1e-5 m, patch 0.25 R, %s: RMS / predicted %.2f, worst %.2f x predicted, "
                "worst relative error %.3f\n", method.name, ratio, worst_ratio, worst_rel);
  }
}

TEST(Curvature, EigenAndCgalAgree) {
#ifndef EIGENHAND_HAVE_CGAL
  GTEST_SKIP() << "built without CGAL: the CGAL jet-fitting curvature method is not compiled in";
#else
  // The same quadric model on the same patch, in different frames (the
  // interpolated vertex normal against the PCA frame): they agree far closer
  // than either is to the truth, with and without noise.
  const double a = 0.04, b = 0.03, c = 0.02;
  geometry::Mesh m = test::ellipsoid_mesh(a, b, c, 6);
  const Method eigen = methods()[0], cgal = methods()[1];
  for (const double sigma : {0.0, 1e-5}) {
    if (sigma > 0) test::add_noise(m, sigma, 9);
    std::mt19937 rng(8);
    double worst = 0;
    for (int q = 0; q < 16; ++q) {
      const Eigen::Vector3d p = test::ellipsoid_point(a, b, c, random_unit(rng));
      const double radius = 0.3 / test::ellipsoid_curvature(a, b, c, p).k1;
      const CurvatureResult e = fit(m, p, eigen, radius), g = fit(m, p, cgal, radius);
      if (!e.ok() || !g.ok()) continue;
      EXPECT_NEAR(e.k1, g.k1, 2e-3 * e.k1);
      EXPECT_NEAR(e.k2, g.k2, 2e-3 * e.k1);
      EXPECT_NEAR(e.residual_std, g.residual_std, 0.05 * e.residual_std);
      worst = std::max({worst, std::abs(e.k1 - g.k1) / e.k1, std::abs(e.k2 - g.k2) / e.k1});
    }
    std::printf("[ measured ] ellipsoid, sigma %.0e: eigen and cgal2 differ by at most %.2e k1\n", sigma, worst);
  }
#endif
}

TEST(Curvature, CgalNeedsRegistration) {
#ifndef EIGENHAND_HAVE_CGAL
  GTEST_SKIP() << "built without CGAL: the CGAL jet-fitting curvature method is not compiled in";
#else
  const geometry::Mesh m = test::ellipsoid_mesh(0.02, 0.02, 0.02, 3);
  CurvatureSettings s;
  s.method = CurvatureMethod::cgal;
  geometry::register_curvature_backend(CurvatureMethod::cgal, nullptr);
  EXPECT_EQ(geometry::principal_curvatures(m, {0, 0, 0.02}, s).status, CurvatureStatus::method_unavailable);
  geometry::register_cgal_curvature();
  EXPECT_TRUE(geometry::principal_curvatures(m, {0, 0, 0.02}, s).ok());
#endif
}

TEST(Curvature, ConcaveAndSaddleSigns) {
  // The inside of a ball (winding flipped: normals point to the centre) is concave.
  geometry::Mesh m = test::ellipsoid_mesh(0.02, 0.02, 0.02, 5);
  m.triangles.col(1).swap(m.triangles.col(2));
  geometry::compute_vertex_normals(m);
  CurvatureSettings s;
  s.radius = 0.003;
  const CurvatureResult in = geometry::principal_curvatures(m, {0, 0, 0.02}, s);
  ASSERT_TRUE(in.ok()) << in.message;
  EXPECT_NEAR(in.k1, -50, 0.5);
  EXPECT_NEAR(in.k2, -50, 0.5);
  EXPECT_LT(in.normal.z(), -0.999);
  // Saddle z = (x^2 - y^2) / (2 * 0.05), outward normal +z: convexity -z'' gives k1 = +20 along y, k2 = -20 along x.
  std::vector<Eigen::Vector3d> v;
  test::TriangleList t;
  const int n = 41;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = (i - 20) * 2e-4, y = (j - 20) * 2e-4;
      v.emplace_back(x, y, (x * x - y * y) / 0.1);
    }
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j + 1 < n; ++j) {
      t.push_back({i * n + j, (i + 1) * n + j, (i + 1) * n + j + 1});
      t.push_back({i * n + j, (i + 1) * n + j + 1, i * n + j + 1});
    }
  const CurvatureResult sad = geometry::principal_curvatures(test::mesh_of(v, t), {0, 0, 0}, s);
  ASSERT_TRUE(sad.ok()) << sad.message;
  EXPECT_NEAR(sad.k1, 20, 0.2);
  EXPECT_NEAR(sad.k2, -20, 0.2);
  EXPECT_LT(angle_deg(sad.d1, Eigen::Vector3d::UnitY()), 0.1);
  const geometry::PrincipalRadii radii = geometry::principal_radii(sad);
  EXPECT_NEAR(radii[0], 0.05, 1e-3);
  EXPECT_NEAR(radii[1], -0.05, 1e-3);
  EXPECT_NEAR(geometry::angle_to_first_direction(sad, {1, 1, 0}), std::numbers::pi / 4, 1e-3);
  EXPECT_TRUE(std::isnan(geometry::angle_to_first_direction(sad, {0, 0, 1})));
}

TEST(Curvature, FlatDirectionsBecomeInfiniteRadii) {
  CurvatureResult r;
  r.k1 = 50;
  r.k2 = 1e-9;
  const geometry::PrincipalRadii radii = geometry::principal_radii(r);
  EXPECT_DOUBLE_EQ(radii[0], 0.02);
  EXPECT_TRUE(std::isinf(radii[1]) && radii[1] > 0);
  EXPECT_DOUBLE_EQ(geometry::principal_radii(r, 0, 1e-12)[1], 1e9);
  r.k2 = -0.04;  // below 1e-3 |k1|: not resolved, flat
  EXPECT_TRUE(std::isinf(geometry::principal_radii(r)[1]));
  r.k2 = -0.06;
  EXPECT_DOUBLE_EQ(geometry::principal_radii(r)[1], -1 / 0.06);
  r.k1 = r.k2 = 1e-12;  // a plane
  EXPECT_TRUE(std::isinf(geometry::principal_radii(r)[0]) && std::isinf(geometry::principal_radii(r)[1]));
}

TEST(Curvature, StatusesNameWhatIsWrong) {
  const geometry::Mesh m = test::ellipsoid_mesh(0.02, 0.02, 0.02, 4);
  auto expect = [&](const Eigen::Vector3d& p, const CurvatureSettings& s, CurvatureStatus st, const std::string& needle) {
    const CurvatureResult r = geometry::principal_curvatures(m, p, s);
    EXPECT_EQ(r.status, st) << geometry::to_string(r.status) << ": " << r.message;
    EXPECT_NE(r.message.find(needle), std::string::npos) << r.message;
    EXPECT_EQ(std::isnan(r.k1) && std::isnan(r.k2), st != CurvatureStatus::ok);
  };
  const Eigen::Vector3d top(0, 0, 0.02);
  CurvatureSettings s;
  s.jet_degree = 5;
  expect(top, s, CurvatureStatus::invalid_input, "jet_degree");
  s = {};
  s.radius = -1;
  expect(top, s, CurvatureStatus::invalid_input, "radius");
  s = {};
  s.vertex_count = 2;
  expect(top, s, CurvatureStatus::invalid_input, "vertex_count");
  expect({0, 0, std::nan("")}, {}, CurvatureStatus::invalid_input, "not finite");
  expect({0, 0, 0.05}, {}, CurvatureStatus::off_surface, "farther than the patch");
  s = {};
  s.radius = 1e-4;  // below the edge length: the foot triangle's corners at most
  expect(top, s, CurvatureStatus::too_few_vertices, "at least 6");
  expect(top, {}, CurvatureStatus::ok, "");
  // A ribbon: every vertex on one of two lines y = 0, y = 1 mm, so y^2 and y
  // are proportional over the patch and the quadric is not determined.
  std::vector<Eigen::Vector3d> v;
  test::TriangleList t;
  for (int i = 0; i < 20; ++i) {
    v.emplace_back(i * 1e-3, 0, 0);
    v.emplace_back(i * 1e-3, 1e-3, 0);
    if (i > 0) {
      t.push_back({2 * i - 2, 2 * i, 2 * i + 1});
      t.push_back({2 * i - 2, 2 * i + 1, 2 * i - 1});
    }
  }
  const CurvatureResult ribbon = geometry::principal_curvatures(test::mesh_of(v, t), {0.01, 5e-4, 0}, {});
  EXPECT_EQ(ribbon.status, CurvatureStatus::ill_conditioned) << ribbon.message;
  EXPECT_NE(ribbon.message.find("do not determine"), std::string::npos) << ribbon.message;
  EXPECT_EQ(geometry::principal_curvatures(geometry::Mesh{}, top, {}).status, CurvatureStatus::invalid_input);
}
