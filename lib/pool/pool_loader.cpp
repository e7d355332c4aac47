#include <cmath>
#include <set>

#include "lib/io/strict_yaml.hpp"
#include "lib/pool/pool.hpp"

namespace eigenhand::pool {
using io::Node;

namespace {

Contact read_contact(const Node& c, const model::HandModel& m) {
  c.expect_map({"link", "position", "normal", "friction", "model", "torsion"});
  Contact k;
  k.line = c.line();
  const Node ln = c.at("link");
  k.link = m.link_index(ln.as_string());
  if (k.link < 0) ln.fail("design '" + m.name + "' has no link '" + ln.as_string() + "'");
  k.position = c.at("position").as_vector3();
  const Node nn = c.at("normal");
  k.normal = nn.as_vector3();
  if (std::abs(k.normal.norm() - 1.0) > 1e-6) nn.fail("normal is not a unit vector (norm " + std::to_string(k.normal.norm()) + ")");
  const Node fn = c.at("friction");
  k.friction = fn.as_double();
  if (k.friction < 0) fn.fail("negative friction coefficient");
  k.model = m.contact_model;
  if (const auto mn = c.get("model"))
    if (!model::contact_model_from_string(mn->as_string(), &k.model)) mn->fail("expected pcwf or soft, got '" + mn->as_string() + "'");
  const auto tn = c.get("torsion");
  if (k.model == model::ContactModel::soft) {
    if (!tn) c.fail("a soft contact needs 'torsion' (max torsional moment over normal force, m)");
    k.torsion = tn->as_double();
    if (k.torsion < 0) tn->fail("negative torsion");
  } else if (tn) {
    tn->fail("'torsion' applies to soft contacts only");
  }
  return k;
}

Grasp read_grasp(const Node& g, const model::HandModel& m) {
  g.expect_map({"id", "object", "joints", "object_origin", "object_radius", "contacts"});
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
    if (joint.dof < 0) v.fail("joint '" + name + "' is fixed");
    const double q = v.as_double();
    if (q < joint.lower - 1e-9 || q > joint.upper + 1e-9)
      v.fail("joint '" + name + "' value " + std::to_string(q) + " is outside its limits [" + std::to_string(joint.lower) +
             ", " + std::to_string(joint.upper) + "]");
    out.q[joint.dof] = q;
  }
  for (int d = 0; d < m.dofs(); ++d)
    if (std::isnan(out.q[d])) jn.fail("missing joint '" + m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(d)])].name + "'");
  out.object_origin = g.at("object_origin").as_vector3();
  if (const auto r = g.get("object_radius")) {
    out.object_radius = r->as_double();
    if (!(*out.object_radius > 0)) r->fail("object_radius must be positive");
  }
  for (const Node& c : g.at("contacts").items()) out.contacts.push_back(read_contact(c, m));
  return out;
}

}  // namespace

Pool load_pool(const std::string& path, const model::HandModel& m) {
  const Node root = Node::load_file(path);
  root.expect_map({"format", "design", "friction_edges", "grasps"});
  const Node fmt = root.at("format");
  if (fmt.as_string() != "eigenhand-pool/1") fmt.fail("unsupported format '" + fmt.as_string() + "' (expected eigenhand-pool/1)");
  Pool p;
  p.file = path;
  const Node dn = root.at("design");
  p.design = dn.as_string();
  if (p.design != m.name) dn.fail("pool is for design '" + p.design + "', not '" + m.name + "'");
  if (const auto fe = root.get("friction_edges")) {
    p.friction_edges = fe->as_int();
    if (p.friction_edges < 3 || p.friction_edges > 64) fe->fail("friction_edges must be between 3 and 64");
  }
  const Node gn = root.at("grasps");
  std::set<std::string> ids;
  for (const Node& g : gn.items()) {
    Grasp grasp = read_grasp(g, m);
    if (!ids.insert(grasp.id).second) g.at("id").fail("duplicate grasp id '" + grasp.id + "'");
    p.grasps.push_back(std::move(grasp));
  }
  if (p.grasps.empty()) gn.fail("the pool holds no grasps");
  return p;
}

}  // namespace eigenhand::pool
