// Checks of numeric command-line options: every number an option takes must be
// finite, and each option states its physical range. CLI11 reads "inf",
// "1e309" (which overflows to inf) and "nan" as doubles, and its own range
// checks let NaN through (comparisons with NaN are false) and answer inf with
// the largest double printed in 309 digits; these checks do neither.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace eigenhand::cli {

// A finite number in [lo, hi]; the message states the range and the unit
// ("must be a finite number in [0, 1e+06] N, got 'inf'").
CLI::Validator finite_in(double lo, double hi, const std::string& unit);

// A finite number in (lo, hi]: for quantities that must be strictly positive.
CLI::Validator finite_above(double lo, double hi, const std::string& unit);

// Adds a finite check to every option of `app` and of its subcommands whose
// type is a number (CLI11 type names FLOAT, INT, UINT, NUMBER), so that no
// numeric option, checked for its range or not, accepts inf or NaN. Call once,
// after every command has registered its options.
void require_finite_numbers(CLI::App& app);

}  // namespace eigenhand::cli
