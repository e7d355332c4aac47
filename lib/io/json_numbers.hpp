// JSON text whose numbers are written in the shortest form that reads back
// to the same double. nlohmann::json's float printer (Grisu2) is shortest in
// most cases but not all: it writes 0.0666052247 as 0.06660522469999999.
// Every JSON file eigenhand writes goes through this pass.
#pragma once

#include <string>

namespace eigenhand::io {

// `json` is valid JSON text (as nlohmann::json::dump writes it). Each number
// with a fraction or an exponent is rewritten by std::to_chars (shortest
// round trip), keeping a ".0" where that leaves an integer; integers and
// strings are copied as they are.
std::string shortest_json_numbers(const std::string& json);

}  // namespace eigenhand::io
