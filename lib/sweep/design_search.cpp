#include "lib/sweep/design_search.hpp"

#include <nlopt.h>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "lib/model/link_shapes.hpp"
#include "lib/io/atomic_file.hpp"
#include "lib/io/fnv1a.hpp"
#include "lib/io/input_error.hpp"
#include "lib/io/number_format.hpp"
#include "lib/model/design_loader.hpp"

namespace eigenhand::sweep {
namespace {

struct Context {
  const SweepSpec* spec;
  const std::vector<geometry::CollisionMesh>* objects;
  const std::vector<int>* reference;
  const SearchSettings* settings;
  std::vector<std::string> parameters;
  std::string stage;
  SearchResult* result;
  std::map<std::vector<double>, std::size_t> seen;  // evaluations by point (DIRECT revisits none, the local stage may)
  const std::function<void(const SearchEvaluation&)>* report;
  // Approaches per object, by sim::approach_fingerprint: points that leave
  // the hand's rest posture alone (the ratios) share them, as sweep cells do.
  std::map<std::uint64_t, std::vector<std::vector<sim::Approach>>> approaches;
  std::string fingerprint;  // of the checkpoint's evaluations (empty: no checkpoint)
};

// The checkpoint: one file per evaluation, in the order NLopt asked for them.
std::string evaluation_file(const std::string& dir, std::size_t index) {
  char name[40];
  std::snprintf(name, sizeof name, "evaluation-%06zu.txt", index);
  return (std::filesystem::path(dir) / name).string();
}

void save_evaluation(const Context& c, std::size_t index, const SearchEvaluation& e) {
  std::ostringstream o;
  o << "eigenhand-search-evaluation/1\nfingerprint " << c.fingerprint << "\nindex " << index << "\nstage " << e.stage << "\nx";
  for (double v : e.x) o << " " << io::format_shortest(v);
  o << "\nobjective " << io::format_shortest(e.objective) << "\naverage " << io::format_shortest(e.average) << "\nstatus "
    << (e.cell.ok ? "ok" : "failed") << "\nmessage " << e.cell.message << "\n";
  for (std::size_t k = 0; k < e.cell.objects.size(); ++k) {
    const ObjectCounts& n = e.cell.objects[k];
    o << "object " << c.spec->objects[k].name << " " << n.candidates << " " << n.touched << " " << n.stable << " "
      << n.solver_failures << "\n";
  }
  o << "end\n";
  io::write_file_atomically(evaluation_file(c.settings->checkpoint_dir, index), o.str());
}

// The saved evaluation `index` if it is of this search and at exactly `x`.
bool load_evaluation(const Context& c, std::size_t index, const std::vector<double>& x, SearchEvaluation& out) {
  std::ifstream in(evaluation_file(c.settings->checkpoint_dir, index));
  if (!in) return false;
  std::string line, word;
  const auto next = [&](const std::string& key, std::istringstream& ls) {
    if (!std::getline(in, line)) return false;
    ls = std::istringstream(line);
    return static_cast<bool>(ls >> word) && word == key;
  };
  std::istringstream ls;
  if (!std::getline(in, line) || line != "eigenhand-search-evaluation/1") return false;
  if (!std::getline(in, line) || line != "fingerprint " + c.fingerprint) return false;
  std::size_t i = 0;
  if (!next("index", ls) || !(ls >> i) || i != index) return false;
  SearchEvaluation e;
  if (!next("stage", ls) || !(ls >> e.stage)) return false;
  if (!next("x", ls)) return false;
  for (std::string v; ls >> v;) e.x.push_back(std::strtod(v.c_str(), nullptr));
  if (e.x != x) return false;
  if (!next("objective", ls) || !(ls >> word)) return false;
  e.objective = std::strtod(word.c_str(), nullptr);
  if (!next("average", ls) || !(ls >> word)) return false;
  e.average = std::strtod(word.c_str(), nullptr);
  if (!next("status", ls) || !(ls >> word) || (word != "ok" && word != "failed")) return false;
  e.cell.ok = word == "ok";
  if (!std::getline(in, line) || line.rfind("message ", 0) != 0) return false;
  e.cell.message = line.substr(8);
  for (const auto& ob : c.spec->objects) {
    ObjectCounts n;
    std::string name;
    if (!next("object", ls) || !(ls >> name >> n.candidates >> n.touched >> n.stable >> n.solver_failures) || name != ob.name)
      return false;
    e.cell.objects.push_back(n);
  }
  if (!std::getline(in, line) || line != "end") return false;
  e.cell.values = e.x;
  out = e;
  return true;
}

double normalizer(const Context& c, std::size_t o) {
  const int r = (*c.reference)[o];
  return r > 0 ? r : c.spec->objects[o].count;
}

SearchEvaluation evaluate(Context& c, const std::vector<double>& x) {
  SearchEvaluation e;
  e.stage = c.stage;
  e.x = x;
  e.cell.values = x;
  std::map<std::string, double> overrides;
  for (std::size_t k = 0; k < x.size(); ++k) overrides[c.parameters[k]] = x[k];
  try {
    const model::HandModel m = model::load_design(c.spec->design, overrides, model::DesignSettings{c.spec->package_path});
    const std::vector<double> values = m.parameter_values();
    const sim::HandGeometry hand = sim::make_hand_geometry(m, model::load_link_meshes(m));
    double surrogate = 0, average = 0;
    const sim::HandAxes axes = sim::infer_hand_axes(m, values, hand, c.spec->candidates);
    auto& approaches = c.approaches[sim::approach_fingerprint(m, values, hand, axes)];
    for (std::size_t o = 0; o < c.spec->objects.size(); ++o) {
      sim::CandidateSettings cs = c.spec->candidates;
      cs.count = c.spec->objects[o].count;
      cs.threads = c.settings->threads;
      cs.closing.epsilon_when_unbalanced = c.settings->objective == "surrogate";
      if (approaches.size() <= o) approaches.push_back(sim::approach_candidates(m, values, hand, (*c.objects)[o], cs));
      const auto rs = sim::run_candidates(m, values, hand, (*c.objects)[o], cs, {}, &approaches[o]);
      ObjectCounts n;
      double score = 0;
      const double force = m.actuators.empty() ? 1.0 : m.actuators[0].force;
      for (const auto& r : rs) {
        ++n.candidates;
        if (r.miss) continue;
        n.touched += sim::touched(r);
        const bool stable = sim::is_stable(r.closing.status);
        n.stable += stable;
        n.solver_failures += r.closing.status == sim::ClosingStatus::solver_failure;
        // An unbalanced grasp whose contacts would be pruned once balanced
        // (epsilon below min_epsilon) scores nothing: without this, objects
        // with many near misses on thin parts (the airplane: 0-3 stable of
        // 400, dozens nearly balanced) outweighed all the others.
        const double u = r.closing.final_unbalance;
        const bool prunable = r.closing.status == sim::ClosingStatus::unbalanced &&
                              !(r.closing.epsilon >= cs.closing.min_epsilon);
        if ((r.closing.status == sim::ClosingStatus::stable || r.closing.status == sim::ClosingStatus::unbalanced) &&
            std::isfinite(u) && !prunable)
          score += 1.0 / (1.0 + std::exp((u - 0.05 * force) / (0.02 * force)));
      }
      e.cell.objects.push_back(n);
      surrogate += score / normalizer(c, o);
      average += n.stable / normalizer(c, o);
    }
    surrogate /= static_cast<double>(c.spec->objects.size());
    average /= static_cast<double>(c.spec->objects.size());
    e.cell.ok = true;
    e.average = average;
    e.objective = c.settings->objective == "count" ? average : surrogate;
  } catch (const std::exception& ex) {
    // A point the design refuses scores nothing (NLopt stays inside the
    // bounds, so this is a design that fails to load there).
    e.cell.ok = false;
    e.cell.message = ex.what();
    e.objective = e.average = 0;
  }
  return e;
}

double objective(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;  // derivative-free methods only
  Context& c = *static_cast<Context*>(data);
  std::vector<double> p(x, x + n);
  std::size_t index;
  if (const auto it = c.seen.find(p); it != c.seen.end()) {
    index = it->second;
  } else {
    index = c.result->evaluations.size();
    SearchEvaluation e;
    const bool saved = !c.fingerprint.empty() && load_evaluation(c, index, p, e);
    if (!saved) e = evaluate(c, p);
    e.stage = c.stage;
    e.cell.cell = static_cast<int>(index);
    if (!saved && !c.fingerprint.empty()) save_evaluation(c, index, e);
    c.result->evaluations.push_back(e);
    c.seen[p] = index;
    if (*c.report) (*c.report)(c.result->evaluations.back());
  }
  return -c.result->evaluations[index].objective;  // NLopt minimizes
}

const char* result_text(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS: return "success";
    case NLOPT_STOPVAL_REACHED: return "stopval reached";
    case NLOPT_FTOL_REACHED: return "ftol reached";
    case NLOPT_XTOL_REACHED: return "xtol reached";
    case NLOPT_MAXEVAL_REACHED: return "evaluation budget used";
    case NLOPT_MAXTIME_REACHED: return "time budget used";
    case NLOPT_FAILURE: return "failure";
    case NLOPT_INVALID_ARGS: return "invalid arguments";
    case NLOPT_OUT_OF_MEMORY: return "out of memory";
    case NLOPT_ROUNDOFF_LIMITED: return "roundoff limited";
    case NLOPT_FORCED_STOP: return "forced stop";
    default: return "unknown";
  }
}

}  // namespace


SearchResult search_design(const SweepSpec& spec, const std::vector<geometry::Mesh>& meshes,
                           const std::vector<int>& reference, const SearchSettings& s,
                           const std::function<void(const SearchEvaluation&)>& on_evaluation) {
  std::string why;
  if (!s.IsValid(&why)) throw io::InputError(spec.file, 0, "search: " + why);
  SearchResult res;
  res.parameters = s.parameters;
  if (res.parameters.empty())
    for (const auto& a : spec.axes) res.parameters.push_back(a.parameter);
  const model::HandModel base = model::load_design(spec.design, {}, model::DesignSettings{spec.package_path});
  const std::size_t n = res.parameters.size();
  std::vector<double> lo(n), hi(n), x0(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto it = base.parameter_index.find(res.parameters[k]);
    if (it == base.parameter_index.end())
      throw io::InputError(spec.file, 0, "search: design '" + base.name + "' has no parameter '" + res.parameters[k] + "'");
    const model::Parameter& p = base.parameters[static_cast<std::size_t>(it->second)];
    lo[k] = s.bounds.empty() ? p.min : s.bounds[k].first;
    hi[k] = s.bounds.empty() ? p.max : s.bounds[k].second;
    if (!(std::isfinite(lo[k]) && std::isfinite(hi[k]) && lo[k] < hi[k]))
      throw io::InputError(spec.file, 0, "search: parameter '" + res.parameters[k] + "' needs finite bounds min < max");
    x0[k] = std::clamp(p.value, lo[k], hi[k]);
  }
  std::vector<geometry::CollisionMesh> objects;
  for (const auto& m : meshes) objects.emplace_back(m);
  Context c{&spec, &objects, &reference, &s, res.parameters, "", &res, {}, &on_evaluation, {}, ""};
  if (!s.checkpoint_dir.empty()) {
    // The grid's cells' fingerprint (spec without search and output, design,
    // meshes), the search section and the normalization.
    io::Fnv1a f;
    f.add(std::string("eigenhand-search-evaluation/1"));
    f.add(sweep_fingerprint(spec, meshes));
    YAML::Emitter section;
    section << YAML::LoadFile(spec.file)["search"];
    f.add(std::string(section.c_str()));
    for (int r : reference) f.add(static_cast<double>(r));
    char hex[20];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(f.h));
    c.fingerprint = hex;
    std::filesystem::create_directories(s.checkpoint_dir);
  }
  auto run = [&](nlopt_algorithm alg, int evaluations, std::vector<double>& x, const char* stage) {
    c.stage = stage;
    nlopt_opt opt = nlopt_create(alg, static_cast<unsigned>(n));
    nlopt_set_lower_bounds(opt, lo.data());
    nlopt_set_upper_bounds(opt, hi.data());
    nlopt_set_min_objective(opt, objective, &c);  // of the negated objective
    nlopt_set_maxeval(opt, evaluations);
    nlopt_set_xtol_rel(opt, 1e-4);
    double f = 0;
    const nlopt_result r = nlopt_optimize(opt, x.data(), &f);
    nlopt_destroy(opt);
    res.message += std::string(res.message.empty() ? "" : "; ") + stage + ": " + result_text(r);
  };
  std::vector<double> x = x0;
  if (s.global != "none") {
    if (s.global == "crs2") nlopt_srand(s.seed);
    run(s.global == "crs2" ? NLOPT_GN_CRS2_LM : NLOPT_GN_DIRECT_L, s.global_evaluations, x, "global");
  }
  // The local stage starts from the best point so far.
  for (std::size_t i = 0; i < res.evaluations.size(); ++i)
    if (res.best < 0 || res.evaluations[i].objective > res.evaluations[static_cast<std::size_t>(res.best)].objective)
      res.best = static_cast<int>(i);
  if (res.best >= 0) x = res.evaluations[static_cast<std::size_t>(res.best)].x;
  if (s.local != "none") run(s.local == "cobyla" ? NLOPT_LN_COBYLA : NLOPT_LN_BOBYQA, s.local_evaluations, x, "local");
  res.best = res.best_average = -1;
  for (std::size_t i = 0; i < res.evaluations.size(); ++i) {
    const auto& e = res.evaluations[i];
    if (res.best < 0 || e.objective > res.evaluations[static_cast<std::size_t>(res.best)].objective)
      res.best = static_cast<int>(i);
    if (res.best_average < 0 || e.average > res.evaluations[static_cast<std::size_t>(res.best_average)].average)
      res.best_average = static_cast<int>(i);
  }
  return res;
}

}  // namespace eigenhand::sweep
