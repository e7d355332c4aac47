// A number for a JSON report: finite as is, NaN or infinity as null (JSON has
// neither, and a reader should see "no value", not a parse error).
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>

namespace eigenhand::cli {

inline nlohmann::json json_number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace eigenhand::cli
