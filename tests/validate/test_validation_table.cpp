// validate::run_table, the pipeline of `eigenhand validate --table`, called
// as a library: every candidate gets a row, the touched ones a rollout, the
// object's weight is its mesh's (a 64-gon prism's closed-form volume), and
// the rows do not depend on the thread count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lib/geometry/mesh.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/validate/validation_report.hpp"
#include "lib/validate/validation_table.hpp"

namespace eigenhand {
namespace {

const std::string kDataDir = EIGENHAND_DATA_DIR;

validate::ValidationTable run(int threads) {
  const model::HandModel m = model::load_design(kDataDir + "/designs/sdm4f");
  validate::TableSettings s;
  s.candidates.count = 4;
  s.candidates.threads = threads;
  s.density = 500;
  std::vector<validate::TableObject> objects{{"cylinder", geometry::load_mesh(kDataDir + "/pools/objects/cylinder.obj")}};
  return validate::run_table(m, objects, s);
}

TEST(ValidationTable, EveryCandidateARowEveryTouchedOneARollout) {
  const validate::ValidationTable one = run(1);
  ASSERT_EQ(one.objects.size(), 1u);
  ASSERT_EQ(one.rows.size(), 4u);
  // Weight: density * volume * g, the cylinder a prism over the inscribed
  // regular 64-gon of radius 35 mm, 120 mm tall (float32 vertices: 1e-6).
  const double r = 0.035, h = 0.12, pi = std::acos(-1.0);
  const double volume = 0.5 * 64 * r * r * std::sin(2 * pi / 64) * h;
  EXPECT_NEAR(one.objects[0].weight / (500 * volume * validate::RolloutSettings{}.gravity), 1.0, 1e-6);
  int touched = 0;
  for (const validate::TableRow& row : one.rows) {
    EXPECT_EQ(row.object, "cylinder");
    EXPECT_EQ(row.touched, sim::touched(row.q));
    if (!row.touched) continue;
    ++touched;
    EXPECT_FALSE(row.r.outcome.empty()) << "a touched candidate without its rollout";
    EXPECT_EQ(row.r.directions.size(), 6u);
  }
  EXPECT_GT(touched, 0);
  EXPECT_GT(one.objects[0].pieces, 0);

  const validate::ValidationTable two = run(2);
  ASSERT_EQ(two.rows.size(), one.rows.size());
  for (std::size_t k = 0; k < one.rows.size(); ++k) {
    EXPECT_EQ(two.rows[k].q.closing.status, one.rows[k].q.closing.status);
    EXPECT_EQ(two.rows[k].r.outcome, one.rows[k].r.outcome);
    EXPECT_EQ(two.rows[k].r.held, one.rows[k].r.held);
    EXPECT_EQ(two.rows[k].r.release_displacement, one.rows[k].r.release_displacement);  // bit for bit
  }
}

// The reporter: one CSV row per candidate, the JSON's counts those of the
// rows, the ranking within --top and among stable grasps only.
TEST(ValidationTable, TheReportCountsWhatTheRowsHold) {
  validate::ValidationTable t = run(1);
  validate::TableReportOptions o;
  o.design = "sdm4f";
  o.count = 4;
  o.top = 1;
  const validate::TableReport r = validate::report_table(t, o);
  EXPECT_EQ(std::count(r.csv.begin(), r.csv.end(), '\n'), 5) << r.csv;  // header + 4 rows
  int touched = 0, stable = 0, held = 0, top = 0;
  for (const validate::TableRow& row : t.rows) {
    touched += row.touched;
    stable += row.touched && sim::is_stable(row.q.closing.status);
    held += row.touched && row.r.held;
    top += row.top;
    if (row.top) EXPECT_TRUE(sim::is_stable(row.q.closing.status));
  }
  EXPECT_LE(top, 1);
  EXPECT_EQ(top, stable > 0 ? 1 : 0);
  const std::string counts = "\"touched\": " + std::to_string(touched) + ",\n      \"stable\": " + std::to_string(stable) +
                             ",\n      \"held_six\": " + std::to_string(held) + ",";
  EXPECT_NE(r.json.find(counts), std::string::npos) << r.json;
  EXPECT_NE(r.text.find("design sdm4f, 4 candidates per object"), std::string::npos) << r.text;
}

TEST(ValidationTable, BadSettingsAreRefusedBeforeAnyWork) {
  const model::HandModel m = model::load_design(kDataDir + "/designs/sdm4f");
  validate::TableSettings s;
  s.candidates.count = 0;
  EXPECT_THROW(validate::run_table(m, {}, s), std::invalid_argument);
}

}  // namespace
}  // namespace eigenhand
