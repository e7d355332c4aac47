#include "lib/pool/contact_geometry_check.hpp"

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "lib/model/link_shapes.hpp"
#include "lib/io/input_error.hpp"
#include "lib/io/number_format.hpp"
#include "lib/io/xml_text.hpp"

namespace eigenhand::pool {

double point_triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Eigen::Vector3d& c) {
  // The closest point by the Voronoi region of p (vertex, edge or face).
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + d1 / (d1 - d3) * ab)).norm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
  const Eigen::Vector3d n = ab.cross(ac);
  return std::abs(n.dot(ap)) / n.norm();  // inside the face: the distance to its plane
}

namespace {

// The largest gap between a unit sphere and its tessellation: 1 minus the
// least distance from the centre to a face's plane.
double sphere_gap(int subdivisions) {
  const geometry::Mesh s = geometry::sphere_mesh(1.0, subdivisions);
  double least = 1.0;
  for (Eigen::Index t = 0; t < s.triangles.rows(); ++t) {
    const Eigen::Vector3d a = s.vertices.row(s.triangles(t, 0)).transpose();
    const Eigen::Vector3d b = s.vertices.row(s.triangles(t, 1)).transpose();
    const Eigen::Vector3d c = s.vertices.row(s.triangles(t, 2)).transpose();
    least = std::min(least, std::abs((b - a).cross(c - a).normalized().dot(a)));
  }
  return 1.0 - least;
}

}  // namespace

void ContactGeometryCheck::load() {
  const geometry::Tessellation tess;
  meshes_ = model::load_link_meshes(model_, tess);
  triangle_normals_.resize(meshes_.size());
  allowance_.assign(meshes_.size(), 0.0);
  for (std::size_t l = 0; l < meshes_.size(); ++l) {
    const geometry::Mesh& m = meshes_[l];
    for (Eigen::Index t = 0; t < m.triangles.rows(); ++t) {
      const Eigen::Vector3d a = m.vertices.row(m.triangles(t, 0)).transpose();
      const Eigen::Vector3d b = m.vertices.row(m.triangles(t, 1)).transpose();
      const Eigen::Vector3d c = m.vertices.row(m.triangles(t, 2)).transpose();
      triangle_normals_[l].push_back((b - a).cross(c - a).normalized());
    }
  }
  // Cylinders and spheres: the tessellation's gap (load_link_meshes read and checked the URDF already).
  const urdf::ModelInterfaceSharedPtr u = urdf::parseURDF(io::read_xml_text(model_.urdf_file));
  const double cylinder_gap = 1.0 - std::cos(M_PI / std::max(tess.cylinder_sides, 3));
  double sphere = -1;
  for (std::size_t l = 0; u && l < model_.links.size(); ++l) {
    const urdf::LinkConstSharedPtr link = u->getLink(model_.links[l].name);
    if (!link) continue;
    std::vector<urdf::CollisionSharedPtr> parts = link->collision_array;
    if (parts.empty() && link->collision) parts.push_back(link->collision);
    for (const auto& c : parts) {
      if (!c || !c->geometry) continue;
      double gap = 0;
      if (c->geometry->type == urdf::Geometry::CYLINDER) {
        gap = static_cast<const urdf::Cylinder&>(*c->geometry).radius * cylinder_gap;
      } else if (c->geometry->type == urdf::Geometry::SPHERE) {
        if (sphere < 0) sphere = sphere_gap(tess.sphere_subdivisions);
        gap = static_cast<const urdf::Sphere&>(*c->geometry).radius * sphere;
      }
      allowance_[l] = std::max(allowance_[l], gap * std::max(1.0, model_.links[l].stretch));
    }
  }
  loaded_ = true;
}

void ContactGeometryCheck::check(const std::string& file, const Grasp& g) {
  if (!enabled_) return;
  if (!loaded_) load();
  for (std::size_t i = 0; i < g.contacts.size(); ++i) {
    const Contact& c = g.contacts[i];
    const std::size_t l = static_cast<std::size_t>(c.link);
    const std::string& name = model_.links[l].name;
    const std::string what = "contact " + std::to_string(i + 1) + " of grasp " + g.id;
    const geometry::Mesh& m = meshes_[l];
    if (m.triangles.rows() == 0)
      throw io::InputError(file, c.line,
                           what + ": link " + name + " has no collision geometry, so the contact cannot be checked against its "
                           "surface (add a <collision> to link '" + name + "' in " + model_.urdf_file + ", or pass --no-geometry-check)");
    std::vector<double>& d = distances_;
    d.resize(static_cast<std::size_t>(m.triangles.rows()));
    double least = std::numeric_limits<double>::infinity();
    for (Eigen::Index t = 0; t < m.triangles.rows(); ++t) {
      d[static_cast<std::size_t>(t)] =
          point_triangle_distance(c.position, m.vertices.row(m.triangles(t, 0)).transpose(), m.vertices.row(m.triangles(t, 1)).transpose(),
                                  m.vertices.row(m.triangles(t, 2)).transpose());
      least = std::min(least, d[static_cast<std::size_t>(t)]);
    }
    const double tolerance = kContactPositionTolerance + allowance_[l];
    if (!(least <= tolerance))
      throw io::InputError(file, c.line,
                           what + " is " + io::format_significant(1e3 * least, 3) + " mm from link " + name + "'s surface (at most " +
                               io::format_significant(1e3 * tolerance, 3) +
                               " mm allowed: put the contact on the link's collision geometry, or pass --no-geometry-check)");
    bool out = false;
    for (std::size_t t = 0; t < d.size() && !out; ++t)
      out = d[t] <= least + 1e-9 && c.normal.dot(triangle_normals_[l][t]) > 0;
    if (!out)
      throw io::InputError(file, c.line,
                           what + ": its normal points into link " + name + " (it must point out of the link, into the object: "
                           "flip it, or pass --no-geometry-check)");
  }
}

}  // namespace eigenhand::pool
