// eigenhand bench anneal: eigengrasp annealing iterations per second with
// the contact energy (4.5)-(4.6) on each object, on one thread; CPU and wall
// time; "bounded": the share of iterations whose neighbour was rejected on
// the energy's bound, without the nearest-point searches. A benchmark, not a
// test: it reports figures and asserts nothing.
#include <chrono>
#include <cstdio>
#include <memory>
#include <thread>

#include <time.h>

#include "lib/planner/grasp_planner.hpp"
#include "tools/eigenhand/bench/benchmarks.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/option_checks.hpp"
#include "tools/eigenhand/plan_inputs.hpp"

namespace eigenhand::cli {
namespace {

struct BenchAnnealOptions {
  std::string design = data_path("designs/gripper2f");
  std::vector<std::string> package_path;  // --package-path
  std::string eigengrasps;
  std::vector<std::string> objects;
  long iterations = 20000;
  std::uint64_t seed = 1;
};

// CPU time of this thread (the machine may be shared: wall time is printed too).
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

int run_bench_anneal(const BenchAnnealOptions& o) {
  const std::vector<std::string> objects = objects_or_the_five(o.objects);
  std::printf("bench anneal: %ld iterations per object, contact energy (4.5)-(4.6), %u hardware threads, 1 used\n",
              o.iterations, std::thread::hardware_concurrency());
  std::printf("%-10s %9s %9s %12s %14s %12s %9s %9s\n", "object", "wall [s]", "CPU [s]", "iter/s (CPU)",
              "us/iter (CPU)", "evals/iter", "illegal", "bounded");
  for (const std::string& path : objects) {
    const Loaded in = load_inputs(o.design, {}, o.eigengrasps, path, 0, false, o.package_path);
    planner::PlannerSettings ps;
    ps.annealing.iterations = o.iterations;
    ps.annealing.seed = o.seed;
    const planner::EigengraspProblem problem(in.model, in.eigengrasps, in.hand, in.object, ps);
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    const planner::AnnealResult r = planner::Annealer(problem.annealing_problem(), ps.annealing).run();
    const double s = cpu_seconds() - c0;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto& c = r.counters;
    std::printf("%-10s %9.3f %9.3f %12.0f %14.2f %12.2f %8.1f%% %8.1f%%\n", in.object_name.c_str(), wall, s,
                static_cast<double>(c.iterations) / s, 1e6 * s / static_cast<double>(std::max<long>(1, c.iterations)),
                static_cast<double>(c.evaluations) / static_cast<double>(std::max<long>(1, c.iterations)),
                100.0 * static_cast<double>(c.illegal) / static_cast<double>(std::max<long>(1, c.evaluations)),
                100.0 * static_cast<double>(c.bound_rejections) / static_cast<double>(std::max<long>(1, c.iterations)));
  }
  std::printf("(the thesis: 2 ms per iteration)\n");
  return kOk;
}

}  // namespace

Runner add_bench_anneal_flags(CLI::App& app) {
  auto o = std::make_shared<BenchAnnealOptions>();
  app.add_option("--design", o->design, "design (with eigengrasps.yaml beside it)")->capture_default_str();
  add_package_path_flag(app, o->package_path);
  app.add_option("--eigengrasps", o->eigengrasps, "eigengrasp file (default: beside the design)");
  app.add_option("--objects", o->objects, "object meshes (default: the five thesis objects)");
  app.add_option("--iterations", o->iterations, "annealing iterations per object")->check(CLI::Range(1L, 100000000L))->capture_default_str();
  app.add_option("--seed", o->seed, "seed")->check(finite_in(0, 1e18, ""))->capture_default_str();
  return [o] { return run_bench_anneal(*o); };
}

}  // namespace eigenhand::cli
