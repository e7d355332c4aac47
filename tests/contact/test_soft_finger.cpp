// The soft-finger torsion model (lib/contact/soft_finger.hpp) against
// independent computations: relative curvature from the eigenvalues of the
// summed curvature tensors, Johnson's limiting cases, and the Winkler and
// Hertz pressure distributions integrated numerically over the contact
// ellipse (Gauss-Legendre in polar coordinates) for load, frictional moment
// and, for Hertz, the Boussinesq surface displacement.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>

#include "lib/contact/soft_finger.hpp"

using namespace eigenhand::contact;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

// n-point Gauss-Legendre rule on [-1, 1] (Newton on P_n from Chebyshev-like guesses).
struct Rule {
  std::vector<double> x, w;
};
Rule gauss_legendre(int n) {
  Rule r;
  for (int i = 0; i < n; ++i) {
    double x = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    r.x.push_back(x);
    r.w.push_back(2 / ((1 - x * x) * dp * dp));
  }
  return r;
}

// Integral of f over [lo, hi] split into `panels` panels of a 32-point rule.
double integrate(const std::function<double(double)>& f, double lo, double hi, int panels = 16) {
  static const Rule g = gauss_legendre(32);
  double sum = 0;
  const double h = (hi - lo) / panels;
  for (int p = 0; p < panels; ++p)
    for (std::size_t i = 0; i < g.x.size(); ++i) sum += 0.5 * h * g.w[i] * f(lo + h * (p + 0.5 * (g.x[i] + 1)));
  return sum;
}

// Integral over the ellipse x^2/a^2 + y^2/b^2 <= 1 of r^k q, in plain polar
// coordinates (r, phi), where q depends on s = r / R(phi), the fraction of the
// way to the boundary R(phi) = (cos^2/a^2 + sin^2/b^2)^(-1/2). With s = sin t,
// q(s) is passed as a function of t: Winkler 1 - s^2 = cos^2 t, Hertz
// sqrt(1 - s^2) = cos t, so the integrand has no square-root edge.
double over_ellipse(double a, double b, int k, const std::function<double(double)>& q_of_t) {
  return integrate(
      [&](double phi) {
        const double c = std::cos(phi), s = std::sin(phi);
        const double R = 1 / std::sqrt(c * c / (a * a) + s * s / (b * b));
        // r^k r dr with r = R sin t, dr = R cos t dt
        return integrate([&](double t) { return q_of_t(t) * std::pow(R, k + 2) * std::pow(std::sin(t), k + 1) * std::cos(t); },
                         0, kPi / 2, 2);
      },
      0, 2 * kPi, 64);
}

double winkler_q(double t) { return std::cos(t) * std::cos(t); }
double hertz_q(double t) { return std::cos(t); }

SoftFingerInput winkler_input(PrincipalRadii finger, PrincipalRadii object, double angle = 0) {
  SoftFingerInput in;
  in.model = SoftModel::winkler;
  in.load = 0.1;
  in.friction = 0.8;
  in.finger_radii = finger;
  in.object_radii = object;
  in.angle = angle;
  in.depth = 0.002;
  in.modulus = 1e6;
  return in;
}

SoftFingerInput hertz_input(PrincipalRadii finger, PrincipalRadii object, double angle = 0) {
  SoftFingerInput in = winkler_input(finger, object, angle);
  in.model = SoftModel::hertz;
  in.finger_modulus = 2e6;  // silicone rubber
  in.finger_poisson = 0.49;
  in.object_modulus = 3e9;  // a plastic object
  in.object_poisson = 0.35;
  return in;
}

// Relative curvatures as the eigenvalues of half the summed curvature tensors
// of the two surfaces (h = z1 + z2 = x' (K1 + K2) x / 2 = A x^2 + B y^2).
std::pair<double, double> eigen_relative(PrincipalRadii r1, PrincipalRadii r2, double angle) {
  auto tensor = [](PrincipalRadii r, double th) {
    const Eigen::Matrix2d rot = Eigen::Rotation2Dd(th).toRotationMatrix();
    const Eigen::Vector2d k(std::isinf(r[0]) ? 0 : 1 / r[0], std::isinf(r[1]) ? 0 : 1 / r[1]);
    return Eigen::Matrix2d(rot * k.asDiagonal() * rot.transpose());
  };
  const Eigen::Matrix2d H = 0.5 * (tensor(r1, 0.3) + tensor(r2, 0.3 + angle));
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(H);
  return {es.eigenvalues()[0], es.eigenvalues()[1]};
}

}  // namespace

TEST(RelativeCurvature, MatchesTheEigenvaluesOfTheSummedCurvatureTensors) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> radius(0.003, 0.2), angle(-kPi, kPi), coin(0, 1);
  for (int i = 0; i < 500; ++i) {
    auto pick = [&] { const double r = radius(rng); return coin(rng) < 0.2 ? kInf : coin(rng) < 0.2 ? -5 * r : r; };
    const PrincipalRadii r1{pick(), pick()}, r2{pick(), pick()};
    const double al = angle(rng);
    const RelativeCurvature rc = relative_curvature(r1, r2, al);
    const auto [A, B] = eigen_relative(r1, r2, al);
    const double scale = 1 / 0.003;
    EXPECT_NEAR(rc.A, A, 1e-12 * scale);
    EXPECT_NEAR(rc.B, B, 1e-12 * scale);
    EXPECT_LE(rc.A, rc.B);
    // The angle enters through cos 2 alpha only; swapping the bodies changes nothing.
    const RelativeCurvature swapped = relative_curvature(r2, r1, -al + kPi);
    EXPECT_NEAR(swapped.A, rc.A, 1e-12 * scale);
    EXPECT_NEAR(swapped.B, rc.B, 1e-12 * scale);
  }
}

TEST(RelativeCurvature, JohnsonsLimitingCases) {
  const double R = 0.01;
  // Sphere on a plane: R' = R'' = R.
  RelativeCurvature rc = relative_curvature({R, R}, {kInf, kInf}, 0.7);
  EXPECT_DOUBLE_EQ(rc.r_major, R);
  EXPECT_DOUBLE_EQ(rc.r_minor, R);
  // Two spheres: 1/R' = 1/R1 + 1/R2.
  rc = relative_curvature({0.01, 0.01}, {0.03, 0.03}, 0.0);
  EXPECT_NEAR(rc.r_major, 0.0075, 1e-15);
  EXPECT_NEAR(rc.r_minor, 0.0075, 1e-15);
  // Crossed cylinders of equal radius (alpha = 90 deg): a sphere of radius R on a plane.
  rc = relative_curvature({R, kInf}, {R, kInf}, kPi / 2);
  EXPECT_NEAR(rc.r_major, R, 1e-15);
  EXPECT_NEAR(rc.r_minor, R, 1e-15);
  // Parallel cylinders: a line contact, 1/R'' = 1/R1 + 1/R2.
  rc = relative_curvature({R, kInf}, {0.03, kInf}, 0.0);
  EXPECT_EQ(rc.A, 0.0);
  EXPECT_NEAR(rc.r_minor, 0.0075, 1e-15);
  // Ball in a spherical socket (concave, negative radius): 1/R' = 1/R1 - 1/|R2|.
  rc = relative_curvature({0.01, 0.01}, {-0.02, -0.02}, 0.0);
  EXPECT_NEAR(rc.r_major, 0.02, 1e-15);
  // Finger cylinder on a sphere, the pool example: curvatures (100, 0) + (50, 50).
  rc = relative_curvature({0.01, kInf}, {0.02, 0.02}, 0.0);
  EXPECT_NEAR(rc.r_major, 0.02, 1e-15);
  EXPECT_NEAR(rc.r_minor, 0.02 / 3, 1e-15);
}

TEST(Winkler, SphereOnPlaneIsJohnsonsElasticFoundation) {
  const SoftFingerResult r = soft_finger_model(winkler_input({0.01, 0.01}, {kInf, kInf}));
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_DOUBLE_EQ(r.a, r.b);
  // Elastic foundation under a sphere: a^2 = 2 R delta, P = pi K a^4 / (4 h R).
  EXPECT_NEAR(r.a * r.a, 2 * 0.01 * r.approach, 1e-15);
  EXPECT_NEAR(kPi * 1e6 * std::pow(r.a, 4) / (4 * 0.002 * 0.01), 0.1, 1e-14);
  EXPECT_NEAR(r.peak_pressure, 1e6 * r.approach / 0.002, 1e-9);
}

TEST(Winkler, IntegratedPressureGivesTheLoadAndTheSeedMomentForACircle) {
  // Sphere on plane: a = b, where eq. 7.7 / C.6 is exact.
  const SoftFingerInput in = winkler_input({0.01, 0.01}, {kInf, kInf});
  const SoftFingerResult r = soft_finger_model(in);
  ASSERT_TRUE(r.ok()) << r.message;
  const double p0 = in.modulus * r.approach / in.depth;  // C.2 at the centre
  const double load = p0 * over_ellipse(r.a, r.b, 0, winkler_q);
  const double moment = in.friction * p0 * over_ellipse(r.a, r.b, 1, winkler_q);
  EXPECT_NEAR(load / in.load, 1, 1e-12);
  EXPECT_NEAR(load, kPi * in.modulus * r.a * r.b * r.approach / (2 * in.depth), 1e-12 * in.load);  // C.3
  EXPECT_NEAR(moment / load / (8.0 / 15.0 * in.friction * r.a), 1, 1e-9);
  EXPECT_NEAR(r.torsion_thesis / (moment / load), 1, 1e-9);
  EXPECT_NEAR(r.torsion_exact / (moment / load), 1, 1e-9);
  EXPECT_EQ(r.torsion, r.torsion_thesis);  // the default formula
}

TEST(Hertz, IntegratedPressureGivesTheLoadAndTheSeedMomentForACircle) {
  const SoftFingerInput in = hertz_input({0.01, 0.01}, {kInf, kInf});
  const SoftFingerResult r = soft_finger_model(in);
  ASSERT_TRUE(r.ok()) << r.message;
  const double load = r.peak_pressure * over_ellipse(r.a, r.b, 0, hertz_q);
  const double moment = in.friction * r.peak_pressure * over_ellipse(r.a, r.b, 1, hertz_q);
  EXPECT_NEAR(load / in.load, 1, 1e-12);
  EXPECT_NEAR(moment / load / (3 * kPi / 16 * in.friction * r.a), 1, 1e-9);
  EXPECT_NEAR(r.torsion_thesis / (moment / load), 1, 1e-9);
  EXPECT_NEAR(r.torsion_exact / (moment / load), 1, 1e-9);
}

// For an ellipse the moment arm sqrt(x^2 + y^2) averages to the mean radius
// 2 a E(e) / pi, not to sqrt(ab): the integral matches torsion_exact to 1e-9,
// and the thesis' closed form falls short by exactly sqrt(ab) / (2 a E(e) / pi).
TEST(SoftFinger, EllipticalContactsFollowTheMeanRadiusNotSqrtAb) {
  for (const SoftModel model : {SoftModel::winkler, SoftModel::hertz}) {
    for (const PrincipalRadii object : {PrincipalRadii{0.02, 0.02}, PrincipalRadii{0.05, kInf}, PrincipalRadii{0.004, -0.5}}) {
      SoftFingerInput in = model == SoftModel::winkler ? winkler_input({0.01, kInf}, object, 0.4) : hertz_input({0.01, kInf}, object, 0.4);
      const SoftFingerResult r = soft_finger_model(in);
      ASSERT_TRUE(r.ok()) << r.message;
      ASSERT_GT(r.a / r.b, 1.2);
      auto q = model == SoftModel::winkler ? winkler_q : hertz_q;
      const double p0 = r.peak_pressure;
      const double load = p0 * over_ellipse(r.a, r.b, 0, q);
      const double ratio = in.friction * p0 * over_ellipse(r.a, r.b, 1, q) / load;
      EXPECT_NEAR(load / in.load, 1, 1e-10) << to_string(model);
      EXPECT_NEAR(r.torsion_exact / ratio, 1, 1e-9) << to_string(model) << " a/b " << r.a / r.b;
      const double e = std::sqrt(1 - r.b * r.b / (r.a * r.a));
      const double shortfall = std::sqrt(r.a * r.b) / (2 * r.a * std::comp_ellint_2(e) / kPi);
      EXPECT_NEAR(r.torsion_thesis / ratio, shortfall, 1e-9);
      EXPECT_LT(r.torsion_thesis, ratio);
      EXPECT_NEAR(r.torsion_thesis,
                  (model == SoftModel::winkler ? 8.0 / 15.0 : 3 * kPi / 16) * in.friction * std::sqrt(r.a * r.b), 1e-18);
      in.formula = TorsionFormula::exact;
      EXPECT_EQ(soft_finger_model(in).torsion, r.torsion_exact);
    }
  }
  // The size of the thesis' shortfall at a/b = 2: 0.917.
  EXPECT_NEAR(torsion_thesis(SoftModel::winkler, 1, 2, 1) / torsion_exact(SoftModel::winkler, 1, 2, 1), 0.9172, 1e-4);
}

TEST(Winkler, EllipseFollowsAppendixC) {
  const SoftFingerInput in = winkler_input({0.01, kInf}, {0.02, 0.02});
  const SoftFingerResult r = soft_finger_model(in);
  ASSERT_TRUE(r.ok()) << r.message;
  const double delta = std::sqrt(in.load * in.depth / (in.modulus * kPi * std::sqrt(0.02 * 0.02 / 3)));
  EXPECT_NEAR(r.approach, delta, 1e-15);
  EXPECT_NEAR(r.a, std::sqrt(2 * delta * 0.02), 1e-15);
  EXPECT_NEAR(r.b, std::sqrt(2 * delta * 0.02 / 3), 1e-15);
  EXPECT_NEAR(r.a / r.b, std::sqrt(3.0), 1e-12);
}

TEST(Hertz, SphereOnPlaneIsTheClassicalCircle) {
  for (const double R : {0.002, 0.01, 0.1}) {
    SoftFingerInput in = hertz_input({R, R}, {kInf, kInf});
    in.object_modulus = kInf;  // rigid object: E* = E1 / (1 - nu1^2)
    const SoftFingerResult r = soft_finger_model(in);
    ASSERT_TRUE(r.ok()) << r.message;
    const double e_star = in.finger_modulus / (1 - in.finger_poisson * in.finger_poisson);
    EXPECT_NEAR(r.effective_modulus / e_star, 1, 1e-15);
    const double a = std::cbrt(3 * in.load * R / (4 * e_star));
    EXPECT_NEAR(r.a / a, 1, 1e-14);
    EXPECT_NEAR(r.b / a, 1, 1e-14);
    EXPECT_NEAR(r.approach / (a * a / R), 1, 1e-14);
    EXPECT_NEAR(r.peak_pressure / (3 * in.load / (2 * kPi * a * a)), 1, 1e-14);
  }
  // Crossed equal cylinders give the same contact as a sphere of that radius on a plane.
  const SoftFingerResult crossed = soft_finger_model(hertz_input({0.01, kInf}, {0.01, kInf}, kPi / 2));
  const SoftFingerResult sphere = soft_finger_model(hertz_input({0.01, 0.01}, {kInf, kInf}));
  ASSERT_TRUE(crossed.ok());
  EXPECT_NEAR(crossed.a / sphere.a, 1, 1e-12);
  EXPECT_NEAR(crossed.b / sphere.a, 1, 1e-12);
  // Two elastic bodies: 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2.
  EXPECT_NEAR(effective_modulus(2e6, 0.5, 2e6, 0.5), 2e6 / (2 * 0.75), 1e-9);
}

// The exact elliptical solution against the Boussinesq displacement of its own
// pressure p0 sqrt(1 - x^2/a^2 - y^2/b^2): u = (L - M x^2 - N y^2) / E* with
//   M, N, L = (p0 a b / 2) int_0^inf {1/(a^2+w), 1/(b^2+w), 1} dw / sqrt((a^2+w)(b^2+w)w)
// (integrated numerically with w = a^2 tan^2 theta). Contact requires
// M = 1/(2R'), N = 1/(2R''): the gap closes exactly inside the ellipse; L is the approach.
TEST(Hertz, EllipseClosesTheGapUnderItsOwnPressure) {
  for (const double rho : {1.0 + 1e-9, 1.001, 1.3, 2.843, 10.0, 100.0, 1e4}) {
    const double r_minor = 0.01, r_major = rho * r_minor, e_star = 1e6, load = 0.5;
    const EllipticContact c = hertz_contact(r_major, r_minor, load, e_star);
    const double a = c.a, b = c.b, k = c.peak_pressure * a * b / (2 * e_star);
    auto d2 = [&](double t) { return b * b * std::cos(t) * std::cos(t) + a * a * std::sin(t) * std::sin(t); };
    const int panels = rho > 50 ? 256 : 32;  // the integrands sharpen as b/a falls
    const double M = k * integrate([&](double t) { return 2 * std::cos(t) * std::cos(t) / (a * a * std::sqrt(d2(t))); }, 0, kPi / 2, panels);
    const double N = k * integrate([&](double t) { return 2 * std::cos(t) * std::cos(t) / std::pow(d2(t), 1.5); }, 0, kPi / 2, panels);
    const double L = k * integrate([&](double t) { return 2 / std::sqrt(d2(t)); }, 0, kPi / 2, panels);
    EXPECT_NEAR(M * 2 * r_major, 1, 1e-10) << "R'/R'' = " << rho;
    EXPECT_NEAR(N * 2 * r_minor, 1, 1e-10) << "R'/R'' = " << rho;
    EXPECT_NEAR(L / c.approach, 1, 1e-10) << "R'/R'' = " << rho;
    EXPECT_NEAR(2 * kPi * a * b * c.peak_pressure / 3 / load, 1, 1e-14);
    EXPECT_LE(b, a);
  }
  // Hertz's classical point: a/b = 2 belongs to R'/R'' = (4 E(e) - K(e)) / (K(e) - E(e)), e^2 = 3/4.
  const double e = std::sqrt(0.75), K = std::comp_ellint_1(e), E = std::comp_ellint_2(e);
  const EllipticContact c = hertz_contact((4 * E - K) / (K - E), 1.0, 1.0, 1.0);
  EXPECT_NEAR(c.a / c.b, 2, 1e-13);
}

// Greenwood's equivalent-radius approximation, exact for a circle; its error
// in c = sqrt(ab), as stated in soft_finger.hpp: < 0.7 % for R'/R'' <= 2,
// < 3.5 % for <= 5, < 7 % for <= 10 (23 % at 100).
TEST(Hertz, GreenwoodApproximationErrorIsAsStated) {
  const EllipticContact circle = hertz_contact(0.01, 0.01, 1, 1e6), approx_circle = hertz_contact_approx(0.01, 0.01, 1, 1e6);
  EXPECT_NEAR(approx_circle.a / circle.a, 1, 1e-14);
  for (const auto& [rho, bound] : {std::pair{2.0, 0.007}, std::pair{5.0, 0.035}, std::pair{10.0, 0.07}, std::pair{100.0, 0.23}}) {
    const EllipticContact ex = hertz_contact(rho * 0.01, 0.01, 1, 1e6), ap = hertz_contact_approx(rho * 0.01, 0.01, 1, 1e6);
    const double err = std::sqrt(ap.a * ap.b) / std::sqrt(ex.a * ex.b) - 1;
    EXPECT_GT(err, 0);
    EXPECT_LT(err, bound) << "R'/R'' = " << rho;
    EXPECT_LT(std::abs((ap.b / ap.a) / (ex.b / ex.a) - 1), bound) << "R'/R'' = " << rho;
  }
}
