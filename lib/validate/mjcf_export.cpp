#include "lib/validate/mjcf_export.hpp"

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>

#include "lib/model/urdf_pose.hpp"
#include "lib/model/link_shapes.hpp"
#include "lib/io/atomic_file.hpp"
#include "lib/io/output_plan.hpp"
#include "lib/io/input_error.hpp"
#include "lib/io/xml_escape.hpp"
#include "lib/io/xml_text.hpp"
#include "lib/pool/pool_writer.hpp"

namespace eigenhand::validate {

bool MjcfSettings::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(friction >= 0) || !std::isfinite(friction)) return fail("friction must be >= 0");
  if (!(torsion >= 0) || !std::isfinite(torsion)) return fail("torsion must be >= 0");
  if (!contact_model.empty() && contact_model != "soft" && contact_model != "pcwf")
    return fail("contact model must be soft or pcwf, not '" + contact_model + "'");
  if (!(timestep > 0)) return fail("timestep must be > 0");
  if (!(contact_timeconst >= 2 * timestep)) return fail("contact time constant must be >= 2 timesteps");
  if (!(limit_timeconst >= 2 * timestep)) return fail("limit time constant must be >= 2 timesteps");
  for (double d : {contact_impedance, limit_impedance})
    if (!(d > 0 && d < 1)) return fail("impedances must lie in (0, 1)");
  if (!(joint_damping >= 0) || !(joint_armature >= 0)) return fail("joint damping and armature must be >= 0");
  if (!(link_density > 0)) return fail("link density must be > 0");
  if (!(impratio >= 1)) return fail("impratio must be >= 1");
  if (iterations < 1 || noslip_iterations < 0) return fail("solver iterations must be >= 1 (noslip >= 0)");
  if (!gravity.allFinite()) return fail("gravity must be finite");
  return decomposition.IsValid(why);
}

namespace {

std::string num(double v) { return pool::format_number(v == 0 ? 0.0 : v); }

std::string vec(const Eigen::Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

std::string quat(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

std::string esc(const std::string& s) { return io::xml_escape(s, true); }  // attributes may hold '

std::string file_safe(const std::string& s) {
  std::string o;
  for (char c : s) o += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.') ? c : '_';
  return o;
}

struct Writer {
  Writer(const model::HandModel& model, const std::vector<double>& values, const MjcfSettings& settings)
      : m(model), s(settings), act(model::resolve_actuation(model, values)), urdf(urdf::parseURDF(io::read_xml_text(model.urdf_file))) {}
  const model::HandModel& m;
  const MjcfSettings& s;
  model::ResolvedActuation act;
  std::vector<geometry::Mesh> link_meshes;  // loaded only if a link needs them
  urdf::ModelInterfaceSharedPtr urdf;
  std::ostringstream assets, body, equality;  // equality: mimic joints
  MjcfExport out;
  std::vector<std::string> joint_order;  // MJCF joints with qpos, in tree order
  std::map<int, std::vector<std::string>> sites;  // link -> site elements

  void mesh_asset(const std::string& name, const Eigen::MatrixX3d& v, const Eigen::MatrixX3i& f) {
    assets << "    <mesh name=\"" << esc(name) << "\"";
    if (s.mesh_file_prefix.empty()) {
      assets << " vertex=\"";
      for (Eigen::Index i = 0; i < v.rows(); ++i) assets << (i ? "  " : "") << vec(v.row(i).transpose());
      assets << "\"/>\n";
    } else {
      const std::string file = s.mesh_file_prefix + file_safe(name) + ".obj";
      assets << " file=\"" << esc(file) << "\"/>\n";
      out.files.emplace_back(file, obj_text(v, f));
    }
  }

  // The link's collision geoms: URDF primitives as they are; a link with a
  // mesh as its merged link mesh in convex pieces.
  void link_geoms(int l, const std::string& indent) {
    const urdf::LinkConstSharedPtr link = urdf->getLink(m.links[static_cast<std::size_t>(l)].name);
    if (!link) throw io::InputError(m.urdf_file, 0, "link '" + m.links[static_cast<std::size_t>(l)].name + "' missing");
    std::vector<urdf::CollisionSharedPtr> cs = link->collision_array;
    if (cs.empty() && link->collision) cs.push_back(link->collision);
    bool has_mesh = false;
    for (const auto& c : cs)
      if (c && c->geometry && c->geometry->type == urdf::Geometry::MESH) has_mesh = true;
    // A link the design stretches (links: lengths) goes as its stretched
    // link mesh: the URDF's primitives have the old length.
    if (m.links[static_cast<std::size_t>(l)].stretch != 1.0) has_mesh = true;
    const std::string& name = m.links[static_cast<std::size_t>(l)].name;
    int count = 0;
    if (has_mesh) {
      if (link_meshes.empty()) link_meshes = model::load_link_meshes(m);
      const Decomposition d = decompose(link_meshes[static_cast<std::size_t>(l)], s.decomposition);
      for (std::size_t k = 0; k < d.pieces.size(); ++k) {
        if (d.pieces[k].hull_volume < 1e-12) continue;
        const std::string mesh = "link/" + name + "/" + std::to_string(k);
        mesh_asset(mesh, d.pieces[k].vertices, d.pieces[k].triangles);
        body << indent << "<geom class=\"hand\" name=\"" << esc(name + "/" + std::to_string(count++))
             << "\" type=\"mesh\" mesh=\"" << esc(mesh) << "\"/>\n";
      }
    } else {
      for (const auto& c : cs) {
        if (!c || !c->geometry) continue;
        const Eigen::Isometry3d T = model::to_isometry(c->origin);
        body << indent << "<geom class=\"hand\" name=\"" << esc(name + "/" + std::to_string(count++)) << "\" ";
        switch (c->geometry->type) {
          case urdf::Geometry::BOX: {
            const auto& b = static_cast<const urdf::Box&>(*c->geometry);
            body << "type=\"box\" size=\"" << vec(0.5 * Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z)) << "\"";
            break;
          }
          case urdf::Geometry::CYLINDER: {
            const auto& y = static_cast<const urdf::Cylinder&>(*c->geometry);
            body << "type=\"cylinder\" size=\"" << num(y.radius) << " " << num(0.5 * y.length) << "\"";
            break;
          }
          case urdf::Geometry::SPHERE:
            body << "type=\"sphere\" size=\"" << num(static_cast<const urdf::Sphere&>(*c->geometry).radius) << "\"";
            break;
          default:
            break;
        }
        body << " pos=\"" << vec(T.translation()) << "\" quat=\"" << quat(T.linear()) << "\"/>\n";
      }
    }
    if (count == 0 && l != 0)  // MuJoCo needs mass on a moving body
      body << indent << "<inertial pos=\"0 0 0\" mass=\"1e-4\" diaginertia=\"1e-9 1e-9 1e-9\"/>\n";
    for (const std::string& site : sites[l]) body << indent << site << "\n";
  }

  void children(int l, const std::string& indent) {
    for (std::size_t j = 0; j < m.joints.size(); ++j) {
      const model::Joint& J = m.joints[j];
      if (J.parent_link != l) continue;
      const int c = J.child_link;
      body << indent << "<body name=\"" << esc(m.links[static_cast<std::size_t>(c)].name) << "\" pos=\""
           << vec(J.origin.translation()) << "\" quat=\"" << quat(J.origin.linear()) << "\">\n";
      const std::string in = indent + "  ";
      if (J.type != model::JointType::fixed) {
        // A mimic joint takes no spring (the design gives its master one)
        // and follows its master through an <equality><joint>.
        const int dof = J.dof;
        body << in << "<joint name=\"" << esc(J.name) << "\" type=\""
             << (J.type == model::JointType::revolute ? "hinge" : "slide") << "\" axis=\"" << vec(J.axis.normalized())
             << "\" stiffness=\"" << num(dof >= 0 ? act.stiffness[dof] : 0.0) << "\" springref=\""
             << num(dof >= 0 ? act.rest[dof] : 0.0) << "\"";
        if (J.mimic >= 0)
          equality << "    <joint joint1=\"" << esc(J.name) << "\" joint2=\""
                   << esc(m.joints[static_cast<std::size_t>(J.mimic)].name) << "\" polycoef=\"" << num(J.offset) << " "
                   << num(J.multiplier) << " 0 0 0\"/>\n";
        if (J.lower < J.upper)
          body << " limited=\"true\" range=\"" << num(J.lower) << " " << num(J.upper) << "\"";
        else
          body << " limited=\"false\"";
        body << "/>\n";
        joint_order.push_back(J.name);
      }
      link_geoms(c, in);
      children(c, in);
      body << indent << "</body>\n";
    }
  }
};

}  // namespace

std::string obj_text(const Eigen::MatrixX3d& v, const Eigen::MatrixX3i& f) {
  std::ostringstream o;
  o << "# convex piece written by eigenhand (lib/validate/mjcf_export)\n";
  for (Eigen::Index i = 0; i < v.rows(); ++i) o << "v " << vec(v.row(i).transpose()) << "\n";
  for (Eigen::Index i = 0; i < f.rows(); ++i) o << "f " << f(i, 0) + 1 << " " << f(i, 1) + 1 << " " << f(i, 2) + 1 << "\n";
  return o.str();
}

namespace {

// Hand posture at the start: the springs' rest, clamped to the limits.
void start_posture(Writer& w) {
  const model::HandModel& m = w.m;
  MjcfExport& out = w.out;
  out.start_q = w.act.rest;
  for (int i = 0; i < m.dofs(); ++i) {
    const model::Joint& J = m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(i)])];
    if (J.lower < J.upper) out.start_q[i] = std::clamp(out.start_q[i], J.lower, J.upper);
    out.dof_joints.push_back(J.name);
  }
}

// Tendon sites go into their links' bodies.
void tendon_sites(Writer& w) {
  const model::HandModel& m = w.m;
  for (std::size_t t = 0; t < m.tendons.size(); ++t) {
    const auto& route = w.act.routes[t];
    for (std::size_t k = 0; k < route.points.size(); ++k)
      w.sites[route.links[k]].push_back("<site name=\"" + esc(m.tendons[t].name + "/" + std::to_string(k)) +
                                        "\" pos=\"" + vec(route.points[k]) + "\" size=\"0.0005\"/>");
  }
}

// The object's body (a free joint, its inertia from the density, its convex
// pieces); returns its part of the keyframe's qpos (" x y z qw qx qy qz").
std::string object_body(Writer& w, const MjcfObject& o) {
  const MjcfObject* object = &o;
  const MjcfSettings& s = w.s;
  MjcfExport& out = w.out;
  std::shared_ptr<const Decomposition> d = object->pieces;
  if (!d) d = std::make_shared<Decomposition>(decompose(object->mesh, s.decomposition));
  if (!(d->mass.volume > 0)) throw std::invalid_argument("MJCF export: the object mesh encloses no volume");
  if (!(object->density > 0)) throw std::invalid_argument("MJCF export: the object density must be > 0");
  const Eigen::Isometry3d& T = object->pose;
  const double mass = object->density * d->mass.volume;
  const Eigen::Matrix3d I = object->density * d->mass.inertia;
  w.body << "    <body name=\"object\" pos=\"" << vec(T.translation()) << "\" quat=\"" << quat(T.linear()) << "\">\n";
  w.body << "      <freejoint name=\"object\"/>\n";
  w.body << "      <inertial pos=\"" << vec(d->mass.centroid) << "\" mass=\"" << num(mass) << "\" fullinertia=\""
         << num(I(0, 0)) << " " << num(I(1, 1)) << " " << num(I(2, 2)) << " " << num(I(0, 1)) << " " << num(I(0, 2))
         << " " << num(I(1, 2)) << "\"/>\n";
  int count = 0;
  for (std::size_t k = 0; k < d->pieces.size(); ++k) {
    if (d->pieces[k].hull_volume < 1e-12) continue;  // MuJoCo refuses meshes of no volume
    const std::string mesh = "object/" + std::to_string(k);
    w.mesh_asset(mesh, d->pieces[k].vertices, d->pieces[k].triangles);
    w.body << "      <geom class=\"object\" name=\"object/" << count++ << "\" type=\"mesh\" mesh=\"" << esc(mesh)
           << "\"/>\n";
  }
  w.body << "    </body>\n";
  out.has_object = true;
  out.object_mass = mass;
  out.object_pieces = count;
  out.object_excess = d->excess;
  Eigen::Quaterniond q(T.linear());
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  std::ostringstream k;  // (not " " + std::string: GCC 12's -Wrestrict false positive)
  k << ' ' << vec(T.translation()) << ' ' << num(q.w()) << ' ' << num(q.x()) << ' ' << num(q.y()) << ' ' << num(q.z());
  return k.str();
}

// The tendons (spatial through their sites, fixed over their pulleys) and a
// motor on each.
void tendons_and_motors(Writer& w, std::ostringstream& tendons, std::ostringstream& motors) {
  const model::HandModel& m = w.m;
  MjcfExport& out = w.out;
  out.actuator_motors.assign(m.actuators.size(), {});
  for (const auto& a : m.actuators) out.actuator_forces.push_back(a.force);
  for (std::size_t t = 0; t < m.tendons.size(); ++t) {
    const model::Tendon& T = m.tendons[t];
    const auto& route = w.act.routes[t];
    const double force = m.actuators[static_cast<std::size_t>(T.actuator)].force;
    const std::string range = force > 0 ? " ctrllimited=\"true\" ctrlrange=\"0 " + num(force) + "\"" : " ctrllimited=\"false\"";
    auto motor = [&](const std::string& name, double gear) {
      motors << "    <motor name=\"" << esc(name) << "\" tendon=\"" << esc(name) << "\" gear=\"" << num(gear) << "\""
             << range << "/>\n";
      out.actuator_motors[static_cast<std::size_t>(T.actuator)].push_back(name);
    };
    const bool both = !route.points.empty() && !route.pulleys.empty();
    if (!route.points.empty()) {
      tendons << "    <spatial name=\"" << esc(T.name) << "\" width=\"0.0005\">\n";
      for (std::size_t k = 0; k < route.points.size(); ++k)
        tendons << "      <site site=\"" << esc(T.name + "/" + std::to_string(k)) << "\"/>\n";
      tendons << "    </spatial>\n";
      motor(T.name, -T.ratio);
    }
    if (!route.pulleys.empty()) {
      const std::string name = both ? T.name + "/pulleys" : T.name;
      std::vector<std::pair<int, double>> coef;  // dof, summed radius, in first-appearance order
      for (const auto& p : route.pulleys) {
        auto it = std::find_if(coef.begin(), coef.end(), [&](const auto& c) { return c.first == p.dof; });
        if (it == coef.end())
          coef.emplace_back(p.dof, p.radius);
        else
          it->second += p.radius;
      }
      tendons << "    <fixed name=\"" << esc(name) << "\">\n";
      for (const auto& [dof, r] : coef)
        tendons << "      <joint joint=\"" << esc(out.dof_joints[static_cast<std::size_t>(dof)]) << "\" coef=\"" << num(r)
                << "\"/>\n";
      tendons << "    </fixed>\n";
      motor(name, T.ratio);
    }
  }
}

// The keyframe's qpos in the MJCF's joint order, then the object's.
std::string keyframe_qpos(const Writer& w, const std::string& key_object) {
  const model::HandModel& m = w.m;
  const MjcfExport& out = w.out;
  std::ostringstream key;
  for (std::size_t k = 0; k < w.joint_order.size(); ++k) {
    const int j = m.joint_index(w.joint_order[k]);
    key << (k ? " " : "") << num(m.joints[static_cast<std::size_t>(j)].position(out.start_q));
  }
  std::string qpos = key.str() + key_object;
  if (!qpos.empty() && qpos[0] == ' ') qpos.erase(0, 1);
  return qpos;
}

// The document: header comment, options, defaults, then the parts.
std::string document(const Writer& w, const std::string& tendons, const std::string& motors, const std::string& qpos) {
  const model::HandModel& m = w.m;
  const MjcfSettings& s = w.s;
  const MjcfExport& out = w.out;
  const bool soft = out.contact_model == "soft";
  std::ostringstream x;
  x << "<!-- " << esc(m.name) << " exported by eigenhand (lib/validate/mjcf_export.hpp says what maps to what).\n"
    << "     Units SI; world frame = the hand's base frame; the palm is fixed.\n"
    << "     Design: " << esc(m.design_file) << " -->\n";
  x << "<mujoco model=\"" << esc(m.name) << "\">\n";
  x << "  <compiler angle=\"radian\" inertiafromgeom=\"auto\"/>\n";
  x << "  <option timestep=\"" << num(s.timestep) << "\" gravity=\"" << vec(s.gravity) << "\" impratio=\""
    << num(s.impratio) << "\" cone=\"elliptic\" jacobian=\"dense\" solver=\"Newton\" iterations=\"" << s.iterations
    << "\" tolerance=\"" << num(s.tolerance) << "\" noslip_iterations=\"" << s.noslip_iterations
    << "\" noslip_tolerance=\"" << num(s.noslip_tolerance) << "\">\n";
  x << "    <flag multiccd=\"" << (s.multiccd ? "enable" : "disable") << "\"/>\n";
  x << "  </option>\n";
  x << "  <size njmax=\"600\" nconmax=\"200\"/>\n";
  x << "  <default>\n";
  x << "    <joint damping=\"" << num(s.joint_damping) << "\" armature=\"" << num(s.joint_armature) << "\" solreflimit=\""
    << num(s.limit_timeconst) << " 1\" solimplimit=\"" << num(s.limit_impedance) << " " << num(s.limit_impedance)
    << " 0.001\"/>\n";
  x << "    <geom condim=\"" << (soft ? 4 : 3) << "\" friction=\"" << num(s.friction) << " " << num(soft ? s.torsion : 0.0)
    << " 0\" solref=\"" << num(s.contact_timeconst) << " 1\" solimp=\"" << num(s.contact_impedance) << " "
    << num(s.contact_impedance) << " 0.001\" margin=\"0\"/>\n";
  x << "    <default class=\"hand\"><geom contype=\"1\" conaffinity=\"2\" density=\"" << num(s.link_density)
    << "\" rgba=\"0.7 0.7 0.75 1\"/></default>\n";
  x << "    <default class=\"object\"><geom contype=\"2\" conaffinity=\"1\" rgba=\"0.9 0.5 0.2 1\"/></default>\n";
  x << "  </default>\n";
  if (!w.assets.str().empty()) x << "  <asset>\n" << w.assets.str() << "  </asset>\n";
  x << "  <worldbody>\n" << w.body.str() << "  </worldbody>\n";
  if (!tendons.empty()) x << "  <tendon>\n" << tendons << "  </tendon>\n";
  if (!w.equality.str().empty()) x << "  <equality>\n" << w.equality.str() << "  </equality>\n";
  if (!motors.empty()) x << "  <actuator>\n" << motors << "  </actuator>\n";
  if (!qpos.empty()) x << "  <keyframe>\n    <key name=\"start\" qpos=\"" << qpos << "\"/>\n  </keyframe>\n";
  x << "</mujoco>\n";
  return x.str();
}
}  // namespace

MjcfExport export_mjcf(const model::HandModel& m, const std::vector<double>& values, const MjcfObject* object,
                       const MjcfSettings& s) {
  std::string why;
  if (!s.IsValid(&why)) throw std::invalid_argument("MJCF export: " + why);
  Writer w(m, values, s);
  if (!w.urdf) throw io::InputError(m.urdf_file, 0, "not a valid URDF (urdfdom could not parse it)");
  w.out.contact_model = s.contact_model.empty() ? model::to_string(m.contact_model) : s.contact_model;
  start_posture(w);
  tendon_sites(w);
  // Bodies.
  w.body << "    <body name=\"" << esc(m.links[0].name) << "\">\n";
  w.link_geoms(0, "      ");
  w.children(0, "      ");
  w.body << "    </body>\n";

  const std::string key_object = object ? object_body(w, *object) : std::string();
  std::ostringstream tendons, motors;
  tendons_and_motors(w, tendons, motors);
  w.out.xml = document(w, tendons.str(), motors.str(), keyframe_qpos(w, key_object));
  return w.out;
}

void write_mjcf(const MjcfExport& e, const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : fs::path(".");
  for (const auto& [file, text] : e.files) {
    const fs::path p = dir / file;
    if (p.has_parent_path()) fs::create_directories(p.parent_path());
    io::write_file_atomically(p.string(), text);
  }
  io::write_file_atomically(path, e.xml);
}

void stage_mjcf(io::OutputPlan& plan, const MjcfExport& e, const std::string& path, const std::string& mesh_prefix) {
  namespace fs = std::filesystem;
  plan.put(path, e.xml);
  if (e.files.empty()) return;
  const fs::path dir = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : fs::path(".");
  std::vector<std::string> files;
  for (const auto& f : e.files) files.push_back(f.first.substr(mesh_prefix.size()));
  plan.folder("the mesh folder", (dir / mesh_prefix).string(), files);
  for (const auto& [file, text] : e.files) plan.put((dir / file).string(), text);
}

}  // namespace eigenhand::validate
