// The soft-finger torsion coefficient e_z (max torsional moment / normal
// force, m; conventions' pool key `torsion`) from the local geometry and the
// materials of the two bodies in contact, after thesis ch. 7.3 and App. C.
//
//   1. Relative principal radii R' >= R'' of the gap h = x^2/(2R') + y^2/(2R'')
//      from each body's principal radii and the angle between them
//      (Johnson, Contact Mechanics, 1985, §4.1).
//   2. Contact ellipse semi-axes a >= b (a along the R' direction) under the
//      load P: Winkler elastic foundation (thesis App. C, eq. C.1) or Hertz
//      (Johnson §4.2, exact elliptic-integral solution; an approximate
//      equivalent-radius form is given for comparison).
//   3. e_z for frictional rotation about the centre of the ellipse
//      (Howe & Cutkosky 1996): mu * (integral of r p) / (integral of p).
//
// The thesis' closed forms, Winkler (8/15) mu sqrt(ab) (eq. 7.7, C.6) and
// Hertz (3 pi/16) mu sqrt(ab) (eq. 7.8), are exact only for a circular
// contact (a = b). For an ellipse the same integral gives exactly
//   (8/15) mu rbar  and  (3 pi/16) mu rbar,   rbar = 2 a E(e) / pi,
// where rbar is the ellipse's perimeter over 2 pi, e^2 = 1 - b^2/a^2 and E the
// complete elliptic integral of the second kind: the moment arm sqrt(x^2+y^2)
// averages to the ellipse's mean radius, not to sqrt(ab). Since
// rbar >= sqrt(ab), the thesis' value underestimates e_z (by 8 % at a/b = 2,
// by half at a/b = 11), which is conservative. Both are returned; `formula` picks the one reported
// as `torsion` (default: the thesis', so that results compare with the thesis).
//
// e_z grows with the load (a, b ~ P^(1/4) Winkler, P^(1/3) Hertz), while the
// linearized model takes it constant: give as load the normal force the
// contact is expected to carry (e.g. its share of the design's grasp_force).
#pragma once

#include <array>
#include <string>

#include "lib/geometry/principal_radii.hpp"

namespace eigenhand::contact {

enum class SoftModel { winkler, hertz };
enum class TorsionFormula { thesis, exact };
enum class SoftFingerStatus {
  ok,
  invalid_input,   // a value out of its domain (load <= 0, modulus <= 0, radius 0, NaN, ...)
  flat_contact,    // no relative curvature at all (both flat, or surfaces that fit exactly): e_z undefined
  line_contact,    // zero relative curvature in one direction (cylinder on plane, parallel cylinders)
  interpenetrating,  // negative relative curvature in some direction (a concave surface tighter than the convex one)
  out_of_range,    // valid input outside the model's domain (Winkler: compression >= layer depth)
};

const char* to_string(SoftModel m);
const char* to_string(TorsionFormula f);
const char* to_string(SoftFingerStatus s);
bool soft_model_from_string(const std::string& s, SoftModel* out);
bool torsion_formula_from_string(const std::string& s, TorsionFormula* out);

// Principal radii of curvature of one body at the contact, m. +infinity is a
// flat direction; a concave direction has a negative radius; 0 is invalid.
using PrincipalRadii = geometry::PrincipalRadii;

struct SoftFingerInput {
  SoftModel model = SoftModel::winkler;
  TorsionFormula formula = TorsionFormula::thesis;
  double load = 0;          // P, normal force, N (> 0)
  double friction = 0;      // mu (>= 0)
  PrincipalRadii finger_radii{};
  PrincipalRadii object_radii{};
  double angle = 0;         // rad, between the directions of finger_radii[0] and object_radii[0]
  // Winkler: an elastic layer of depth h on a rigid base, p = K * compression / h.
  double depth = 0;         // h, m (> 0)
  double modulus = 0;       // K, Pa (> 0)
  // Hertz: Young's moduli (Pa, > 0; +infinity = rigid, not both) and Poisson's ratios (-1 < nu <= 0.5).
  double finger_modulus = 0, finger_poisson = 0;
  double object_modulus = 0, object_poisson = 0;
};

struct SoftFingerResult {
  SoftFingerStatus status = SoftFingerStatus::invalid_input;
  std::string message;      // empty when ok; otherwise what is wrong, in words
  // Fields not defined for the status are NaN (never read them unless ok(),
  // except r_major/r_minor, which are set from flat_contact on: +inf for a flat direction).
  double r_major = 0, r_minor = 0;  // R' >= R'', m
  double a = 0, b = 0;              // contact semi-axes, a >= b, m
  double approach = 0;              // Winkler: compression delta at the centre; Hertz: approach of distant points, m
  double peak_pressure = 0;         // p0 at the centre, Pa
  double effective_modulus = 0;     // Hertz: E*, Pa (NaN for Winkler)
  double torsion_thesis = 0;          // e_z by the thesis' eq. 7.7 / 7.8, m
  double torsion_exact = 0;         // e_z by the exact integral (ellipse mean radius), m
  double torsion = 0;               // the one `formula` picks, m
  bool ok() const { return status == SoftFingerStatus::ok; }
};

// Validates `in` and computes everything above. Never throws for bad values:
// the status says what went wrong.
SoftFingerResult soft_finger_model(const SoftFingerInput& in);

// ---- Building blocks (no validation: inputs as documented) ----

// Johnson §4.1: with body curvatures k = 1/R (0 for a flat direction),
//   A + B = 1/2 (k1' + k1'' + k2' + k2''),
//   |B - A| = 1/2 sqrt((k1' - k1'')^2 + (k2' - k2'')^2 + 2 (k1' - k1'')(k2' - k2'') cos 2 alpha),
// A <= B, R' = 1/(2A) >= R'' = 1/(2B) (+inf where A or B is 0).
struct RelativeCurvature {
  double A = 0, B = 0;  // 1/m
  double r_major = 0, r_minor = 0;  // R', R'', m
};
RelativeCurvature relative_curvature(const PrincipalRadii& body1, const PrincipalRadii& body2, double angle);

struct EllipticContact {
  double a = 0, b = 0, approach = 0, peak_pressure = 0;
};

// Thesis App. C: delta = sqrt(P h / (K pi sqrt(R' R''))), a = sqrt(2 delta R'),
// b = sqrt(2 delta R''), p0 = K delta / h.
EllipticContact winkler_contact(double r_major, double r_minor, double load, double depth, double modulus);

// 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2 (Johnson §4.2); E = +inf is rigid.
double effective_modulus(double e1, double nu1, double e2, double nu2);

// Exact Hertz elliptical contact (Johnson §4.2, elliptical contacts): with e^2 = 1 - b^2/a^2,
//   R'/R'' = ((a/b)^2 E(e) - K(e)) / (K(e) - E(e))   (root-found for b/a),
//   a^3 = 3 P R' (K(e) - E(e)) / (pi E* e^2),  p0 = 3 P / (2 pi a b),
//   approach = p0 b K(e) / E*.
// b/a is root-found to ~1e-13 relative (tests check the Boussinesq gap closure to
// 1e-10 up to R'/R'' = 1e4); needs R'/R'' <= kMaxHertzAspect.
EllipticContact hertz_contact(double r_major, double r_minor, double load, double e_star);
inline constexpr double kMaxHertzAspect = 1e6;

// Approximate Hertz (Greenwood 1985, J. Tribology 107:501, as in Johnson §4.2):
// c = sqrt(ab) = (3 P Re / (4 E*))^(1/3), Re = sqrt(R' R''), b/a = (R'/R'')^(-2/3).
// Exact for a circle; tests/contact/test_soft_finger.cpp states its error.
EllipticContact hertz_contact_approx(double r_major, double r_minor, double load, double e_star);

// e_z for a contact ellipse (a >= b): the thesis' sqrt(ab) forms and the exact ones.
double torsion_thesis(SoftModel m, double friction, double a, double b);
double torsion_exact(SoftModel m, double friction, double a, double b);

}  // namespace eigenhand::contact
