// eigenhand contact: the soft-finger torsion coefficient e_z of one contact
// from its geometry and materials (thesis ch. 7.3, App. C; lib/contact/soft_finger.hpp).
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "lib/contact/soft_finger.hpp"
#include "lib/io/number_format.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/option_checks.hpp"
#include "tools/eigenhand/commands.hpp"

namespace eigenhand::cli {
namespace {

struct ContactOptions {
  std::string model, formula = "thesis";
  double load = 0, friction = 0, angle = 0;
  std::vector<std::string> finger_radii, object_radii;
  std::optional<double> depth, modulus, finger_poisson, object_poisson;
  std::optional<std::string> finger_modulus, object_modulus;
  bool json = false;
};

// Radii and moduli may be infinite (flat, rigid): "inf" or YAML's ".inf".
double parse_extended(const std::string& flag, const std::string& text) {
  const std::string t = text == ".inf" || text == "+.inf" ? "inf" : text;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || *end != '\0' || errno == ERANGE || std::isnan(v) || v == -HUGE_VAL)
    throw std::invalid_argument(flag + ": expected a number or inf, got '" + text + "'");
  return v;
}

contact::PrincipalRadii parse_radii(const std::string& flag, const std::vector<std::string>& xs) {
  return {parse_extended(flag, xs.at(0)), parse_extended(flag, xs.at(1))};
}

std::string json_text(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "null" : v > 0 ? "\"inf\"" : "\"-inf\"";
  return io::format_exact(v);  // shortest text that reads back as v
}

int run_contact(const ContactOptions& o) {
  contact::SoftFingerInput in;
  if (!contact::soft_model_from_string(o.model, &in.model)) throw std::invalid_argument("--model: expected winkler or hertz");
  contact::torsion_formula_from_string(o.formula, &in.formula);  // CLI11 checked the value
  const bool winkler = in.model == contact::SoftModel::winkler;
  // Each model takes its own material flags and refuses the other's.
  const bool has_winkler = o.depth || o.modulus;
  const bool has_hertz = o.finger_modulus || o.finger_poisson || o.object_modulus || o.object_poisson;
  if (winkler && has_hertz) throw std::invalid_argument("--model winkler takes --depth and --modulus, not the Hertz material flags");
  if (!winkler && has_winkler) throw std::invalid_argument("--model hertz takes --finger-modulus/--finger-poisson/--object-modulus/--object-poisson, not --depth or --modulus");
  if (winkler && !(o.depth && o.modulus)) throw std::invalid_argument("--model winkler needs --depth H (m) and --modulus K (Pa)");
  if (!winkler && !(o.finger_modulus && o.finger_poisson && o.object_modulus && o.object_poisson))
    throw std::invalid_argument("--model hertz needs --finger-modulus, --finger-poisson, --object-modulus and --object-poisson");
  in.load = o.load;
  in.friction = o.friction;
  in.angle = o.angle;
  in.finger_radii = parse_radii("--finger-radii", o.finger_radii);
  in.object_radii = parse_radii("--object-radii", o.object_radii);
  if (winkler) {
    in.depth = *o.depth;
    in.modulus = *o.modulus;
  } else {
    in.finger_modulus = parse_extended("--finger-modulus", *o.finger_modulus);
    in.object_modulus = parse_extended("--object-modulus", *o.object_modulus);
    in.finger_poisson = *o.finger_poisson;
    in.object_poisson = *o.object_poisson;
  }
  const contact::SoftFingerResult r = contact::soft_finger_model(in);
  if (!r.ok()) throw std::invalid_argument(std::string("no soft-finger model (") + contact::to_string(r.status) + "): " + r.message);

  const char* thesis_form = winkler ? "(8/15) mu sqrt(ab), thesis eq. 7.7" : "(3 pi/16) mu sqrt(ab), thesis eq. 7.8";
  const char* exact_form = winkler ? "(8/15) mu * ellipse mean radius" : "(3 pi/16) mu * ellipse mean radius";
  if (o.json) {
    std::cout << "{\"model\": \"" << contact::to_string(in.model) << "\", \"formula\": \"" << contact::to_string(in.formula)
              << "\", \"units\": \"SI (m, N, Pa)\",\n \"load\": " << json_text(in.load) << ", \"friction\": "
              << json_text(in.friction) << ",\n \"r_major\": " << json_text(r.r_major) << ", \"r_minor\": "
              << json_text(r.r_minor) << ", \"a\": " << json_text(r.a) << ", \"b\": " << json_text(r.b)
              << ",\n \"approach\": " << json_text(r.approach) << ", \"peak_pressure\": " << json_text(r.peak_pressure)
              << ", \"effective_modulus\": " << json_text(r.effective_modulus) << ",\n \"torsion_thesis\": "
              << json_text(r.torsion_thesis) << ", \"torsion_exact\": " << json_text(r.torsion_exact)
              << ", \"torsion\": " << json_text(r.torsion) << "}\n";
    return kOk;
  }
  std::printf("soft-finger contact, %s model (thesis ch. 7.3%s), SI units\n", contact::to_string(in.model),
              winkler ? ", App. C" : "; Johnson 1985 §4.2, exact elliptical solution");
  std::printf("  load P = %.6g N, friction mu = %.6g\n", in.load, in.friction);
  if (!winkler) std::printf("  effective modulus E* = %.6g Pa\n", r.effective_modulus);
  std::printf("  relative radii of curvature  R' = %.6g m, R'' = %.6g m\n", r.r_major, r.r_minor);
  std::printf("  contact ellipse semi-axes    a = %.6g m, b = %.6g m (a along R')\n", r.a, r.b);
  std::printf("  %-28s %.6g m\n", winkler ? "layer compression delta" : "approach delta", r.approach);
  std::printf("  peak pressure p0             %.6g Pa\n", r.peak_pressure);
  std::printf("  e_z, thesis %-36s %.6g m\n", thesis_form, r.torsion_thesis);
  std::printf("  e_z, exact  %-36s %.6g m\n", exact_form, r.torsion_exact);
  std::printf("e_z = %.6g m (formula %s; the pool's `torsion`)\n", r.torsion, contact::to_string(in.formula));
  return kOk;
}

}  // namespace

Runner add_contact_command(CLI::App& app) {
  auto o = std::make_shared<ContactOptions>();
  app.description(
      "The soft-finger torsion coefficient e_z (max torsional moment / normal force, m) of one contact from the principal\n"
      "radii of curvature of finger and object and their materials (thesis ch. 7.3, App. C). SI units throughout.\n"
      "A radius or modulus may be 'inf' (flat, rigid); a concave radius is negative.\n"
      "Exit 0 on success, 2 on bad or degenerate input (e.g. both surfaces flat).");
  app.add_option("--model", o->model, "winkler (thin elastic layer on a rigid base) or hertz (elastic half-spaces)")
      ->required()
      ->check(CLI::IsMember({"winkler", "hertz"}));
  app.add_option("--load", o->load, "normal force P the contact carries, N")->check(finite_above(0, 1e4, "N"))->required();
  app.add_option("--friction", o->friction, "friction coefficient mu")->check(finite_in(0, 10, ""))->required();
  app.add_option("--finger-radii", o->finger_radii, "the finger's principal radii of curvature R1 R2, m")->required()->expected(2);
  app.add_option("--object-radii", o->object_radii, "the object's principal radii of curvature R1 R2, m")->required()->expected(2);
  app.add_option("--angle", o->angle, "angle between the directions of the first finger and first object radius, rad")
      ->check(finite_in(-10, 10, "rad"))
      ->capture_default_str();
  app.add_option("--depth", o->depth, "winkler: layer thickness h, m")->check(finite_above(0, 1, "m"));
  app.add_option("--modulus", o->modulus, "winkler: foundation modulus K, Pa")->check(finite_above(0, 1e15, "Pa"));
  app.add_option("--finger-modulus", o->finger_modulus, "hertz: finger Young's modulus E1, Pa (inf = rigid)");
  app.add_option("--finger-poisson", o->finger_poisson, "hertz: finger Poisson's ratio nu1")->check(finite_above(-1, 0.5, ""));
  app.add_option("--object-modulus", o->object_modulus, "hertz: object Young's modulus E2, Pa (inf = rigid)");
  app.add_option("--object-poisson", o->object_poisson, "hertz: object Poisson's ratio nu2")->check(finite_above(-1, 0.5, ""));
  app.add_option("--formula", o->formula, "which e_z to report as the result: thesis (eq. 7.7/7.8, sqrt(ab)) or exact (mean radius)")
      ->check(CLI::IsMember({"thesis", "exact"}))
      ->capture_default_str();
  app.add_flag("--json", o->json, "print the result as JSON on stdout");
  return [o] { return run_contact(*o); };
}

}  // namespace eigenhand::cli
