// validate::run_table, the pipeline of `eigenhand validate --table`, called
// as a library: every candidate gets a row, the touched ones a rollout, the
// object's weight is its mesh's (a 64-gon prism's closed-form volume), and
// the rows do not depend on the thread count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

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
    // The stiffness beside epsilon: exactly where the closing ended stable,
    // and positive there (a stable grasp of the cylinder resists every twist).
    const bool stable_row = row.touched && sim::is_stable(row.q.closing.status);
    EXPECT_EQ(std::isfinite(row.stiffness), stable_row) << row.q.start.index;
    if (stable_row) EXPECT_GT(row.stiffness, 0) << row.q.start.index;
  }
  EXPECT_LE(top, 1);
  EXPECT_EQ(top, stable > 0 ? 1 : 0);
  const std::string counts = "\"touched\": " + std::to_string(touched) + ",\n      \"stable\": " + std::to_string(stable) +
                             ",\n      \"held_six\": " + std::to_string(held) + ",";
  EXPECT_NE(r.json.find(counts), std::string::npos) << r.json;
  EXPECT_NE(r.text.find("design sdm4f, 4 candidates per object"), std::string::npos) << r.text;
}

// A table of made-up rows (no closing, no rollout): five candidates of one
// object, four stable, whose epsilon and stiffness disagree on the best.
validate::ValidationTable made_up_table() {
  const double nan = std::nan("");
  struct Made {
    sim::ClosingStatus status;
    double epsilon, stiffness;
  };
  const std::vector<Made> made = {{sim::ClosingStatus::stable, 0.30, 1800},
                                  {sim::ClosingStatus::stable, 0.35, 200},
                                  {sim::ClosingStatus::stable, 0.33, nan},  // no K: ranks last by stiffness
                                  {sim::ClosingStatus::slip, nan, nan},
                                  {sim::ClosingStatus::stable, 0.31, 900}};
  validate::ValidationTable t;
  for (std::size_t i = 0; i < made.size(); ++i) {
    validate::TableRow row;
    row.object = "thing";
    row.touched = true;
    row.q.start.index = static_cast<int>(i);
    row.q.closing.status = made[i].status;
    row.q.closing.epsilon = made[i].epsilon;
    row.q.closing.final_unbalance = made[i].status == sim::ClosingStatus::stable ? 0.0 : 1.0;
    row.stiffness = made[i].stiffness;
    t.rows.push_back(row);
  }
  validate::TableObjectResult o;
  o.name = "thing";
  o.weight = 1.0;
  t.objects.push_back(o);
  return t;
}

std::vector<int> top_rows(const validate::ValidationTable& t) {
  std::vector<int> out;
  for (const validate::TableRow& row : t.rows)
    if (row.top) out.push_back(row.q.start.index);
  return out;
}

// #GA by epsilon takes the two largest epsilons, by stiffness the two
// stiffest (a stable row without K only after every number); the CSV's last
// column is each row's stiffness; the JSON and the text give #GA by both
// measures with their medians (worked out by hand from the rows above).
TEST(ValidationTable, RankByChoosesGaByEpsilonOrStiffness) {
  validate::TableReportOptions o;
  o.design = "made-up";
  o.count = 5;
  o.top = 2;
  validate::ValidationTable t = made_up_table();
  const validate::TableReport by_e = validate::report_table(t, o);
  EXPECT_EQ(top_rows(t), (std::vector<int>{1, 2}));
  std::istringstream in(by_e.csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.substr(line.rfind(',') + 1), "stiffness");
  const std::vector<std::string> last = {"1800.0", "200.0", "", "", "900.0"};
  for (const std::string& expected : last) {
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(line.substr(line.rfind(',') + 1), expected) << line;
  }
  const auto j = nlohmann::json::parse(by_e.json);
  EXPECT_EQ(j["rank_by"], "epsilon");
  const auto& r = j["objects"]["thing"]["ranking"];
  EXPECT_EQ(r["epsilon"]["top"], 2);
  EXPECT_NEAR(r["epsilon"]["median_epsilon"].get<double>(), 0.34, 1e-15);
  EXPECT_NEAR(r["epsilon"]["median_stiffness"].get<double>(), 200, 1e-12);  // the one finite value
  EXPECT_NEAR(r["stiffness"]["median_epsilon"].get<double>(), 0.305, 1e-15);
  EXPECT_NEAR(r["stiffness"]["median_stiffness"].get<double>(), 1350, 1e-12);
  EXPECT_NE(by_e.text.find("#GA by epsilon and by stiffness"), std::string::npos) << by_e.text;
  EXPECT_NE(by_e.text.find("ordered by final unbalance then epsilon, at most 2"), std::string::npos) << by_e.text;

  o.rank_by = sim::RankBy::stiffness;
  t = made_up_table();
  const validate::TableReport by_k = validate::report_table(t, o);
  EXPECT_EQ(top_rows(t), (std::vector<int>{0, 4}));
  EXPECT_EQ(nlohmann::json::parse(by_k.json)["rank_by"], "stiffness");
  EXPECT_NE(by_k.text.find("ordered by stiffness then epsilon, at most 2"), std::string::npos) << by_k.text;
  // The section is the same whichever ranking the table uses.
  const auto section = [](const std::string& text) { return text.substr(text.find("#GA by epsilon and by stiffness")); };
  EXPECT_EQ(section(by_k.text).substr(0, 400), section(by_e.text).substr(0, 400));

  o.top = 10;
  t = made_up_table();
  validate::report_table(t, o);
  EXPECT_EQ(top_rows(t), (std::vector<int>{0, 1, 2, 4}));  // every stable row, the slip one never
}

TEST(ValidationTable, BadSettingsAreRefusedBeforeAnyWork) {
  const model::HandModel m = model::load_design(kDataDir + "/designs/sdm4f");
  validate::TableSettings s;
  s.candidates.count = 0;
  EXPECT_THROW(validate::run_table(m, {}, s), std::invalid_argument);
}

}  // namespace
}  // namespace eigenhand
