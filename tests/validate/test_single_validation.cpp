// One grasp's validation (lib/validate/single_validation) called as a
// library: its JSON and trace equal what the CLI writes for the same grasp;
// the quasistatic part is the closing `simulate` gives for that candidate;
// the exported object's mass is the density times the mesh's volume
// (divergence theorem over its triangles, worked out here); and a malformed
// mesh throws io::InputError with its file and line.
#include <gtest/gtest.h>

#include "lib/io/input_error.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/sim/simulate_run.hpp"
#include "lib/validate/single_validation.hpp"
#include "lib/validate/single_validation_report.hpp"
#include "support/fixtures.hpp"
#include "support/run_command.hpp"
#include "support/temp_files.hpp"

namespace eigenhand::validate {
namespace {

const model::HandModel& sdm4f() {
  static const model::HandModel m = model::load_design(test::data("designs/sdm4f"));
  return m;
}

// A short rollout: the test is of the pipeline, not of the hold.
SingleValidationRequest short_request() {
  SingleValidationRequest r;
  r.object_file = test::data("pools/objects/cylinder.obj");
  r.candidate = 2;
  r.count = 12;
  r.rollout.close_time = 0.2;
  r.rollout.settle_time = 0.1;
  r.rollout.release_time = 0.05;
  r.rollout.hold_time = 0.2;
  return r;
}

TEST(SingleValidationPipeline, WritesWhatTheCliWrites) {
  test::TempDir dir;
  SingleValidationRequest r = short_request();
  r.trace = true;
  const SingleValidation v = run_single_validation(sdm4f(), r);
  const auto cli = test::run("validate -q --object " + r.object_file +
                             " --candidate 2 -n 12 --close-time 0.2 --settle-time 0.1 --release-time 0.05 "
                             "--hold-time 0.2 --json " + dir.file("v.json") + " --trace " + dir.file("t.csv"));
  ASSERT_EQ(cli.code, 0) << cli.output;
  EXPECT_EQ(single_validation_json(sdm4f(), r.object_file, v, false), test::read_text(dir.file("v.json")));
  EXPECT_EQ(rollout_trace_csv(v.rollout), test::read_text(dir.file("t.csv")));
  EXPECT_FALSE(v.rollout.trace.empty());
}

TEST(SingleValidationPipeline, TheClosingOfSimulateAndTheMassOfTheMesh) {
  const SingleValidationRequest r = short_request();
  const SingleValidation v = run_single_validation(sdm4f(), r);
  sim::SimulateRequest s;
  s.object_file = r.object_file;
  s.candidate = 2;
  s.count = 12;
  const sim::CandidateResult c = sim::run_simulate(sdm4f(), s);
  EXPECT_EQ(v.quasistatic.closing.status, c.closing.status);
  EXPECT_EQ(v.quasistatic.closing.q, c.closing.q);
  EXPECT_TRUE(v.object.pose.isApprox(c.object_pose, 0.0));
  // Volume = sum over triangles of a . (b x c) / 6.
  const geometry::Mesh& m = v.object.mesh;
  double volume = 0;
  for (Eigen::Index t = 0; t < m.triangles.rows(); ++t) {
    const Eigen::Vector3d a = m.vertices.row(m.triangles(t, 0)).transpose();
    const Eigen::Vector3d b = m.vertices.row(m.triangles(t, 1)).transpose();
    const Eigen::Vector3d d = m.vertices.row(m.triangles(t, 2)).transpose();
    volume += a.dot(b.cross(d)) / 6.0;
  }
  EXPECT_NEAR(v.exported.object_mass, r.density * volume, 1e-9 * r.density * volume);
}

TEST(SingleValidationPipeline, MalformedMeshThrowsWithItsLine) {
  test::TempDir dir;
  SingleValidationRequest r = short_request();
  r.object_file = dir.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.5\nf 1 2 x\n");
  try {
    run_single_validation(sdm4f(), r);
    FAIL() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.file(), r.object_file);
    EXPECT_EQ(e.line(), 5);
  }
  r = short_request();
  r.position = {0, 0, 0.1};
  EXPECT_THROW(run_single_validation(sdm4f(), r), std::invalid_argument);  // a candidate and a pose
}

}  // namespace
}  // namespace eigenhand::validate
