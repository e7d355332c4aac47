// eigenhand bench analyze: per-grasp equilibrium QPs per second on seeded
// random 4-contact gripper2f grasps (middle and distal links of both fingers,
// postures made feasible: see tests/support/feasible_grasps.hpp), pcwf and soft,
// on 1..N threads.
// A benchmark, not a test: it reports figures and asserts nothing.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <thread>

#include "lib/analysis/equilibrium.hpp"
#include "tests/support/feasible_grasps.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/pool/transpose.hpp"
#include "solvers/active_set_lsq.hpp"
#include "tools/eigenhand/bench/benchmarks.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/option_checks.hpp"

namespace eigenhand::cli {
namespace {

struct BenchOptions {
  std::string design = data_path("designs/gripper2f");
  std::vector<std::string> package_path;  // --package-path
  int grasps = 2000;
  int friction_edges = 8;
  double seconds = 2.0;
  std::vector<int> threads = {1, 2};
  double tendon_force = -1;
};

struct Rate {
  double per_second = 0;
  long solved = 0;
};

// Runs `work(i)` over items round-robin on `threads` threads for about `seconds`.
template <typename Work>
Rate measure(int threads, double seconds, std::size_t items, const Work& work) {
  std::atomic<long> total{0};
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + std::chrono::duration<double>(seconds);
  auto worker = [&](int t) {
    long n = 0;
    for (std::size_t i = static_cast<std::size_t>(t);; i = (i + static_cast<std::size_t>(threads)) % items) {
      work(t, i);
      if ((++n & 63) == 0 && std::chrono::steady_clock::now() >= deadline) break;
    }
    total += n;
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker, t);
  for (auto& th : pool) th.join();
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return Rate{static_cast<double>(total) / elapsed, total};
}

int run_bench_analyze(const BenchOptions& o) {
  const model::HandModel m = load_hand(o.design, {}, o.package_path);
  if (m.name != "gripper2f") throw std::invalid_argument("bench analyze draws gripper2f grasps; --design must be a gripper2f");
  const auto act = model::resolve_actuation(m, m.parameter_values());
  analysis::EquilibriumSettings es;
  if (o.tendon_force >= 0) es.tendon_force = o.tendon_force;
  std::printf("bench analyze: %d random 4-contact grasps per model, k = %d, %s, %u hardware threads\n", o.grasps,
              o.friction_edges, es.tendon_force ? "tendon force fixed" : "tendon force free",
              std::thread::hardware_concurrency());
  std::printf("%-6s %8s %6s %16s %16s %10s %10s %10s %8s\n", "model", "unknowns", "thr", "QP only [1/s]",
              "blocks+QP [1/s]", "stable", "unbalanced", "slip", "failed");
  for (const auto cm : {model::ContactModel::pcwf, model::ContactModel::soft}) {
    testdata::FeasibleGraspSpec spec;
    spec.contacts = testdata::gripper2f_four_contact_spec(cm, 2, 3);
    spec.friction_edges = o.friction_edges;
    spec.tendon_force = es.tendon_force;
    const auto grasps = testdata::feasible_random_grasps(m, spec, o.grasps, 20261212);
    std::vector<solvers::LsqProblem> problems;
    int counts[4] = {0, 0, 0, 0};
    blocks::GraspBlocks ws;
    for (const auto& g : grasps) {
      blocks::build_grasp_blocks(m, act, g, o.friction_edges, ws);
      problems.push_back(analysis::equilibrium_problem(m, ws, es));
      counts[static_cast<int>(analysis::analyze_equilibrium(m, ws, es).status)]++;
    }
    for (int th : o.threads) {
      const Rate qp = measure(th, o.seconds, problems.size(), [&](int, std::size_t i) {
        const auto r = solvers::solve_lsq_active_set(problems[i]);
        if (r.iterations < 0) std::abort();  // keeps the call from being optimized away
      });
      std::vector<blocks::GraspBlocks> spaces(static_cast<std::size_t>(th));
      const Rate full = measure(th, o.seconds, grasps.size(), [&](int t, std::size_t i) {
        auto& w = spaces[static_cast<std::size_t>(t)];
        blocks::build_grasp_blocks(m, act, grasps[i], o.friction_edges, w);
        if (analysis::analyze_equilibrium(m, w, es).iterations < 0) std::abort();
      });
      std::printf("%-6s %8ld %6d %16.0f %16.0f %10d %10d %10d %8d\n", model::to_string(cm),
                  static_cast<long>(problems.front().A.cols()), th, qp.per_second, full.per_second, counts[0], counts[1],
                  counts[2], counts[3]);
    }
  }
  return kOk;
}

}  // namespace

Runner add_bench_analyze_flags(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  app.add_option("--design", o->design, "a gripper2f design")->capture_default_str();
  add_package_path_flag(app, o->package_path);
  app.add_option("--grasps", o->grasps, "random grasps per contact model")->check(CLI::Range(1, 10000000))->capture_default_str();
  app.add_option("--friction-edges", o->friction_edges, "k")->check(CLI::Range(3, 64))->capture_default_str();
  app.add_option("--seconds", o->seconds, "time per measurement")->check(CLI::Range(0.01, 3600.0))->capture_default_str();
  app.add_option("--threads", o->threads, "thread counts to measure")->check(CLI::Range(1, 1024))->capture_default_str();
  app.add_option("--tendon-force", o->tendon_force, "fix tendon tensions (default: free)")->check(finite_in(0, 1e4, "N"));
  return [o] { return run_bench_analyze(*o); };
}

}  // namespace eigenhand::cli
