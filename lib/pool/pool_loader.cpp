#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <unordered_set>

#include "lib/contact/mesh_soft_contacts.hpp"
#include "lib/io/input_limits.hpp"
#include "lib/io/number_format.hpp"
#include "lib/io/strict_yaml.hpp"
#include "lib/model/physical_ranges.hpp"
#include "lib/pool/contact_geometry_check.hpp"
#include "lib/pool/pool.hpp"
#include "lib/pool/pool_writer.hpp"

namespace eigenhand::pool {
using io::Node;

namespace {

io::SourceSpot spot_of(const Node& n) { return {n.file(), n.line(), n.path()}; }

// ---- soft_model: e_z derived from the contact's geometry and materials
// (thesis ch. 7.3, App. C; lib/contact/soft_finger.hpp) instead of given as `torsion`.

// A radius of curvature (m, negative for concave) or a modulus (Pa) where
// YAML's .inf means flat or rigid; as_double takes finite numbers only.
double read_number_or_inf(const Node& n) {
  if (n.is_scalar()) {
    const std::string s = n.as_string();
    for (const char* inf : {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF"})
      if (s == inf) return std::numeric_limits<double>::infinity();
  }
  return n.as_double();
}

contact::PrincipalRadii read_radii(const Node& n) {
  const auto xs = n.items();
  if (xs.size() != 2) n.fail("expected the 2 principal radii of curvature [R1, R2] (m; .inf for flat, negative for concave)");
  contact::PrincipalRadii r{};
  for (std::size_t i = 0; i < 2; ++i) {
    r[i] = read_number_or_inf(xs[i]);
    if (r[i] == 0) xs[i].fail("a radius of curvature cannot be 0 (.inf for flat, negative for concave)");
  }
  return r;
}

double read_positive(const Node& map, const std::string& key, const char* what, bool allow_inf = false) {
  const Node n = map.at(key);
  const double v = allow_inf ? read_number_or_inf(n) : n.as_double();
  if (!(v > 0)) n.fail(std::string(what) + " must be positive, got " + n.as_string());
  return v;
}

double read_poisson(const Node& map, const std::string& key) {
  const Node n = map.at(key);
  const double v = n.as_double();
  if (!(v > -1.0 && v <= 0.5)) n.fail("Poisson's ratio must lie in (-1, 0.5], got " + n.as_string());
  return v;
}

// The object's principal radii and the angle, from `object_radii` (+ `angle`)
// or fitted to a mesh (thesis §7.3; lib/geometry/curvature.hpp):
//
//   object_mesh: meshes/mug.off        # OFF, OBJ, STL, PLY, in metres; relative to the pool file's folder
//   object_point: [0.01, 0.0, 0.035]  # the contact point, in the mesh file's own coordinates
//   object_patch_radius: 0.004         # optional: fit every vertex within 4 mm of it, or
//   object_patch_vertices: 40          # optional: its 40 nearest vertices (the default)
//   finger_direction: [0.0, 0.0, 1.0]  # optional, instead of `angle`, in the mesh's coordinates
//
// The point is given in the mesh's coordinates, not in the base frame: a
// pool gives no object orientation, principal radii do not depend on the
// pose, and one mesh file then serves every grasp of its object. For the
// same reason the angle cannot come from the grasp's kinematics: it is
// `angle` (rad, between the finger's first principal direction and the
// object's first one, d1, the direction of greatest convexity; default 0) or
// it comes from `finger_direction`, the finger's first principal direction
// expressed in the mesh's coordinates (projected on the tangent plane).
// The fit itself (lib/contact/mesh_soft_contacts.hpp) runs after reading:
// here the radii and the angle are read into `in`, or, with object_mesh, what
// to fit them to is recorded and no mesh is opened.
std::shared_ptr<const contact::ObjectMeshFit> read_object_geometry(const Node& s, contact::SoftFingerInput& in) {
  const auto mesh_n = s.get("object_mesh");
  if (!mesh_n) {
    for (const char* key : {"object_point", "object_patch_radius", "object_patch_vertices", "finger_direction"})
      if (const auto kn = s.get(key)) kn->fail(std::string("'") + key + "' needs 'object_mesh'");
    if (!s.has("object_radii")) s.fail("missing 'object_radii' (the object's principal radii) or 'object_mesh' (a mesh to fit them to)");
    in.object_radii = read_radii(s.at("object_radii"));
    in.angle = io::get_double(s, "angle", 0.0);
    return nullptr;
  }
  if (s.has("object_radii")) mesh_n->fail("give either 'object_radii' or 'object_mesh', not both");
  auto fit = std::make_shared<contact::ObjectMeshFit>();
  const Node point_n = s.at("object_point");
  fit->point = point_n.as_vector3();
  const auto radius_n = s.get("object_patch_radius");
  const auto count_n = s.get("object_patch_vertices");
  if (radius_n && count_n) count_n->fail("give either 'object_patch_radius' or 'object_patch_vertices', not both");
  if (radius_n) fit->settings.radius = read_positive(s, "object_patch_radius", "object_patch_radius (m)");
  if (count_n) {
    fit->settings.vertex_count = count_n->as_int();
    if (fit->settings.vertex_count < 6) count_n->fail("object_patch_vertices must be at least 6 (the fit has 6 unknowns)");
  }
  std::filesystem::path mesh_path = mesh_n->as_string();
  if (mesh_path.is_relative()) mesh_path = std::filesystem::path(s.file()).parent_path() / mesh_path;
  fit->mesh = mesh_path.string();
  const auto dir_n = s.get("finger_direction");
  if (dir_n && s.has("angle")) dir_n->fail("give either 'angle' or 'finger_direction', not both");
  in.angle = io::get_double(s, "angle", 0.0);
  if (dir_n) {
    fit->finger_direction = dir_n->as_vector3();
    fit->direction_at = spot_of(*dir_n);
  }
  fit->mesh_at = spot_of(*mesh_n);
  fit->point_at = spot_of(point_n);
  fit->soft_model_at = spot_of(s);
  return fit;
}

// Reads `soft_model` into k.soft_model and, unless its object geometry is a
// mesh (k.object_mesh, fitted later), derives e_z into k.torsion; a degenerate
// contact (both flat, line contact, ...) is an error at the soft_model's line.
void read_soft_model(const Node& s, Contact& k) {
  s.expect_map({"model", "formula", "load", "finger_radii", "object_radii", "angle", "depth", "modulus", "finger_modulus",
                "finger_poisson", "object_modulus", "object_poisson", "object_mesh", "object_point",
                "object_patch_radius", "object_patch_vertices", "finger_direction"});
  contact::SoftFingerInput in;
  const Node mn = s.at("model");
  if (!contact::soft_model_from_string(mn.as_string(), &in.model)) mn.fail("expected winkler or hertz, got '" + mn.as_string() + "'");
  if (const auto fn = s.get("formula"))
    if (!contact::torsion_formula_from_string(fn->as_string(), &in.formula)) fn->fail("expected thesis or exact, got '" + fn->as_string() + "'");
  in.friction = k.friction;
  in.load = read_positive(s, "load", "load (the contact's normal force, N)");
  in.finger_radii = read_radii(s.at("finger_radii"));
  k.object_mesh = read_object_geometry(s, in);
  const bool winkler = in.model == contact::SoftModel::winkler;
  for (const char* key : {"depth", "modulus", "finger_modulus", "finger_poisson", "object_modulus", "object_poisson"}) {
    const bool winkler_key = std::string(key) == "depth" || std::string(key) == "modulus";
    if (const auto kn = s.get(key); kn && winkler_key != winkler)
      kn->fail(std::string("'") + key + "' belongs to the " + (winkler ? "hertz" : "winkler") + " model, not " + mn.as_string());
  }
  if (winkler) {
    in.depth = read_positive(s, "depth", "depth (layer thickness h, m)");
    in.modulus = read_positive(s, "modulus", "modulus (K, Pa)");
  } else {
    in.finger_modulus = read_positive(s, "finger_modulus", "finger_modulus (Pa, .inf for rigid)", true);
    in.finger_poisson = read_poisson(s, "finger_poisson");
    in.object_modulus = read_positive(s, "object_modulus", "object_modulus (Pa, .inf for rigid)", true);
    in.object_poisson = read_poisson(s, "object_poisson");
  }
  if (!k.object_mesh) k.torsion = contact::derive_torsion(in, spot_of(s));
  k.soft_model = in;
}

std::string range_text(double lo, double hi) {
  return "[" + io::format_significant(lo) + ", " + io::format_significant(hi) + "]";
}

// A position in metres: three finite numbers, each within +-kMaxPositionMetres.
Eigen::Vector3d read_position(const Node& n) {
  const Eigen::Vector3d v = n.as_vector3();
  for (int i = 0; i < 3; ++i)
    if (std::abs(v[i]) > io::limits::kMaxPositionMetres) {
      const Node x = n.items()[static_cast<std::size_t>(i)];
      x.fail("coordinate " + x.as_string() + " m is beyond the position bound: each must lie in " +
             range_text(-io::limits::kMaxPositionMetres, io::limits::kMaxPositionMetres) + " m");
    }
  return v;
}

Contact read_contact(const Node& c, const model::HandModel& m) {
  c.expect_map({"link", "position", "normal", "friction", "model", "torsion", "soft_model"});
  Contact k;
  k.line = c.line();
  const Node ln = c.at("link");
  k.link = m.link_index(ln.as_string());
  if (k.link < 0) ln.fail("design '" + m.name + "' has no link '" + ln.as_string() + "'");
  k.position = read_position(c.at("position"));
  const Node nn = c.at("normal");
  k.normal = nn.as_vector3();
  if (std::abs(k.normal.norm() - 1.0) > 1e-6) nn.fail("normal is not a unit vector (norm " + std::to_string(k.normal.norm()) + ")");
  const Node fn = c.at("friction");
  k.friction = fn.as_double();
  const std::string mu_range = "the coefficient must lie in " + range_text(0.0, io::limits::kMaxFriction);
  if (k.friction < 0) fn.fail("negative friction coefficient " + fn.as_string() + " (" + mu_range + ")");
  if (k.friction > io::limits::kMaxFriction)
    fn.fail("friction coefficient " + fn.as_string() + " is above the bound (" + mu_range + "; at " +
            io::format_significant(io::limits::kMaxFriction) + " the cone's half-angle is already 84.3 degrees)");
  k.model = m.contact_model;
  if (const auto mn = c.get("model"))
    if (!model::contact_model_from_string(mn->as_string(), &k.model)) mn->fail("expected pcwf or soft, got '" + mn->as_string() + "'");
  const auto tn = c.get("torsion");
  const auto sn = c.get("soft_model");
  if (k.model == model::ContactModel::soft) {
    if (tn && sn) sn->fail("give either 'torsion' or 'soft_model', not both");
    if (!tn && !sn)
      c.fail("a soft contact needs 'torsion' (max torsional moment over normal force, m) or 'soft_model' (the geometry and "
             "materials to derive it from)");
    if (sn) {
      read_soft_model(*sn, k);
    } else {
      k.torsion = tn->as_double();
      const std::string ez_range = "e_z must lie in " + range_text(0.0, io::limits::kMaxTorsionMetres) + " m";
      if (k.torsion < 0) tn->fail("negative torsion " + tn->as_string() + " (" + ez_range + ")");
      if (k.torsion > io::limits::kMaxTorsionMetres) tn->fail("torsion " + tn->as_string() + " m is above the bound (" + ez_range + ")");
    }
  } else if (tn) {
    tn->fail("'torsion' applies to soft contacts only");
  } else if (sn) {
    sn->fail("'soft_model' applies to soft contacts only");
  }
  return k;
}

// A posture this close to a limit (rad or m) is at it: a stop may be stated
// there, and a joint there with no stop stated is warned about.
constexpr double kAtLimit = 1e-9;

const char* side_name(int side) { return side > 0 ? "upper" : "lower"; }

// `stops: {JOINT: upper|lower}`: joints resting on a mechanical limit. Each
// must be a moving joint whose posture (already read into out.q) is that
// limit within kAtLimit. Kept in dof order.
void read_stops(const Node& sn, const model::HandModel& m, Grasp& out) {
  if (!sn.is_map()) sn.fail("expected a map of joint names to upper or lower, e.g. {JOINT: upper}");
  for (const auto& [name, v] : sn.entries()) {
    const int j = m.joint_index(name);
    if (j < 0) v.fail("design '" + m.name + "' has no joint '" + name + "'");
    const auto& joint = m.joints[static_cast<std::size_t>(j)];
    if (joint.dof < 0) v.fail("joint '" + name + "' is fixed: only a moving joint rests on a stop");
    const std::string side_text = v.is_scalar() ? v.as_string() : std::string();
    if (side_text != "upper" && side_text != "lower")
      v.fail("joint '" + name + "': expected upper or lower (the limit it rests on), got '" + (v.is_scalar() ? side_text : std::string("a non-scalar")) + "'");
    const int side = side_text == "upper" ? 1 : -1;
    const double limit = side > 0 ? joint.upper : joint.lower;
    const double q = out.q[joint.dof];
    if (!(std::abs(q - limit) <= kAtLimit))
      v.fail("grasp '" + out.id + "': joint '" + name + "' rests on its " + side_text + " stop, but its posture " + format_number(q) +
             " is not its " + side_text + " limit " + format_number(limit) + " (within 1e-9; set the joint to " + format_number(limit) +
             " or drop the stop)");
    out.stops.emplace_back(joint.dof, side);
  }
  std::sort(out.stops.begin(), out.stops.end());
}

Grasp read_grasp(const Node& g, const model::HandModel& m, std::uint64_t max_contacts, std::vector<std::string>& warnings) {
  g.expect_map({"id", "object", "joints", "object_origin", "object_radius", "object_mass", "contacts", "stops"});
  Grasp out;
  out.line = g.line();
  out.id = g.at("id").as_string();
  out.object = g.at("object").as_string();
  out.q = Eigen::VectorXd::Constant(m.dofs(), std::nan(""));
  const Node jn = g.at("joints");
  for (const auto& [name, v] : jn.entries()) {
    const int j = m.joint_index(name);
    if (j < 0) v.fail("design '" + m.name + "' has no joint '" + name + "'");
    const auto& joint = m.joints[static_cast<std::size_t>(j)];
    if (joint.mimic >= 0)  // a pool lists dofs only
      v.fail("joint '" + name + "' mimics '" + m.joints[static_cast<std::size_t>(joint.mimic)].name +
             "': a pool lists dofs only (drop it; its value follows its master's)");
    if (joint.dof < 0) v.fail("joint '" + name + "' is fixed");
    const double q = v.as_double();
    if (q < joint.lower - 1e-9 || q > joint.upper + 1e-9)
      v.fail("joint '" + name + "' value " + std::to_string(q) + " is outside its limits [" + std::to_string(joint.lower) +
             ", " + std::to_string(joint.upper) + "]");
    out.q[joint.dof] = q;
  }
  for (int d = 0; d < m.dofs(); ++d)
    if (std::isnan(out.q[d])) jn.fail("missing joint '" + m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(d)])].name + "'");
  if (const auto sn = g.get("stops")) read_stops(*sn, m, out);
  // A joint exactly at a limit with no stop stated is analysed as free;
  // the reader is told, and no stop is added.
  for (const auto& [name, v] : jn.entries()) {
    const auto& joint = m.joints[static_cast<std::size_t>(m.joint_index(name))];
    const double q = out.q[joint.dof];
    for (const int side : {1, -1}) {
      const double limit = side > 0 ? joint.upper : joint.lower;
      if (!(std::abs(q - limit) <= kAtLimit)) continue;
      if (std::find(out.stops.begin(), out.stops.end(), std::make_pair(joint.dof, side)) != out.stops.end()) continue;
      warnings.push_back(io::InputError(v.file(), v.line(),
                                        v.path() + ": grasp '" + out.id + "': joint '" + name + "' sits at its " + side_name(side) +
                                            " limit " + format_number(limit) + " with no stop stated: analysed as a free joint (add `stops: {" +
                                            name + ": " + side_name(side) + "}` if it rests on the stop)")
                             .what());
      break;
    }
  }
  out.object_origin = read_position(g.at("object_origin"));
  if (const auto r = g.get("object_radius")) {
    out.object_radius = r->as_double();
    if (!(*out.object_radius > 0) || *out.object_radius > io::limits::kMaxPositionMetres)
      r->fail("object_radius must be positive and at most " + io::format_significant(io::limits::kMaxPositionMetres) + " m, got " + r->as_string());
  }
  if (const auto w = g.get("object_mass")) {
    out.object_mass = w->as_double();
    if (!(*out.object_mass > 0) || *out.object_mass > model::kMaxObjectMass)
      w->fail("object_mass must be positive and at most " + io::format_significant(model::kMaxObjectMass) + " kg, got " + w->as_string());
  }
  const Node cn = g.at("contacts");
  if (cn.item_count() > max_contacts)
    cn.fail("the grasp has " + std::to_string(cn.item_count()) + " contacts; at most " + std::to_string(max_contacts) +
            " (the limit) per grasp");
  const auto contacts = cn.items();
  out.contacts.reserve(contacts.size());
  for (const Node& c : contacts) out.contacts.push_back(read_contact(c, m));
  return out;
}

const std::initializer_list<const char*> kPoolKeys = {"format", "design", "friction_edges", "grasps"};

// The top-level entries other than `grasps`; each is checked as soon as it is
// read (and again on the whole root: a key given only after the grasps).
void read_root_value(const std::string& key, const Node& value, const model::HandModel& m, Pool& p) {
  if (key == "format") {
    if (value.as_string() != "eigenhand-pool/1")
      value.fail("unsupported format '" + value.as_string() + "' (expected eigenhand-pool/1)");
  } else if (key == "design") {
    p.design = value.as_string();
    if (p.design != m.name) value.fail("pool is for design '" + p.design + "', not '" + m.name + "'");
  } else if (key == "friction_edges") {
    p.friction_edges = value.as_int();
    if (p.friction_edges < 3 || p.friction_edges > 64) value.fail("friction_edges must be between 3 and 64");
  }
}

}  // namespace

// The pool is read grasp by grasp (io::Node::load_file with a streamed
// `grasps`): only one grasp's YAML is held at a time, next to the compact
// structs already read.
Pool read_pool(const std::string& path, const model::HandModel& m, const PoolLoadOptions& caps) {
  Pool p;
  ContactGeometryCheck geometry(m, caps.check_geometry);
  p.file = path;
  std::unordered_set<std::string> ids;
  Node::Streamed streamed;
  streamed.key = "grasps";
  streamed.on_root_key = [&](const Node& key) {
    const std::string k = (key.is_scalar() ? key.as_string() : std::string());
    for (const char* a : kPoolKeys)
      if (k == a) return;
    std::string list;
    for (const char* a : kPoolKeys) list += std::string(list.empty() ? "" : ", ") + a;
    key.fail("unknown key '" + k + "' (allowed: " + list + ")");
  };
  streamed.on_root_value = [&](const Node& key, const Node& value) { read_root_value((key.is_scalar() ? key.as_string() : std::string()), value, m, p); };
  streamed.on_item = [&](const Node& g, std::uint32_t index) {
    if (index >= caps.grasps) g.fail("the pool holds more than " + std::to_string(caps.grasps) + " grasps (the limit; split it)");
    Grasp grasp = read_grasp(g, m, caps.contacts_per_grasp, p.warnings);
    if (!ids.insert(grasp.id).second) g.at("id").fail("duplicate grasp id '" + grasp.id + "'");
    geometry.check(path, grasp);
    p.grasps.push_back(std::move(grasp));
  };
  streamed.on_restart = [&] {
    p.grasps.clear();
    p.warnings.clear();
    ids.clear();
  };
  const Node root = Node::load_file(path, streamed);
  root.expect_map(kPoolKeys);
  for (const char* key : {"format", "design"}) read_root_value(key, root.at(key), m, p);
  if (const auto fe = root.get("friction_edges")) read_root_value("friction_edges", *fe, m, p);
  const Node gn = root.at("grasps");
  if (!gn.is_sequence()) gn.fail("expected a list");
  if (p.grasps.empty()) gn.fail("the pool holds no grasps");
  return p;
}

void resolve_mesh_soft_contacts(Pool& pool, contact::ObjectMeshes& meshes) {
  for (Grasp& g : pool.grasps)
    for (Contact& c : g.contacts)
      if (c.object_mesh && c.soft_model) c.torsion = contact::resolve_mesh_soft_contact(*c.object_mesh, meshes, *c.soft_model);
}

Pool load_pool(const std::string& path, const model::HandModel& m, const PoolLoadOptions& caps) {
  Pool p = read_pool(path, m, caps);
  contact::ObjectMeshes meshes;
  resolve_mesh_soft_contacts(p, meshes);
  return p;
}

}  // namespace eigenhand::pool
