#include "lib/model/urdf_structure.hpp"

#include <tinyxml.h>

#include <set>
#include <vector>

#include "lib/io/input_error.hpp"

namespace eigenhand::model {
namespace {

std::string attribute(const TiXmlElement* e, const char* name) {
  const char* v = e ? e->Attribute(name) : nullptr;
  return v ? v : "";
}

// "'a', 'b' and 'c'"
std::string name_list(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + ("'" + names[i] + "'");
  return out;
}

}  // namespace

UrdfLines check_urdf_structure(const std::string& urdf_file, const std::string& text) {
  using io::InputError;
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error())
    throw InputError(urdf_file, doc.ErrorRow(), std::string("not well-formed XML: ") + doc.ErrorDesc());
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw InputError(urdf_file, 0, "no <robot> element: not a URDF");

  UrdfLines lines;
  std::vector<std::string> link_order;
  for (const TiXmlElement* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    const std::string name = attribute(l, "name");
    if (name.empty()) throw InputError(urdf_file, l->Row(), "<link>: no name");
    if (!lines.links.emplace(name, l->Row()).second)
      throw InputError(urdf_file, l->Row(), "link '" + name + "': a second link of that name (line " +
                                                std::to_string(lines.links.at(name)) + " has the first)");
    link_order.push_back(name);
  }
  std::map<std::string, std::string> parent_joint;               // child link -> joint
  std::map<std::string, std::vector<std::string>> child_links;   // parent link -> children
  std::map<std::string, std::string> joint_child;                // joint -> child link
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const std::string name = attribute(j, "name");
    const int row = j->Row();
    if (name.empty()) throw InputError(urdf_file, row, "<joint>: no name");
    if (!lines.joints.emplace(name, row).second)
      throw InputError(urdf_file, row, "joint '" + name + "': a second joint of that name (line " +
                                           std::to_string(lines.joints.at(name)) + " has the first)");
    const std::string parent = attribute(j->FirstChildElement("parent"), "link");
    const std::string child = attribute(j->FirstChildElement("child"), "link");
    for (const auto& [role, link] : {std::pair<const char*, std::string>{"parent", parent}, {"child", child}}) {
      if (link.empty()) throw InputError(urdf_file, row, "joint '" + name + "': no <" + role + " link=...>");
      if (!lines.links.count(link))
        throw InputError(urdf_file, row, "joint '" + name + "': " + role + " link '" + link + "' does not exist");
    }
    if (parent == child) throw InputError(urdf_file, row, "joint '" + name + "': link '" + parent + "' is its own parent");
    if (const auto it = parent_joint.find(child); it != parent_joint.end())
      throw InputError(urdf_file, row, "joint '" + name + "': link '" + child + "' is already the child of joint '" +
                                           it->second + "': a link hangs from one joint only (the links form a tree)");
    parent_joint[child] = name;
    child_links[parent].push_back(child);
    joint_child[name] = child;
  }
  if (link_order.empty()) throw InputError(urdf_file, robot->Row(), "no <link>: a hand needs at least its palm");

  std::vector<std::string> roots;
  for (const std::string& l : link_order)
    if (!parent_joint.count(l)) roots.push_back(l);
  if (roots.size() > 1) {
    std::vector<std::string> others(roots.begin() + 1, roots.end());
    throw InputError(urdf_file, lines.links.at(roots[1]),
                     "links " + name_list(roots) + " have no parent joint: the URDF holds parts not connected to each " +
                         "other (connect " + name_list(others) + " to the hand with a joint, or remove " +
                         (others.size() > 1 ? "them" : "it") + ")");
  }
  // Every link reached from the root; with one parent each, what is left
  // over hangs in cycles of joints that no chain from the root enters.
  std::set<std::string> reached;
  std::vector<std::string> todo(roots.begin(), roots.end());
  while (!todo.empty()) {
    const std::string l = todo.back();
    todo.pop_back();
    if (!reached.insert(l).second) continue;
    for (const std::string& c : child_links[l]) todo.push_back(c);
  }
  std::vector<std::string> detached;
  for (const std::string& l : link_order)
    if (!reached.count(l)) detached.push_back(l);
  if (!detached.empty()) {
    std::vector<std::string> joints;
    for (const std::string& l : detached) joints.push_back(parent_joint.at(l));
    throw InputError(urdf_file, lines.joints.at(joints.front()),
                     "links " + name_list(detached) + " hang in a cycle of joints (" + name_list(joints) + ")" +
                         (roots.empty() ? " and no link is left as the root"
                                        : " detached from the root '" + roots.front() + "'") +
                         ": the links must form one tree from the root (give the cycle's first link a parent on the hand)");
  }
  return lines;
}

}  // namespace eigenhand::model
