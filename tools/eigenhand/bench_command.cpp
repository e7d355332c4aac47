// eigenhand bench: the benchmarks (tools/eigenhand/bench/, one file each),
// each a subcommand; this file only names them and dispatches.
#include <memory>

#include "tools/eigenhand/bench/benchmarks.hpp"
#include "tools/eigenhand/commands.hpp"

namespace eigenhand::cli {

Runner add_bench_command(CLI::App& app) {
  app.description("Benchmarks (they report, they do not assert).");
  app.require_subcommand(1, 1);
  CLI::App* a = app.add_subcommand("analyze", "per-grasp equilibrium QPs per second, pcwf and soft, 4 contacts");
  const Runner analyze = add_bench_analyze_flags(*a);
  CLI::App* b = app.add_subcommand("optimize", "global design QP solve time and peak memory over synthetic pool sizes");
  const Runner optimize = add_bench_optimize_flags(*b);
  CLI::App* c = app.add_subcommand("candidates",
                                   "time per candidate grasp analysis (approach + closing) and candidates per second, "
                                   "SDM hand on the shipped objects");
  const Runner candidates = add_bench_candidates_flags(*c);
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
  return [=] {
    if (a->parsed()) return analyze();
    if (b->parsed()) return optimize();
    if (d->parsed()) return anneal();
    if (e->parsed()) return interactive();
    if (v->parsed()) return validate();
    if (l->parsed()) return pool_load();
    return candidates();
  };
}

}  // namespace eigenhand::cli
