#include "lib/pool/pool_writer.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "lib/io/atomic_file.hpp"
#include "lib/io/number_format.hpp"

namespace eigenhand::pool {

std::string format_number(double v) {
  if (!std::isfinite(v)) throw std::invalid_argument("pool writer: non-finite number");
  return io::format_round_trip(v);  // a YAML float for the human eye ("1.0"); the loader parses either
}

namespace {

// A YAML scalar for a name: plain when it is safe, double-quoted otherwise.
std::string yaml_string(const std::string& s) {
  bool plain = !s.empty() && (std::isalnum(static_cast<unsigned char>(s[0])) || s[0] == '_');
  for (const char c : s)
    plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == '/');
  static const char* reserved[] = {"true", "false", "null", "yes", "no", "on", "off", "y", "n"};
  std::string lower;
  for (const char c : s) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* r : reserved) plain = plain && lower != r;
  if (plain) return s;
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string vec3(const Eigen::Vector3d& v) {
  return "[" + format_number(v.x()) + ", " + format_number(v.y()) + ", " + format_number(v.z()) + "]";
}

void comment_lines(std::ostringstream& o, const std::string& text, const std::string& indent) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) o << indent << "#" << (line.empty() ? "" : " ") << line << "\n";
}

}  // namespace

std::string render_pool(const Pool& pool, const model::HandModel& m, const PoolWriteOptions& options) {
  if (!options.grasp_comments.empty() && options.grasp_comments.size() != pool.grasps.size())
    throw std::invalid_argument("pool writer: grasp_comments must have one entry per grasp");
  std::ostringstream o;
  comment_lines(o, options.header, "");
  o << "format: eigenhand-pool/1\n";
  o << "design: " << yaml_string(pool.design.empty() ? m.name : pool.design) << "\n";
  o << "friction_edges: " << pool.friction_edges << "\n";
  o << "grasps:\n";
  for (std::size_t i = 0; i < pool.grasps.size(); ++i) {
    const Grasp& g = pool.grasps[i];
    if (g.q.size() != m.dofs()) throw std::invalid_argument("pool writer: grasp '" + g.id + "' has a posture of the wrong size");
    if (!options.grasp_comments.empty() && !options.grasp_comments[i].empty()) comment_lines(o, options.grasp_comments[i], "  ");
    o << "  - id: " << yaml_string(g.id) << "\n";
    o << "    object: " << yaml_string(g.object) << "\n";
    o << "    joints: {";
    for (int d = 0; d < m.dofs(); ++d) {
      const auto& j = m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(d)])];
      o << (d ? ", " : "") << yaml_string(j.name) << ": " << format_number(g.q[d]);
    }
    o << "}\n";
    if (!g.stops.empty()) {
      std::vector<std::pair<int, int>> stops = g.stops;  // dof order, as the loader keeps them
      std::sort(stops.begin(), stops.end());
      o << "    stops: {";
      for (std::size_t k = 0; k < stops.size(); ++k) {
        const auto [dof, side] = stops[k];
        if (dof < 0 || dof >= m.dofs() || (side != 1 && side != -1))
          throw std::invalid_argument("pool writer: grasp '" + g.id + "' has a stop on an unknown dof or side");
        o << (k ? ", " : "") << yaml_string(m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(dof)])].name)
          << ": " << (side > 0 ? "upper" : "lower");
      }
      o << "}\n";
    }
    o << "    object_origin: " << vec3(g.object_origin) << "\n";
    if (g.object_radius) o << "    object_radius: " << format_number(*g.object_radius) << "\n";
    if (g.object_mass) o << "    object_mass: " << format_number(*g.object_mass) << "\n";
    if (g.contacts.empty()) {
      o << "    contacts: []\n";
      continue;
    }
    o << "    contacts:\n";
    for (const Contact& c : g.contacts) {
      if (c.link < 0 || c.link >= static_cast<int>(m.links.size()))
        throw std::invalid_argument("pool writer: grasp '" + g.id + "' has a contact on an unknown link");
      o << "      - {link: " << yaml_string(m.links[static_cast<std::size_t>(c.link)].name) << ", position: " << vec3(c.position)
        << ", normal: " << vec3(c.normal) << ", friction: " << format_number(c.friction) << ", model: " << model::to_string(c.model);
      if (c.model == model::ContactModel::soft) o << ", torsion: " << format_number(c.torsion);
      o << "}\n";
    }
  }
  return o.str();
}

void write_pool(const std::string& path, const Pool& pool, const model::HandModel& m, const PoolWriteOptions& options) {
  io::write_file_atomically(path, render_pool(pool, m, options));
}

}  // namespace eigenhand::pool
