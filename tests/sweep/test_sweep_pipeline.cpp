// The sweep pipeline (lib/sweep/sweep_run) called as a library: its files
// equal the CLI's for the same spec; two processes sharing the grid (run
// one after the other, as ranks 1 and 0) compute half the cells each and
// give the one-process files; a second run resumes every cell from the
// checkpoints and computes none; and a malformed object mesh throws
// io::InputError with its file and line.
#include <gtest/gtest.h>

#include "lib/io/input_error.hpp"
#include "lib/sweep/sweep_run.hpp"
#include "lib/sweep/sweep_spec.hpp"
#include "support/fixtures.hpp"
#include "support/run_command.hpp"
#include "support/temp_files.hpp"

namespace eigenhand::sweep {
namespace {

std::string spec_text(const std::string& object, bool search) {
  return "format: eigenhand-sweep/1\n"
         "design: " + test::data("designs/sdm4f") + "\n"
         "candidates: 4\n"
         "objects:\n"
         "  - " + object + "\n"
         "grid:\n"
         "  torque_ratio: [0.4, 0.8]\n"
         "  stiffness_ratio: {from: 0.3, to: 0.6, step: 0.3}\n" +
         (search ? "search:\n  global: direct_l\n  global_evaluations: 3\n  local: none\n" : "");
}

SweepRunOptions options(const std::string& out) {
  SweepRunOptions o;
  o.output = out;
  o.threads = 2;
  return o;
}

TEST(SweepPipeline, WritesWhatTheCliWrites) {
  test::TempDir dir;
  const std::string spec_file = dir.write("spec.yaml", spec_text(test::data("pools/objects/cylinder.obj"), true));
  const SweepSpec spec = load_sweep_spec(spec_file);
  const SweepOutcome r = run(spec, options(dir.file("lib")));
  ASSERT_TRUE(r.gathered);
  ASSERT_EQ(r.cells.size(), 4u);
  EXPECT_EQ(r.computed, 4);
  ASSERT_TRUE(r.search.has_value());
  EXPECT_EQ(r.search->evaluations.size(), 3u);
  const auto cli = test::run("sweep " + spec_file + " -o " + dir.file("cli") + " --no-plots -q --threads 2");
  ASSERT_EQ(cli.code, 0) << cli.output;
  const SweepFiles f = sweep_files(dir.file("cli"));
  EXPECT_EQ(sweep_csv(spec, r.cells, r.summary), test::read_text(f.csv));
  EXPECT_EQ(sweep_json(spec, r.cells, r.summary), test::read_text(f.json));
  EXPECT_EQ(search_csv(spec, *r.search), test::read_text(f.search_csv));
  EXPECT_EQ(search_json(spec, *r.search, r.summary), test::read_text(f.search_json));
}

TEST(SweepPipeline, TwoProcessesShareTheGridAndResume) {
  test::TempDir dir;
  const SweepSpec spec = load_sweep_spec(dir.write("spec.yaml", spec_text(test::data("pools/objects/cylinder.obj"), false)));
  const SweepOutcome one = run(spec, options(dir.file("one")));
  ASSERT_TRUE(one.gathered);

  SweepRunOptions second = options(dir.file("two"));
  second.processes.rank = 1;
  second.processes.ranks = 2;
  const SweepOutcome r1 = run(spec, second);
  EXPECT_FALSE(r1.gathered);
  EXPECT_EQ(r1.computed, 2);  // cells 1 and 3
  second.processes.rank = 0;
  const SweepOutcome r0 = run(spec, second);
  ASSERT_TRUE(r0.gathered);
  EXPECT_EQ(r0.computed, 2);  // cells 0 and 2; 1 and 3 gathered from rank 1's checkpoints
  EXPECT_EQ(sweep_csv(spec, r0.cells, r0.summary), sweep_csv(spec, one.cells, one.summary));

  const SweepOutcome again = run(spec, options(dir.file("one")));
  EXPECT_EQ(again.computed, 0);
  EXPECT_EQ(again.resumed, 4);
  EXPECT_EQ(sweep_csv(spec, again.cells, again.summary), sweep_csv(spec, one.cells, one.summary));
}

TEST(SweepPipeline, MalformedMeshThrowsWithItsLine) {
  test::TempDir dir;
  const std::string mesh = dir.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 zero\nf 1 2 3\n");
  const SweepSpec spec = load_sweep_spec(dir.write("spec.yaml", spec_text(mesh, false)));
  try {
    run(spec, options(dir.file("out")));
    FAIL() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.file(), mesh);
    EXPECT_EQ(e.line(), 4);
  }
  // With a settle step (as MPI runs have), the failure goes there instead.
  SweepRunOptions o = options(dir.file("out"));
  bool saw = false;
  o.processes.settle = [&](std::exception_ptr e) {
    saw = e != nullptr;
    return false;
  };
  EXPECT_FALSE(run(spec, o).gathered);
  EXPECT_TRUE(saw);
}

}  // namespace
}  // namespace eigenhand::sweep
