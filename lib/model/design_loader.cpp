#include "lib/model/design_loader.hpp"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>

#include "lib/model/urdf_pose.hpp"
#include "lib/io/number_format.hpp"
#include "lib/io/strict_yaml.hpp"
#include "lib/io/xml_text.hpp"
#include "lib/model/package_path.hpp"
#include "lib/model/physical_ranges.hpp"
#include "lib/model/urdf_structure.hpp"

namespace eigenhand::model {
namespace fs = std::filesystem;
using io::InputError;
using io::Node;

namespace {

// Whether a YAML file's top level holds `format: eigenhand-design/1`: a
// line scan, so that a broken neighbour (or a pool or spec) beside the design
// neither counts nor stops the load.
bool is_design_yaml(const fs::path& f) {
  std::ifstream in(f);
  std::string line;
  for (int n = 0; n < 200 && std::getline(in, line); ++n) {
    if (line.rfind("format:", 0) != 0) continue;
    std::string v = line.substr(7);
    if (const auto hash = v.find('#'); hash != std::string::npos) v.erase(hash);
    v.erase(0, v.find_first_not_of(" \t\"'"));
    v.erase(v.find_last_not_of(" \t\r\"'") + 1);
    return v == "eigenhand-design/1";
  }
  return false;
}

}  // namespace

std::string resolve_design_file(const std::string& path) {
  // error_code forms throughout: a name too long or a folder that cannot be
  // searched is bad input (the caller's "cannot open"), not an internal error.
  std::error_code ec;
  const fs::path p(path);
  if (!fs::is_directory(p, ec)) return path;
  // The folder's one design YAML, whatever its name: a .yaml or .yml file
  // whose top level says format: eigenhand-design/1.
  std::vector<std::string> designs;
  for (fs::directory_iterator it(p, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path f = it->path();
    if (f.extension() != ".yaml" && f.extension() != ".yml") continue;
    std::error_code fec;
    if (fs::is_regular_file(f, fec) && is_design_yaml(f)) designs.push_back(f.string());
  }
  if (ec) throw InputError(path, 0, "cannot list the folder: " + ec.message());
  std::sort(designs.begin(), designs.end());
  if (designs.size() == 1) return designs[0];
  if (designs.empty())
    throw InputError(path, 0, "folder holds no design YAML (a .yaml file with format: eigenhand-design/1)");
  std::string list;
  for (const auto& d : designs) list += (list.empty() ? "" : ", ") + fs::path(d).filename().string();
  throw InputError(path, 0, "folder holds " + std::to_string(designs.size()) + " design YAMLs (" + list +
                                "): name one (--design " + (p / fs::path(designs[0]).filename()).string() + ")");
}

namespace {

// A <mimic> joint follows its master, q = multiplier q_master + offset. The
// master must be a moving joint that mimics none (no chains). The mimic
// joint's own limits narrow its master's range to the postures that keep it
// inside them, so every check of the master's limits keeps both in range.
void resolve_mimics(const std::string& urdf_file, const std::function<int(const std::string&)>& joint_line,
                    const std::map<std::string, std::string>& mimics, HandModel& m) {
  for (const auto& [name, master_name] : mimics) {
    Joint& j = m.joints[static_cast<std::size_t>(m.joint_index(name))];
    const int line = joint_line(name);
    const int mi = m.joint_index(master_name);
    if (mi < 0) throw InputError(urdf_file, line, "joint '" + name + "': mimics unknown joint '" + master_name + "'");
    Joint& master = m.joints[static_cast<std::size_t>(mi)];
    if (master.type == JointType::fixed)
      throw InputError(urdf_file, line, "joint '" + name + "': mimics fixed joint '" + master_name + "' (mimic a moving joint)");
    if (mimics.count(master_name))
      throw InputError(urdf_file, line,
                       "joint '" + name + "': mimics '" + master_name + "', itself a mimic joint (name its master '" +
                           mimics.at(master_name) + "' instead, with the multipliers and offsets composed)");
    j.mimic = mi;
    j.mimic_dof = master.dof;
    if (j.lower <= -1e300 && j.upper >= 1e300) continue;  // continuous: no limits to keep
    if (j.multiplier == 0.0) {
      if (j.offset < j.lower || j.offset > j.upper)
        throw InputError(urdf_file, line, "joint '" + name + "': mimic offset " + io::format_significant(j.offset) +
                                              " with multiplier 0 lies outside its limits");
      continue;
    }
    double lo = (j.lower - j.offset) / j.multiplier, hi = (j.upper - j.offset) / j.multiplier;
    if (lo > hi) std::swap(lo, hi);
    master.lower = std::max(master.lower, lo);
    master.upper = std::min(master.upper, hi);
    if (master.lower > master.upper)
      throw InputError(urdf_file, line,
                       "joint '" + name + "': no posture of its master '" + master_name +
                           "' keeps both joints inside their limits (widen the limits, or change the mimic offset)");
  }
}

void load_kinematics(const std::string& urdf_file, HandModel& m) {
  const std::string text = io::read_xml_text(urdf_file);
  const UrdfLines lines = check_urdf_structure(urdf_file, text);
  auto joint_line = [&](const std::string& name) {
    const auto it = lines.joints.find(name);
    return it == lines.joints.end() ? 0 : it->second;
  };
  const urdf::ModelInterfaceSharedPtr u = urdf::parseURDF(text);
  if (!u) throw InputError(urdf_file, 0, "not a valid URDF (urdfdom could not parse it)");
  const urdf::LinkConstSharedPtr root = u->getRoot();
  if (!root) throw InputError(urdf_file, 0, "URDF has no root link");
  m.links.push_back(Link{root->name, -1});
  // urdfdom lets a joint whose parent is its own child (or a longer loop)
  // through; walking it would recurse until the stack overflows (fuzz finding
  // finding 18). A hand is a tree: every link is reached once, and no chain is
  // deeper than this.
  constexpr int kMaxDepth = 1000;
  std::set<std::string> reached = {root->name};
  std::map<std::string, std::string> mimics;  // mimic joint -> its master's name
  // Depth first, children in joint-name order: a stable order for postures.
  std::function<void(const urdf::LinkConstSharedPtr&, int, int)> visit = [&](const urdf::LinkConstSharedPtr& link, int li,
                                                                             int depth) {
    if (depth > kMaxDepth)
      throw InputError(urdf_file, 0, "link '" + link->name + "' lies more than " + std::to_string(kMaxDepth) + " joints from the root");
    std::vector<urdf::JointSharedPtr> children = link->child_joints;
    std::sort(children.begin(), children.end(), [](const auto& a, const auto& b) { return a->name < b->name; });
    for (const auto& uj : children) {
      Joint j;
      j.name = uj->name;
      j.parent_link = li;
      j.origin = to_isometry(uj->parent_to_joint_origin_transform);
      switch (uj->type) {
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS: j.type = JointType::revolute; break;
        case urdf::Joint::PRISMATIC: j.type = JointType::prismatic; break;
        case urdf::Joint::FIXED: j.type = JointType::fixed; break;
        default: throw InputError(urdf_file, joint_line(uj->name), "joint '" + uj->name + "': only revolute, continuous, prismatic and fixed joints are supported");
      }
      if (j.type != JointType::fixed) {
        Eigen::Vector3d a(uj->axis.x, uj->axis.y, uj->axis.z);
        if (!(a.norm() > 1e-12)) throw InputError(urdf_file, joint_line(uj->name), "joint '" + uj->name + "': zero axis");
        j.axis = a.normalized();
        if (uj->type == urdf::Joint::CONTINUOUS || !uj->limits) {
          j.lower = -1e300;
          j.upper = 1e300;
        } else {
          j.lower = uj->limits->lower;
          j.upper = uj->limits->upper;
          if (j.lower > j.upper) throw InputError(urdf_file, joint_line(uj->name), "joint '" + uj->name + "': lower limit above upper limit");
        }
        if (uj->mimic) {
          // Resolved once every joint is known (the master may come later).
          mimics[j.name] = uj->mimic->joint_name;
          j.multiplier = uj->mimic->multiplier;
          j.offset = uj->mimic->offset;
          if (!std::isfinite(j.multiplier) || !std::isfinite(j.offset))
            throw InputError(urdf_file, joint_line(uj->name), "joint '" + uj->name + "': mimic multiplier and offset must be finite");
        } else {
          j.dof = static_cast<int>(m.dof_joints.size());
          m.dof_joints.push_back(static_cast<int>(m.joints.size()));
        }
      }
      const urdf::LinkConstSharedPtr child = u->getLink(uj->child_link_name);
      if (!child) throw InputError(urdf_file, joint_line(uj->name), "joint '" + uj->name + "': child link '" + uj->child_link_name + "' does not exist");
      if (!reached.insert(child->name).second)
        throw InputError(urdf_file, joint_line(uj->name),
                         "joint '" + uj->name + "' leads back to link '" + child->name +
                             "', already reached from the root: the links must form a tree, without loops");
      j.child_link = static_cast<int>(m.links.size());
      m.links.push_back(Link{child->name, static_cast<int>(m.joints.size())});
      m.joints.push_back(j);
      visit(child, j.child_link, depth + 1);
    }
  };
  visit(root, 0, 0);
  resolve_mimics(urdf_file, joint_line, mimics, m);
}

LinearExpr read_expr(const Node& n, HandModel& m) {
  LinearExpr e;
  std::string why;
  if (!n.is_scalar()) n.fail("expected a number or a linear expression of parameters");
  std::vector<bool> free;
  free.reserve(m.parameters.size());
  for (const auto& p : m.parameters) free.push_back(p.free);
  if (!parse_linear_expr(n.as_string(), m.parameter_index, m.parameter_values(), free, &e, &why)) n.fail(why);
  for (int p : e.folded) m.parameters[static_cast<std::size_t>(p)].folded = true;
  for (int p : e.folded) m.parameters[static_cast<std::size_t>(p)].used = true;
  for (const auto& [p, c] : e.terms) m.parameters[static_cast<std::size_t>(p)].used = true;
  return e;
}

void load_parameters(const Node& root, HandModel& m) {
  const auto params = root.get("parameters");
  if (!params) return;
  for (const auto& [name, p] : params->entries()) {
    p.expect_map({"value", "free", "min", "max"});
    Parameter par;
    par.name = name;
    const Node vn = p.at("value");
    par.value = vn.as_double();
    par.value_offset = vn.offset();
    par.value_length = static_cast<int>(vn.as_string().size());
    if (const auto f = p.get("free")) par.free = f->as_bool();
    if (const auto lo = p.get("min")) par.min = lo->as_double();
    if (const auto hi = p.get("max")) par.max = hi->as_double();
    if (par.min > par.max) p.fail("min " + std::to_string(par.min) + " is above max " + std::to_string(par.max));
    if (par.value < par.min || par.value > par.max) p.fail("value lies outside [min, max]");
    m.parameter_index[name] = static_cast<int>(m.parameters.size());
    m.parameters.push_back(par);
  }
}

void apply_overrides(const Node& root, const std::map<std::string, double>& overrides, HandModel& m) {
  const auto params = root.get("parameters");
  auto line_of = [&](const std::string& name) {
    if (params && params->is_map())
      for (const auto& [k, v] : params->entries())
        if (k == name) return v.line();
    return params ? params->line() : 0;
  };
  for (const auto& [name, value] : overrides) {
    const auto it = m.parameter_index.find(name);
    if (it == m.parameter_index.end())
      throw InputError(m.design_file, params ? params->line() : 0,
                       "override of unknown parameter '" + name + "' (design '" + m.name + "' has no such parameter)");
    Parameter& p = m.parameters[static_cast<std::size_t>(it->second)];
    if (!std::isfinite(value)) throw InputError(m.design_file, line_of(name), "override of '" + name + "' is not finite");
    if (value < p.min || value > p.max)
      throw InputError(m.design_file, line_of(name),
                       "override " + name + " = " + std::to_string(value) + " lies outside [" + std::to_string(p.min) +
                           ", " + std::to_string(p.max) + "]");
    p.value = value;
  }
}

// `links:`: a link's length is the distance from its joint to its one child
// joint. It enters the kinematics nonlinearly, so no free parameter may
// appear in it (a sweep or a search varies it by reloading with overrides).
void load_link_lengths(const Node& root, HandModel& m) {
  const auto links = root.get("links");
  if (!links) return;
  for (const auto& [name, ln] : links->entries()) {
    ln.expect_map({"length"});
    const int l = m.link_index(name);
    if (l < 0) ln.fail("unknown link '" + name + "'");
    std::vector<int> children;
    for (std::size_t j = 0; j < m.joints.size(); ++j)
      if (m.joints[j].parent_link == l) children.push_back(static_cast<int>(j));
    if (children.size() != 1)
      ln.fail("link '" + name + "' has " + std::to_string(children.size()) +
              " child joints: a length is defined for a link with exactly one");
    Joint& child = m.joints[static_cast<std::size_t>(children[0])];
    const double old_length = child.origin.translation().norm();
    if (!(old_length > 1e-9)) ln.fail("link '" + name + "': its child joint '" + child.name + "' sits at its origin: no length to scale");
    const Node len = ln.at("length");
    const LinearExpr e = read_expr(len, m);
    for (const auto& [p, c] : e.terms)
      if (m.parameters[static_cast<std::size_t>(p)].free)
        len.fail("parameter '" + m.parameters[static_cast<std::size_t>(p)].name +
                 "' is free: a link length enters the kinematics nonlinearly, so it cannot be free for the design QP "
                 "(give it free: false and sweep or search it)");
    for (const auto& [p, c] : e.terms) m.parameters[static_cast<std::size_t>(p)].folded = true;
    const double length = e.evaluate(m.parameter_values());
    if (!(length > 0 && std::isfinite(length))) len.fail("length must be positive, got " + std::to_string(length));
    Link& link = m.links[static_cast<std::size_t>(l)];
    link.stretch_axis = child.origin.translation() / old_length;
    link.stretch = length / old_length;
    child.origin.translation() = length * link.stretch_axis;
  }
}

// A coordinate expression of a routing point on a stretched link: p_k +
// (s - 1) u_k (u . p), linear in the point's expressions.
LinearExpr stretched(const Link& link, const LinearExpr* xyz[3], int k) {
  LinearExpr out = *xyz[k];
  const double f = (link.stretch - 1.0) * link.stretch_axis[k];
  for (int i = 0; i < 3; ++i) {
    const double c = f * link.stretch_axis[i];
    if (c == 0.0) continue;
    out.constant += c * xyz[i]->constant;
    for (const auto& [p, coefficient] : xyz[i]->terms) out.terms.emplace_back(p, c * coefficient);
  }
  return out;
}

void load_actuation(const Node& root, HandModel& m) {
  m.springs.assign(static_cast<std::size_t>(m.dofs()), Spring{LinearExpr::number(0), LinearExpr::number(0)});
  std::vector<bool> sprung(static_cast<std::size_t>(m.dofs()), false);
  const auto springs = root.get("springs");
  if (springs) {
    for (const auto& [name, s] : springs->entries()) {
      const int j = m.joint_index(name);
      if (j < 0) s.fail("unknown joint '" + name + "'");
      const Joint& joint = m.joints[static_cast<std::size_t>(j)];
      if (joint.mimic >= 0)
        s.fail("joint '" + name + "' mimics '" + m.joints[static_cast<std::size_t>(joint.mimic)].name +
               "' and has no dof of its own: give the spring to '" + m.joints[static_cast<std::size_t>(joint.mimic)].name +
               "' (a spring k, rest r on the mimic joint acts on its master as stiffness multiplier^2 k, rest (r - offset) / multiplier)");
      if (joint.dof < 0) s.fail("joint '" + name + "' is fixed and takes no spring");
      if (sprung[static_cast<std::size_t>(joint.dof)]) s.fail("joint '" + name + "' has two springs");
      sprung[static_cast<std::size_t>(joint.dof)] = true;
      s.expect_map({"stiffness", "rest"});
      Spring sp{read_expr(s.at("stiffness"), m), LinearExpr::number(0)};
      if (const auto r = s.get("rest")) sp.rest = read_expr(*r, m);
      const double k = sp.stiffness.evaluate(m.parameter_values());
      if (k < 0) s.fail("negative stiffness " + io::format_significant(k) + " (a spring's stiffness must be >= 0)");
      if (!(k <= kMaxStiffness))
        s.fail("stiffness " + io::format_significant(k) + " is outside [0, " + io::format_significant(kMaxStiffness) +
               "] N m/rad (N/m for a prismatic joint): give a physical stiffness");
      m.springs[static_cast<std::size_t>(m.joints[static_cast<std::size_t>(j)].dof)] = sp;
    }
  }
  // Every dof names its spring, even a zero one: a joint left out would
  // otherwise get no stiffness without a word.
  for (int d = 0; d < m.dofs(); ++d)
    if (!sprung[static_cast<std::size_t>(d)]) {
      const std::string& joint = m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(d)])].name;
      throw InputError(m.design_file, springs ? springs->line() : 1,
                       "springs: joint '" + joint + "' has no spring (give one; for none, say so: springs: " + joint +
                           ": {stiffness: 0, rest: 0})");
    }
  if (const auto acts = root.get("actuators")) {
    for (const auto& [name, a] : acts->entries()) {
      a.expect_map({"force"});
      Actuator act{name, 1.0};
      if (const auto f = a.get("force")) {
        // A number or an expression of fixed parameters (so that a sweep or
        // `--set` can vary it by reloading); a free one would make the
        // tension a design unknown, which the design QP does not take.
        const LinearExpr e = read_expr(*f, m);
        for (const auto& [p, c] : e.terms)
          if (m.parameters[static_cast<std::size_t>(p)].free)
            f->fail("parameter '" + m.parameters[static_cast<std::size_t>(p)].name +
                    "' is free: an actuator force takes fixed parameters only (give it free: false)");
        for (const auto& [p, c] : e.terms) m.parameters[static_cast<std::size_t>(p)].folded = true;
        act.force = e.evaluate(m.parameter_values());
        if (!std::isfinite(act.force)) f->fail("actuator force is not finite");
      }
      if (act.force < 0) a.fail("negative actuator force");
      if (act.force > kMaxForce)
        a.fail("actuator force " + io::format_significant(act.force) + " N is outside [0, " + io::format_significant(kMaxForce) +
               "] N: give a physical tension");
      m.actuators.push_back(act);
    }
  }
  if (const auto tendons = root.get("tendons")) {
    for (const auto& [name, t] : tendons->entries()) {
      t.expect_map({"actuator", "ratio", "points", "pulleys"});
      Tendon td;
      td.name = name;
      const Node an = t.at("actuator");
      const std::string aname = an.as_string();
      for (std::size_t i = 0; i < m.actuators.size(); ++i)
        if (m.actuators[i].name == aname) td.actuator = static_cast<int>(i);
      if (td.actuator < 0) an.fail("unknown actuator '" + aname + "'");
      td.ratio = io::get_double(t, "ratio", 1.0);
      if (!(td.ratio > 0)) t.at("ratio").fail("ratio must be positive");
      const auto points = t.get("points");
      if (points && !points->is_sequence() && !(points->is_scalar() && points->as_string().empty()))
        points->fail("expected a list of routing points");
      if (points && points->is_sequence()) for (const Node& pt : points->items()) {
        pt.expect_map({"link", "position"});
        RoutingPoint rp;
        const Node ln = pt.at("link");
        rp.link = m.link_index(ln.as_string());
        if (rp.link < 0) ln.fail("unknown link '" + ln.as_string() + "'");
        const Node pos = pt.at("position");
        const auto xyz = pos.items();
        if (xyz.size() != 3) pos.fail("expected a list of 3 coordinates");
        rp.x = read_expr(xyz[0], m);
        rp.y = read_expr(xyz[1], m);
        rp.z = read_expr(xyz[2], m);
        const Link& link = m.links[static_cast<std::size_t>(rp.link)];
        if (link.stretch != 1.0) {
          const LinearExpr* p[3] = {&rp.x, &rp.y, &rp.z};
          const LinearExpr x = stretched(link, p, 0), y = stretched(link, p, 1), z = stretched(link, p, 2);
          rp.x = x, rp.y = y, rp.z = z;
        }
        td.points.push_back(rp);
      }
      if (const auto pulleys = t.get("pulleys")) {
        if (!pulleys->is_sequence()) pulleys->fail("expected a list of pulleys {joint: NAME, radius: EXPR}");
        for (const Node& pn : pulleys->items()) {
          pn.expect_map({"joint", "radius"});
          const Node jn = pn.at("joint");
          TendonPulley tp;
          tp.joint = m.joint_index(jn.as_string());
          if (tp.joint < 0) jn.fail("unknown joint '" + jn.as_string() + "'");
          const Joint& j = m.joints[static_cast<std::size_t>(tp.joint)];
          if (j.type != JointType::revolute)
            jn.fail("joint '" + jn.as_string() + "' is not revolute: a pulley needs a revolute joint");
          tp.dof = j.driving_dof();  // a mimic joint's pulley acts on its master's dof
          tp.radius = read_expr(pn.at("radius"), m);
          td.pulleys.push_back(tp);
        }
      }
      if (td.points.size() == 1) points->fail("a tendon needs at least 2 routing points (or none, with pulleys)");
      if (td.points.empty() && td.pulleys.empty())
        t.fail("tendon '" + name + "' needs at least one pulley or 2 routing points");
      m.tendons.push_back(td);
    }
  }
}

// A free parameter that no expression names would still get an "optimal"
// value from the design QP, meaning nothing: an error. A fixed one is only
// dead text: a warning.
void check_parameters_used(const Node& root, HandModel& m) {
  const auto params = root.get("parameters");
  if (!params) return;
  for (const auto& [name, p] : params->entries()) {
    const Parameter& par = m.parameters[static_cast<std::size_t>(m.parameter_index.at(name))];
    if (par.used) continue;
    if (par.free)
      p.fail("free parameter '" + name +
             "' is used by no spring, tendon, link length or actuator (drop it, or make it fixed: free: false)");
    m.warnings.push_back(m.design_file + ":" + std::to_string(p.line()) + ": parameters: fixed parameter '" + name +
                         "' is used by nothing (drop it)");
  }
}

}  // namespace

HandModel load_design(const std::string& path, const std::map<std::string, double>& overrides,
                      const DesignSettings& settings) {
  const std::string file = resolve_design_file(path);
  const Node root = Node::load_file(file);
  root.expect_map({"format", "name", "urdf", "length_scale", "stable_tolerance", "grasp_force", "contact_model",
                   "parameters", "links", "springs", "actuators", "tendons"});
  const Node fmt = root.at("format");
  if (fmt.as_string() != "eigenhand-design/1") fmt.fail("unsupported format '" + fmt.as_string() + "' (expected eigenhand-design/1)");
  HandModel m;
  m.name = root.at("name").as_string();
  m.design_file = file;
  m.package_path = package_search_path(settings.package_path,
                                       settings.use_ros_package_path ? std::getenv("ROS_PACKAGE_PATH") : nullptr);
  const Node un = root.at("urdf");
  const fs::path urdf = fs::path(file).parent_path() / un.as_string();
  m.urdf_file = urdf.string();
  try {
    load_kinematics(m.urdf_file, m);
  } catch (const InputError& e) {
    // Point at the design line that named the URDF too.
    un.fail(e.what());
  }
  m.length_scale = io::get_double(root, "length_scale", m.length_scale);
  if (!(m.length_scale > 0)) root.at("length_scale").fail("must be positive");
  if (m.length_scale > kMaxLengthScale)
    root.at("length_scale").fail("must be in (0, " + io::format_significant(kMaxLengthScale) + "] m, got " + io::format_significant(m.length_scale));
  m.stable_tolerance = io::get_double(root, "stable_tolerance", m.stable_tolerance);
  if (!(m.stable_tolerance >= 0)) root.at("stable_tolerance").fail("must be >= 0");
  if (m.stable_tolerance > kMaxStableTolerance)
    root.at("stable_tolerance").fail("must be in [0, " + io::format_significant(kMaxStableTolerance) + "], got " + io::format_significant(m.stable_tolerance));
  m.grasp_force = io::get_double(root, "grasp_force", m.grasp_force);
  if (!(m.grasp_force > 0)) root.at("grasp_force").fail("must be positive");
  if (m.grasp_force > kMaxForce)
    root.at("grasp_force").fail("must be in (0, " + io::format_significant(kMaxForce) + "] N, got " + io::format_significant(m.grasp_force));
  if (const auto cm = root.get("contact_model"))
    if (!contact_model_from_string(cm->as_string(), &m.contact_model)) cm->fail("expected pcwf or soft");
  load_parameters(root, m);
  apply_overrides(root, overrides, m);
  load_link_lengths(root, m);
  load_actuation(root, m);
  check_parameters_used(root, m);
  return m;
}

}  // namespace eigenhand::model
