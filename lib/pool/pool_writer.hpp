// Writes a Pool as eigenhand-pool/1 YAML (docs/conventions.md) that
// load_pool() reads back identically: every number in the shortest decimal
// form that parses back to the same double (std::to_chars, up to 17
// significant digits, so never fewer digits than the value holds; -0 is
// written as 0), joints in the model's dof order, one contact per line.
// Deterministic: the same pool gives the same bytes.
#pragma once

#include <string>
#include <vector>

#include "lib/model/hand_model.hpp"
#include "lib/pool/pool.hpp"

namespace eigenhand::pool {

struct PoolWriteOptions {
  std::string header;                       // comment lines (without '#') above the document
  std::vector<std::string> grasp_comments;  // optional, one per grasp: a comment line above it
};

std::string render_pool(const Pool& pool, const model::HandModel& m, const PoolWriteOptions& options = {});

// render_pool, then io::write_file_atomically.
void write_pool(const std::string& path, const Pool& pool, const model::HandModel& m, const PoolWriteOptions& options = {});

// The number as render_pool writes it.
std::string format_number(double v);

}  // namespace eigenhand::pool
