// The plan pipeline (lib/planner/plan_run, plan_report) called as a
// library: its CSV, trace and pool equal what the CLI writes for the same
// input; the runs take seeds seed, seed+1, ...; the pool holds exactly the
// form-closed grasps and the mean and SD are those of the per-run counts
// (worked out here from the runs); and a malformed eigengrasp file throws
// io::InputError with its file and line.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/io/input_error.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/planner/plan_report.hpp"
#include "lib/planner/plan_run.hpp"
#include "support/fixtures.hpp"
#include "support/run_command.hpp"
#include "support/temp_files.hpp"

namespace eigenhand::planner {
namespace {

struct Planned {
  PlanInputs in;
  PlanRequest r;
  PlanOutcome out;
};

Planned plan_glass(const model::HandModel& m, int runs) {
  Planned p{load_plan_inputs(m, "", test::data("pools/objects/glass.obj"), 0, {}), {}, {}};
  p.r.settings.annealing.iterations = 500;
  p.r.settings.annealing.best_count = 3;
  p.r.settings.annealing.trace_every = 250;
  p.r.seed = 3;
  p.r.runs = runs;
  p.out = run_plan(m, p.in.eigengrasps, p.in.hand, p.in.object, p.in.object_name, p.r);
  return p;
}

TEST(PlanPipeline, WritesWhatTheCliWrites) {
  test::TempDir dir;
  const model::HandModel& m = test::gripper2f();
  const Planned p = plan_glass(m, 2);
  const std::string object = test::data("pools/objects/glass.obj");
  const auto cli = test::run("plan -q --design " + test::data("designs/gripper2f") + " --object " + object +
                             " --iterations 500 --best 3 --seed 3 --runs 2 --trace-every 250 --csv " + dir.file("p.csv") +
                             " --trace " + dir.file("t.csv") + " -o " + dir.file("p.yaml"));
  ASSERT_EQ(cli.code, 0) << cli.output;
  ASSERT_FALSE(p.out.pool.grasps.empty());
  EXPECT_EQ(plan_csv(m, p.in.eigengrasps, p.out), test::read_text(dir.file("p.csv")));
  EXPECT_EQ(plan_trace_csv(p.out), test::read_text(dir.file("t.csv")));
  const PlanReportContext ctx{object, "glass", test::data("designs/gripper2f"), dir.file("p.yaml")};
  EXPECT_EQ(plan_pool_text(m, p.r, p.out, ctx), test::read_text(dir.file("p.yaml")));
}

TEST(PlanPipeline, SeedsCountsAndPool) {
  const model::HandModel& m = test::gripper2f();
  const Planned p = plan_glass(m, 3);
  ASSERT_EQ(p.out.runs.size(), 3u);
  std::vector<int> counts;
  std::size_t form_closed = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(p.out.runs[k].seed, 3u + k);
    int n = 0;
    for (const PlannedGrasp& g : p.out.runs[k].result.grasps) n += g.form_closed;
    EXPECT_EQ(n, p.out.runs[k].result.form_closed);
    counts.push_back(n);
    form_closed += static_cast<std::size_t>(n);
  }
  EXPECT_EQ(p.out.pool.grasps.size(), form_closed);
  const double mean = (counts[0] + counts[1] + counts[2]) / 3.0;
  const double sd = std::sqrt(((counts[0] - mean) * (counts[0] - mean) + (counts[1] - mean) * (counts[1] - mean) +
                               (counts[2] - mean) * (counts[2] - mean)) / 2.0);
  EXPECT_NEAR(p.out.mean, mean, 1e-12);
  EXPECT_NEAR(p.out.sd, sd, 1e-12);
}

TEST(PlanPipeline, MalformedEigengraspsThrowWithTheirLine) {
  test::TempDir dir;
  const std::string good = test::read_text(test::data("designs/gripper2f/eigengrasps.yaml"));
  const std::string bad = dir.write("eg.yaml", good + "unknown_key: 1\n");
  int lines = 0;
  for (char ch : good) lines += ch == '\n';
  try {
    load_plan_inputs(test::gripper2f(), bad, test::data("pools/objects/glass.obj"), 0, {});
    FAIL() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.file(), bad);
    EXPECT_EQ(e.line(), lines + 1);
  }
}

}  // namespace
}  // namespace eigenhand::planner
