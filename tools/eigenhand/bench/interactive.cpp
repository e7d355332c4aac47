// eigenhand bench interactive: the interactive planner's latency (thesis ch. 5)
// on a shipped operator stream: per approach (a sample that moves the wrist),
// the wall time from the annealing reaching it to the closing of its first
// form-closed pre-grasp, over repeated replays; and the two stages' rates.
// A benchmark, not a test: it reports figures and asserts nothing.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <thread>
#include <vector>

#include "lib/planner/interactive_planner.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/option_checks.hpp"
#include "tools/eigenhand/bench/benchmarks.hpp"
#include "tools/eigenhand/plan_inputs.hpp"

namespace eigenhand::cli {

namespace {

struct BenchInteractiveOptions {
  std::string design = data_path("designs/human20");
  std::vector<std::string> package_path;  // --package-path
  std::string object = data_path("pools/objects/glass.obj");
  std::string input = data_path("examples/interactive/human20-glass.csv");
  int dimensions = 2;
  double cone_distance = 0.07;
  int repeats = 3;
  int threads = 1;
};

int run_bench_interactive(const BenchInteractiveOptions& o) {
  const Loaded in = load_inputs(o.design, {}, "", o.object, o.dimensions, false, o.package_path);
  const planner::OperatorStream stream = planner::read_operator_stream(o.input, in.eigengrasps.space);
  planner::InteractiveSettings s;
  s.planner.cone->max_distance = o.cone_distance;
  sim::ClosingSettings closing;
  closing.hold_object = true;  // the thesis' closing of dexterous hands, as Table 4.1 runs it
  std::printf(
      "bench interactive: design %s, object %s, stream %s (%zu samples), %d eigengrasps, cone %.3g m, runs of %ld "
      "iterations, %d closing thread(s), %u hardware threads, %d replays\n",
      in.model.name.c_str(), in.object_name.c_str(), o.input.c_str(), stream.samples.size(), in.eigengrasps.space.size(),
      o.cone_distance, s.planner.annealing.restart_every, o.threads, std::thread::hardware_concurrency(), o.repeats);
  std::printf("%6s %8s %10s %10s %11s %7s %11s  %s\n", "replay", "wall [s]", "iter/s", "evals/iter", "closings/s", "queued",
              "form-closed", "first form-closed per approach [s after it]");
  std::vector<double> latency;
  int missed = 0;
  for (int rep = 0; rep < o.repeats; ++rep) {
    const planner::InteractiveResult r =
        planner::plan_interactive(in.model, in.eigengrasps, in.hand, in.object, in.object_name, stream, s, closing, o.threads);
    std::string per;
    for (const auto& a : r.approaches) {
      char cell[32];
      if (a.first_form_closed < 0) {
        std::snprintf(cell, sizeof cell, " none");
        ++missed;
      } else {
        const double t = r.candidates[static_cast<std::size_t>(a.first_form_closed)].closed_wall - a.wall;
        latency.push_back(t);
        std::snprintf(cell, sizeof cell, " %.3f", t);
      }
      per += cell;
    }
    const double iters = static_cast<double>(r.iterations);
    std::printf("%6d %8.3f %10.0f %10.2f %11.2f %7zu %11d %s\n", rep, r.wall_seconds, iters / r.wall_seconds,
                static_cast<double>(r.counters.evaluations) / std::max(1.0, iters),
                static_cast<double>(r.candidates.size()) / r.wall_seconds, r.candidates.size(), r.form_closed, per.c_str());
  }
  if (latency.empty()) {
    std::printf("no approach gave a form-closed grasp\n");
    return kOk;
  }
  std::printf("time to the first form-closed grasp per approach: min %.3f s, median %.3f s, max %.3f s over %zu approaches",
              *std::min_element(latency.begin(), latency.end()), percentile(latency, 0.5),
              *std::max_element(latency.begin(), latency.end()), latency.size());
  if (missed) std::printf(" (%d approaches without one)", missed);
  std::printf("\n(the thesis: 3.3-3.9 s)\n");
  return kOk;
}

}  // namespace

Runner add_bench_interactive_flags(CLI::App& app) {
  auto o = std::make_shared<BenchInteractiveOptions>();
  app.add_option("--design", o->design, "design (with eigengrasps.yaml beside it)")->capture_default_str();
  add_package_path_flag(app, o->package_path);
  app.add_option("--object", o->object, "object mesh")->capture_default_str();
  app.add_option("--input", o->input, "operator stream CSV (plan --interactive --input)")->capture_default_str();
  app.add_option("--dimensions", o->dimensions, "eigengrasps used (the file's first K; the thesis: 2)")
      ->check(CLI::Range(1, 1000))->capture_default_str();
  app.add_option("--cone-distance", o->cone_distance, "m, largest |l| along the search direction")
      ->check(finite_in(0, 10, "m"))->capture_default_str();
  app.add_option("--repeats", o->repeats, "replays of the stream")->check(CLI::Range(1, 1000))->capture_default_str();
  app.add_option("--threads", o->threads, "threads closing pre-grasps")->check(CLI::Range(1, 256))->capture_default_str();
  return [o] { return run_bench_interactive(*o); };
}

}  // namespace eigenhand::cli
