// eigenhand stiffness as the real binary, and the contact stiffness from the
// soft-finger models: the JSON's K is the library's, CSV one row per grasp,
// bad input is FILE:LINE with exit 2 and nothing written; k_n = dP/d(approach)
// against central differences of the Hertz and Winkler models' approach.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "lib/stiffness/pool_stiffness.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The shipped pinch-cyl-r025 (pools/gripper2f-basics.yaml) with soft
// contacts whose e_z comes from a soft_model (`model` hertz or winkler).
std::string soft_model_pool(const std::string& model) {
  const std::string sm =
      model == "hertz"
          ? "{model: hertz, load: 0.1, finger_radii: [0.01, 0.01], object_radii: [0.04, .inf], finger_modulus: 2.0e6, "
            "finger_poisson: 0.45, object_modulus: .inf, object_poisson: 0.3}"
          : "{model: winkler, load: 0.1, finger_radii: [0.01, .inf], object_radii: [0.02, 0.02], angle: 0.0, depth: "
            "0.002, modulus: 1.0e6}";
  return "format: eigenhand-pool/1\n"
         "design: gripper2f\n"
         "grasps:\n"
         "  - id: pinch\n"
         "    object: block\n"
         "    joints: {left_1: -0.1, left_2: 0.1, left_3: 0.2973032941183674, right_1: -0.1, right_2: 0.1, right_3: "
         "0.2973032941183674}\n"
         "    object_origin: [0.0, 0.0849276070425786, 0.0]\n"
         "    contacts:\n"
         "      - {link: left_3, position: [0.006, 0.014860605070371116, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8,\n"
         "         model: soft, soft_model: " + sm + "}\n"
         "      - {link: right_3, position: [-0.006, 0.014860605070371116, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8,\n"
         "         model: soft, soft_model: " + sm + "}\n";
}

class StiffnessCli : public ::testing::Test {
 protected:
  test::TempDir dir;
  std::string design = test::data("designs/gripper2f");
  std::string pool = test::data("pools/gripper2f-basics.yaml");
  void expect_nothing_written() {
    for (const auto& e : std::filesystem::directory_iterator(dir.path()))
      if (e.path().extension() != ".yaml") ADD_FAILURE() << "written: " << e.path();
  }
};

}  // namespace

TEST_F(StiffnessCli, JsonHoldsTheLibrarysKAndCsvOneRowPerGrasp) {
  const std::string csv = dir.file("s.csv"), json = dir.file("s.json");
  const auto r = test::run("stiffness --design " + design + " --pool " + pool + " --csv " + csv + " --json " + json);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("pinch-cyl-r025"), std::string::npos);
  const std::string csv_text = slurp(csv);
  EXPECT_EQ(std::count(csv_text.begin(), csv_text.end(), '\n'), 16);  // header + 15 grasps
  const auto j = nlohmann::json::parse(slurp(json));
  ASSERT_EQ(j["grasps"].size(), 15u);
  const std::vector<stiffness::GraspStiffnessResult> lib =
      stiffness::pool_stiffness(test::gripper2f(), pool::load_pool(pool, test::gripper2f()), {});
  int with_k = 0;
  for (std::size_t i = 0; i < lib.size(); ++i) {
    const auto& g = j["grasps"][i];
    EXPECT_EQ(g.contains("K"), lib[i].analysed) << g["id"];
    if (!lib[i].analysed) continue;
    ++with_k;
    const Eigen::Matrix<double, 6, 6>& K = lib[i].stiffness.K;
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b)
        EXPECT_NEAR(g["K"][a][b].get<double>(), K(a, b), 1e-8 * K.norm()) << g["id"];  // 9 significant digits
    EXPECT_NEAR(g["min_eigenvalue"].get<double>(), lib[i].quality.min_eigenvalue, 1e-8 * lib[i].stiffness.eigenvalues[5]);
  }
  EXPECT_EQ(with_k, 12);
  // Deterministic: a second run writes the same bytes.
  const std::string json2 = dir.file("s2.json");
  ASSERT_EQ(test::run("stiffness -q --threads 1 --design " + design + " --pool " + pool + " --json " + json2).code, 0);
  EXPECT_EQ(slurp(json2), slurp(json));
}

TEST_F(StiffnessCli, OneGraspAndTheContactModelsStiffness) {
  const std::string p = dir.write("hertz.yaml", soft_model_pool("hertz"));
  const std::string json = dir.file("h.json");
  const auto r = test::run("stiffness -q --design " + design + " --pool " + p + " --grasp pinch --contact-model-stiffness --json " + json);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(slurp(json));
  ASSERT_EQ(j["grasps"].size(), 1u);
  ASSERT_EQ(j["grasps"][0]["status"], "stable");
  const double k0 = j["grasps"][0]["contacts"][0]["normal"].get<double>();
  EXPECT_GT(k0, 0.0);
  EXPECT_NEAR(j["grasps"][0]["contacts"][1]["normal"].get<double>(), k0, 1e-6 * k0);  // the mirror image
}

TEST_F(StiffnessCli, BadInputIsFileLineExitTwoNothingWritten) {
  const std::string json = dir.file("x.json");
  // The shipped pool's contacts give torsion, not soft_model: no contact-model stiffness.
  auto r = test::run("stiffness --pool " + pool + " --contact-model-stiffness --json " + json);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("gripper2f-basics.yaml:37: soft_model: missing"), std::string::npos) << r.output;
  r = test::run("stiffness --pool " + pool + " --tendon locked --json " + json);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--tendon-stiffness"), std::string::npos) << r.output;
  r = test::run("stiffness --pool " + pool + " --grasp nothing-like-it --json " + json);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--grasp: no grasp with id 'nothing-like-it'"), std::string::npos) << r.output;
  r = test::run("stiffness --pool " + pool + " --contact-stiffness -3 --json " + json);
  EXPECT_EQ(r.code, 2) << r.output;
  r = test::run("stiffness --pool " + pool + " --contact-stiffness 10 --contact-model-stiffness --json " + json);
  EXPECT_EQ(r.code, 2) << r.output;
  expect_nothing_written();
}

TEST(ContactModelStiffness, IsTheSlopeOfTheModelsLoadApproachCurve) {
  for (const std::string model : {"hertz", "winkler"}) {
    test::TempDir dir;
    const pool::Pool p = pool::load_pool(dir.write("p.yaml", soft_model_pool(model)), test::gripper2f());
    const pool::Contact& c = p.grasps[0].contacts[0];
    ASSERT_TRUE(c.soft_model);
    for (double load : {0.05, 0.25, 1.0}) {
      const double k = stiffness::soft_model_normal_stiffness(p.file, c, load);
      // Central difference of P against the approach: 2 h P / (approach(P + hP) - approach(P - hP)).
      contact::SoftFingerInput in = *c.soft_model;
      const double h = 1e-5;
      in.load = load * (1 + h);
      const double ap = contact::soft_finger_model(in).approach;
      in.load = load * (1 - h);
      const double am = contact::soft_finger_model(in).approach;
      EXPECT_NEAR(k, 2 * h * load / (ap - am), 1e-6 * k) << model << " at " << load << " N";
    }
    EXPECT_EQ(stiffness::soft_model_normal_stiffness(p.file, c, 0.0), 0.0);
  }
}

// The candidates' CSV carries each stable candidate's stiffness quality
// (smallest eigenvalue of K, scaled metric, about its final QP): the same as
// `eigenhand stiffness` finds for the pool the candidates wrote, analysed at
// the design's actuator force (the closing's final QP is that pool analysis).
TEST_F(StiffnessCli, CandidatesCsvHasTheStiffnessOfEachStableCandidate) {
  const std::string sdm = test::data("designs/sdm4f");
  const std::string cpool = dir.file("c.yaml"), ccsv = dir.file("c.csv"), scsv = dir.file("s.csv");
  auto r = test::run("candidates -q --threads 1 --design " + sdm + " --object " + test::data("pools/objects/glass.obj") +
                     " -n 12 -o " + cpool + " --csv " + ccsv);
  ASSERT_EQ(r.code, 0) << r.output;
  r = test::run("stiffness -q --design " + sdm + " --pool " + cpool + " --tendon-force 5 --csv " + scsv);
  ASSERT_EQ(r.code, 0) << r.output;
  auto rows = [](const std::string& text) {
    std::vector<std::vector<std::string>> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
      std::vector<std::string> f;
      bool quoted = false;
      std::string cur;
      for (char ch : line) {
        if (ch == '"') quoted = !quoted;
        else if (ch == ',' && !quoted) { f.push_back(cur); cur.clear(); }
        else cur += ch;
      }
      f.push_back(cur);
      out.push_back(f);
    }
    return out;
  };
  const auto cand = rows(slurp(ccsv)), stiff = rows(slurp(scsv));
  ASSERT_EQ(cand[0].back(), "stiffness");
  std::map<std::string, std::string> by_id;  // id -> min_eigenvalue
  for (std::size_t i = 1; i < stiff.size(); ++i) by_id[stiff[i][0]] = stiff[i][3];
  int stable = 0;
  for (std::size_t i = 1; i < cand.size(); ++i) {
    const std::string& id = cand[i][2];
    if (cand[i][7] != "stable") {
      EXPECT_EQ(cand[i].back(), "") << id;
      continue;
    }
    ++stable;
    ASSERT_TRUE(by_id.count(id)) << id;
    const double a = std::stod(cand[i].back()), b = std::stod(by_id[id]);
    EXPECT_NEAR(a, b, 1e-8 * std::abs(b)) << id;
  }
  EXPECT_GE(stable, 2);
}
