#include "lib/render/scene_check.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "lib/io/input_error.hpp"

namespace eigenhand::render {
namespace {

using nlohmann::json;

struct Checker {
  std::string file;

  [[noreturn]] void fail(const std::string& field, const std::string& reason) const {
    throw io::InputError(file, 0, field + ": " + reason);
  }
  const json& member(const json& o, const std::string& at, const std::string& key) const {
    const std::string field = at.empty() ? key : at + "." + key;
    if (!o.contains(key)) fail(field, "missing (see docs/viewer.md for the scene format)");
    return o.at(key);
  }
  const json& array(const json& o, const std::string& at, const std::string& key) const {
    const json& a = member(o, at, key);
    if (!a.is_array()) fail(at.empty() ? key : at + "." + key, "must be an array");
    return a;
  }
  double number(const json& v, const std::string& field) const {
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(field, "must be a finite number");
    return v.get<double>();
  }
  void numbers(const json& a, const std::string& field, std::size_t n) const {
    if (!a.is_array() || a.size() != n) fail(field, "must be an array of " + std::to_string(n) + " numbers");
    for (std::size_t i = 0; i < n; ++i) number(a[i], field + "[" + std::to_string(i) + "]");
  }
  long index(const json& v, const std::string& field, long lo, long count, const std::string& what) const {
    if (!v.is_number_integer() || v.get<long>() < lo || v.get<long>() >= count)
      fail(field, "must be " + (lo < 0 ? std::string("-1 or ") : std::string()) + "the index of one of the " +
                      std::to_string(count) + " " + what);
    return v.get<long>();
  }

  // A mesh: vertices [x,y,z,...], faces [i,j,k,...] into them.
  void mesh(const json& m, const std::string& at) const {
    if (!m.is_object()) fail(at, "must be an object with name, vertices and faces");
    if (!member(m, at, "name").is_string()) fail(at + ".name", "must be a string");
    const json& v = array(m, at, "vertices");
    const json& f = array(m, at, "faces");
    if (v.size() % 3) fail(at + ".vertices", "holds " + std::to_string(v.size()) + " numbers, not x,y,z triples");
    if (f.size() % 3) fail(at + ".faces", "holds " + std::to_string(f.size()) + " indices, not triangles");
    for (std::size_t i = 0; i < v.size(); ++i) number(v[i], at + ".vertices[" + std::to_string(i) + "]");
    for (std::size_t i = 0; i < f.size(); ++i)
      index(f[i], at + ".faces[" + std::to_string(i) + "]", 0, static_cast<long>(v.size() / 3), "vertices");
  }

  void poses(const json& g, const std::string& at, std::size_t links) const {
    const json& p = array(g, at, "link_poses");
    if (p.size() != links)
      fail(at + ".link_poses", std::to_string(p.size()) + " poses for " + std::to_string(links) + " links");
    for (std::size_t i = 0; i < p.size(); ++i) numbers(p[i], at + ".link_poses[" + std::to_string(i) + "]", 16);
  }

  void contact(const json& c, const std::string& at, long links) const {
    if (!c.is_object()) fail(at, "must be an object");
    index(member(c, at, "link"), at + ".link", 0, links, "links");
    numbers(member(c, at, "point"), at + ".point", 3);
    numbers(member(c, at, "normal"), at + ".normal", 3);
    number(member(c, at, "friction"), at + ".friction");
    const json& cone = array(c, at, "cone");
    for (std::size_t j = 0; j < cone.size(); ++j) numbers(cone[j], at + ".cone[" + std::to_string(j) + "]", 3);
    const json& f = member(c, at, "force");
    if (!f.is_null()) numbers(f, at + ".force", 3);
  }

  void grasp(const json& g, const std::string& at, std::size_t links, long objects) const {
    if (!g.is_object()) fail(at, "must be an object");
    if (!member(g, at, "id").is_string()) fail(at + ".id", "must be a string");
    if (!member(g, at, "status").is_string()) fail(at + ".status", "must be a string");
    const long object = index(member(g, at, "object"), at + ".object", -1, objects, "objects");
    if (object >= 0 || g.contains("object_pose")) numbers(member(g, at, "object_pose"), at + ".object_pose", 16);
    poses(g, at, links);
    const json& numbers_ = member(g, at, "numbers");
    if (!numbers_.is_object()) fail(at + ".numbers", "must be an object of named numbers");
    for (const auto& [k, v] : numbers_.items())
      if (!v.is_null()) number(v, at + ".numbers." + k);
    const json& cs = array(g, at, "contacts");
    for (std::size_t i = 0; i < cs.size(); ++i)
      contact(cs[i], at + ".contacts[" + std::to_string(i) + "]", static_cast<long>(links));
    const json& w = member(g, at, "wrench");
    if (!w.is_null()) {
      if (!w.is_object()) fail(at + ".wrench", "must be null or an object with force and torque");
      numbers(member(w, at + ".wrench", "force"), at + ".wrench.force", 3);
      numbers(member(w, at + ".wrench", "torque"), at + ".wrench.torque", 3);
    }
    if (g.contains("trace")) {
      const json& t = array(g, at, "trace");
      for (std::size_t i = 0; i < t.size(); ++i) {
        const std::string s = at + ".trace[" + std::to_string(i) + "]";
        if (!t[i].is_object()) fail(s, "must be an object with t and link_poses");
        number(member(t[i], s, "t"), s + ".t");
        poses(t[i], s, links);
      }
    }
  }
};

}  // namespace

void check_scene(const std::string& text, const std::string& file) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    const std::size_t at = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    throw io::InputError(file, line, "not JSON (a scene is eigenhand-scene/1 JSON): " + std::string(e.what()));
  }
  const Checker c{file};
  if (!doc.is_object()) c.fail("(document)", "must be a JSON object");
  const json& format = c.member(doc, "", "format");
  if (format != "eigenhand-scene/1") c.fail("format", format.dump() + ", expected \"eigenhand-scene/1\"");
  if (c.member(doc, "", "units") != "m") c.fail("units", doc["units"].dump() + ", expected \"m\" (SI lengths)");
  if (c.number(c.member(doc, "", "force_scale_m_per_N"), "force_scale_m_per_N") <= 0)
    c.fail("force_scale_m_per_N", "must be positive (metres of arrow per newton)");
  const json& links = c.array(doc, "", "links");
  const json& objects = c.array(doc, "", "objects");
  const json& grasps = c.array(doc, "", "grasps");
  for (std::size_t i = 0; i < links.size(); ++i) c.mesh(links[i], "links[" + std::to_string(i) + "]");
  for (std::size_t i = 0; i < objects.size(); ++i) c.mesh(objects[i], "objects[" + std::to_string(i) + "]");
  if (grasps.empty()) c.fail("grasps", "empty: a scene shows at least one grasp");
  for (std::size_t i = 0; i < grasps.size(); ++i)
    c.grasp(grasps[i], "grasps[" + std::to_string(i) + "]", links.size(), static_cast<long>(objects.size()));
}

}  // namespace eigenhand::render
