// The simulate and candidates pipelines (lib/sim/simulate_run,
// candidates_run) called as a library: the files they render equal, byte for
// byte, what the CLI writes for the same input; their values agree with what
// is known without the code (an object out of reach is never touched, the
// trace's tension is the actuation times the actuator force, the counts of
// a table row add up); and a malformed object mesh throws io::InputError
// naming its file and line.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "lib/io/input_error.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/pool/pool.hpp"
#include "lib/sim/candidates_run.hpp"
#include "lib/sim/simulate_report.hpp"
#include "lib/sim/simulate_run.hpp"
#include "support/fixtures.hpp"
#include "support/run_command.hpp"
#include "support/temp_files.hpp"

namespace eigenhand::sim {
namespace {

const model::HandModel& sdm4f() {
  static const model::HandModel m = model::load_design(test::data("designs/sdm4f"));
  return m;
}

std::vector<std::string> csv_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(SimulatePipeline, WritesWhatTheCliWrites) {
  test::TempDir dir;
  SimulateRequest r;
  r.object_file = test::data("pools/objects/cylinder.obj");
  r.candidate = 3;
  r.count = 40;
  r.trace = true;
  const CandidateResult c = run_simulate(sdm4f(), r);
  const auto run = test::run("simulate -q --candidate 3 -n 40 --object " + r.object_file + " --json " +
                             dir.file("s.json") + " --trace " + dir.file("s.csv"));
  ASSERT_EQ(run.code, 0) << run.output;
  EXPECT_EQ(simulate_json(sdm4f(), r.object_file, c), test::read_text(dir.file("s.json")));
  EXPECT_EQ(simulate_trace_csv(sdm4f(), c.closing), test::read_text(dir.file("s.csv")));
}

TEST(SimulatePipeline, ObjectOutOfReachIsNeverTouched) {
  SimulateRequest r;
  r.object_file = test::data("pools/objects/cylinder.obj");
  r.position = {2.0, 0.0, 0.0};  // 2 m from the base: beyond any link of a 0.2 m hand
  r.trace = true;
  const CandidateResult c = run_simulate(sdm4f(), r);
  EXPECT_EQ(c.closing.status, ClosingStatus::no_contact);
  EXPECT_TRUE(c.closing.contacts.empty());
  EXPECT_TRUE(c.closing.events.empty());
  EXPECT_EQ(c.object_pose.translation(), Eigen::Vector3d(2.0, 0.0, 0.0));
  // The trace: tension = actuation x the actuator's force, row by row; the
  // last row is the final posture that the JSON names joint by joint.
  const double force = sdm4f().actuators.at(0).force;
  const auto lines = csv_lines(simulate_trace_csv(sdm4f(), c.closing));
  ASSERT_EQ(lines.size(), c.closing.trace.size() + 1);
  for (std::size_t k = 0; k < c.closing.trace.size(); ++k) {
    std::istringstream row(lines[k + 1]);
    std::string step, s, t;
    std::getline(row, step, ',');
    std::getline(row, s, ',');
    std::getline(row, t, ',');
    EXPECT_EQ(std::stoul(step), k);
    EXPECT_NEAR(std::stod(t), std::stod(s) * force, 1e-12 * force);
  }
  const auto j = nlohmann::json::parse(simulate_json(sdm4f(), r.object_file, c));
  EXPECT_EQ(j["outcome"], "no_contact");
  ASSERT_EQ(j["joints"].size(), static_cast<std::size_t>(sdm4f().dofs()));
  for (int i = 0; i < sdm4f().dofs(); ++i)
    EXPECT_EQ(j["joints"][sdm4f().joints[static_cast<std::size_t>(sdm4f().dof_joints[static_cast<std::size_t>(i)])].name]
                  .get<double>(),
              c.closing.trace.back().q[i]);
}

TEST(SimulatePipeline, MalformedMeshThrowsWithItsLine) {
  test::TempDir dir;
  SimulateRequest r;
  r.object_file = dir.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 nine\n");
  try {
    run_simulate(sdm4f(), r);
    FAIL() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.file(), r.object_file);
    EXPECT_EQ(e.line(), 4);
    EXPECT_NE(std::string(e.what()).find(r.object_file + ":4: "), std::string::npos) << e.what();
  }
  r.object_file = test::data("pools/objects/cylinder.obj");
  r.candidate = 40;
  r.count = 40;
  EXPECT_THROW(run_simulate(sdm4f(), r), std::invalid_argument);
}

TEST(CandidatesPipeline, WritesWhatTheCliWrites) {
  test::TempDir dir;
  CandidatesRequest r;
  r.object_files = {test::data("pools/objects/mug.obj")};
  r.settings.count = 16;
  r.settings.threads = 2;
  r.command = "the command";
  const CandidatesOutcome out = run_candidate_grasps(sdm4f(), r);
  const auto run = test::run("candidates -q --object " + r.object_files[0] + " -n 16 --threads 2 -o " +
                             dir.file("mug.yaml"));
  ASSERT_EQ(run.code, 0) << run.output;
  EXPECT_EQ(out.csv, test::read_text(dir.file("mug.candidates.csv")));
  // The pool's header names the command line; the grasps below it are the CLI's.
  const std::string cli_pool = test::read_text(dir.file("mug.yaml"));
  ASSERT_EQ(out.objects.size(), 1u);
  const std::string& pool = out.objects[0].pool_text;
  ASSERT_FALSE(pool.empty());
  EXPECT_EQ(pool.substr(pool.find("\ndesign:")), cli_pool.substr(cli_pool.find("\ndesign:")));
}

TEST(CandidatesPipeline, CountsAddUpAndThePoolHoldsTheTouched) {
  CandidatesRequest r;
  r.object_files = {test::data("pools/objects/glass.obj"), test::data("pools/objects/mug.obj")};
  r.settings.count = 12;
  r.settings.threads = 2;
  const CandidatesOutcome out = run_candidate_grasps(sdm4f(), r);
  ASSERT_EQ(out.objects.size(), 2u);
  EXPECT_EQ(out.objects[0].name, "glass");
  EXPECT_EQ(out.objects[1].name, "mug");
  const auto lines = csv_lines(out.csv);
  EXPECT_EQ(lines.size(), 1u + 24u);  // header, a row per candidate
  for (const ObjectCandidates& o : out.objects) {
    ASSERT_EQ(o.results.size(), 12u);
    int miss = 0, touch = 0, stable = 0;
    for (const CandidateResult& c : o.results) {
      miss += c.miss;
      touch += touched(c);
      stable += !c.miss && is_stable(c.closing.status);
    }
    EXPECT_EQ(o.miss, miss);
    EXPECT_EQ(o.touched, touch);
    EXPECT_EQ(o.stable, stable);
    EXPECT_LE(o.stable, o.touched);
    EXPECT_LE(o.touched + o.miss, 12);
    if (o.touched == 0) continue;
    test::TempDir dir;
    const pool::Pool p = pool::load_pool(dir.write("p.yaml", o.pool_text), sdm4f());
    EXPECT_EQ(static_cast<int>(p.grasps.size()), o.touched);
  }
}

TEST(CandidatesPipeline, FlatMeshThrowsNamingIt) {
  test::TempDir dir;
  CandidatesRequest r;
  r.object_files = {dir.write("flat.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")};
  try {
    run_candidate_grasps(sdm4f(), r);
    FAIL() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.file(), r.object_files[0]);
    EXPECT_NE(e.reason().find("flat"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace eigenhand::sim
