// Time to build one soft contact model from a mesh: load the file, fit the
// object's principal curvatures at the contact, derive e_z (Winkler) — the
// step the thesis' FEA takes 1-3 minutes for (§7.2). A report, not a test:
//
//   build/tests/bench_curvature [repetitions]
//
// The mesh is a 10,000-triangle latitude-longitude sphere of radius 3 cm,
// written as OFF to a temporary folder. Each line gives the median over the
// repetitions of one step, and of the whole, per method.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <unistd.h>
#include <string>
#include <vector>

#include "lib/contact/soft_finger.hpp"
#include "lib/geometry/curvature.hpp"
#include "tests/geometry/synthetic_meshes.hpp"
#ifdef EIGENHAND_HAVE_CGAL
#include "lib/geometry/curvature_cgal.hpp"
#endif

using namespace eigenhand;

namespace {

double median_seconds(int n, const std::function<void()>& f) {
  std::vector<double> t;
  for (int i = 0; i < n; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::nth_element(t.begin(), t.begin() + n / 2, t.end());
  return t[static_cast<std::size_t>(n / 2)];
}

double contact_torsion(const geometry::CurvatureResult& c) {
  contact::SoftFingerInput in;
  in.model = contact::SoftModel::winkler;
  in.load = 0.1;
  in.friction = 0.8;
  in.finger_radii = {0.01, 0.01};
  in.object_radii = geometry::principal_radii(c);
  in.depth = 0.002;
  in.modulus = 1e6;
  return contact::soft_finger_model(in).torsion;
}

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 51;
  const auto dir = std::filesystem::temp_directory_path() / ("eigenhand-bench-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "sphere.off").string();
  geometry::write_off(test::latlong_sphere(0.03, 50, 100), file);
  const geometry::Mesh mesh = geometry::load_mesh(file);
  std::printf("mesh: %d triangles, %d vertices; %d repetitions, medians\n", mesh.triangle_count(), mesh.vertex_count(), reps);
  const Eigen::Vector3d point = Eigen::Vector3d(1, 2, 2).normalized() * 0.03;

  struct Case {
    const char* name;
    geometry::CurvatureSettings s;
  };
  std::vector<Case> cases(1, Case{"eigen", {}});
#ifdef EIGENHAND_HAVE_CGAL
  geometry::register_cgal_curvature();
  for (const int d : {2, 4}) {
    geometry::CurvatureSettings s;
    s.method = geometry::CurvatureMethod::cgal;
    s.jet_degree = d;
    cases.push_back({d == 2 ? "cgal2" : "cgal4", s});
  }
#endif
  const double load = median_seconds(reps, [&] { (void)geometry::load_mesh(file); });
  std::printf("%-6s load %8.3f ms\n", "", 1e3 * load);
  for (const Case& c : cases) {
    geometry::CurvatureResult r;
    const double fit = median_seconds(reps, [&] { r = geometry::principal_curvatures(mesh, point, c.s); });
    double ez = 0;
    const double model = median_seconds(reps, [&] { ez = contact_torsion(r); });
    const double whole = median_seconds(reps, [&] {
      const geometry::Mesh m = geometry::load_mesh(file);
      ez = contact_torsion(geometry::principal_curvatures(m, point, c.s));
    });
    std::printf("%-6s fit %8.3f ms, e_z %8.4f ms, load + fit + e_z %8.3f ms (k1 %.3f, k2 %.3f 1/m, e_z %.4g m, %s)\n",
                c.name, 1e3 * fit, 1e3 * model, 1e3 * whole, r.k1, r.k2, ez, geometry::to_string(r.status));
  }
  std::filesystem::remove_all(dir);
  return 0;
}
