// eigenhand bench analyze: per-grasp equilibrium QPs per second on seeded
// random 4-contact gripper2f grasps (middle and distal links of both fingers,
// postures made feasible: see tests/support/feasible_grasps.hpp), pcwf and soft,
// on 1..N threads.
// A benchmark, not a test: it reports figures and asserts nothing.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <random>

#include "lib/analysis/equilibrium.hpp"
#include "lib/design/design_problem.hpp"
#include "lib/pool/transpose.hpp"
#include "lib/model/design_loader.hpp"
#include "tests/support/feasible_grasps.hpp"
#include "solvers/active_set_lsq.hpp"
#include "tools/eigenhand/bench_candidates.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/option_checks.hpp"
#include "tools/eigenhand/commands.hpp"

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

int run_bench(const BenchOptions& o) {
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
    grasp::GraspBlocks ws;
    for (const auto& g : grasps) {
      grasp::build_grasp_blocks(m, act, g, o.friction_edges, ws);
      problems.push_back(analysis::equilibrium_problem(m, ws, es));
      counts[static_cast<int>(analysis::analyze_equilibrium(m, ws, es).status)]++;
    }
    for (int th : o.threads) {
      const Rate qp = measure(th, o.seconds, problems.size(), [&](int, std::size_t i) {
        const auto r = solvers::solve_lsq_active_set(problems[i]);
        if (r.iterations < 0) std::abort();  // keeps the call from being optimized away
      });
      std::vector<grasp::GraspBlocks> spaces(static_cast<std::size_t>(th));
      const Rate full = measure(th, o.seconds, grasps.size(), [&](int t, std::size_t i) {
        auto& w = spaces[static_cast<std::size_t>(t)];
        grasp::build_grasp_blocks(m, act, grasps[i], o.friction_edges, w);
        if (analysis::analyze_equilibrium(m, w, es).iterations < 0) std::abort();
      });
      std::printf("%-6s %8ld %6d %16.0f %16.0f %10d %10d %10d %8d\n", model::to_string(cm),
                  static_cast<long>(problems.front().A.cols()), th, qp.per_second, full.per_second, counts[0], counts[1],
                  counts[2], counts[3]);
    }
  }
  return kOk;
}

struct BenchOptimizeOptions {
  std::string design = data_path("designs/gripper2f");
  std::vector<std::string> package_path;  // --package-path
  std::string pool = data_path("pools/household-2f.yaml");
  std::vector<int> sizes = {140, 2000, 20000};
  std::vector<std::string> backends = {"ipopt", "ipm"};
  double skip_ipopt_above = 1e9;
  bool no_geometry_check = false;
};

// The shipped pool with transposes, replicated to `size` grasps with small
// seeded posture perturbations (1e-3 rad): synthetic pools of any size.
pool::Pool synthetic_pool(const model::HandModel& m, const pool::Pool& base, int size) {
  pool::Pool p = base;
  const auto map = pool::transpose_map(m);
  const std::size_t n = base.grasps.size();
  for (std::size_t i = 0; i < n; ++i) p.grasps.push_back(pool::transpose_grasp(map, base.grasps[i]));
  const std::vector<pool::Grasp> seeds = p.grasps;
  p.grasps.clear();
  std::mt19937_64 rng(20261212);
  std::normal_distribution<double> nd(0.0, 1e-3);
  for (int g = 0; g < size; ++g) {
    pool::Grasp grasp = seeds[static_cast<std::size_t>(g) % seeds.size()];
    if (g >= static_cast<int>(seeds.size()))
      for (int d = 0; d < grasp.q.size(); ++d) grasp.q[d] += nd(rng);
    grasp.id += "-" + std::to_string(g);
    p.grasps.push_back(std::move(grasp));
  }
  return p;
}

int run_bench_optimize(const BenchOptimizeOptions& o) {
  const model::HandModel m = load_hand(o.design, {}, o.package_path);
  pool::PoolLoadOptions load;
  load.check_geometry = !o.no_geometry_check;
  const pool::Pool base = pool::load_pool(o.pool, m, load);
  const design::DesignSpec spec = design::default_design_spec(m);
  const auto P = static_cast<Eigen::Index>(spec.free.size());
  std::printf("bench optimize: %s replicated with perturbations, %ld free parameters, %u hardware threads\n",
              o.pool.c_str(), static_cast<long>(P), std::thread::hardware_concurrency());
  std::printf("%8s %8s %8s %12s %12s %12s %14s %6s %s\n", "grasps", "used", "backend", "build [s]", "solve [s]",
              "peak [MB]", "objective", "iters", "status");
  std::fflush(stdout);
  for (const int size : o.sizes) {
    for (const auto& backend : o.backends) {
      if (backend == "ipopt" && size > o.skip_ipopt_above) continue;
      // Each measurement in a child process, so that its peak memory is its own.
      const pid_t pid = fork();
      if (pid == 0) {
        const auto t0 = std::chrono::steady_clock::now();
        const pool::Pool p = synthetic_pool(m, base, size);
        const auto pr = design::build_design_problem(m, p, spec);
        const auto t1 = std::chrono::steady_clock::now();
        const auto sol = design::solve_design(pr, backend == "ipm" ? design::DesignBackend::ipm : design::DesignBackend::ipopt);
        const auto t2 = std::chrono::steady_clock::now();
        rusage ru{};
        getrusage(RUSAGE_SELF, &ru);
        std::printf("%8d %8zu %8s %12.3f %12.3f %12.1f %14.8e %6d %s\n", size, pr.qp.blocks.size(), backend.c_str(),
                    std::chrono::duration<double>(t1 - t0).count(), std::chrono::duration<double>(t2 - t1).count(),
                    static_cast<double>(ru.ru_maxrss) / 1024.0, sol.objective, sol.solver.iterations,
                    solvers::to_string(sol.solver.status));
        std::fflush(stdout);
        _exit(0);
      }
      int status = 0;
      waitpid(pid, &status, 0);
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) std::printf("%8d %8s %8s   (measurement failed)\n", size, "-", backend.c_str());
    }
  }
  return kOk;
}

}  // namespace

Runner add_bench_command(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  app.description("Benchmarks (they report, they do not assert).");
  app.require_subcommand(1, 1);
  CLI::App* a = app.add_subcommand("analyze", "per-grasp equilibrium QPs per second, pcwf and soft, 4 contacts");
  a->add_option("--design", o->design, "a gripper2f design")->capture_default_str();
  add_package_path_flag(*a, o->package_path);
  a->add_option("--grasps", o->grasps, "random grasps per contact model")->check(CLI::Range(1, 10000000))->capture_default_str();
  a->add_option("--friction-edges", o->friction_edges, "k")->check(CLI::Range(3, 64))->capture_default_str();
  a->add_option("--seconds", o->seconds, "time per measurement")->check(CLI::Range(0.01, 3600.0))->capture_default_str();
  a->add_option("--threads", o->threads, "thread counts to measure")->check(CLI::Range(1, 1024))->capture_default_str();
  a->add_option("--tendon-force", o->tendon_force, "fix tendon tensions (default: free)")->check(finite_in(0, 1e4, "N"));
  auto oo = std::make_shared<BenchOptimizeOptions>();
  CLI::App* b = app.add_subcommand("optimize", "global design QP solve time and peak memory over synthetic pool sizes");
  b->add_option("--design", oo->design, "design")->capture_default_str();
  add_package_path_flag(*b, oo->package_path);
  b->add_option("--pool", oo->pool, "pool to replicate (with its transposes)")->capture_default_str();
  b->add_option("--sizes", oo->sizes, "pool sizes")->check(CLI::Range(1, 10000000))->capture_default_str();
  b->add_option("--backends", oo->backends, "ipopt and/or ipm")->check(CLI::IsMember({"ipopt", "ipm"}))->capture_default_str();
  b->add_option("--skip-ipopt-above", oo->skip_ipopt_above, "do not run Ipopt on pools larger than this")->check(finite_in(0, 1e9, ""));
  add_no_geometry_check_flag(*b, oo->no_geometry_check);
  auto co = std::make_shared<BenchCandidatesOptions>();
  CLI::App* c = app.add_subcommand("candidates",
                                   "time per candidate grasp analysis (approach + closing) and candidates per second, "
                                   "SDM hand on the shipped objects");
  add_bench_candidates_flags(*c, *co);
  CLI::App* d = app.add_subcommand("anneal", "eigengrasp annealing iterations per second (contact energy, thesis ch. 4)");
  const Runner anneal = add_bench_anneal_flags(*d);
  CLI::App* e = app.add_subcommand("interactive",
                                   "interactive planner (thesis ch. 5): time to the first form-closed grasp per approach "
                                   "on a shipped operator stream, human20 and the glass");
  const Runner interactive = add_bench_interactive_flags(*e);
  CLI::App* v = app.add_subcommand("validate",
                                   "the quasistatic side of validate --table (thesis Table 6.1): approach and analysis "
                                   "time per touched candidate, no MuJoCo");
  const Runner validate = add_bench_validate_flags(*v);
  CLI::App* l = app.add_subcommand("pool-load", "pool loading: MB/s and peak RSS on a large pool (a shipped pool's grasps repeated)");
  const Runner pool_load = add_bench_pool_load_flags(*l);
  return [o, oo, co, a, b, d, e, v, l, anneal, interactive, validate, pool_load] {
    if (a->parsed()) return run_bench(*o);
    if (b->parsed()) return run_bench_optimize(*oo);
    if (d->parsed()) return anneal();
    if (e->parsed()) return interactive();
    if (v->parsed()) return validate();
    if (l->parsed()) return pool_load();
    return run_bench_candidates(*co);
  };
}

}  // namespace eigenhand::cli
