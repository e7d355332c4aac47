// The potential quality (5.1) against the GWS it is defined from
// (lib/quality/gws.hpp): with every desired contact on the object (Delta = 0)
// it is that GWS's epsilon; a common weight w scales the hull, so epsilon
// scales by w; a contact with 1 - Delta <= 0 takes no part.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/planner/potential_quality.hpp"

using namespace eigenhand;

namespace {

// Four contacts at the corners of a regular tetrahedron (3 cm from the
// centre), pressing toward it: form-closed with friction.
std::vector<planner::PotentialContact> tetrahedron(double delta) {
  const double r = 0.03 / std::sqrt(3.0);
  std::vector<planner::PotentialContact> out;
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(r, r, r), Eigen::Vector3d(r, -r, -r), Eigen::Vector3d(-r, r, -r),
                                  Eigen::Vector3d(-r, -r, r)})
    out.push_back(planner::PotentialContact{p, -p.normalized(), delta});
  return out;
}

quality::GwsQuality direct(const std::vector<planner::PotentialContact>& cs, const planner::PotentialQualitySettings& s) {
  std::vector<quality::GwsContact> g;
  for (const auto& c : cs) g.push_back(quality::GwsContact{c.point, c.normal, s.friction, model::ContactModel::pcwf, 0.0});
  return quality::gws_quality(quality::gws_wrenches(g, Eigen::Vector3d::Zero(), s.friction_edges, s.rho));
}

}  // namespace

TEST(PotentialQuality, ContactsOnTheObjectGiveTheirGws) {
  const planner::PotentialQualitySettings s;
  const quality::GwsQuality p = planner::potential_quality(tetrahedron(0.0), Eigen::Vector3d::Zero(), s);
  const quality::GwsQuality g = direct(tetrahedron(0.0), s);
  ASSERT_TRUE(g.form_closed()) << g.message;
  EXPECT_TRUE(p.form_closed());
  EXPECT_NEAR(p.epsilon, g.epsilon, 1e-12);
  EXPECT_GT(p.epsilon, 0.05);
}

TEST(PotentialQuality, ACommonWeightScalesEpsilon) {
  const planner::PotentialQualitySettings s;
  const double e0 = planner::potential_quality(tetrahedron(0.0), Eigen::Vector3d::Zero(), s).epsilon;
  for (const double delta : {0.25, 0.5, 0.9}) {
    const double e = planner::potential_quality(tetrahedron(delta), Eigen::Vector3d::Zero(), s).epsilon;
    EXPECT_NEAR(e, (1.0 - delta) * e0, 1e-12 * e0) << delta;
  }
}

TEST(PotentialQuality, FarContactsTakeNoPart) {
  const planner::PotentialQualitySettings s;
  std::vector<planner::PotentialContact> cs = tetrahedron(0.0);
  cs[3].delta = 1.0;  // weight 0: out
  const quality::GwsQuality p = planner::potential_quality(cs, Eigen::Vector3d::Zero(), s);
  const std::vector<planner::PotentialContact> three(cs.begin(), cs.begin() + 3);
  const quality::GwsQuality g = direct(three, s);
  EXPECT_EQ(p.status, g.status);
  EXPECT_NEAR(p.epsilon, g.epsilon, 1e-12);
  // Weights 0.5 and 1.5 against 1: the nearer contact counts more.
  cs[3].delta = 0.5;
  const double half = planner::potential_quality(cs, Eigen::Vector3d::Zero(), s).epsilon;
  const double whole = planner::potential_quality(tetrahedron(0.0), Eigen::Vector3d::Zero(), s).epsilon;
  EXPECT_GT(half, 0.0);
  EXPECT_LT(half, whole);
  for (auto& c : cs) c.delta = 2.0;
  const quality::GwsQuality none = planner::potential_quality(cs, Eigen::Vector3d::Zero(), s);
  EXPECT_EQ(none.status, quality::GwsStatus::degenerate);
  EXPECT_EQ(none.epsilon, 0.0);
  EXPECT_NE(none.message.find("no desired contact within reach"), std::string::npos);
}
