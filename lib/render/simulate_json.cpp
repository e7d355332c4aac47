#include "lib/render/simulate_json.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "lib/io/input_error.hpp"

namespace eigenhand::render {
namespace {

using Json = nlohmann::json;

int line_of(const std::string& text, std::size_t byte) {
  int line = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

struct Reader {
  std::string path, text;
  // The line of the first occurrence of "key": a JSON parser keeps no positions, and simulate writes each key once per line.
  int line(const std::string& key, std::size_t from = 0) const {
    const std::size_t at = text.find("\"" + key + "\"", from);
    return at == std::string::npos ? 0 : line_of(text, at);
  }
  [[noreturn]] void fail(const std::string& key, const std::string& reason, std::size_t from = 0) const {
    throw io::InputError(path, line(key, from), key + ": " + reason);
  }
  const Json& need(const Json& j, const std::string& key) const {
    if (!j.is_object() || !j.contains(key)) fail(key, "missing (is this the output of `eigenhand simulate --json`?)");
    return j.at(key);
  }
  Eigen::Vector3d vec3(const Json& j, const std::string& key) const {
    if (!j.is_array() || j.size() != 3) fail(key, "expected 3 numbers");
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) {
      if (!j[static_cast<std::size_t>(k)].is_number()) fail(key, "expected 3 numbers");
      v[k] = j[static_cast<std::size_t>(k)].get<double>();
    }
    if (!v.allFinite()) fail(key, "not finite");
    return v;
  }
};

}  // namespace

SimulatedGrasp read_simulate_json(const std::string& path, const model::HandModel& model,
                                  const SimulatedContactDefaults& defaults) {
  Reader r{path, {}};
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw io::InputError(path, 0, "cannot read the file (check the path)");
    std::ostringstream ss;
    ss << in.rdbuf();
    r.text = ss.str();
  }
  Json j;
  try {
    j = Json::parse(r.text);
  } catch (const Json::parse_error& e) {
    throw io::InputError(path, line_of(r.text, e.byte), std::string("not valid JSON (") + e.what() + ")");
  }
  if (!j.is_object()) throw io::InputError(path, 1, "expected a JSON object (the output of `eigenhand simulate --json`)");
  SimulatedGrasp out;
  const Json& design = r.need(j, "design");
  if (!design.is_string() || design.get<std::string>() != model.name)
    r.fail("design", "the outcome is of design '" + (design.is_string() ? design.get<std::string>() : "?") +
                         "', not of '" + model.name + "' (give its --design)");
  const Json& object = r.need(j, "object");
  if (!object.is_string()) r.fail("object", "expected the mesh file's name");
  out.object_mesh = object.get<std::string>();
  const Json& outcome = r.need(j, "outcome");
  if (!outcome.is_string()) r.fail("outcome", "expected a status");
  out.outcome = outcome.get<std::string>();
  if (j.contains("epsilon") && j["epsilon"].is_number()) out.epsilon = j["epsilon"].get<double>();

  const Json& pose = r.need(j, "object_pose");
  const Eigen::Vector3d p = r.vec3(r.need(pose, "position"), "position");
  const Json& qj = r.need(pose, "quaternion_wxyz");
  if (!qj.is_array() || qj.size() != 4) r.fail("quaternion_wxyz", "expected 4 numbers");
  Eigen::Vector4d qv;
  for (int k = 0; k < 4; ++k) {
    if (!qj[static_cast<std::size_t>(k)].is_number()) r.fail("quaternion_wxyz", "expected 4 numbers");
    qv[k] = qj[static_cast<std::size_t>(k)].get<double>();
  }
  if (!qv.allFinite() || std::abs(qv.norm() - 1.0) > 1e-6) r.fail("quaternion_wxyz", "not a unit quaternion");
  out.object_pose.linear() = Eigen::Quaterniond(qv[0], qv[1], qv[2], qv[3]).normalized().toRotationMatrix();
  out.object_pose.translation() = p;

  pool::Grasp& g = out.grasp;
  g.id = "simulate";
  g.object = out.object_mesh;
  g.object_origin = p;
  g.q = Eigen::VectorXd::Zero(model.dofs());
  const Json& joints = r.need(j, "joints");
  if (!joints.is_object()) r.fail("joints", "expected a map joint -> angle");
  for (const auto& [name, value] : joints.items()) {
    const int ji = model.joint_index(name);
    if (ji < 0 || model.joints[static_cast<std::size_t>(ji)].dof < 0)
      r.fail(name, "the design '" + model.name + "' has no such moving joint");
    if (!value.is_number() || !std::isfinite(value.get<double>())) r.fail(name, "expected a finite angle");
    g.q[model.joints[static_cast<std::size_t>(ji)].dof] = value.get<double>();
  }
  if (j.contains("stops") && j["stops"].is_object())
    for (const auto& [name, side] : j["stops"].items()) {
      const int ji = model.joint_index(name);
      if (ji < 0 || model.joints[static_cast<std::size_t>(ji)].dof < 0) r.fail(name, "no such moving joint", r.text.find("\"stops\""));
      if (!side.is_string() || (side != "upper" && side != "lower")) r.fail(name, "expected upper or lower", r.text.find("\"stops\""));
      g.stops.emplace_back(model.joints[static_cast<std::size_t>(ji)].dof, side == "upper" ? 1 : -1);
    }
  const Json& contacts = r.need(j, "contacts");
  if (!contacts.is_array()) r.fail("contacts", "expected a list");
  std::size_t from = r.text.find("\"contacts\"");
  for (const Json& c : contacts) {
    pool::Contact pc;
    const Json& link = r.need(c, "link");
    if (!link.is_string() || model.link_index(link.get<std::string>()) < 0) r.fail("link", "the design has no such link", from);
    pc.link = model.link_index(link.get<std::string>());
    pc.position = r.vec3(r.need(c, "position"), "position");
    pc.normal = r.vec3(r.need(c, "normal"), "normal");
    if (std::abs(pc.normal.norm() - 1.0) > 1e-6) r.fail("normal", "not a unit vector", from);
    pc.friction = defaults.friction;
    pc.model = defaults.model.value_or(model.contact_model);
    pc.torsion = pc.model == model::ContactModel::soft ? defaults.torsion : 0.0;
    pc.line = r.line("link", from);
    g.contacts.push_back(pc);
    const std::size_t next = r.text.find("\"link\"", from == std::string::npos ? 0 : from + 1);
    from = next == std::string::npos ? from : next + 1;
  }
  return out;
}

}  // namespace eigenhand::render
