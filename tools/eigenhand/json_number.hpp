// A number for a JSON report: finite as is, NaN or infinity as null (lib/io/json_values.hpp).
#pragma once

#include "lib/io/json_values.hpp"

namespace eigenhand::cli {

using io::json_number;

}  // namespace eigenhand::cli
