// eigenhand bench optimize: the global design QP's build and solve time and
// peak memory (each measurement in its own process) over synthetic pools of
// growing size, Ipopt and the block interior-point method; with --params, the
// interior point's dense and sparse shared systems on a synthetic problem with
// many parameters.
// A benchmark, not a test: it reports figures and asserts nothing.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <random>
#include <thread>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "lib/design/design_problem.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/pool/transpose.hpp"
#include "solvers/block_qp_ipm.hpp"
#include "solvers/synthetic_block_qp.hpp"
#include "tools/eigenhand/bench/benchmarks.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/option_checks.hpp"

namespace eigenhand::cli {
namespace {

struct BenchOptimizeOptions {
  std::string design = data_path("designs/gripper2f");
  std::vector<std::string> package_path;  // --package-path
  std::string pool = data_path("pools/household-2f.yaml");
  std::vector<int> sizes = {140, 2000, 20000};
  std::vector<std::string> backends = {"ipopt", "ipm"};
  double skip_ipopt_above = 1e9;
  bool no_geometry_check = false;
  std::vector<int> params;        // --params: the synthetic many-parameter problem instead of the pool
  int param_blocks = 1000;        // its blocks
  std::vector<std::string> kkt = {"dense_schur", "sparse_cholmod"};
  int threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));  // build and IPM workers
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

// Peak memory of this process, MB.
double peak_mb() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_maxrss) / 1024.0;
}

// The interior point's two shared systems on the seeded synthetic problem
// with many parameters (solvers/synthetic_block_qp.hpp), each in a child process.
int run_bench_params(const BenchOptimizeOptions& o) {
  std::printf("bench optimize --params: synthetic design QP, %d blocks (12 unknowns, 2 equalities, 4 residual rows, "
              "4 global + 2 own parameters each), %d threads\n", o.param_blocks, o.threads);
  std::printf("%8s %8s %15s %12s %12s %12s %14s %6s %s\n", "params", "blocks", "kkt", "build [s]", "solve [s]",
              "peak [MB]", "objective", "iters", "status");
  std::fflush(stdout);
  for (const int P : o.params) {
    for (const auto& kkt : o.kkt) {
      const pid_t pid = fork();
      if (pid == 0) {
        const auto t0 = std::chrono::steady_clock::now();
        const solvers::BlockQp qp = solvers::synthetic_many_parameter_qp(o.param_blocks, P);
        const auto t1 = std::chrono::steady_clock::now();
        solvers::IpmSettings s;
        s.threads = o.threads;
        s.kkt = kkt == "dense_schur" ? solvers::KktSolve::dense_schur : solvers::KktSolve::sparse_cholmod;
        const auto r = solvers::solve_block_qp_ipm(qp, s);
        const auto t2 = std::chrono::steady_clock::now();
        std::printf("%8d %8d %15s %12.3f %12.3f %12.1f %14.8e %6d %s\n", P, o.param_blocks, r.kkt.c_str(),
                    std::chrono::duration<double>(t1 - t0).count(), std::chrono::duration<double>(t2 - t1).count(),
                    peak_mb(), r.objective, r.iterations, solvers::to_string(r.status));
        std::fflush(stdout);
        _exit(0);
      }
      int status = 0;
      waitpid(pid, &status, 0);
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) std::printf("%8d %8d %15s   (measurement failed)\n", P, o.param_blocks, kkt.c_str());
    }
  }
  return kOk;
}

int run_bench_optimize(const BenchOptimizeOptions& o) {
  if (!o.params.empty()) return run_bench_params(o);
  const model::HandModel m = load_hand(o.design, {}, o.package_path);
  pool::PoolLoadOptions load;
  load.check_geometry = !o.no_geometry_check;
  const pool::Pool base = pool::load_pool(o.pool, m, load);
  design::DesignSpec spec = design::default_design_spec(m);
  spec.threads = o.threads;
  const auto P = static_cast<Eigen::Index>(spec.free.size());
  std::printf("bench optimize: %s replicated with perturbations, %ld free parameters, %u hardware threads, %d used\n",
              o.pool.c_str(), static_cast<long>(P), std::thread::hardware_concurrency(), o.threads);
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
        solvers::Backend which = solvers::Backend::ipm;
        solvers::backend_from_string(backend, &which);  // (CLI11 admits ipopt and ipm only)
        const auto sol = design::solve_design(pr, which, o.threads);
        const auto t2 = std::chrono::steady_clock::now();
        std::printf("%8d %8zu %8s %12.3f %12.3f %12.1f %14.8e %6d %s\n", size, pr.qp.blocks.size(), backend.c_str(),
                    std::chrono::duration<double>(t1 - t0).count(), std::chrono::duration<double>(t2 - t1).count(),
                    peak_mb(), sol.objective, sol.solver.iterations,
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

Runner add_bench_optimize_flags(CLI::App& app) {
  auto o = std::make_shared<BenchOptimizeOptions>();
  app.add_option("--design", o->design, "design")->capture_default_str();
  add_package_path_flag(app, o->package_path);
  app.add_option("--pool", o->pool, "pool to replicate (with its transposes)")->capture_default_str();
  app.add_option("--sizes", o->sizes, "pool sizes")->check(CLI::Range(1, 10000000))->capture_default_str();
  app.add_option("--backends", o->backends, "ipopt and/or ipm")->check(CLI::IsMember({"ipopt", "ipm"}))->capture_default_str();
  app.add_option("--skip-ipopt-above", o->skip_ipopt_above, "do not run Ipopt on pools larger than this")->check(finite_in(0, 1e9, ""));
  add_no_geometry_check_flag(app, o->no_geometry_check);
  app.add_option("--params", o->params,
                 "instead of the pool: a synthetic design QP with this many parameters (each size in turn)")
      ->check(CLI::Range(1, 100000));
  app.add_option("--param-blocks", o->param_blocks, "blocks of the --params problem")
      ->check(CLI::Range(1, 10000000))->capture_default_str();
  app.add_option("--kkt", o->kkt, "--params: the interior point's shared systems to time")
      ->check(CLI::IsMember({"dense_schur", "sparse_cholmod"}))->capture_default_str();
  app.add_option("--threads", o->threads, "workers of the build and of the interior point (results do not depend on it)")
      ->check(CLI::Range(1, 256))->capture_default_str();
  return [o] { return run_bench_optimize(*o); };
}

}  // namespace eigenhand::cli
