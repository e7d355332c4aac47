// Simulated annealing after Ingber (1989) (thesis §4.2, §5.5, appendix A): the
// neighbour function (A.1) and its densities (A.2)/(A.3) by histograms, the
// biased jump with sigma = 1, the schedule, reproducibility, the best list,
// and illegal states.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "lib/planner/annealing.hpp"

using namespace eigenhand;
using planner::Annealer;
using planner::AnnealProblem;
using planner::AnnealSettings;

namespace {

// The (1 - alpha) quantile of chi-square with k degrees of freedom, Wilson
// and Hilferty (1931): k (1 - 2/(9k) + z sqrt(2/(9k)))^3, z the normal
// quantile (z = 4.753 for alpha = 1e-6). Accurate to about 1% for k >= 10.
double chi2_quantile(int k, double z) {
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + z * std::sqrt(a), 3);
}

// Mass of density f over [a, b] by composite Simpson with n (even) steps.
template <typename F>
double simpson(const F& f, double a, double b, int n = 200) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += f(a + i * h) * (i % 2 ? 4 : 2);
  return s * h / 3;
}

// Written out from the thesis (appendix A), independently of lib/planner:
// (A.1), its inverse, and the density (A.3) of y when u is normal of mean
// u_t and variance 1 - sigma (the thesis's words, §5.5 and appendix A)
// truncated to [-1, 1]: n(u(y)) |du/dy| / Z, with |du/dy| = 2 PDF_y(y) of
// (A.2) = 1 / ((|y| + T) ln(1 + 1/T)) and Z the normal's mass on [-1, 1].
double thesis_y(double u, double t) { return (u < 0 ? -1.0 : 1.0) * t * (std::pow(1.0 + 1.0 / t, std::abs(u)) - 1.0); }
double thesis_u(double y, double t) { return (y < 0 ? -1.0 : 1.0) * std::log1p(std::abs(y) / t) / std::log1p(1.0 / t); }
double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }
double thesis_biased_pdf(double y, double t, double ut, double sigma) {
  const double v = 1.0 - sigma, u = thesis_u(y, t);
  const double z = normal_cdf((1.0 - ut) / std::sqrt(v)) - normal_cdf((-1.0 - ut) / std::sqrt(v));
  const double n = std::exp(-(u - ut) * (u - ut) / (2 * v)) / std::sqrt(2 * M_PI * v);
  return n / z / ((std::abs(y) + t) * std::log1p(1.0 / t));
}

struct Histogram {
  double chi2 = 0;          // Pearson's statistic against the expected masses
  double max_z = 0;         // largest |observed - expected| in binomial standard deviations
  double total_mass = 0;    // sum of the expected masses (1 if the density is normalized)
  int bins = 0;             // after pooling
};

// Samples `n` jumps from draw() and compares them with density `pdf` over
// `bins` bins equally spaced in the generating variable u (so every bin
// holds a similar share whatever T), expected masses by Simpson's rule in y.
template <typename Draw, typename Pdf>
Histogram histogram(double t, int bins, long n, const Draw& draw, const Pdf& pdf) {
  std::vector<double> edges(static_cast<std::size_t>(bins + 1));
  for (int j = 0; j <= bins; ++j) edges[static_cast<std::size_t>(j)] = thesis_y(-1.0 + 2.0 * j / bins, t);
  std::vector<long> count(static_cast<std::size_t>(bins), 0);
  for (long i = 0; i < n; ++i) {
    const double y = draw();
    const auto it = std::upper_bound(edges.begin(), edges.end(), y);
    const long b = std::clamp<long>(it - edges.begin() - 1, 0, bins - 1);
    ++count[static_cast<std::size_t>(b)];
  }
  // Bins expecting fewer than 5 draws (the far tails of a biased density)
  // are pooled into one, as Pearson's test requires.
  Histogram h;
  double pooled_e = 0, pooled_o = 0;
  auto add = [&](double o, double e) {
    const double p = e / static_cast<double>(n);
    h.chi2 += (o - e) * (o - e) / e;
    h.max_z = std::max(h.max_z, std::abs(o - e) / std::sqrt(e * (1 - p)));
    ++h.bins;
  };
  for (int j = 0; j < bins; ++j) {
    const double p = simpson(pdf, edges[static_cast<std::size_t>(j)], edges[static_cast<std::size_t>(j + 1)]);
    h.total_mass += p;
    const double e = p * static_cast<double>(n), o = static_cast<double>(count[static_cast<std::size_t>(j)]);
    if (e < 5) {
      pooled_e += e;
      pooled_o += o;
    } else {
      add(o, e);
    }
  }
  if (pooled_e > 0) add(pooled_o, pooled_e);
  return h;
}

}  // namespace

TEST(Ingber, JumpFunctionAndItsInverse) {
  for (const double t : {1.0, 0.1, 1e-3, 1e-6}) {
    EXPECT_NEAR(planner::ingber_jump(1.0, t), 1.0, 1e-12);
    EXPECT_NEAR(planner::ingber_jump(-1.0, t), -1.0, 1e-12);
    EXPECT_EQ(planner::ingber_jump(0.0, t), 0.0);
    for (double u = -1.0; u <= 1.0; u += 0.0625) {
      const double y = planner::ingber_jump(u, t);
      EXPECT_LE(std::abs(y), 1.0 + 1e-15);
      EXPECT_NEAR(planner::ingber_jump_inverse(y, t), u, 1e-12) << "T " << t;
    }
  }
  // Small jumps grow more likely as T falls: the median |y| (u = 0.5).
  EXPECT_GT(planner::ingber_jump(0.5, 1.0), planner::ingber_jump(0.5, 0.01));
  EXPECT_NEAR(planner::ingber_jump(0.5, 0.01), 0.01 * (std::sqrt(101.0) - 1.0), 1e-15);
}

// (A.2): u ~ U[-1, 1]. 400,000 draws in 40 bins; pass if Pearson's chi-square
// is below its 1 - 1e-6 quantile (39 dof: ~95) and no bin is off by more
// than 5 binomial standard deviations; bins expecting fewer than 5 draws are
// pooled into one first. (Seeded: the draws are fixed.)
TEST(Ingber, UnbiasedNeighbourDensityIsA2) {
  for (const double t : {0.5, 0.01}) {
    planner::Random rng(101);
    const Histogram h = histogram(
        t, 40, 400000, [&] { return planner::draw_jump(rng, t, std::nullopt, 0.0, 64).y; },
        [&](double y) { return planner::ingber_jump_pdf(y, t); });
    EXPECT_NEAR(h.total_mass, 1.0, 1e-6);
    EXPECT_LT(h.chi2, chi2_quantile(h.bins - 1, 4.753)) << "T " << t;
    EXPECT_LT(h.max_z, 5.0) << "T " << t;
  }
}

// (A.3): u ~ N(u_t, 1 - sigma) on [-1, 1], with the target jump 0.5 of the
// thesis's Figure 5.8, against the density written out above. Same bounds
// as above; the biased draws also fail the unbiased density (A.2) by far,
// so the test tells the two apart.
TEST(Ingber, BiasedNeighbourDensityIsA3) {
  for (const double t : {0.3, 0.02}) {
    for (const double sigma : {0.0, 0.5, 0.95}) {
      const double target_jump = 0.5;
      const double ut = thesis_u(target_jump, t);
      long fallbacks = 0;
      planner::Random rng(202);
      auto draw = [&] {
        const planner::JumpDraw d = planner::draw_jump(rng, t, target_jump, sigma, 64);
        fallbacks += d.fallback;
        return d.y;
      };
      const Histogram h =
          histogram(t, 40, 400000, draw, [&](double y) { return thesis_biased_pdf(y, t, ut, sigma); });
      EXPECT_EQ(fallbacks, 0);
      EXPECT_NEAR(h.total_mass, 1.0, 1e-6) << "T " << t << " sigma " << sigma;
      EXPECT_LT(h.chi2, chi2_quantile(h.bins - 1, 4.753)) << "T " << t << " sigma " << sigma;
      EXPECT_LT(h.max_z, 5.0) << "T " << t << " sigma " << sigma;
      planner::Random again(202);
      const Histogram wrong = histogram(
          t, 40, 400000, [&] { return planner::draw_jump(again, t, target_jump, sigma, 64).y; },
          [&](double y) { return planner::ingber_jump_pdf(y, t); });
      EXPECT_GT(wrong.chi2, 100 * chi2_quantile(wrong.bins - 1, 4.753));
    }
  }
}

// A biased neighbour of a bounded variable (Annealer::neighbour), from the
// thesis: the target jump (5.5) y_t = (x_t - x) / (x_max - x_min) gives
// u_t = y^-1(y_t) (5.6); u is normal (mean u_t, variance 1 - sigma), y = y(u)
// (A.1) and x' = x + y (x_max - x_min) (5.4). A draw that leaves the bounds
// is drawn again (Ingber), so x' follows the same normal truncated to the u
// whose x' stays inside, [y^-1((x_min - x) / range), y^-1((x_max - x) / range)]
// (a part of [-1, 1], so truncating to [-1, 1] first changes nothing):
//     P(x' in [a, b]) = [Phi(u(a)) - Phi(u(b))] / (mass of the in-bounds u),
// with Phi the standardized normal CDF. The chance that all 20 draws leave
// (then x' is clamped) is below 1e-7 here (checked).
// 200,000 draws in 40 equal bins of x'; Pearson's chi-square below its
// 1 - 1e-6 quantile and no bin off by more than 5 standard deviations.
TEST(Annealing, BiasedNeighbourOfABoundedVariableIsTheTruncatedNormalThroughA1) {
  const double lo = -1.0, hi = 2.0, range = hi - lo, target = 1.7;
  for (const double x : {0.5, 1.6})
    for (const double sigma : {0.3, 0.8}) {
      SCOPED_TRACE(::testing::Message() << "x " << x << " sigma " << sigma);
      AnnealProblem p;
      p.lower = Eigen::VectorXd::Constant(1, lo);
      p.upper = Eigen::VectorXd::Constant(1, hi);
      p.energy = [](const Eigen::VectorXd&) { return std::optional<double>(0.0); };
      AnnealSettings s;
      s.seed = 303;
      s.generating_t0 = 0.3;
      Annealer a(p, s);
      a.set_target(0, planner::Target{target, sigma});
      const double t = a.generating_temperature();
      const double ut = thesis_u((target - x) / range, t), sd = std::sqrt(1.0 - sigma);
      auto cdf = [&](double xp) { return normal_cdf((thesis_u((xp - x) / range, t) - ut) / sd); };
      const double inside = cdf(hi) - cdf(lo);
      // A draw keeps u in [-1, 1] with probability z, then x' in the bounds
      // with inside / z: all 20 draws leave (a clamp) with (1 - inside / z)^20.
      const double z = normal_cdf((1.0 - ut) / sd) - normal_cdf((-1.0 - ut) / sd);
      ASSERT_LT(std::pow(1.0 - inside / z, 20) * 200000, 0.05) << inside / z;
      const int bins = 40;
      const long n = 200000;
      std::vector<long> count(bins, 0);
      const Eigen::VectorXd x0 = Eigen::VectorXd::Constant(1, x);
      for (long i = 0; i < n; ++i) {
        const double xp = a.neighbour(x0)[0];
        ASSERT_TRUE(xp >= lo && xp <= hi) << xp;
        ++count[static_cast<std::size_t>(std::min(bins - 1, static_cast<int>((xp - lo) / range * bins)))];
      }
      double chi2 = 0, max_z = 0, total = 0;
      for (int b = 0; b < bins; ++b) {
        const double pb = (cdf(lo + range * (b + 1) / bins) - cdf(lo + range * b / bins)) / inside;
        total += pb;
        const double e = pb * n, o = static_cast<double>(count[static_cast<std::size_t>(b)]);
        ASSERT_GT(e, 5.0) << b;
        chi2 += (o - e) * (o - e) / e;
        max_z = std::max(max_z, std::abs(o - e) / std::sqrt(e * (1 - pb)));
      }
      EXPECT_NEAR(total, 1.0, 1e-12);
      EXPECT_LT(chi2, chi2_quantile(bins - 1, 4.753)) << "T " << t;
      EXPECT_LT(max_z, 5.0);
      EXPECT_EQ(a.counters().bound_clamps, 0);
      EXPECT_EQ(a.counters().bias_fallbacks, 0);
    }
}

namespace {

AnnealProblem bowl(int n) {
  AnnealProblem p;
  p.lower = Eigen::VectorXd::Constant(n, -1.0);
  p.upper = Eigen::VectorXd::Constant(n, 2.0);
  p.energy = [](const Eigen::VectorXd& x) -> std::optional<double> {
    return (x.array() - 0.3).square().sum();
  };
  return p;
}

// Rastrigin-like: many local minima, the global one at 0.
AnnealProblem bumpy(int n) {
  AnnealProblem p;
  p.lower = Eigen::VectorXd::Constant(n, -2.0);
  p.upper = Eigen::VectorXd::Constant(n, 2.0);
  p.energy = [](const Eigen::VectorXd& x) -> std::optional<double> {
    return (x.array().square() - 0.2 * (2 * M_PI * 2 * x.array()).cos() + 0.2).sum();
  };
  return p;
}

}  // namespace

TEST(Annealing, TargetWithFullConfidenceIsReachedInOneJump) {
  AnnealProblem p = bowl(3);
  std::vector<Eigen::VectorXd> seen;
  auto energy = p.energy;
  p.energy = [&](const Eigen::VectorXd& x) {
    seen.push_back(x);
    return energy(x);
  };
  p.start = Eigen::Vector3d(-0.7, 1.2, 0.4);
  AnnealSettings s;
  s.iterations = 10;
  Annealer a(p, s);
  const double target = 1.2345678901234567;  // no short binary fraction
  a.set_target(0, planner::Target{target, 1.0});
  a.set_target(2, planner::Target{-0.9, 1.0});
  ASSERT_TRUE(a.start());
  ASSERT_TRUE(a.step());
  ASSERT_EQ(seen.size(), 2u);  // the start, then the first neighbour
  EXPECT_EQ(seen[1][0], target);
  EXPECT_EQ(seen[1][2], -0.9);
  EXPECT_NE(seen[1][1], 1.2);  // the free variable moved on its own
  // A full-confidence target from the far end of the range, at a cold temperature.
  const Eigen::VectorXd n = a.neighbour(Eigen::Vector3d(2.0, 0.0, 2.0));
  EXPECT_EQ(n[0], target);
  EXPECT_EQ(n[2], -0.9);
  EXPECT_THROW(a.set_target(0, planner::Target{2.5, 1.0}), std::invalid_argument);
  EXPECT_THROW(a.set_target(0, planner::Target{0.0, 1.5}), std::invalid_argument);
}

TEST(Annealing, ScheduleReachesItsFinalTemperatures) {
  AnnealSettings s;
  s.iterations = 5000;
  s.generating_t0 = 0.8;
  s.generating_final = 2e-5;
  s.acceptance_t0 = 3.0;
  s.acceptance_final = 1e-3;
  Annealer a(bowl(4), s);
  ASSERT_TRUE(a.start());
  // T(k) = T0 exp(-c k^(1/D)) with T(K) = final: T(1) = T0 (final/T0)^(1/K^(1/D)).
  const double kd = std::pow(5000.0, 0.25);
  EXPECT_NEAR(a.generating_temperature(), 0.8 * std::pow(2e-5 / 0.8, 1.0 / kd), 1e-14);
  EXPECT_NEAR(a.acceptance_temperature(), 3.0 * std::pow(1e-3 / 3.0, 1.0 / kd), 1e-13);
  for (int k = 1; k < 5000; ++k) ASSERT_TRUE(a.step());
  EXPECT_NEAR(a.generating_temperature() / 2e-5, 1.0, 1e-12);
  EXPECT_NEAR(a.acceptance_temperature() / 1e-3, 1.0, 1e-12);
  EXPECT_FALSE(a.step());
  EXPECT_FALSE(a.step());  // stays finished
  EXPECT_EQ(a.counters().iterations, 5000);
}

TEST(Annealing, RestartResetsTheTemperature) {
  AnnealSettings s;
  s.iterations = 50;
  s.restart_every = 20;
  Annealer a(bowl(2), s);
  ASSERT_TRUE(a.start());
  const double first = a.generating_temperature();
  for (int k = 0; k < 20; ++k) a.step();
  EXPECT_DOUBLE_EQ(a.generating_temperature(), first);  // iteration 21 = 1 of the next period
  a.step();
  a.restart();
  EXPECT_DOUBLE_EQ(a.generating_temperature(), first);
}

TEST(Annealing, FindsTheMinimumOfABowl) {
  AnnealSettings s;
  s.iterations = 20000;
  s.seed = 3;
  s.acceptance_t0 = 1.0;
  s.acceptance_final = 1e-6;
  const auto r = Annealer(bowl(4), s).run();
  ASSERT_EQ(r.status, planner::AnnealStatus::finished);
  EXPECT_LT(r.best.front().energy, 1e-4);
  EXPECT_LT((r.best.front().x.array() - 0.3).abs().maxCoeff(), 1e-2);
  EXPECT_EQ(r.counters.iterations, 20000);
  EXPECT_EQ(r.counters.illegal, 0);
  EXPECT_GT(r.counters.accepted, 0);
}

TEST(Annealing, SameSeedSameRun) {
  AnnealSettings s;
  s.iterations = 5000;
  s.seed = 42;
  s.trace_every = 500;
  const auto a = Annealer(bumpy(3), s).run();
  const auto b = Annealer(bumpy(3), s).run();
  ASSERT_EQ(a.best.size(), b.best.size());
  for (std::size_t i = 0; i < a.best.size(); ++i) {
    EXPECT_EQ(a.best[i].x, b.best[i].x);
    EXPECT_EQ(a.best[i].energy, b.best[i].energy);
    EXPECT_EQ(a.best[i].iteration, b.best[i].iteration);
  }
  EXPECT_EQ(a.current, b.current);
  EXPECT_EQ(a.counters.accepted, b.counters.accepted);
  EXPECT_EQ(a.counters.evaluations, b.counters.evaluations);
  ASSERT_EQ(a.trace.size(), 10u);
  EXPECT_EQ(a.trace.back().best_energy, b.trace.back().best_energy);
  s.seed = 43;
  const auto c = Annealer(bumpy(3), s).run();
  EXPECT_NE(c.best.front().x, a.best.front().x);
}

TEST(Annealing, BestListIsDistinctAndSorted) {
  AnnealSettings s;
  s.iterations = 20000;
  s.seed = 5;
  AnnealProblem p = bumpy(2);
  const double radius = 0.25;
  p.distinct = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return (a - b).norm() > radius; };
  const auto r = Annealer(p, s).run();
  ASSERT_EQ(r.best.size(), 20u);
  for (std::size_t i = 0; i < r.best.size(); ++i) {
    if (i > 0) {
      EXPECT_LE(r.best[i - 1].energy, r.best[i].energy);
    }
    EXPECT_EQ(*p.energy(r.best[i].x), r.best[i].energy);
    for (std::size_t j = 0; j < i; ++j) EXPECT_GT((r.best[i].x - r.best[j].x).norm(), radius) << i << " " << j;
  }
  EXPECT_LT(r.best.front().energy, 1e-3);  // the global minimum at 0
  EXPECT_LT(r.best.front().x.norm(), 0.05);
}

TEST(Annealing, BestListKeepsOneRepresentativePerNeighbourhood) {
  planner::BestList list(3, [](const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return std::abs(a[0] - b[0]) > 1.0; });
  auto x = [](double v) { return Eigen::VectorXd::Constant(1, v); };
  EXPECT_TRUE(list.offer(x(0.0), 5.0, 1));
  EXPECT_FALSE(list.offer(x(0.5), 6.0, 2));  // near 0.0 and worse
  EXPECT_TRUE(list.offer(x(0.6), 4.0, 3));   // near 0.0 and better: replaces it
  ASSERT_EQ(list.states().size(), 1u);
  EXPECT_EQ(list.states()[0].x[0], 0.6);
  EXPECT_TRUE(list.offer(x(3.0), 7.0, 4));
  EXPECT_TRUE(list.offer(x(-3.0), 1.0, 5));
  EXPECT_EQ(list.threshold(), 7.0);
  EXPECT_FALSE(list.offer(x(10.0), 8.0, 6));  // full, worse than all
  EXPECT_TRUE(list.offer(x(10.0), 2.0, 7));   // full, pushes 7.0 out
  ASSERT_EQ(list.states().size(), 3u);
  EXPECT_EQ(list.states()[0].energy, 1.0);
  EXPECT_EQ(list.states()[1].energy, 2.0);
  EXPECT_EQ(list.states()[2].energy, 4.0);
  // One state near two listed ones (1.5 is within 1 of 0.6 and of 2.2) beats both: both leave.
  planner::BestList two(5, [](const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return std::abs(a[0] - b[0]) > 1.0; });
  two.offer(x(0.6), 3.0, 1);
  two.offer(x(2.2), 2.0, 2);
  EXPECT_TRUE(two.offer(x(1.5), 1.0, 3));
  ASSERT_EQ(two.states().size(), 1u);
  EXPECT_EQ(two.states()[0].x[0], 1.5);
}

TEST(Annealing, IllegalRegionIsAvoidedAndCounted) {
  AnnealProblem p = bowl(2);  // minimum at (0.3, 0.3), inside the illegal region
  long refused = 0;
  p.energy = [&](const Eigen::VectorXd& x) -> std::optional<double> {
    if (x[0] > 0.0) {
      ++refused;
      return std::nullopt;
    }
    return (x.array() - 0.3).square().sum();
  };
  AnnealSettings s;
  s.iterations = 3000;
  const auto r = Annealer(p, s).run();
  ASSERT_EQ(r.status, planner::AnnealStatus::finished);
  EXPECT_EQ(r.counters.illegal, refused);
  EXPECT_GT(r.counters.illegal, 100);
  for (const auto& b : r.best) EXPECT_LE(b.x[0], 0.0);
  EXPECT_NEAR(r.best.front().x[0], 0.0, 0.02);  // pressed against the boundary
  EXPECT_EQ(r.counters.evaluations, r.counters.illegal + r.counters.iterations - r.counters.stuck + 1);
}

TEST(Annealing, EverywhereIllegalTerminatesWithTheCount) {
  AnnealProblem p = bowl(2);
  p.energy = [](const Eigen::VectorXd&) -> std::optional<double> { return std::nullopt; };
  AnnealSettings s;
  s.iterations = 1000;
  s.max_start_draws = 500;
  const auto r = Annealer(p, s).run();
  EXPECT_EQ(r.status, planner::AnnealStatus::no_legal_start);
  EXPECT_EQ(r.counters.start_draws, 500);
  EXPECT_EQ(r.counters.illegal, 500);
  EXPECT_EQ(r.counters.iterations, 0);
  EXPECT_TRUE(r.best.empty());
  EXPECT_NE(r.message.find("500"), std::string::npos);
}

TEST(Annealing, NoLegalNeighbourEndsEveryIterationStuck) {
  // Legal only at the given start: every iteration draws max_illegal_draws
  // neighbours, finds none, and the run still ends after `iterations`.
  AnnealProblem p = bowl(2);
  const Eigen::Vector2d start(0.5, 0.5);
  p.start = start;
  p.energy = [&](const Eigen::VectorXd& x) -> std::optional<double> {
    if (x == start) return 1.0;
    return std::nullopt;
  };
  AnnealSettings s;
  s.iterations = 200;
  s.max_illegal_draws = 30;
  const auto r = Annealer(p, s).run();
  EXPECT_EQ(r.status, planner::AnnealStatus::finished);
  EXPECT_EQ(r.counters.iterations, 200);
  EXPECT_EQ(r.counters.stuck, 200);
  EXPECT_EQ(r.counters.illegal, 200 * 30);
  ASSERT_EQ(r.best.size(), 1u);
  EXPECT_EQ(r.current, start);
}

TEST(Annealing, RefusesBadSettingsAndBounds) {
  AnnealSettings s;
  s.generating_final = 2.0;  // above t0
  EXPECT_THROW(Annealer(bowl(2), s), std::invalid_argument);
  AnnealProblem p = bowl(2);
  p.upper[1] = -2.0;
  EXPECT_THROW(Annealer(p, AnnealSettings{}), std::invalid_argument);
  AnnealProblem q = bowl(2);
  q.energy = [](const Eigen::VectorXd&) -> std::optional<double> { return std::nan(""); };
  EXPECT_THROW(Annealer(q, AnnealSettings{}).run(), std::runtime_error);
}
