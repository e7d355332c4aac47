// Shared fixtures: the shipped design and pools, loaded once per test binary.
#pragma once

#include <string>

#include "lib/model/design_loader.hpp"
#include "lib/pool/pool.hpp"

namespace eigenhand::test {

inline std::string data(const std::string& relative) { return std::string(EIGENHAND_DATA_DIR) + "/" + relative; }

inline const model::HandModel& gripper2f() {
  static const model::HandModel m = model::load_design(data("designs/gripper2f"));
  return m;
}

}  // namespace eigenhand::test
