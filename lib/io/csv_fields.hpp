// The pieces of eigenhand's strict CSV readers (the postures of `eigengrasps
// fit`, the operator stream of `plan --interactive`): fields split on commas
// and trimmed, numbers read whole and finite.
#pragma once

#include <string>
#include <vector>

namespace eigenhand::io {

// `s` without leading and trailing blanks (space, tab, CR).
std::string csv_trim(const std::string& s);
// The comma-separated fields of one line, each trimmed; a trailing comma
// gives a last empty field.
std::vector<std::string> csv_split(const std::string& line);
// `s` as a finite double, read whole (no trailing characters; a leading '+'
// allowed); false otherwise.
bool csv_number(const std::string& s, double* v);

}  // namespace eigenhand::io
