#include "lib/geometry/shapes.hpp"

#include <tinyxml.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <utility>

#include "lib/io/input_error.hpp"
#include "lib/io/xml_text.hpp"
#include "lib/model/package_path.hpp"

namespace eigenhand::geometry {
namespace fs = std::filesystem;

Mesh box_mesh(const Eigen::Vector3d &size) {
  Eigen::MatrixX3d v(8, 3);
  for (int i = 0; i < 8; ++i)
    v.row(i) << ((i & 1) ? 0.5 : -0.5) * size.x(), ((i & 2) ? 0.5 : -0.5) * size.y(), ((i & 4) ? 0.5 : -0.5) * size.z();
  Eigen::MatrixX3i t(12, 3);
  // Two triangles per face, counter-clockwise seen from outside.
  t << 0, 2, 1, 1, 2, 3,  // z-
      4, 5, 6, 5, 7, 6,   // z+
      0, 1, 4, 1, 5, 4,   // y-
      2, 6, 3, 3, 6, 7,   // y+
      0, 4, 2, 2, 4, 6,   // x-
      1, 3, 5, 3, 7, 5;   // x+
  return make_mesh(std::move(v), std::move(t));
}

Mesh cylinder_mesh(double radius, double length, int sides) {
  const int n = std::max(sides, 3);
  Eigen::MatrixX3d v(2 * n + 2, 3);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    v.row(i) << radius * std::cos(a), radius * std::sin(a), -0.5 * length;
    v.row(n + i) << radius * std::cos(a), radius * std::sin(a), 0.5 * length;
  }
  v.row(2 * n) << 0, 0, -0.5 * length;
  v.row(2 * n + 1) << 0, 0, 0.5 * length;
  Eigen::MatrixX3i t(4 * n, 3);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    t.row(4 * i) << i, j, n + j;
    t.row(4 * i + 1) << i, n + j, n + i;
    t.row(4 * i + 2) << 2 * n, j, i;              // bottom cap, seen from below
    t.row(4 * i + 3) << 2 * n + 1, n + i, n + j;  // top cap
  }
  return make_mesh(std::move(v), std::move(t));
}

Mesh sphere_mesh(double radius, int subdivisions) {
  const double p = (1 + std::sqrt(5.0)) / 2;
  std::vector<Eigen::Vector3d> v = {{-1, p, 0},  {1, p, 0},  {-1, -p, 0}, {1, -p, 0}, {0, -1, p},  {0, 1, p},
                                    {0, -1, -p}, {0, 1, -p}, {p, 0, -1},  {p, 0, 1},  {-p, 0, -1}, {-p, 0, 1}};
  std::vector<Eigen::Vector3i> f = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                    {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                                    {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (auto &x : v) x.normalize();
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      return mid[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<Eigen::Vector3i> g;
    for (const auto &t : f) {
      const int a = midpoint(t[0], t[1]), b = midpoint(t[1], t[2]), c = midpoint(t[2], t[0]);
      g.insert(g.end(), {{t[0], a, c}, {t[1], b, a}, {t[2], c, b}, {a, b, c}});
    }
    f.swap(g);
  }
  Eigen::MatrixX3d V(static_cast<Eigen::Index>(v.size()), 3);
  for (std::size_t i = 0; i < v.size(); ++i) V.row(static_cast<Eigen::Index>(i)) = radius * v[i].transpose();
  Eigen::MatrixX3i T(static_cast<Eigen::Index>(f.size()), 3);
  for (std::size_t i = 0; i < f.size(); ++i) T.row(static_cast<Eigen::Index>(i)) = f[i].transpose();
  return make_mesh(std::move(V), std::move(T));
}

void append_mesh(Mesh &into, const Mesh &part, const Eigen::Isometry3d &pose) {
  const Eigen::Index nv = into.vertices.rows(), nt = into.triangles.rows();
  Eigen::MatrixX3d v(nv + part.vertices.rows(), 3);
  Eigen::MatrixX3i t(nt + part.triangles.rows(), 3);
  v.topRows(nv) = into.vertices;
  t.topRows(nt) = into.triangles;
  for (Eigen::Index i = 0; i < part.vertices.rows(); ++i)
    v.row(nv + i) = (pose * Eigen::Vector3d(part.vertices.row(i).transpose())).transpose();
  t.bottomRows(part.triangles.rows()) = part.triangles.array() + static_cast<int>(nv);
  into.vertices = std::move(v);
  into.triangles = std::move(t);
  compute_vertex_normals(into);
}

namespace {

Eigen::Isometry3d to_isometry(const urdf::Pose &p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() << p.position.x, p.position.y, p.position.z;
  T.linear() =
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  return T;
}

Mesh shape_mesh(const urdf::Geometry &g, const std::string &urdf_file, const std::vector<std::string> &package_path,
                const std::string &link, const Tessellation &tess) {
  const std::string where = "link '" + link + "' <collision>: ";
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto &b = static_cast<const urdf::Box &>(g);
      return box_mesh({b.dim.x, b.dim.y, b.dim.z});
    }
    case urdf::Geometry::CYLINDER: {
      const auto &c = static_cast<const urdf::Cylinder &>(g);
      return cylinder_mesh(c.radius, c.length, tess.cylinder_sides);
    }
    case urdf::Geometry::SPHERE:
      return sphere_mesh(static_cast<const urdf::Sphere &>(g).radius, tess.sphere_subdivisions);
    case urdf::Geometry::MESH: {
      const auto &m = static_cast<const urdf::Mesh &>(g);
      fs::path p = m.filename;
      if (model::is_package_uri(m.filename)) {
        try {
          p = model::resolve_package_uri(m.filename, package_path);
        } catch (const std::invalid_argument &e) {
          throw io::InputError(urdf_file, 0, where + e.what());
        }
      }
      if (m.filename.rfind("file://", 0) == 0) p = m.filename.substr(7);
      if (p.is_relative()) p = fs::path(urdf_file).parent_path() / p;
      Mesh mesh = load_mesh(p.string());
      for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i)
        mesh.vertices.row(i) = mesh.vertices.row(i).cwiseProduct(Eigen::RowVector3d(m.scale.x, m.scale.y, m.scale.z));
      if (m.scale.x * m.scale.y * m.scale.z < 0)
        mesh.triangles.col(1).swap(mesh.triangles.col(2));  // a mirror flips winding
      compute_vertex_normals(mesh);
      return mesh;
    }
  }
  throw io::InputError(urdf_file, 0, where + "unknown geometry type");
}

// urdfdom drops a <collision> it cannot read (a coordinate "nan", "inf" or
// "1e400" in its <origin>, a bad <geometry> size) with a console message
// only, and returns the link without it: the hand would then pass through the
// object there. So every <collision> is read again here (TinyXML, which
// urdfdom's Debian package depends on) and its numbers checked; a link whose
// collisions urdfdom did not all keep is refused.
void check_number_list(const std::string &urdf_file, const TiXmlElement &e, const char *attribute, std::size_t count,
                       const std::string &where) {
  const char *text = e.Attribute(attribute);
  if (!text) return;
  std::istringstream in(text);
  std::size_t n = 0;
  for (std::string word; in >> word; ++n) {
    char *end = nullptr;
    const double v = std::strtod(word.c_str(), &end);
    if (end == word.c_str() || *end != '\0' || !std::isfinite(v))
      throw io::InputError(urdf_file, e.Row(),
                           where + "<" + e.Value() + " " + attribute + ">: '" + word + "' is not a finite number");
  }
  if (count > 0 && n != count)
    throw io::InputError(urdf_file, e.Row(),
                         where + "<" + e.Value() + " " + attribute + ">: expected " + std::to_string(count) + " numbers, got " +
                             std::to_string(n));
}

// Number of <collision> elements of each link, after checking their numbers.
std::map<std::string, int> check_collisions(const std::string &urdf_file, const std::string &xml) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  std::map<std::string, int> count;
  if (doc.Error()) return count;  // urdfdom refused the file already, or will say why
  const TiXmlElement *robot = doc.FirstChildElement("robot");
  if (!robot) return count;
  for (const TiXmlElement *link = robot->FirstChildElement("link"); link; link = link->NextSiblingElement("link")) {
    const char *name = link->Attribute("name");
    if (!name) continue;
    for (const TiXmlElement *c = link->FirstChildElement("collision"); c; c = c->NextSiblingElement("collision")) {
      const std::string where = "link '" + std::string(name) + "' <collision> ";
      ++count[name];
      if (const TiXmlElement *o = c->FirstChildElement("origin")) {
        check_number_list(urdf_file, *o, "xyz", 3, where);
        check_number_list(urdf_file, *o, "rpy", 3, where);
      }
      const TiXmlElement *g = c->FirstChildElement("geometry");
      if (!g) continue;
      for (const TiXmlElement *shape = g->FirstChildElement(); shape; shape = shape->NextSiblingElement()) {
        check_number_list(urdf_file, *shape, "size", 3, where);
        check_number_list(urdf_file, *shape, "radius", 1, where);
        check_number_list(urdf_file, *shape, "length", 1, where);
        check_number_list(urdf_file, *shape, "scale", 3, where);
      }
    }
  }
  return count;
}

}  // namespace

namespace {

// A link the design gives another length (model::Link::stretch): every
// vertex p -> p + (s - 1) (p . u) u, the normals recomputed.
void stretch_link_mesh(const model::Link &link, Mesh &mesh) {
  if (link.stretch == 1.0 || mesh.vertices.rows() == 0) return;
  const Eigen::RowVector3d u = link.stretch_axis.transpose();
  for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i)
    mesh.vertices.row(i) += (link.stretch - 1.0) * mesh.vertices.row(i).dot(u) * u;
  compute_vertex_normals(mesh);
}

}  // namespace

std::vector<Mesh> load_link_meshes(const model::HandModel &model, const Tessellation &tess) {
  const std::string xml = io::read_xml_text(model.urdf_file);
  const std::map<std::string, int> collisions = check_collisions(model.urdf_file, xml);
  const urdf::ModelInterfaceSharedPtr u = urdf::parseURDF(xml);
  if (!u) throw io::InputError(model.urdf_file, 0, "not a valid URDF (urdfdom could not parse it)");
  std::vector<Mesh> meshes(model.links.size());
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    meshes[l].vertices.resize(0, 3);
    meshes[l].triangles.resize(0, 3);
    meshes[l].normals.resize(0, 3);
    const urdf::LinkConstSharedPtr link = u->getLink(model.links[l].name);
    if (!link) throw io::InputError(model.urdf_file, 0, "link '" + model.links[l].name + "' missing");
    for (const auto &c : link->collision_array) {
      if (!c || !c->geometry) continue;
      append_mesh(meshes[l], shape_mesh(*c->geometry, model.urdf_file, model.package_path, link->name, tess), to_isometry(c->origin));
    }
    if (link->collision_array.empty() && link->collision && link->collision->geometry)
      append_mesh(meshes[l], shape_mesh(*link->collision->geometry, model.urdf_file, model.package_path, link->name, tess),
                  to_isometry(link->collision->origin));
    const std::size_t kept = link->collision_array.empty() ? (link->collision ? 1 : 0) : link->collision_array.size();
    const auto declared = collisions.find(link->name);
    if (declared != collisions.end() && kept < static_cast<std::size_t>(declared->second))
      throw io::InputError(model.urdf_file, 0,
                           "link '" + link->name + "': urdfdom could read only " + std::to_string(kept) + " of its " +
                               std::to_string(declared->second) + " <collision> elements (see its message above)");
    stretch_link_mesh(model.links[l], meshes[l]);
  }
  return meshes;
}

}  // namespace eigenhand::geometry
