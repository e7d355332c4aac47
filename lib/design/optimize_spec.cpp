#include "lib/design/optimize_spec.hpp"

#include <cmath>
#include <filesystem>
#include <optional>
#include <limits>

#include "lib/io/number_format.hpp"
#include "lib/io/strict_yaml.hpp"
#include "lib/model/physical_ranges.hpp"
#include "solvers/active_set_lsq.hpp"
#include "solvers/solve.hpp"

namespace eigenhand::design {
using io::InputError;
using io::Node;

namespace {

std::string relative_to(const std::string& spec_file, const std::string& p) {
  const std::filesystem::path path(p);
  return path.is_absolute() ? p : (std::filesystem::path(spec_file).parent_path() / path).lexically_normal().string();
}

int parameter_or_fail(const model::HandModel& m, const std::string& name, const std::string& file, int line) {
  const auto it = m.parameter_index.find(name);
  if (it == m.parameter_index.end()) throw InputError(file, line, "design '" + m.name + "' has no parameter '" + name + "'");
  return it->second;
}

std::string interval_text(double lo, double hi) { return "[" + io::format_significant(lo) + ", " + io::format_significant(hi) + "]"; }

// Whether C p = d has a solution with lower <= p <= upper (finite bounds):
// p = lower + s, 0 <= s <= upper - lower, as a nonnegative least-squares
// feasibility problem [C 0; I I] [s; t] = [d - C lower; upper - lower].
bool equalities_admit_a_point(const Eigen::MatrixXd& C, const Eigen::VectorXd& d, const Eigen::VectorXd& lower,
                              const Eigen::VectorXd& upper) {
  const Eigen::Index P = C.cols(), E = C.rows();
  solvers::LsqProblem fe;
  fe.A.resize(0, 2 * P);
  fe.f.resize(0);
  fe.E.setZero(E + P, 2 * P);
  fe.E.topLeftCorner(E, P) = C;
  fe.E.bottomLeftCorner(P, P).setIdentity();
  fe.E.bottomRightCorner(P, P).setIdentity();
  fe.b.resize(E + P);
  fe.b.head(E) = d - C * lower;
  fe.b.tail(P) = upper - lower;
  return solvers::solve_lsq_active_set(fe).status == solvers::QpStatus::optimal;
}

// The smallest value a linear expression takes with the free parameters
// (index free[k]) anywhere in [lower[k], upper[k]] and the others at their
// values.
double smallest_value(const model::LinearExpr& e, const model::HandModel& m, const DesignSpec& d) {
  double v = e.constant;
  for (const auto& [i, c] : e.terms) {
    double x = m.parameters[static_cast<std::size_t>(i)].value;
    for (std::size_t k = 0; k < d.free.size(); ++k)
      if (d.free[k] == i) x = c > 0 ? d.lower[static_cast<Eigen::Index>(k)] : d.upper[static_cast<Eigen::Index>(k)];
    v += c * x;
  }
  return v;
}

}  // namespace

OptimizeSpec load_optimize_spec(const std::string& path) {
  const Node root = Node::load_file(path);
  root.expect_map({"format", "design", "pool", "pools", "object_weights", "objective", "rounds", "round_steps", "transpose", "free", "bounds",
                   "equalities", "baseline", "grasp_force", "tendon_force", "backend", "output", "strict", "geometry_check"});
  const Node fmt = root.at("format");
  if (fmt.as_string() != "eigenhand-optimize/1") fmt.fail("unsupported format '" + fmt.as_string() + "' (expected eigenhand-optimize/1)");
  OptimizeSpec s;
  s.file = path;
  s.design = relative_to(path, root.at("design").as_string());
  const auto one = root.get("pool"), many = root.get("pools");
  if (one && many) many->fail("give pool: or pools:, not both");
  if (many) {
    for (const Node& e : many->items()) {
      WeightedPool wp;
      if (e.is_scalar()) {
        wp.path = relative_to(path, e.as_string());
      } else {
        e.expect_map({"pool", "weight"});
        wp.path = relative_to(path, e.at("pool").as_string());
        if (const auto w = e.get("weight")) {
          wp.weight = w->as_double();
          if (!(wp.weight > 0) || wp.weight > 1e6) w->fail("weight must lie in (0, 1e6]");
        }
      }
      s.pools.push_back(wp);
    }
    if (s.pools.empty()) many->fail("pools: lists no pool");
  } else {
    s.pools.push_back({relative_to(path, root.at("pool").as_string()), 1.0});
  }
  s.pool = s.pools.front().path;
  if (const auto ow = root.get("object_weights"))
    for (const auto& [name, v] : ow->entries()) {
      const double w = v.as_double();
      if (!(w > 0) || w > 1e6) v.fail("weight must lie in (0, 1e6]");
      s.object_weights[name] = w;
    }
  if (const auto ob = root.get("objective")) {
    const auto o = objective_from_string(ob->as_string());
    if (!o) ob->fail("expected squares, norms or reweighted, got '" + ob->as_string() + "'");
    s.objective = *o;
  }
  if (const auto r = root.get("rounds")) {
    s.objective_settings.rounds = r->as_int();
    if (s.objective_settings.rounds < 1 || s.objective_settings.rounds > 50) r->fail("rounds must lie in [1, 50]");
  }
  if (const auto r = root.get("round_steps")) {
    s.objective_settings.round_steps = r->as_int();
    if (s.objective_settings.round_steps < 1 || s.objective_settings.round_steps > 60)
      r->fail("round_steps must lie in [1, 60]");
  }
  s.output = relative_to(path, root.at("output").as_string());
  if (const auto t = root.get("transpose")) s.transpose = t->as_bool();
  if (const auto t = root.get("strict")) s.strict = t->as_bool();
  if (const auto t = root.get("geometry_check")) s.geometry_check = t->as_bool();
  if (const auto f = root.get("free"))
    for (const Node& n : f->items()) s.free.push_back(n.as_string());
  if (const auto b = root.get("bounds"))
    for (const auto& [name, v] : b->entries()) {
      const auto xs = v.items();
      if (xs.size() != 2) v.fail("expected [min, max]");
      s.bounds[name] = {xs[0].as_double(), xs[1].as_double()};
    }
  if (const auto eqs = root.get("equalities"))
    for (const Node& e : eqs->items()) {
      e.expect_map({"terms", "value"});
      LinearEquality le;
      le.line = e.line();
      for (const auto& [name, c] : e.at("terms").entries()) le.terms[name] = c.as_double();
      le.value = e.at("value").as_double();
      s.equalities.push_back(le);
    }
  if (const auto b = root.get("baseline"))
    for (const auto& [name, v] : b->entries()) s.baseline[name] = v.as_double();
  if (const auto g = root.get("grasp_force"); g && g->is_map()) {
    g->expect_map({"per_weight"});
    const Node k = g->at("per_weight");
    s.grasp_force_per_weight = k.as_double();
    if (!(*s.grasp_force_per_weight > 0 && *s.grasp_force_per_weight <= 1e3))
      k.fail("must be in (0, 1000], got " + io::format_significant(*s.grasp_force_per_weight) +
             " (total normal force per grasp over the object's weight)");
  } else if (g) {
    s.grasp_force = g->as_double();
    if (!(*s.grasp_force > 0 && *s.grasp_force <= model::kMaxForce))
      g->fail("must be in (0, " + io::format_significant(model::kMaxForce) + "] N, got " + io::format_significant(*s.grasp_force) +
              " (the total normal force per grasp)");
  }
  if (const auto t = root.get("tendon_force")) {
    s.tendon_force = t->as_double();
    if (!(s.tendon_force > 0 && s.tendon_force <= model::kMaxForce))
      t->fail("must be in (0, " + io::format_significant(model::kMaxForce) + "] N, got " + io::format_significant(s.tendon_force));
  }
  if (const auto b = root.get("backend")) {
    const std::string v = b->as_string();
    solvers::Backend backend{};
    if (!solvers::backend_from_string(v, &backend) || !solvers::serves_block_qp(backend))
      b->fail("expected ipopt or ipm, got '" + v + "'");
    s.backend = backend;
  }
  return s;
}

OptimizeSpec spec_from_flags(const std::string& design, const std::string& design_name, const std::string& pool) {
  OptimizeSpec s;
  s.design = design;
  s.pool = pool;
  s.pools = {{pool, 1.0}};
  s.output = "optimize-" + design_name;
  return s;
}

DesignSpec resolve_design_spec(const OptimizeSpec& s, const model::HandModel& m) {
  // Line numbers of the spec's entries, for errors on names and bounds (none
  // without a spec file: flags only).
  const std::optional<Node> root = s.file.empty() ? std::nullopt : std::optional<Node>(Node::load_file(s.file));
  auto line_of_key = [&](const char* section, const std::string& key) {
    if (!root) return 0;
    if (const auto sec = root->get(section)) {
      if (sec->is_map())
        for (const auto& [k, v] : sec->entries())
          if (k == key) return v.line();
      if (sec->is_sequence())
        for (const Node& n : sec->items())
          if (n.is_scalar() && n.as_string() == key) return n.line();
      return sec->line();
    }
    return 0;
  };
  DesignSpec d = default_design_spec(m);
  if (!s.free.empty()) {
    d.free.clear();
    for (const auto& name : s.free) d.free.push_back(parameter_or_fail(m, name, s.file, line_of_key("free", name)));
  }
  if (d.free.empty()) throw InputError(s.file, 0, "no free parameters (the design marks none free and the spec names none)");
  const auto P = static_cast<Eigen::Index>(d.free.size());
  set_design_bounds(m, d);
  for (const auto& [name, lh] : s.bounds) {
    const int line = line_of_key("bounds", name);
    const int idx = parameter_or_fail(m, name, s.file, line);
    Eigen::Index k = -1;
    for (Eigen::Index i = 0; i < P; ++i)
      if (d.free[static_cast<std::size_t>(i)] == idx) k = i;
    if (k < 0) throw InputError(s.file, line, "parameter '" + name + "' has bounds but is not free");
    if (lh.first > lh.second) throw InputError(s.file, line, "crossed bounds for '" + name + "': min " + std::to_string(lh.first) + " > max " + std::to_string(lh.second));
    // An optimized design must load again: its values must lie in the range
    // the design declares for them.
    const model::Parameter& par = m.parameters[static_cast<std::size_t>(idx)];
    if (lh.first < par.min || lh.second > par.max)
      throw InputError(s.file, line, "bounds: " + name + ": " + interval_text(lh.first, lh.second) +
                                         " reaches outside the design's range " + interval_text(par.min, par.max) +
                                         " for it (narrow the bounds to that range, or widen min/max in " +
                                         m.design_file + ")");
    d.lower[k] = lh.first;
    d.upper[k] = lh.second;
  }
  for (Eigen::Index k = 0; k < P; ++k) {
    // Equal bounds leave nothing to vary (and no finite-difference step).
    if (d.lower[k] != d.upper[k]) continue;
    const std::string& name = m.parameters[static_cast<std::size_t>(d.free[static_cast<std::size_t>(k)])].name;
    throw InputError(s.file, s.bounds.count(name) ? line_of_key("bounds", name) : line_of_key("free", name),
                     "bounds: " + name + ": min == max == " + io::format_significant(d.lower[k]) +
                         " fixes it (drop it from free, and set its value under baseline, or give min < max)");
  }
  // A joint stiffness below zero is not a spring: every stiffness must stay
  // >= 0 anywhere within the bounds.
  for (std::size_t dof = 0; dof < m.springs.size(); ++dof) {
    const model::LinearExpr& k = m.springs[dof].stiffness;
    const double lowest = smallest_value(k, m, d);
    if (lowest >= 0) continue;
    std::string names;
    int line = 0;
    for (const auto& [i, c] : k.terms) {
      const std::string& name = m.parameters[static_cast<std::size_t>(i)].name;
      names += (names.empty() ? "" : ", ") + name;
      if (!line && s.bounds.count(name)) line = line_of_key("bounds", name);
    }
    const std::string& joint = m.joints[static_cast<std::size_t>(m.dof_joints[dof])].name;
    const std::string reason = "the stiffness of joint '" + joint + "' (" + names + ") reaches " + io::format_significant(lowest) +
                               " N m/rad within the bounds; a stiffness must be >= 0 (raise the lower bound)";
    if (line) throw InputError(s.file, line, "bounds: " + reason);
    throw InputError(m.design_file, 0, "parameters: " + reason + " in the design's min/max");
  }
  d.C.setZero(static_cast<Eigen::Index>(s.equalities.size()), P);
  d.d.resize(static_cast<Eigen::Index>(s.equalities.size()));
  for (std::size_t e = 0; e < s.equalities.size(); ++e) {
    const auto& le = s.equalities[e];
    double rhs = le.value;
    for (const auto& [name, c] : le.terms) {
      const int idx = parameter_or_fail(m, name, s.file, le.line);
      Eigen::Index k = -1;
      for (Eigen::Index i = 0; i < P; ++i)
        if (d.free[static_cast<std::size_t>(i)] == idx) k = i;
      if (k >= 0) d.C(static_cast<Eigen::Index>(e), k) += c;
      else rhs -= c * m.parameters[static_cast<std::size_t>(idx)].value;  // a fixed parameter moves to the right side
    }
    d.d[static_cast<Eigen::Index>(e)] = rhs;
  }
  if (!s.equalities.empty()) {
    const int line = s.equalities.front().line;
    if (!d.lower.allFinite() || !d.upper.allFinite())
      throw InputError(s.file, line, "equalities: the parameters they constrain need finite bounds (give min and max)");
    if (!equalities_admit_a_point(d.C, d.d, d.lower, d.upper))
      throw InputError(s.file, line,
                       "equalities: the parameter equalities cannot hold within the parameters' bounds (relax a value "
                       "or widen the bounds)");
  }
  d.grasp_force = s.grasp_force.value_or(m.grasp_force);
  d.tendon_force = s.tendon_force;
  d.strict = s.strict;
  return d;
}

std::vector<double> baseline_values(const OptimizeSpec& s, const model::HandModel& m) {
  std::vector<double> v = m.parameter_values();
  if (s.baseline.empty()) return v;
  const Node root = Node::load_file(s.file);
  for (const auto& [name, value] : s.baseline) {
    int line = 0;
    if (const auto b = root.get("baseline"))
      for (const auto& [k, n] : b->entries())
        if (k == name) line = n.line();
    v[static_cast<std::size_t>(parameter_or_fail(m, name, s.file, line))] = value;
  }
  return v;
}

}  // namespace eigenhand::design
