// eigenhand contact end to end: the figures it prints are the library's,
// in SI units, and bad or degenerate input exits 2 with a clear message.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>

#include "lib/contact/soft_finger.hpp"
#include "tests/support/run_command.hpp"

using eigenhand::test::run;

namespace {

const std::string kWinkler =
    "contact --model winkler --load 0.1 --friction 0.8 --finger-radii 0.01 inf --object-radii 0.02 0.02 --depth 0.002 --modulus 1e6";
const std::string kHertz =
    "contact --model hertz --load 0.05 --friction 0.6 --finger-radii 0.01 0.015 --object-radii 0.04 -0.2 --angle 0.5 "
    "--finger-modulus 2e6 --finger-poisson 0.49 --object-modulus inf --object-poisson 0.3";

// The number after `"key": ` in the JSON output.
double json_value(const std::string& out, const std::string& key) {
  const auto at = out.find("\"" + key + "\": ");
  if (at == std::string::npos) return std::nan("");
  return std::strtod(out.c_str() + at + key.size() + 4, nullptr);
}

void expect_bad(const std::string& args, const std::string& needle) {
  const auto r = run(args);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(needle), std::string::npos) << "expected '" << needle << "' in: " << r.output;
}

}  // namespace

TEST(ContactCli, WinklerTablePrintsTheRadiiAxesAndTorsionInSI) {
  const auto r = run(kWinkler);
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* needle : {"SI units", "R' = 0.02 m, R'' = 0.00666667 m", "a = 0.00172339 m, b = 0.000994998 m",
                             "e_z = 0.000558716 m (formula thesis"})
    EXPECT_NE(r.output.find(needle), std::string::npos) << "expected '" << needle << "' in: " << r.output;
}

TEST(ContactCli, JsonCarriesTheLibrarysValuesExactly) {
  const auto r = run(kHertz + " --json --formula exact");
  ASSERT_EQ(r.code, 0) << r.output;
  eigenhand::contact::SoftFingerInput in;
  in.model = eigenhand::contact::SoftModel::hertz;
  in.formula = eigenhand::contact::TorsionFormula::exact;
  in.load = 0.05;
  in.friction = 0.6;
  in.finger_radii = {0.01, 0.015};
  in.object_radii = {0.04, -0.2};
  in.angle = 0.5;
  in.finger_modulus = 2e6;
  in.finger_poisson = 0.49;
  in.object_modulus = std::numeric_limits<double>::infinity();
  in.object_poisson = 0.3;
  const auto lib = eigenhand::contact::soft_finger_model(in);
  ASSERT_TRUE(lib.ok()) << lib.message;
  EXPECT_EQ(json_value(r.output, "r_major"), lib.r_major);
  EXPECT_EQ(json_value(r.output, "r_minor"), lib.r_minor);
  EXPECT_EQ(json_value(r.output, "a"), lib.a);
  EXPECT_EQ(json_value(r.output, "b"), lib.b);
  EXPECT_EQ(json_value(r.output, "torsion"), lib.torsion_exact);
  EXPECT_EQ(json_value(r.output, "torsion_thesis"), lib.torsion_thesis);
  EXPECT_NE(r.output.find("\"units\": \"SI (m, N, Pa)\""), std::string::npos);
}

TEST(ContactCli, BadOrDegenerateInputExitsTwo) {
  expect_bad("contact --model winkler --load 0.1 --friction 0.8 --finger-radii inf inf --object-radii .inf inf --depth 0.002 --modulus 1e6",
             "both surfaces are flat");
  expect_bad("contact --model winkler --load 0.1 --friction 0.8 --finger-radii 0.01 inf --object-radii inf inf --depth 0.002 --modulus 1e6",
             "line contact");
  expect_bad("contact --model winkler --load -0.1 --friction 0.8 --finger-radii 0.01 inf --object-radii 0.02 0.02 --depth 0.002 --modulus 1e6",
             "--load: must be a finite number in (0, 10000] N, got '-0.1'");
  expect_bad("contact --model winkler --load 0.1 --friction 0.8 --finger-radii 0.01 inf --object-radii 0.02 0.02 --depth 0.002",
             "needs --depth H (m) and --modulus K (Pa)");
  expect_bad(kWinkler + " --finger-poisson 0.5", "not the Hertz material flags");
  expect_bad(kHertz + " --depth 0.002", "not --depth or --modulus");
  expect_bad("contact --model hertz --load 0.05 --friction 0.6 --finger-radii 0.01 0.015 --object-radii 0.04 -0.2 "
             "--finger-modulus 2e6 --finger-poisson 0.49 --object-poisson 0.3",
             "needs --finger-modulus");
  expect_bad("contact --model rubber --load 0.1 --friction 0.8 --finger-radii 0.01 inf --object-radii 0.02 0.02", "--model");
  expect_bad("contact --model winkler --load 0.1 --friction 0.8 --finger-radii 0.01 flat --object-radii 0.02 0.02 --depth 0.002 --modulus 1e6",
             "expected a number or inf, got 'flat'");
  expect_bad("contact --model winkler --load 0.1 --friction 0.8 --finger-radii 0.01 --object-radii 0.02 0.02 --depth 0.002 --modulus 1e6",
             "--finger-radii");
  std::string poisson = kHertz;
  poisson.replace(poisson.find("--finger-poisson 0.49"), 21, "--finger-poisson 0.7");
  expect_bad(poisson, "--finger-poisson: must be a finite number in (-1, 0.5], got '0.7'");
}
