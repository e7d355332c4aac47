// The potential quality (5.1) against the GWS it is defined from
// (lib/quality/gws.hpp): with every desired contact on the object (Delta = 0)
// it is that GWS's epsilon; a common weight w scales the hull, so epsilon
// scales by w; a contact with 1 - Delta <= 0 takes no part.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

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

// An epsilon found without the library's wrenches or hull: the points of
// (5.1) written out here from the conventions (edge form, per contact
// [n; p x n / rho] and [n + mu d_j; p x (n + mu d_j) / rho], the k edges d_j
// at angles 2 pi j / k in the basis t1 = n x e / |n x e| (e = z unless
// |n_z| >= 0.9, then x), t2 = n x t1), each scaled by its weight 1 - Delta
// (contacts of weight <= 0 left out); and the radius of the largest
// origin-centred ball inside their hull as the least support value
// h(u) = max_j u . w_j over unit u. Returns the least h over 20,000 seeded
// random directions, then refined by projected subgradient steps from the
// best ones: an upper bound on epsilon that approaches it as the descent
// nears the nearest facet's normal.
double least_support(const std::vector<planner::PotentialContact>& cs, const planner::PotentialQualitySettings& s) {
  std::vector<Eigen::Matrix<double, 6, 1>> w;
  for (const auto& c : cs) {
    const double weight = 1.0 - c.delta;
    if (weight <= 0) continue;
    const Eigen::Vector3d& n = c.normal;
    const Eigen::Vector3d e = std::abs(n.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
    const Eigen::Vector3d t1 = n.cross(e).normalized(), t2 = n.cross(t1);
    auto add = [&](const Eigen::Vector3d& f) {
      Eigen::Matrix<double, 6, 1> x;
      x << f, c.point.cross(f) / s.rho;
      w.push_back(weight * x);
    };
    add(n);
    for (int j = 0; j < s.friction_edges; ++j) {
      const double a = 2 * M_PI * j / s.friction_edges;
      add(n + s.friction * (std::cos(a) * t1 + std::sin(a) * t2));
    }
  }
  auto h = [&](Eigen::Matrix<double, 6, 1> u) {
    u.normalize();
    double m = -std::numeric_limits<double>::infinity();
    for (const auto& x : w) m = std::max(m, u.dot(x));
    return m;
  };
  std::mt19937 rng(51);
  std::normal_distribution<double> g(0, 1);
  auto random_unit = [&] {
    Eigen::Matrix<double, 6, 1> u;
    for (int i = 0; i < 6; ++i) u[i] = g(rng);
    return Eigen::Matrix<double, 6, 1>(u.normalized());
  };
  std::vector<std::pair<double, Eigen::Matrix<double, 6, 1>>> samples;
  for (int i = 0; i < 20000; ++i) {
    const auto u = random_unit();
    samples.emplace_back(h(u), u);
  }
  std::partial_sort(samples.begin(), samples.begin() + 32, samples.end(),
                    [](const auto& a, const auto& b) { return a.first < b.first; });
  double best = samples.front().first;
  for (int start = 0; start < 32; ++start) {
    Eigen::Matrix<double, 6, 1> u = samples[static_cast<std::size_t>(start)].second;
    // Projected subgradient steps on the sphere (diminishing), keeping the best.
    for (int k = 0; k < 4000; ++k) {
      std::size_t top = 0;
      for (std::size_t j = 1; j < w.size(); ++j)
        if (u.dot(w[j]) > u.dot(w[top])) top = j;
      const Eigen::Matrix<double, 6, 1> grad = w[top] - u.dot(w[top]) * u;
      if (grad.norm() < 1e-15) break;
      u = (u - 0.05 / std::sqrt(1.0 + k) * grad.normalized()).normalized();
      best = std::min(best, h(u));
    }
  }
  return best;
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
  // The same number from the wrenches of (5.1) written out here: the ball
  // fits (no direction supports less), and the descent comes within 3 % of
  // it (measured 1e-4).
  const double own = least_support(tetrahedron(0.0), s);
  EXPECT_GE(own, p.epsilon * (1 - 1e-9));
  EXPECT_LE(own, p.epsilon * 1.03);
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
  // Against the wrenches written out here (measured 1.7 % above: the
  // descent's accuracy; the whole grasp's epsilon is 31 % above).
  const double own = least_support(cs, s);
  EXPECT_GE(own, half * (1 - 1e-9));
  EXPECT_LE(own, half * 1.03);
  for (auto& c : cs) c.delta = 2.0;
  const quality::GwsQuality none = planner::potential_quality(cs, Eigen::Vector3d::Zero(), s);
  EXPECT_EQ(none.status, quality::GwsStatus::degenerate);
  EXPECT_EQ(none.epsilon, 0.0);
  EXPECT_NE(none.message.find("no desired contact within reach"), std::string::npos);
}
