#include "lib/geometry/mesh_closure.hpp"

#include <Eigen/Geometry>
#include <cstdio>
#include <map>
#include <utility>

#include "lib/io/number_format.hpp"

namespace eigenhand::geometry {

MeshClosure mesh_closure(const Mesh& mesh) {
  MeshClosure c;
  // Per undirected edge (low, high): how many triangles use it, and the sum
  // of their directions (+1 for low -> high, -1 for high -> low): two
  // consistently wound triangles traverse a shared edge in opposite
  // directions, so the sum is 0.
  std::map<std::pair<int, int>, std::pair<int, int>> edges;
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, 0)).transpose();
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(t, 1)).transpose();
    const Eigen::Vector3d d = mesh.vertices.row(mesh.triangles(t, 2)).transpose();
    c.signed_volume += a.dot(b.cross(d)) / 6.0;
    for (int k = 0; k < 3; ++k) {
      const int from = mesh.triangles(t, k), to = mesh.triangles(t, (k + 1) % 3);
      auto& e = edges[{std::min(from, to), std::max(from, to)}];
      ++e.first;
      e.second += from < to ? 1 : -1;
    }
  }
  for (const auto& [key, e] : edges) {
    if (e.first == 1) ++c.boundary_edges;
    else if (e.first > 2) ++c.nonmanifold_edges;
    else if (e.second != 0) ++c.flipped_edges;
  }
  return c;
}

std::string closure_problem(const MeshClosure& c) {
  std::string out;
  auto add = [&](int n, const char* what) {
    if (n == 0) return;
    out += (out.empty() ? "" : ", ") + std::to_string(n) + " " + what;
  };
  add(c.boundary_edges, c.boundary_edges == 1 ? "boundary edge (the mesh is open)" : "boundary edges (the mesh is open)");
  add(c.nonmanifold_edges, "edges shared by more than two triangles");
  add(c.flipped_edges, "edges where neighbouring triangles are wound in opposite senses");
  if (c.closed() && !(c.signed_volume > 0)) {
    out = "signed volume " + io::format_significant(c.signed_volume, 3) + " m^3 <= 0 (the mesh is wound inside out: its normals point inward)";
  }
  return out;
}

}  // namespace eigenhand::geometry
