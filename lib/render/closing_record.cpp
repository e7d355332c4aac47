#include "lib/render/closing_record.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "lib/io/input_error.hpp"

namespace eigenhand::render {
namespace {

using nlohmann::json;

std::string read_text(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw io::InputError(path, 0, "cannot read the " + what + " (check the path)");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

[[noreturn]] void fail(const std::string& file, const std::string& field, const std::string& reason) {
  throw io::InputError(file, 0, field + ": " + reason);
}

double number(const std::string& file, const json& v, const std::string& field) {
  if (!v.is_number() || !std::isfinite(v.get<double>())) fail(file, field, "must be a finite number");
  return v.get<double>();
}

Eigen::Vector3d vec3(const std::string& file, const json& v, const std::string& field) {
  if (!v.is_array() || v.size() != 3) fail(file, field, "must be an array of 3 numbers");
  return {number(file, v[0], field + "[0]"), number(file, v[1], field + "[1]"), number(file, v[2], field + "[2]")};
}

const json& member(const std::string& file, const json& o, const std::string& key, const std::string& at = "") {
  const std::string field = at.empty() ? key : at + "." + key;
  if (!o.is_object() || !o.contains(key)) fail(file, field, "missing (is this the --json of eigenhand simulate?)");
  return o.at(key);
}

// The model's dof index of each joint name.
int dof_of(const model::HandModel& m, const std::string& joint) {
  const int j = m.joint_index(joint);
  for (int d = 0; d < m.dofs(); ++d)
    if (m.dof_joints[static_cast<std::size_t>(d)] == j) return d;
  return -1;
}

std::string dof_names(const model::HandModel& m) {
  std::string s;
  for (int d = 0; d < m.dofs(); ++d)
    s += (d ? ", " : "") + m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(d)])].name;
  return s;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',') out.emplace_back();
    else if (c != '\r') out.back() += c;
  }
  return out;
}

}  // namespace

ClosingRecord read_closing_json(const std::string& path, const model::HandModel& m, double friction) {
  const std::string text = read_text(path, "closing (--json of eigenhand simulate)");
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    const std::size_t at = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    throw io::InputError(path, 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n')),
                         std::string("not JSON: ") + e.what());
  }
  ClosingRecord r;
  const json& object = member(path, j, "object");
  const json& outcome = member(path, j, "outcome");
  if (!object.is_string() || !outcome.is_string()) fail(path, "object, outcome", "must be strings");
  r.object = object.get<std::string>();
  r.outcome = outcome.get<std::string>();

  const json& pose = member(path, j, "object_pose");
  const Eigen::Vector3d p = vec3(path, member(path, pose, "position", "object_pose"), "object_pose.position");
  const json& wxyz = member(path, pose, "quaternion_wxyz", "object_pose");
  if (!wxyz.is_array() || wxyz.size() != 4) fail(path, "object_pose.quaternion_wxyz", "must be an array of 4 numbers");
  Eigen::Quaterniond quat(number(path, wxyz[0], "object_pose.quaternion_wxyz[0]"),
                          number(path, wxyz[1], "object_pose.quaternion_wxyz[1]"),
                          number(path, wxyz[2], "object_pose.quaternion_wxyz[2]"),
                          number(path, wxyz[3], "object_pose.quaternion_wxyz[3]"));
  if (!(std::abs(quat.norm() - 1.0) < 1e-6)) fail(path, "object_pose.quaternion_wxyz", "must be a unit quaternion");
  r.object_pose.linear() = quat.normalized().toRotationMatrix();
  r.object_pose.translation() = p;

  const json& joints = member(path, j, "joints");
  r.q = Eigen::VectorXd::Zero(m.dofs());
  for (int d = 0; d < m.dofs(); ++d) {
    const std::string& name = m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(d)])].name;
    if (!joints.is_object() || !joints.contains(name))
      fail(path, "joints." + name, "missing: the design " + m.name + " moves the joints " + dof_names(m) +
                                       " (give the --design that simulate closed)");
    r.q[d] = number(path, joints.at(name), "joints." + name);
  }

  const json& contacts = member(path, j, "contacts");
  if (!contacts.is_array()) fail(path, "contacts", "must be an array");
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const std::string at = "contacts[" + std::to_string(k) + "]";
    const json& c = contacts[k];
    const json& link = member(path, c, "link", at);
    pool::Contact pc;
    pc.link = link.is_string() ? m.link_index(link.get<std::string>()) : -1;
    if (pc.link < 0) fail(path, at + ".link", link.dump() + " is not a link of the design " + m.name);
    pc.position = vec3(path, member(path, c, "position", at), at + ".position");
    pc.normal = vec3(path, member(path, c, "normal", at), at + ".normal");
    if (!(pc.normal.norm() > 0.5)) fail(path, at + ".normal", "must be a unit vector");
    pc.normal.normalize();
    pc.friction = friction;
    r.contacts.push_back(pc);
    r.normal_forces.push_back(c.contains("normal_force") && c["normal_force"].is_number()
                                  ? number(path, c["normal_force"], at + ".normal_force")
                                  : std::numeric_limits<double>::quiet_NaN());
  }
  // The closing's own numbers, with their units in the keys (null ones left out).
  for (const auto& [key, name] : std::vector<std::pair<std::string, std::string>>{{"epsilon", "epsilon"},
                                                                                   {"max_unbalance", "max_unbalance_N"},
                                                                                   {"final_unbalance", "final_unbalance_N"},
                                                                                   {"actuation", "actuation"},
                                                                                   {"min_distance", "min_distance_m"}})
    if (j.contains(key) && j[key].is_number()) r.numbers.emplace_back(name, number(path, j[key], key));
  return r;
}

std::vector<ClosingStep> read_closing_trace(const std::string& path, const model::HandModel& m) {
  std::istringstream in(read_text(path, "closing trace (--trace of eigenhand simulate)"));
  std::string line;
  if (!std::getline(in, line)) throw io::InputError(path, 1, "empty file, expected the header step,actuation,...");
  const std::vector<std::string> header = split_csv_line(line);
  const std::vector<std::string> fixed = {"step", "actuation", "tension", "contacts"};
  if (header.size() < fixed.size() || !std::equal(fixed.begin(), fixed.end(), header.begin()))
    throw io::InputError(path, 1, "header: must start with step,actuation,tension,contacts (the --trace of eigenhand simulate)");
  std::vector<int> dof;  // column -> dof
  for (std::size_t c = fixed.size(); c < header.size(); ++c) {
    dof.push_back(dof_of(m, header[c]));
    if (dof.back() < 0)
      throw io::InputError(path, 1, "header: '" + header[c] + "' is not a moving joint of the design " + m.name +
                                        " (its joints: " + dof_names(m) + ")");
  }
  if (static_cast<int>(dof.size()) != m.dofs())
    throw io::InputError(path, 1, "header: " + std::to_string(dof.size()) + " joint columns, the design " + m.name +
                                      " moves " + std::to_string(m.dofs()) + " (" + dof_names(m) + ")");
  std::vector<ClosingStep> steps;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> f = split_csv_line(line);
    if (f.size() != header.size())
      throw io::InputError(path, n, std::to_string(f.size()) + " fields, the header has " + std::to_string(header.size()));
    const auto value = [&](std::size_t c) {
      std::size_t used = 0;
      double v = std::numeric_limits<double>::quiet_NaN();
      try {
        v = std::stod(f[c], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != f[c].size() || f[c].empty() || !std::isfinite(v))
        throw io::InputError(path, n, header[c] + ": '" + f[c] + "' is not a finite number");
      return v;
    };
    ClosingStep s;
    s.actuation = value(1);
    s.q = Eigen::VectorXd::Zero(m.dofs());
    for (std::size_t c = 0; c < dof.size(); ++c) s.q[dof[c]] = value(fixed.size() + c);
    steps.push_back(std::move(s));
  }
  if (steps.empty()) throw io::InputError(path, 2, "no steps after the header");
  return steps;
}

}  // namespace eigenhand::render
