#include "lib/model/link_shapes.hpp"

#include <tinyxml.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <utility>

#include "lib/model/urdf_pose.hpp"
#include "lib/io/input_error.hpp"
#include "lib/io/xml_text.hpp"
#include "lib/model/package_path.hpp"

namespace eigenhand::model {
namespace fs = std::filesystem;
using geometry::Mesh;
using geometry::Tessellation;

namespace {

Mesh shape_mesh(const urdf::Geometry &g, const std::string &urdf_file, const std::vector<std::string> &package_path,
                const std::string &link, const Tessellation &tess) {
  const std::string where = "link '" + link + "' <collision>: ";
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto &b = static_cast<const urdf::Box &>(g);
      return geometry::box_mesh({b.dim.x, b.dim.y, b.dim.z});
    }
    case urdf::Geometry::CYLINDER: {
      const auto &c = static_cast<const urdf::Cylinder &>(g);
      return geometry::cylinder_mesh(c.radius, c.length, tess.cylinder_sides);
    }
    case urdf::Geometry::SPHERE:
      return geometry::sphere_mesh(static_cast<const urdf::Sphere &>(g).radius, tess.sphere_subdivisions);
    case urdf::Geometry::MESH: {
      const auto &m = static_cast<const urdf::Mesh &>(g);
      fs::path p = m.filename;
      if (is_package_uri(m.filename)) {
        try {
          p = resolve_package_uri(m.filename, package_path);
        } catch (const std::invalid_argument &e) {
          throw io::InputError(urdf_file, 0, where + e.what());
        }
      }
      if (m.filename.rfind("file://", 0) == 0) p = m.filename.substr(7);
      if (p.is_relative()) p = fs::path(urdf_file).parent_path() / p;
      Mesh mesh = geometry::load_mesh(p.string());
      for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i)
        mesh.vertices.row(i) = mesh.vertices.row(i).cwiseProduct(Eigen::RowVector3d(m.scale.x, m.scale.y, m.scale.z));
      if (m.scale.x * m.scale.y * m.scale.z < 0)
        mesh.triangles.col(1).swap(mesh.triangles.col(2));  // a mirror flips winding
      geometry::compute_vertex_normals(mesh);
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
void stretch_link_mesh(const Link &link, Mesh &mesh) {
  if (link.stretch == 1.0 || mesh.vertices.rows() == 0) return;
  const Eigen::RowVector3d u = link.stretch_axis.transpose();
  for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i)
    mesh.vertices.row(i) += (link.stretch - 1.0) * mesh.vertices.row(i).dot(u) * u;
  geometry::compute_vertex_normals(mesh);
}

}  // namespace

std::vector<Mesh> load_link_meshes(const HandModel &model, const Tessellation &tess) {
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
      geometry::append_mesh(meshes[l], shape_mesh(*c->geometry, model.urdf_file, model.package_path, link->name, tess), to_isometry(c->origin));
    }
    if (link->collision_array.empty() && link->collision && link->collision->geometry)
      geometry::append_mesh(meshes[l], shape_mesh(*link->collision->geometry, model.urdf_file, model.package_path, link->name, tess),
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

}  // namespace eigenhand::model
