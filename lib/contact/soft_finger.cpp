#include "lib/contact/soft_finger.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "lib/io/number_format.hpp"

namespace eigenhand::contact {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string num(double v) { return io::format_significant(v, 6); }

double curvature(double radius) { return std::isinf(radius) ? 0.0 : 1.0 / radius; }

// (K(m) - E(m)) / m and (E(m) - (1 - m) K(m)) / m with m = e^2, the two
// combinations the Hertz solution needs. Both are differences of nearly equal
// numbers for small m, so there they come from the power series
//   K - E = pi/2 sum_{n>=1} c_n^2 (2n / (2n - 1)) m^n,  c_n = (2n-1)!! / (2n)!!,
// and the second one is K - (K - E)/m.
struct EllipticDiffs {
  double k = 0;         // K(m)
  double e = 0;         // E(m)
  double k_minus_e = 0; // (K - E) / m
  double e_minus_k = 0; // (E - (1 - m) K) / m
};

EllipticDiffs elliptic_diffs(double m) {
  EllipticDiffs d;
  const double modulus = std::sqrt(m);
  d.k = std::comp_ellint_1(modulus);
  d.e = std::comp_ellint_2(modulus);
  if (m < 0.1) {
    double c2 = 1.0, mn = 1.0, sum = 0.0;  // c_n^2 and m^(n-1)
    for (int n = 1; n < 200; ++n) {
      const double f = (2.0 * n - 1.0) / (2.0 * n);
      c2 *= f * f;
      const double term = c2 * (2.0 * n / (2.0 * n - 1.0)) * mn;
      sum += term;
      if (term < 1e-18 * sum) break;
      mn *= m;
    }
    d.k_minus_e = 0.5 * kPi * sum;
  } else {
    d.k_minus_e = (d.k - d.e) / m;
  }
  d.e_minus_k = d.k - d.k_minus_e;
  return d;
}

// R'/R'' that an ellipse of aspect beta = b/a <= 1 belongs to (Hertz).
double hertz_aspect_of(double beta) {
  const double m = 1.0 - beta * beta;
  const EllipticDiffs d = elliptic_diffs(m);
  return d.e_minus_k / (beta * beta * d.k_minus_e);
}

// b/a for R'/R'' = rho >= 1: Illinois (modified regula falsi) on
// u = ln(b/a), where ln(hertz_aspect_of) is smooth and nearly linear
// (slope about -3/2, the Greenwood asymptote).
double hertz_beta(double rho) {
  if (rho <= 1.0) return 1.0;
  const double target = std::log(rho);
  auto f = [&](double u) { return std::log(hertz_aspect_of(std::exp(u))) - target; };
  double hi = 0.0, fhi = -target;  // beta = 1: aspect 1
  double lo = -(2.0 / 3.0) * target, flo = f(lo);
  while (flo <= 0) {  // the Greenwood guess is on the round side: step further out
    hi = lo;
    fhi = flo;
    lo -= std::log(2.0);
    flo = f(lo);
  }
  int side = 0;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * std::max(1.0, -lo); ++it) {
    const double u = (lo * fhi - hi * flo) / (fhi - flo);
    const double fu = f(u);
    if (std::abs(fu) < 1e-15) return std::exp(u);  // ln(R'/R'') to rounding
    if (fu > 0) {
      lo = u;
      flo = fu;
      if (side == +1) fhi *= 0.5;
      side = +1;
    } else {
      hi = u;
      fhi = fu;
      if (side == -1) flo *= 0.5;
      side = -1;
    }
  }
  return std::exp(0.5 * (lo + hi));
}

SoftFingerResult fail(SoftFingerStatus s, std::string message) {
  SoftFingerResult r;
  r.status = s;
  r.message = std::move(message);
  r.r_major = r.r_minor = r.a = r.b = r.approach = r.peak_pressure = r.effective_modulus = kNaN;
  r.torsion_thesis = r.torsion_exact = r.torsion = kNaN;
  return r;
}

// The first thing wrong with the plain values of `in`, or "".
std::string invalid_value(const SoftFingerInput& in) {
  if (!(in.load > 0) || !std::isfinite(in.load)) return "load must be a positive finite force (N), got " + num(in.load);
  if (!(in.friction >= 0) || !std::isfinite(in.friction)) return "friction must be finite and >= 0, got " + num(in.friction);
  if (!std::isfinite(in.angle)) return "angle must be finite (rad), got " + num(in.angle);
  for (int body = 0; body < 2; ++body)
    for (const double r : body == 0 ? in.finger_radii : in.object_radii)
      if (std::isnan(r) || r == 0)
        return std::string(body == 0 ? "finger" : "object") + " radius must be nonzero (+inf for flat, negative for concave), got " +
               num(r);
  if (in.model == SoftModel::winkler) {
    if (!(in.depth > 0) || !std::isfinite(in.depth)) return "depth (layer thickness h) must be positive and finite (m), got " + num(in.depth);
    if (!(in.modulus > 0) || !std::isfinite(in.modulus)) return "modulus (K) must be positive and finite (Pa), got " + num(in.modulus);
  } else {
    for (const auto& [name, e] : {std::pair{"finger_modulus", in.finger_modulus}, std::pair{"object_modulus", in.object_modulus}})
      if (!(e > 0)) return std::string(name) + " must be positive (Pa; +inf for rigid), got " + num(e);
    if (std::isinf(in.finger_modulus) && std::isinf(in.object_modulus)) return "finger and object cannot both be rigid (infinite modulus)";
    for (const auto& [name, nu] : {std::pair{"finger_poisson", in.finger_poisson}, std::pair{"object_poisson", in.object_poisson}})
      if (!(nu > -1.0 && nu <= 0.5)) return std::string(name) + " must lie in (-1, 0.5], got " + num(nu);
  }
  return "";
}

}  // namespace

const char* to_string(SoftModel m) { return m == SoftModel::winkler ? "winkler" : "hertz"; }
const char* to_string(TorsionFormula f) { return f == TorsionFormula::thesis ? "thesis" : "exact"; }
const char* to_string(SoftFingerStatus s) {
  switch (s) {
    case SoftFingerStatus::ok: return "ok";
    case SoftFingerStatus::invalid_input: return "invalid_input";
    case SoftFingerStatus::flat_contact: return "flat_contact";
    case SoftFingerStatus::line_contact: return "line_contact";
    case SoftFingerStatus::interpenetrating: return "interpenetrating";
    case SoftFingerStatus::out_of_range: return "out_of_range";
  }
  return "?";
}

bool soft_model_from_string(const std::string& s, SoftModel* out) {
  if (s == "winkler") *out = SoftModel::winkler;
  else if (s == "hertz") *out = SoftModel::hertz;
  else return false;
  return true;
}

bool torsion_formula_from_string(const std::string& s, TorsionFormula* out) {
  if (s == "thesis") *out = TorsionFormula::thesis;
  else if (s == "exact") *out = TorsionFormula::exact;
  else return false;
  return true;
}

RelativeCurvature relative_curvature(const PrincipalRadii& body1, const PrincipalRadii& body2, double angle) {
  const double k1a = curvature(body1[0]), k1b = curvature(body1[1]);
  const double k2a = curvature(body2[0]), k2b = curvature(body2[1]);
  const double sum = 0.5 * (k1a + k1b + k2a + k2b);  // A + B
  const double d1 = k1a - k1b, d2 = k2a - k2b;
  // d1^2 + d2^2 + 2 d1 d2 cos 2a = (d1 + d2 cos 2a)^2 + (d2 sin 2a)^2: never negative by rounding.
  const double diff = 0.5 * std::hypot(d1 + d2 * std::cos(2 * angle), d2 * std::sin(2 * angle));  // |B - A|
  RelativeCurvature rc;
  rc.A = 0.5 * (sum - diff);
  rc.B = 0.5 * (sum + diff);
  rc.r_major = rc.A == 0 ? kInf : 0.5 / rc.A;
  rc.r_minor = rc.B == 0 ? kInf : 0.5 / rc.B;
  return rc;
}

EllipticContact winkler_contact(double r_major, double r_minor, double load, double depth, double modulus) {
  EllipticContact c;
  c.approach = std::sqrt(load * depth / (modulus * kPi * std::sqrt(r_major * r_minor)));
  c.a = std::sqrt(2 * c.approach * r_major);
  c.b = std::sqrt(2 * c.approach * r_minor);
  c.peak_pressure = modulus * c.approach / depth;
  return c;
}

double effective_modulus(double e1, double nu1, double e2, double nu2) {
  const double c1 = std::isinf(e1) ? 0.0 : (1 - nu1 * nu1) / e1;
  const double c2 = std::isinf(e2) ? 0.0 : (1 - nu2 * nu2) / e2;
  return 1.0 / (c1 + c2);
}

EllipticContact hertz_contact(double r_major, double r_minor, double load, double e_star) {
  const double beta = hertz_beta(r_major / r_minor);
  const EllipticDiffs d = elliptic_diffs(1.0 - beta * beta);
  EllipticContact c;
  c.a = std::cbrt(3 * load * r_major * d.k_minus_e / (kPi * e_star));
  c.b = beta * c.a;
  c.peak_pressure = 3 * load / (2 * kPi * c.a * c.b);
  c.approach = c.peak_pressure * c.b * d.k / e_star;
  return c;
}

EllipticContact hertz_contact_approx(double r_major, double r_minor, double load, double e_star) {
  const double re = std::sqrt(r_major * r_minor);
  const double c_mean = std::cbrt(3 * load * re / (4 * e_star));
  const double beta = std::pow(r_major / r_minor, -2.0 / 3.0);
  EllipticContact c;
  c.a = c_mean / std::sqrt(beta);
  c.b = c_mean * std::sqrt(beta);
  c.peak_pressure = 3 * load / (2 * kPi * c.a * c.b);
  c.approach = c_mean * c_mean / re;  // the circular contact's delta = c^2 / R
  return c;
}

double torsion_thesis(SoftModel m, double friction, double a, double b) {
  return (m == SoftModel::winkler ? 8.0 / 15.0 : 3.0 * kPi / 16.0) * friction * std::sqrt(a * b);
}

double torsion_exact(SoftModel m, double friction, double a, double b) {
  // Mean radius of the ellipse: perimeter 4 a E(e) over 2 pi.
  const double e = std::sqrt(std::max(0.0, 1.0 - (b / a) * (b / a)));
  const double mean_radius = 2.0 * a * std::comp_ellint_2(e) / kPi;
  return (m == SoftModel::winkler ? 8.0 / 15.0 : 3.0 * kPi / 16.0) * friction * mean_radius;
}

SoftFingerResult soft_finger_model(const SoftFingerInput& in) {
  if (const std::string why = invalid_value(in); !why.empty()) return fail(SoftFingerStatus::invalid_input, why);
  const RelativeCurvature rc = relative_curvature(in.finger_radii, in.object_radii, in.angle);
  // Curvatures that cancel (a concave object fitting the finger) leave
  // rounding-level residues: below 1e-12 of the largest curvature is zero.
  double scale = 0;
  for (const double r : in.finger_radii) scale = std::max(scale, std::abs(curvature(r)));
  for (const double r : in.object_radii) scale = std::max(scale, std::abs(curvature(r)));
  const double tol = 1e-12 * scale;
  auto with_radii = [&](SoftFingerResult r) {
    r.r_major = std::abs(rc.A) <= tol ? kInf : rc.r_major;
    r.r_minor = std::abs(rc.B) <= tol ? kInf : rc.r_minor;
    return r;
  };
  if (scale == 0)
    return with_radii(fail(SoftFingerStatus::flat_contact,
                           "both surfaces are flat: with no relative curvature the contact area, and so e_z, is set by the "
                           "bodies' edges, not by this model"));
  if (rc.A < -tol)
    return with_radii(fail(SoftFingerStatus::interpenetrating,
                           "negative relative curvature (1/(2A) = " + num(rc.r_major) +
                               " m): a concave surface is tighter than the convex one, so the surfaces would intersect "
                               "around the contact point"));
  if (std::abs(rc.B) <= tol)
    return with_radii(fail(SoftFingerStatus::flat_contact,
                           "the surfaces fit each other exactly (no relative curvature in any direction): e_z is not "
                           "defined by this model"));
  if (std::abs(rc.A) <= tol)
    return with_radii(fail(SoftFingerStatus::line_contact,
                           "zero relative curvature along one direction (e.g. a cylinder on a plane, or parallel "
                           "cylinders): a line contact, whose length and e_z this model does not give"));

  SoftFingerResult r;
  r.status = SoftFingerStatus::ok;
  r.r_major = rc.r_major;
  r.r_minor = rc.r_minor;
  EllipticContact c;
  if (in.model == SoftModel::winkler) {
    c = winkler_contact(r.r_major, r.r_minor, in.load, in.depth, in.modulus);
    r.effective_modulus = kNaN;
    if (c.approach >= in.depth)
      return with_radii(fail(SoftFingerStatus::out_of_range,
                             "the Winkler layer would be compressed by " + num(c.approach) + " m, not less than its depth " +
                                 num(in.depth) + " m: lower the load or give a stiffer or thicker layer"));
  } else {
    if (r.r_major / r.r_minor > kMaxHertzAspect)
      return with_radii(fail(SoftFingerStatus::out_of_range,
                             "R'/R'' = " + num(r.r_major / r.r_minor) + " exceeds " + num(kMaxHertzAspect) +
                                 ": the contact is effectively a line contact"));
    r.effective_modulus = effective_modulus(in.finger_modulus, in.finger_poisson, in.object_modulus, in.object_poisson);
    c = hertz_contact(r.r_major, r.r_minor, in.load, r.effective_modulus);
  }
  r.a = c.a;
  r.b = c.b;
  r.approach = c.approach;
  r.peak_pressure = c.peak_pressure;
  r.torsion_thesis = torsion_thesis(in.model, in.friction, c.a, c.b);
  r.torsion_exact = torsion_exact(in.model, in.friction, c.a, c.b);
  r.torsion = in.formula == TorsionFormula::thesis ? r.torsion_thesis : r.torsion_exact;
  // Inputs each in their domain but far apart in scale (a load of 1e308 N)
  // overflow the formulas: a NaN or infinite e_z is no answer.
  for (const double v : {r.a, r.b, r.approach, r.peak_pressure, r.torsion_thesis, r.torsion_exact})
    if (!std::isfinite(v))
      return with_radii(fail(SoftFingerStatus::out_of_range,
                             "the contact's size overflows (load " + num(in.load) +
                                 " N against the materials' moduli): no finite e_z; give a load and materials of "
                                 "physical size"));
  return r;
}

}  // namespace eigenhand::contact
