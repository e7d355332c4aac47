#include "lib/sweep/sweep_spec.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "lib/geometry/mesh.hpp"
#include "lib/io/number_format.hpp"
#include "lib/io/strict_yaml.hpp"

namespace eigenhand::sweep {
using io::Node;

namespace {

// Every cell keeps each candidate's start pose (about 200 bytes) until it is
// done, all pending cells at once: 100,000 per object is some 100 MB per
// cell for five objects, and days of closing (the thesis used 150-1,000).
constexpr int kMaxCandidates = 100000;
constexpr const char* kCandidatesRange = "candidates must be between 1 and 100000";


std::string relative_to(const std::string& spec_file, const std::string& p) {
  const std::filesystem::path path(p);
  return path.is_absolute() ? p : (std::filesystem::path(spec_file).parent_path() / path).lexically_normal().string();
}

std::string format_value(double v) { return io::format_exact(v); }

void read_closing(const Node& n, sim::ClosingSettings& c) {
  n.expect_map({"contact_tolerance", "max_joint_step", "unbalance_limit", "min_epsilon", "friction", "contact_model",
                "torsion", "friction_edges", "gws_friction_edges", "contact_patches", "max_steps",
                "hold_object"});
  c.contact_tolerance = io::get_double(n, "contact_tolerance", c.contact_tolerance);
  c.max_joint_step = io::get_double(n, "max_joint_step", c.max_joint_step);
  c.unbalance_limit = io::get_double(n, "unbalance_limit", c.unbalance_limit);
  c.min_epsilon = io::get_double(n, "min_epsilon", c.min_epsilon);
  c.friction = io::get_double(n, "friction", c.friction);
  c.contact_model = io::get_string(n, "contact_model", c.contact_model);
  c.torsion = io::get_double(n, "torsion", c.torsion);
  if (const auto v = n.get("friction_edges")) c.friction_edges = v->as_int();
  if (const auto v = n.get("gws_friction_edges")) c.gws_friction_edges = v->as_int();
  if (const auto v = n.get("contact_patches")) c.contact_patches = v->as_bool();
  if (const auto v = n.get("hold_object")) c.hold_object = v->as_bool();
  if (const auto v = n.get("max_steps")) c.max_steps = v->as_int();
  std::string why;
  if (!c.IsValid(&why)) n.fail("closing: " + why);
}

}  // namespace

std::vector<double> grid_values(double from, double to, double step) {
  std::vector<double> v;
  if (!(step > 0) || !(to >= from)) return v;
  const double n = (to - from) / step;
  const long count = static_cast<long>(std::floor(n + 1e-9)) + 1;
  for (long i = 0; i < count && i < 1000000; ++i) {
    const std::string text = io::format_significant(from + static_cast<double>(i) * step, 12);
    // Rounding, and a last value within 1e-9 of a step past `to`, may leave
    // [from, to]: a design bound there would refuse the cell.
    v.push_back(std::clamp(std::strtod(text.c_str(), nullptr), from, to));
  }
  return v;
}

bool SearchSettings::IsValid(std::string* why) const {
  auto bad = [&](const std::string& w) {
    if (why) *why = w;
    return false;
  };
  if (global != "direct_l" && global != "crs2" && global != "none") return bad("global must be direct_l, crs2 or none");
  if (local != "bobyqa" && local != "cobyla" && local != "none") return bad("local must be bobyqa, cobyla or none");
  if (objective != "surrogate" && objective != "count") return bad("objective must be surrogate or count");
  if (global_evaluations < 1 || local_evaluations < 1) return bad("evaluation budgets must be >= 1");
  if (global == "none" && local == "none") return bad("give a global or a local method");
  if (threads < 1) return bad("threads must be >= 1");
  if (!bounds.empty() && bounds.size() != parameters.size()) return bad("one [min, max] per parameter");
  return true;
}

int SweepSpec::cells() const {
  int n = 1;
  for (const auto& a : axes) n *= static_cast<int>(a.values.size());
  return n;
}

std::vector<double> SweepSpec::cell_values(int cell) const {
  std::vector<double> v(axes.size());
  for (std::size_t k = axes.size(); k-- > 0;) {
    const int n = static_cast<int>(axes[k].values.size());
    v[k] = axes[k].values[static_cast<std::size_t>(cell % n)];
    cell /= n;
  }
  return v;
}

void check_grid_against_design(const SweepSpec& spec, const model::HandModel& design) {
  for (const GridAxis& a : spec.axes) {
    const auto it = design.parameter_index.find(a.parameter);
    if (it == design.parameter_index.end()) {
      std::string names;
      for (const model::Parameter& p : design.parameters) names += (names.empty() ? "" : ", ") + p.name;
      throw io::InputError(spec.file, a.line,
                           "grid: " + a.parameter + ": design '" + design.name + "' has no parameter '" + a.parameter +
                               "' (its parameters: " + names + ")");
    }
    const model::Parameter& p = design.parameters[static_cast<std::size_t>(it->second)];
    for (std::size_t i = 0; i < a.values.size(); ++i)
      if (a.values[i] < p.min || a.values[i] > p.max)
        throw io::InputError(spec.file, a.value_lines.empty() ? a.line : a.value_lines[i],
                             "grid: " + a.parameter + ": value " + format_value(a.values[i]) +
                                 " lies outside the design's range [" + format_value(p.min) + ", " + format_value(p.max) +
                                 "] for it (keep the grid within it, or widen min/max in " + design.design_file + ")");
  }
}

namespace {

// units: the objects' mesh unit (m, mm, cm or in; default m), for all of
// them or, in an object's own entry, for that one.
double units_of(const Node& n) {
  double f = 1.0;
  if (!geometry::length_unit_metres(n.as_string(), &f)) n.fail("units: '" + n.as_string() + "' is not m, mm, cm or in");
  return f;
}

// One entry of objects: a mesh path, or {mesh, name, candidates, units}.
SweepObject read_object(const Node& o, const std::string& path, int count, double scale) {
  SweepObject so;
  so.scale = scale;
  // A path without a file name ("", "dir/", "a/..") names a folder: no mesh, and no name from its stem.
  auto mesh_of = [&](const Node& n) {
    const std::string m = relative_to(path, n.as_string());
    if (std::filesystem::path(m).filename().empty()) n.fail("mesh '" + n.as_string() + "' names a folder, not a file");
    return m;
  };
  if (o.is_scalar()) {
    so.mesh = mesh_of(o);
  } else {
    o.expect_map({"mesh", "name", "candidates", "units"});
    so.mesh = mesh_of(o.at("mesh"));
    if (const auto u = o.get("units")) so.scale = units_of(*u);
    if (const auto c = o.get("candidates")) {
      so.count = c->as_int();
      if (so.count < 1 || so.count > kMaxCandidates) c->fail(kCandidatesRange);
    } else {
      so.count = count;
    }
    if (const auto nm = o.get("name")) so.name = nm->as_string();
  }
  if (o.is_scalar()) so.count = count;
  if (so.name.empty()) so.name = std::filesystem::path(so.mesh).stem().string();
  return so;
}

// One parameter of grid: {from, to, step} or a list of values.
GridAxis read_axis(const std::string& name, const Node& v) {
  GridAxis a;
  a.parameter = name;
  a.line = v.line();
  if (v.is_map()) {
    v.expect_map({"from", "to", "step"});
    const double from = v.at("from").as_double(), to = v.at("to").as_double(), step = v.at("step").as_double();
    if (!(step > 0)) v.at("step").fail("step must be positive");
    if (!(to >= from)) v.at("to").fail("to must be >= from");
    if ((to - from) / step > 10000) v.fail("more than 10000 values");
    a.values = grid_values(from, to, step);
    // The values are rounded to 12 significant digits: a step below that
    // resolution of from and to would repeat them.
    for (std::size_t i = 1; i < a.values.size(); ++i)
      if (a.values[i] == a.values[i - 1])
        v.at("step").fail("step is too small for the values (12 significant digits): " + format_value(a.values[i]) +
                          " would repeat");
  } else {
    const std::vector<Node> items = v.items();
    if (items.size() > 100000) v.fail("more than 100000 values");
    std::set<double> seen;  // 0 and -0 are the same value
    for (const Node& x : items) {
      const double value = x.as_double();
      if (!seen.insert(value).second) x.fail("value " + format_value(value) + " is given twice");
      a.values.push_back(value);
      a.value_lines.push_back(x.line());
    }
    if (a.values.empty()) v.fail("give at least one value");
  }
  return a;
}

// The search: section.
SearchSettings read_search(const Node& q) {
  q.expect_map({"parameters", "bounds", "global", "global_evaluations", "local", "local_evaluations", "objective", "seed"});
  SearchSettings ss;
  if (const auto p = q.get("parameters"))
    for (const Node& x : p->items()) {
      const std::string name = x.as_string();
      for (const auto& seen : ss.parameters)
        if (seen == name) x.fail("parameter '" + name + "' is listed twice");
      ss.parameters.push_back(name);
    }
  // Checked here, not only when the search starts (after the whole grid).
  if (const auto b = q.get("bounds"))
    for (const Node& x : b->items()) {
      const auto v = x.items();
      if (v.size() != 2) x.fail("expected [min, max]");
      const double lo = v[0].as_double(), hi = v[1].as_double();
      if (!(lo < hi)) x.fail("expected [min, max] with min < max");
      ss.bounds.emplace_back(lo, hi);
    }
  ss.global = io::get_string(q, "global", ss.global);
  ss.local = io::get_string(q, "local", ss.local);
  ss.objective = io::get_string(q, "objective", ss.objective);
  if (const auto v = q.get("global_evaluations")) ss.global_evaluations = v->as_int();
  if (const auto v = q.get("local_evaluations")) ss.local_evaluations = v->as_int();
  if (const auto v = q.get("seed")) ss.seed = static_cast<unsigned>(v->as_int());
  std::string why;
  if (!ss.IsValid(&why)) q.fail(why);
  return ss;
}

}  // namespace

SweepSpec load_sweep_spec(const std::string& path) {
  const Node root = Node::load_file(path);
  root.expect_map({"format", "design", "objects", "units", "candidates", "grid", "closing", "margin", "output", "search"});
  const Node fmt = root.at("format");
  if (fmt.as_string() != "eigenhand-sweep/1")
    fmt.fail("unsupported format '" + fmt.as_string() + "' (expected eigenhand-sweep/1)");
  SweepSpec s;
  s.file = path;
  s.design = relative_to(path, root.at("design").as_string());
  int count = 400;
  if (const auto c = root.get("candidates")) {
    count = c->as_int();
    if (count < 1 || count > kMaxCandidates) c->fail(kCandidatesRange);
  }
  const auto top_units = root.get("units");
  const double scale = top_units ? units_of(*top_units) : 1.0;
  const Node objects = root.at("objects");
  for (const Node& o : objects.items()) {
    SweepObject so = read_object(o, path, count, scale);
    for (const auto& other : s.objects)
      if (other.name == so.name) o.fail("two objects are named '" + so.name + "'");
    if (so.name == "average") o.fail("'average' is reserved for the mean over objects");
    s.objects.push_back(so);
  }
  if (s.objects.empty()) objects.fail("give at least one object");
  const Node grid = root.at("grid");
  for (const auto& [name, v] : grid.entries()) s.axes.push_back(read_axis(name, v));
  if (s.axes.empty() || s.axes.size() > 2) grid.fail("give one or two parameters");
  long long cells = 1;  // each axis has at most 100000 values: no overflow
  for (const auto& a : s.axes) cells *= static_cast<long long>(a.values.size());
  if (cells > 100000) grid.fail("more than 100000 cells");
  if (const auto c = root.get("closing")) read_closing(*c, s.candidates.closing);
  s.candidates.margin = io::get_double(root, "margin", s.candidates.margin);
  if (!(s.candidates.margin > 0)) root.at("margin").fail("margin must be positive");
  if (const auto o = root.get("output")) s.output = relative_to(path, o->as_string());
  if (const auto q = root.get("search")) s.search = read_search(*q);
  return s;
}

}  // namespace eigenhand::sweep
