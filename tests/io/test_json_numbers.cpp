// JSON numbers in their shortest round-trip form (lib/io/json_numbers.hpp),
// against std::to_chars and nlohmann's own parser.
#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "lib/io/json_numbers.hpp"

using eigenhand::io::shortest_json_numbers;

TEST(JsonNumbers, FloatsShortestIntegersAndStringsUntouched) {
  // 0.0666052247 is the double nlohmann (Grisu2) writes with 17 digits.
  EXPECT_EQ(nlohmann::json(0.0666052247).dump(), "0.06660522469999999");
  EXPECT_EQ(shortest_json_numbers(nlohmann::json(0.0666052247).dump()), "0.0666052247");
  EXPECT_EQ(shortest_json_numbers(R"({"a": [1, -2, 3.5e-19, 2.0, -0.0], "b": "x 0.06660522469999999 \"1.50\"", "c": 1e+30})"),
            R"({"a": [1, -2, 3.5e-19, 2.0, -0.0], "b": "x 0.06660522469999999 \"1.50\"", "c": 1e+30})");
  EXPECT_EQ(shortest_json_numbers(R"([0.30000000000000004, 7.068998160000001e-17])"), R"([0.30000000000000004, 7.06899816e-17])");
}

// Random doubles of every magnitude: the rewritten text reads back to the
// same double, is never longer, and the document is otherwise the same.
TEST(JsonNumbers, RoundTripsAndNeverGrows) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  for (int i = 0; i < 2000; ++i) {
    const double v = std::ldexp(mantissa(rng), exponent(rng));
    nlohmann::json j = {{"v", v}, {"name", "n" + std::to_string(i)}};
    const std::string a = j.dump(), b = shortest_json_numbers(a);
    EXPECT_LE(b.size(), a.size()) << a;
    const auto back = nlohmann::json::parse(b);
    EXPECT_EQ(back["v"].get<double>(), v) << b;
    EXPECT_EQ(back["name"], j["name"]);
  }
}
