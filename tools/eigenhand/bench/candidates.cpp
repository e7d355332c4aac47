// eigenhand bench candidates: time per candidate grasp analysis (approach +
// quasistatic closing, thesis Algorithm 2) on the SDM hand and the shipped
// objects, and candidates analysed per second on 1..N threads. The thesis
// reports 100-200 ms for a stable grasp (§6.3.2). A benchmark, not a test.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <thread>

#include "lib/model/link_shapes.hpp"
#include "lib/model/design_loader.hpp"
#include "tools/eigenhand/bench/benchmarks.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/closing_options.hpp"

namespace eigenhand::cli {
namespace {

struct BenchCandidatesOptions {
  ClosingOptions common;
  std::vector<std::string> objects;  // empty: the five thesis objects in pools/objects
  int count = 100;                   // candidates per object
  std::vector<int> threads = {1, 2};
};

int run_bench_candidates(const BenchCandidatesOptions& o) {
  const std::vector<std::string> objects = objects_or_the_five(o.objects);
  const model::HandModel m = load_hand(o.common.design, parse_overrides(o.common.set), o.common.package_path);
  const std::vector<double> values = m.parameter_values();
  const sim::HandGeometry hand = sim::make_hand_geometry(m, model::load_link_meshes(m));
  std::printf("bench candidates: design %s, %d candidates per object, %u hardware threads\n", m.name.c_str(), o.count,
              std::thread::hardware_concurrency());
  std::printf("Per candidate (approach + closing, one thread's wall time; times in ms):\n");
  std::printf("%-10s %6s %6s %9s %9s %9s %9s %9s\n", "object", "cands", "stable", "mean", "median", "p90",
              "stable", "other");
  std::vector<geometry::CollisionMesh> meshes;
  for (const auto& f : objects) meshes.emplace_back(load_object(f, false, o.common.units.metres()));
  sim::CandidateSettings s;
  s.count = o.count;
  s.closing = o.common.closing;
  std::vector<double> all, all_stable;
  for (std::size_t k = 0; k < objects.size(); ++k) {
    s.threads = 1;
    const auto rs = sim::run_candidates(m, values, hand, meshes[k], s);
    std::vector<double> t, ts, to;
    for (const auto& r : rs) {
      t.push_back(1e3 * r.seconds);
      (!r.miss && sim::is_stable(r.closing.status) ? ts : to).push_back(1e3 * r.seconds);
    }
    auto mean = [](const std::vector<double>& v) {
      double a = 0;
      for (double x : v) a += x;
      return v.empty() ? 0.0 : a / static_cast<double>(v.size());
    };
    std::printf("%-10s %6zu %6zu %9.2f %9.2f %9.2f %9.2f %9.2f\n",
                std::filesystem::path(objects[k]).stem().string().c_str(), rs.size(), ts.size(), mean(t),
                percentile(t, 0.5), percentile(t, 0.9), mean(ts), mean(to));
    all.insert(all.end(), t.begin(), t.end());
    all_stable.insert(all_stable.end(), ts.begin(), ts.end());
  }
  double sum = 0, sum_stable = 0;
  for (double x : all) sum += x;
  for (double x : all_stable) sum_stable += x;
  std::printf("%-10s %6zu %6zu %9.2f %9.2f %9.2f %9.2f\n", "all", all.size(), all_stable.size(),
              all.empty() ? 0.0 : sum / static_cast<double>(all.size()), percentile(all, 0.5), percentile(all, 0.9),
              all_stable.empty() ? 0.0 : sum_stable / static_cast<double>(all_stable.size()));
  std::printf("Throughput over all objects (wall time):\n%8s %12s %14s\n", "threads", "seconds", "candidates/s");
  for (const int th : o.threads) {
    s.threads = th;
    const auto t0 = std::chrono::steady_clock::now();
    std::size_t n = 0;
    for (const auto& mesh : meshes) n += sim::run_candidates(m, values, hand, mesh, s).size();
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%8d %12.2f %14.1f\n", th, secs, static_cast<double>(n) / secs);
    std::fflush(stdout);
  }
  return kOk;
}

}  // namespace

Runner add_bench_candidates_flags(CLI::App& app) {
  auto o = std::make_shared<BenchCandidatesOptions>();
  add_closing_flags(app, o->common);
  app.add_option("--object", o->objects, "object mesh, repeatable (default: glass, flask, mug, phone, airplane)");
  app.add_option("-n,--count", o->count, "candidates per object")->check(CLI::Range(1, 100000))->capture_default_str();
  app.add_option("--threads", o->threads, "thread counts to measure")->check(CLI::Range(1, 1024))->capture_default_str();
  return [o] { return run_bench_candidates(*o); };
}

}  // namespace eigenhand::cli
