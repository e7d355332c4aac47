// eigenhand eigengrasps fit and eigenhand plan end to end: reports, written
// files, FILE:LINE errors with nothing written.
#include <gtest/gtest.h>

#include <cstdio>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "lib/planner/eigengrasps.hpp"
#include "lib/planner/random.hpp"
#include "lib/pool/pool.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;

namespace {

// 200 gripper2f postures in a 2-D subspace (flexion of both fingers, curl of
// the distal joints) plus 1e-4 rad noise.
std::string postures_csv() {
  planner::Random rng(21);
  std::string out = "right_3,right_2,right_1,left_3,left_2,left_1\n";
  char buf[200];
  for (int i = 0; i < 200; ++i) {
    const double a = rng.uniform(0.0, 0.8), b = rng.uniform(-0.3, 0.3);
    double q[6];  // left_1..3, right_1..3
    for (int f = 0; f < 2; ++f) {
      q[3 * f + 0] = a + 1e-4 * rng.normal();
      q[3 * f + 1] = a + 0.5 * b + 1e-4 * rng.normal();
      q[3 * f + 2] = 0.2 + b + 1e-4 * rng.normal();
    }
    std::snprintf(buf, sizeof buf, "%.10f,%.10f,%.10f,%.10f,%.10f,%.10f\n", q[5], q[4], q[3], q[2], q[1], q[0]);
    out += buf;
  }
  return out;
}

}  // namespace

TEST(EigengraspsCli, FitWritesTheSubspaceAndReportsTheVariance) {
  test::TempDir dir;
  const std::string csv = dir.write("postures.csv", postures_csv());
  const std::string out = dir.file("fit.yaml");
  const auto r = test::run("eigengrasps fit " + csv + " -k 2 -o " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("200 postures of design gripper2f"), std::string::npos) << r.output;
  const auto at = r.output.find("2 eigengrasps explain ");
  ASSERT_NE(at, std::string::npos) << r.output;
  EXPECT_GT(std::stod(r.output.substr(at + 22)), 99.99) << r.output;  // percent
  const planner::EigengraspFile f = planner::load_eigengrasps(out, test::gripper2f());
  ASSERT_EQ(f.space.size(), 2);
  ASSERT_EQ(f.variance.size(), 2u);
  EXPECT_GT(f.variance[0] + f.variance[1], 0.9999);
  // The flexion direction (1,1,0,1,1,0)/2 lies in the fitted span.
  Eigen::VectorXd flex(6);
  flex << 1, 1, 0, 1, 1, 0;
  const Eigen::VectorXd q = f.space.origin() + 0.1 * flex;
  EXPECT_LE((f.space.project(q) - q).norm(), 1e-3);
}

TEST(EigengraspsCli, BadCsvExitsTwoAndWritesNothing) {
  test::TempDir dir;
  const std::string csv = dir.write("postures.csv", "left_1,left_2,left_3,right_1,right_2,right_3\n0,0,0,0,0,0\n0,0,0,0,zero,0\n");
  const std::string out = dir.file("fit.yaml");
  const auto r = test::run("eigengrasps fit " + csv + " -o " + out);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(csv + ":3: field 5 is not a finite number: 'zero'"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  const auto k = test::run("eigengrasps fit " + dir.write("ok.csv", postures_csv()) + " -k 9 -o " + out);
  EXPECT_EQ(k.code, 2) << k.output;
  EXPECT_NE(k.output.find("-k must lie in [1, 6]"), std::string::npos) << k.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(PlanCli, WritesTheFormClosedGraspsAsAPool) {
  test::TempDir dir;
  const std::string pool = dir.file("pool.yaml"), csv = dir.file("plan.csv");
  const auto r = test::run("plan --object " + test::data("pools/objects/cylinder.obj") +
                           " --iterations 3000 --best 5 --threads 2 -o " + pool + " --csv " + csv);
  ASSERT_EQ(r.code, 0) << r.output;
  // The CSV has one row per closed pre-grasp; its form_closed column counts
  // the pool's grasps, and the posture where each closing ended follows it.
  std::istringstream rows(test::read_text(csv));
  std::string line;
  std::getline(rows, line);
  EXPECT_NE(line.find(",status,contacts,epsilon,form_closed,q_left_1,q_left_2,q_left_3,q_right_1,q_right_2,q_right_3"),
            std::string::npos)
      << line;
  const auto split = [](const std::string& row) {
    std::vector<std::string> cells;
    std::istringstream cs(row);
    for (std::string c; std::getline(cs, c, ',');) cells.push_back(c);
    if (!row.empty() && row.back() == ',') cells.emplace_back();  // an empty last cell
    return cells;
  };
  const std::vector<std::string> header = split(line);
  ASSERT_EQ(header.size(), 23u) << line;  // run, seed, rank, quality, 6 pose, 2 amplitudes, 4 closing, 6 joints, links
  ASSERT_EQ(header[15], "form_closed");
  ASSERT_EQ(header[22], "contact_links");
  int lines = 0, closed = 0;
  while (std::getline(rows, line)) {
    ++lines;
    const std::vector<std::string> cells = split(line);
    ASSERT_EQ(cells.size(), header.size()) << line;
    closed += cells[15] == "1";
    for (std::size_t k = 16; k < 22; ++k) EXPECT_TRUE(std::isfinite(std::stod(cells[k]))) << line;
    // As many contacts as the contacts column says touch at least one link, and only links of gripper2f.
    if (cells[13] != "0") {
      EXPECT_FALSE(cells[22].empty()) << line;
      std::istringstream names(cells[22]);
      for (std::string n; names >> n;) EXPECT_TRUE(n == "palm" || n.rfind("left_", 0) == 0 || n.rfind("right_", 0) == 0) << n;
    }
  }
  EXPECT_EQ(lines, 5);
  ASSERT_GT(closed, 0) << r.output;
  const pool::Pool p = pool::load_pool(pool, test::gripper2f());
  EXPECT_EQ(static_cast<int>(p.grasps.size()), closed);
  EXPECT_NE(r.output.find("form-closed: " + std::to_string(closed) + " of 5"), std::string::npos) << r.output;
  for (const auto& g : p.grasps) {
    EXPECT_EQ(g.object, "cylinder");
    EXPECT_FALSE(g.contacts.empty());
  }
  // Same seed, same pool byte for byte, whatever the thread count.
  const std::string again = dir.file("again.yaml");
  const auto r2 = test::run("plan --object " + test::data("pools/objects/cylinder.obj") +
                            " --iterations 3000 --best 5 --threads 1 -q -o " + again);
  ASSERT_EQ(r2.code, 0) << r2.output;
  // (The header names the output path: compare from the document on.)
  const std::string a = test::read_text(again), b = test::read_text(pool);
  EXPECT_EQ(a.substr(a.find("format:")), b.substr(b.find("format:")));
}

TEST(PlanCli, BadInputExitsTwoAndWritesNothing) {
  test::TempDir dir;
  const std::string pool = dir.file("pool.yaml");
  const auto missing = test::run("plan --object " + dir.file("nothing.obj") + " -o " + pool);
  EXPECT_EQ(missing.code, 2) << missing.output;
  const std::string eg = dir.write("eg.yaml", test::replace_once(test::read_text(test::data("designs/gripper2f/eigengrasps.yaml")),
                                                                 "    min: -0.6", "    min: 2.0"));
  const auto bad = test::run("plan --object " + test::data("pools/objects/cylinder.obj") + " --eigengrasps " + eg +
                             " --iterations 10 -o " + pool);
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find(eg + ":" + std::to_string(test::line_of(test::read_text(eg), "    min: 2.0")) + ": "),
            std::string::npos)
      << bad.output;
  EXPECT_FALSE(std::filesystem::exists(pool));
}

// --dimensions K plans in the subspace of the file's first K eigengrasps:
// the CSV has K amplitude columns, and a K the file lacks is bad input.
TEST(PlanCli, DimensionsTakeTheFirstEigengrasps) {
  test::TempDir dir;
  const std::string csv = dir.file("plan.csv");
  const auto r = test::run("plan --design " + test::data("designs/human20") + " --object " +
                           test::data("pools/objects/cylinder.obj") + " --iterations 200 --best 2 --hold-object --dimensions 2 -q --csv " + csv);
  ASSERT_EQ(r.code == 0 || r.code == 1, true) << r.output;  // 1: no form-closed grasp, no pool asked for
  const std::string rows = test::read_text(csv);
  const std::string header = rows.substr(0, rows.find('\n'));
  EXPECT_NE(header.find(",thumb_rotation_mcp_flexion,mcp_extension_pip_flexion,status,"), std::string::npos) << header;
  const auto bad = test::run("plan --design " + test::data("designs/human20") + " --object " +
                             test::data("pools/objects/cylinder.obj") + " --iterations 10 --dimensions 7");
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--dimensions 7: "), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("defines 6 eigengrasps"), std::string::npos) << bad.output;
}

// --trace: the annealing's progress (the thesis' Figure 4.4): a row every
// --trace-every iterations per run, the best quality never falls, and the
// last row's best is the quality of the run's best pre-grasp.
TEST(PlanCli, TraceRecordsTheBestQualityAlongTheRun) {
  test::TempDir dir;
  const std::string trace = dir.file("trace.csv"), csv = dir.file("plan.csv");
  const auto r = test::run("plan --object " + test::data("pools/objects/cylinder.obj") +
                           " --iterations 3000 --runs 2 --best 3 -q --trace-every 1000 --trace " + trace + " --csv " + csv);
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.output;
  std::istringstream rows(test::read_text(trace));
  std::string line;
  std::getline(rows, line);
  EXPECT_EQ(line, "run,seed,iteration,best_quality,current_quality,generating_temperature,acceptance_temperature");
  std::vector<std::vector<double>> t;
  while (std::getline(rows, line)) {
    std::vector<double> v;
    std::istringstream cs(line);
    for (std::string c; std::getline(cs, c, ',');) v.push_back(std::stod(c));
    ASSERT_EQ(v.size(), 7u) << line;
    t.push_back(v);
  }
  ASSERT_EQ(t.size(), 6u);
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(t[i][0], i < 3 ? 1 : 2);
    EXPECT_EQ(t[i][2], 1000.0 * static_cast<double>(i % 3 + 1));
    EXPECT_GE(t[i][3], t[i][4]);  // the best is at least the current
    if (i % 3) EXPECT_GE(t[i][3], t[i - 1][3]);
  }
  // The plan CSV's rank-0 row of each run has the trace's final best quality.
  std::istringstream plan(test::read_text(csv));
  std::getline(plan, line);
  int checked = 0;
  while (std::getline(plan, line)) {
    std::istringstream cs(line);
    std::string run, seed, rank, quality;
    std::getline(cs, run, ','), std::getline(cs, seed, ','), std::getline(cs, rank, ','), std::getline(cs, quality, ',');
    if (rank != "0") continue;
    EXPECT_DOUBLE_EQ(std::stod(quality), t[run == "1" ? 2 : 5][3]) << line;
    ++checked;
  }
  EXPECT_EQ(checked, 2);
}

// --energy potential-quality plans on the GWS epsilon of (5.1): the best
// pre-grasp's quality is an epsilon (0 < Q < 1 here, where the contact-distance
// Q of 15 desired contacts reaches several units), and an unknown energy is
// bad input.
TEST(PlanCli, PotentialQualityEnergy) {
  test::TempDir dir;
  const std::string csv = dir.file("plan.csv");
  const auto r = test::run("plan --object " + test::data("pools/objects/cylinder.obj") +
                           " --iterations 1000 --best 2 --energy potential-quality --csv " + csv);
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.output;
  EXPECT_NE(r.output.find("potential-quality energy"), std::string::npos) << r.output;
  std::istringstream rows(test::read_text(csv));
  std::string line;
  std::getline(rows, line);
  // The run finds potential form closure (Q > 0: an epsilon, not the 0 of
  // a degenerate hull), best first.
  int n = 0;
  double previous = std::numeric_limits<double>::infinity();
  while (std::getline(rows, line)) {
    std::istringstream cs(line);
    std::string cell;
    for (int k = 0; k < 4; ++k) std::getline(cs, cell, ',');
    const double q = std::stod(cell);
    EXPECT_GT(q, 0.0) << line;
    EXPECT_LT(q, 1.0) << line;
    EXPECT_LE(q, previous) << line;
    previous = q;
    ++n;
  }
  EXPECT_EQ(n, 2);
  const auto bad = test::run("plan --object " + test::data("pools/objects/cylinder.obj") + " --iterations 10 --energy fast");
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--energy"), std::string::npos) << bad.output;
}

// plan --interactive replays a stream: a still wrist gives form-closed
// grasps, the pool holds them, the time to the first is reported; a bad
// stream is bad input naming its line, and nothing is written.
TEST(PlanCli, InteractiveReplaysAStream) {
  test::TempDir dir;
  const std::string stream = dir.write("still.csv", "time,x,y,z,rx,ry,rz\n0,0,-0.09,0,0,0,0\n");
  const std::string pool = dir.file("pool.yaml"), csv = dir.file("found.csv");
  const auto r = test::run("plan --interactive --input " + stream + " --object " + test::data("pools/objects/cylinder.obj") +
                           " --approach 0 1 0 --duration 0.6 --restart-every 1000 --threads 2 -o " + pool + " --csv " + csv);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("3000 iterations"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("sample 0 (line 2, stream 0.000 s): candidate "), std::string::npos) << r.output;
  const pool::Pool p = pool::load_pool(pool, test::gripper2f());
  EXPECT_FALSE(p.grasps.empty());
  for (const auto& g : p.grasps) EXPECT_EQ(g.id.rfind("cylinder-interactive-r", 0), 0u) << g.id;
  EXPECT_EQ(test::read_text(csv).substr(0, 60), "candidate,run,rank,iteration,stream_time,sample,quality,dist");
  const std::string bad = dir.write("bad.csv", "time,x,y,z,rx,ry,rz\n0,0,-0.09,0,0,0\n");
  const std::string pool2 = dir.file("pool2.yaml");
  const auto b = test::run("plan --interactive --input " + bad + " --object " + test::data("pools/objects/cylinder.obj") + " -o " + pool2);
  EXPECT_EQ(b.code, 2) << b.output;
  EXPECT_NE(b.output.find(bad + ":2: 6 fields, the header has 7"), std::string::npos) << b.output;
  EXPECT_FALSE(std::filesystem::exists(pool2));
}
