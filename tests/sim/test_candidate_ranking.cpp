// Ranking candidates by epsilon or by stiffness (lib/sim/candidates_report,
// candidates_run; `eigenhand candidates --rank-by --top`): the order rule on
// hand-picked values, and a ranked pool holding exactly the stable
// candidates of the CSV sorted by the CSV's own epsilon or stiffness column;
// the CSV is the same with or without a ranking; the CLI writes what the
// library renders; the stiffness column is the smallest eigenvalue that
// `eigenhand stiffness` finds for the same grasp at the same tension.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "lib/io/number_format.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/pool/pool.hpp"
#include "lib/sim/candidates_report.hpp"
#include "lib/sim/candidates_run.hpp"
#include "support/fixtures.hpp"
#include "support/run_command.hpp"
#include "support/temp_files.hpp"

namespace eigenhand::sim {
namespace {

const model::HandModel& ranking_design() {
  static const model::HandModel m = model::load_design(test::data("designs/sdm4f"));
  return m;
}

const double kNoValue = std::numeric_limits<double>::quiet_NaN();

TEST(CandidateRanking, TheOrderRule) {
  // By stiffness: the stiffer first whatever epsilon says.
  EXPECT_TRUE(ranks_before(RankBy::stiffness, 0.1, 500, 7, 0.3, 400, 1));
  EXPECT_FALSE(ranks_before(RankBy::stiffness, 0.3, 400, 1, 0.1, 500, 7));
  // A stiffness that could not be computed ranks below any number.
  EXPECT_TRUE(ranks_before(RankBy::stiffness, 0.1, 1e-3, 7, 0.3, kNoValue, 1));
  EXPECT_FALSE(ranks_before(RankBy::stiffness, 0.3, kNoValue, 1, 0.1, 1e-3, 7));
  // Equal stiffness: epsilon, then the pose index.
  EXPECT_TRUE(ranks_before(RankBy::stiffness, 0.3, 400, 9, 0.2, 400, 1));
  EXPECT_TRUE(ranks_before(RankBy::stiffness, 0.3, 400, 1, 0.3, 400, 9));
  EXPECT_FALSE(ranks_before(RankBy::stiffness, 0.3, 400, 9, 0.3, 400, 1));
  // By epsilon: stiffness plays no part.
  EXPECT_TRUE(ranks_before(RankBy::epsilon, 0.3, 1, 9, 0.2, 900, 1));
  EXPECT_TRUE(ranks_before(RankBy::epsilon, 0.3, 1, 1, 0.3, 900, 9));
  EXPECT_STREQ(to_string(RankBy::stiffness), "stiffness");
  EXPECT_STREQ(to_string(RankBy::epsilon), "epsilon");
}

// One CSV row's fields (the two quoted poses hold commas).
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) out.emplace_back();
    else out.back() += c;
  }
  return out;
}

struct CsvRow {
  std::string id;
  int index;
  double epsilon, stiffness;
};

// The stable rows of a candidates CSV, by its header's column names.
std::vector<CsvRow> csv_stable_rows(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> head = csv_fields(line);
  auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(head.begin(), head.end(), name) - head.begin());
  };
  const std::size_t id = col("id"), index = col("index"), outcome = col("outcome"), eps = col("epsilon"),
                    stiff = col("stiffness");
  EXPECT_EQ(stiff, head.size() - 1) << "stiffness is the last column";
  std::vector<CsvRow> out;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = csv_fields(line);
    if (f.at(outcome) != "stable") continue;
    out.push_back({f.at(id), std::stoi(f.at(index)), std::stod(f.at(eps)),
                   f.at(stiff).empty() ? kNoValue : std::stod(f.at(stiff))});
  }
  return out;
}

std::vector<std::string> ranked_pool_ids(const std::string& text) {
  test::TempDir dir;
  const pool::Pool p = pool::load_pool(dir.write("p.yaml", text), ranking_design());
  std::vector<std::string> ids;
  for (const auto& g : p.grasps) ids.push_back(g.id);
  return ids;
}

CandidatesRequest mug_request(int count) {
  CandidatesRequest r;
  r.object_files = {test::data("pools/objects/mug.obj")};
  r.settings.count = count;
  r.settings.threads = 2;
  r.command = "the command";
  return r;
}

TEST(CandidateRanking, RankedPoolsAreTheCsvsStableRowsSorted) {
  CandidatesRequest r = mug_request(24);
  const CandidatesOutcome plain = run_candidate_grasps(ranking_design(), r);
  const std::vector<CsvRow> stable = csv_stable_rows(plain.csv);
  ASSERT_GE(stable.size(), 5u) << plain.csv;
  for (const CsvRow& s : stable) EXPECT_GT(s.stiffness, 0) << s.id << ": a stable grasp of the mug resists every twist";

  r.rank_by = RankBy::stiffness;
  r.top = 4;
  const CandidatesOutcome by_k = run_candidate_grasps(ranking_design(), r);
  EXPECT_EQ(by_k.csv, plain.csv) << "the CSV lists every candidate, ranked or not";
  std::vector<CsvRow> sorted = stable;
  std::sort(sorted.begin(), sorted.end(), [](const CsvRow& a, const CsvRow& b) { return a.stiffness > b.stiffness; });
  ASSERT_EQ(by_k.objects.size(), 1u);
  const std::vector<std::string> ids = ranked_pool_ids(by_k.objects[0].pool_text);
  ASSERT_EQ(ids.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(ids[k], sorted[k].id) << "rank " << k + 1;
  // The strict order is not a tie broken by epsilon: the values differ.
  EXPECT_GT(sorted[0].stiffness, sorted[3].stiffness);
  EXPECT_NE(by_k.objects[0].pool_text.find("; rank 1 by stiffness, stiffness "), std::string::npos);
  EXPECT_NE(by_k.table.find("mug: " + std::to_string(stable.size()) + " stable, 4 kept, best by stiffness: " + sorted[0].id),
            std::string::npos)
      << by_k.table;

  // --top alone ranks by epsilon; no --top keeps every stable one.
  r.rank_by.reset();
  r.top = 3;
  const CandidatesOutcome by_e = run_candidate_grasps(ranking_design(), r);
  sorted = stable;
  std::sort(sorted.begin(), sorted.end(), [](const CsvRow& a, const CsvRow& b) {
    return a.epsilon != b.epsilon ? a.epsilon > b.epsilon : a.index < b.index;
  });
  const std::vector<std::string> ide = ranked_pool_ids(by_e.objects[0].pool_text);
  ASSERT_EQ(ide.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(ide[k], sorted[k].id) << "rank " << k + 1;
  r.rank_by = RankBy::stiffness;
  r.top = 0;
  EXPECT_EQ(ranked_pool_ids(run_candidate_grasps(ranking_design(), r).objects[0].pool_text).size(), stable.size());

  r.top = -1;
  EXPECT_THROW(run_candidate_grasps(ranking_design(), r), std::invalid_argument);
}

// The CLI writes the library's ranked pool; the CSV's stiffness equals the
// smallest eigenvalue `eigenhand stiffness` computes from the written pool
// at the design's actuator force (its own equilibrium QP, not the closing's).
TEST(CandidateRanking, TheCliWritesItAndTheStiffnessCommandAgrees) {
  test::TempDir dir;
  CandidatesRequest r = mug_request(24);
  r.rank_by = RankBy::stiffness;
  r.top = 3;
  const CandidatesOutcome out = run_candidate_grasps(ranking_design(), r);
  const auto run = test::run("candidates -q --object " + r.object_files[0] + " -n 24 --threads 2 --rank-by stiffness --top 3 -o " +
                             dir.file("mug.yaml"));
  ASSERT_EQ(run.code, 0) << run.output;
  const std::string cli_pool = test::read_text(dir.file("mug.yaml"));
  const std::string& pool = out.objects[0].pool_text;
  EXPECT_EQ(pool.substr(pool.find("\ndesign:")), cli_pool.substr(cli_pool.find("\ndesign:")));
  EXPECT_NE(cli_pool.find("--rank-by stiffness --top 3"), std::string::npos) << "the header names the ranking";

  std::map<std::string, double> csv;
  for (const CsvRow& s : csv_stable_rows(out.csv)) csv[s.id] = s.stiffness;
  const double force = ranking_design().actuators.at(0).force;
  const auto k = test::run("stiffness -q --design " + test::data("designs/sdm4f") + " --pool " + dir.file("mug.yaml") +
                           " --tendon-force " + io::format_round_trip(force) + " --json " + dir.file("k.json"));
  ASSERT_EQ(k.code, 0) << k.output;
  const auto j = nlohmann::json::parse(test::read_text(dir.file("k.json")));
  ASSERT_EQ(j["grasps"].size(), 3u);
  double previous = std::numeric_limits<double>::infinity();
  for (const auto& g : j["grasps"]) {
    const double e = g["min_eigenvalue"].get<double>();
    EXPECT_NEAR(e / csv.at(g["id"].get<std::string>()), 1.0, 1e-6) << g["id"];
    EXPECT_LE(e, previous * (1 + 1e-9)) << "the pool is best first";
    previous = e;
  }
}

}  // namespace
}  // namespace eigenhand::sim
