// eigenhand bench validate: the quasistatic side of `validate --table` (thesis
// Table 6.1) alone, timed as the table times it: per touched candidate, the
// approach, then the closing and analysis from the approach's end (final QP,
// the weight along six directions at 1, 2 and 4 times, the lift's capacity,
// GWS epsilon). The table divides the MuJoCo rollout time by the analysis
// time; this benchmark measures the divisor without the minutes of rollouts.
// --csv writes every candidate's verdicts (no times), so that a change meant
// only to be faster can be checked for unchanged results.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "lib/model/link_shapes.hpp"
#include "lib/io/output_plan.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/sim/candidates.hpp"
#include "lib/validate/convex_decomposition.hpp"
#include "lib/validate/mujoco_rollout.hpp"
#include "lib/validate/weight_loads.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/option_checks.hpp"
#include "tools/eigenhand/closing_options.hpp"
#include "tools/eigenhand/bench/benchmarks.hpp"

namespace eigenhand::cli {
namespace {

struct BenchValidateOptions {
  ClosingOptions common;
  std::vector<std::string> objects;  // empty: the five thesis objects
  int count = 400;                   // candidates per object, as validate --table
  double density = 500;              // kg/m^3, as validate --table
  int threads = 1;
  std::string csv;
};

double mean(const std::vector<double>& v) {
  double a = 0;
  for (double x : v) a += x;
  return v.empty() ? 0.0 : a / static_cast<double>(v.size());
}

std::string g17(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

int run_bench_validate(const BenchValidateOptions& o) {
  const std::vector<std::string> objects = objects_or_the_five(o.objects);
  const model::HandModel m = load_hand(o.common.design, parse_overrides(o.common.set), o.common.package_path);
  io::OutputPlan plan("bench validate");
  plan_design_inputs(plan, o.common.design, m);
  for (const auto& f : objects) plan.input("--object", f);
  plan.file("--csv", o.csv);
  const std::vector<double> values = m.parameter_values();
  const sim::HandGeometry hand = sim::make_hand_geometry(m, model::load_link_meshes(m));
  sim::CandidateSettings s;
  s.count = o.count;
  s.threads = o.threads;
  s.closing = o.common.closing;
  std::string why;
  if (!s.IsValid(&why)) throw std::invalid_argument(why);
  std::printf("bench validate: design %s, %d candidates per object, density %g kg/m^3, %d thread(s), %u hardware "
              "threads\n",
              m.name.c_str(), o.count, o.density, o.threads, std::thread::hardware_concurrency());
  std::printf("Per touched candidate, ms (one thread's wall time; validate --table's approach and analysis columns):\n");
  std::printf("%-10s %6s %6s %9s %9s %9s %9s %9s %9s\n", "object", "#G", "stable", "approach", "analysis", "median",
              "p90", "stable", "other");
  std::ostringstream csv;
  csv << "object,index,outcome,final_unbalance,epsilon,balanced_at_weight,balanced_at_4x,lift_capacity\n";
  std::vector<double> all_ap, all_qs;
  std::size_t all_stable = 0;
  const double gravity = validate::RolloutSettings{}.gravity;
  for (const std::string& path : objects) {
    const std::string name = object_name(path);
    const geometry::Mesh mesh = load_object(path, false, o.common.units.metres());
    // Untimed, as in the table: the pieces give the weight and its centre.
    const validate::Decomposition pieces = validate::decompose(mesh, validate::DecompositionSettings{});
    const geometry::CollisionMesh cm(mesh);
    sim::CandidateSettings so = s;
    const double weight = o.density * pieces.mass.volume * gravity;
    validate::set_weight_loads(weight, pieces.mass.centroid, so.closing);
    const std::vector<sim::Approach> approaches = sim::approach_candidates(m, values, hand, cm, so);
    const std::vector<sim::CandidateResult> rs = sim::run_candidates(m, values, hand, cm, so, {}, &approaches);
    std::vector<double> ap, qs, qs_stable, qs_other;
    for (std::size_t i = 0; i < rs.size(); ++i) {
      const sim::CandidateResult& r = rs[i];
      const sim::ClosingResult& c = r.closing;
      if (!sim::touched(r)) continue;
      ap.push_back(1e3 * approaches[i].seconds);
      qs.push_back(1e3 * r.seconds);
      const bool stable = sim::is_stable(c.status);
      (stable ? qs_stable : qs_other).push_back(1e3 * r.seconds);
      std::string at1, at4;
      for (std::size_t k = 0; k < c.load_qp.size(); ++k) {
        if (c.load_qp[k].status != analysis::GraspStatus::stable) continue;
        const std::size_t f = k / 6;
        if (f != 0 && f + 1 != validate::kLoadFactors.size()) continue;
        (f == 0 ? at1 : at4) += validate::gravity_direction_label(static_cast<int>(k % 6));
      }
      csv << name << "," << r.start.index << "," << sim::to_string(c.status) << "," << g17(c.final_unbalance) << ","
          << g17(c.epsilon) << "," << at1 << "," << at4 << ","
          << (c.load_capacity.empty() ? std::string() : g17(c.load_capacity[0].multiple)) << "\n";
    }
    std::printf("%-10s %6zu %6zu %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f\n", name.c_str(), qs.size(), qs_stable.size(),
                mean(ap), mean(qs), percentile(qs, 0.5), percentile(qs, 0.9), mean(qs_stable), mean(qs_other));
    std::fflush(stdout);
    all_ap.insert(all_ap.end(), ap.begin(), ap.end());
    all_qs.insert(all_qs.end(), qs.begin(), qs.end());
    all_stable += qs_stable.size();
  }
  std::printf("%-10s %6zu %6zu %9.3f %9.3f %9.3f %9.3f\n", "all", all_qs.size(), all_stable, mean(all_ap),
              mean(all_qs), percentile(all_qs, 0.5), percentile(all_qs, 0.9));
  if (!o.csv.empty()) plan.put(o.csv, csv.str());
  plan.publish();
  return kOk;
}

}  // namespace

Runner add_bench_validate_flags(CLI::App& app) {
  auto o = std::make_shared<BenchValidateOptions>();
  add_closing_flags(app, o->common);
  app.add_option("--object", o->objects, "object mesh, repeatable (default: glass, flask, mug, phone, airplane)");
  app.add_option("-n,--count", o->count, "candidates per object")->check(CLI::Range(1, 100000))->capture_default_str();
  app.add_option("--density", o->density, "object density, kg/m^3")->check(finite_above(0, 1e5, "kg/m^3"))->capture_default_str();
  app.add_option("--threads", o->threads, "closings in parallel (validate --table's --threads)")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  app.add_option("--csv", o->csv, "write every touched candidate's verdicts (outcome, epsilon, loads; no times)");
  return [o] { return run_bench_validate(*o); };
}

}  // namespace eigenhand::cli
