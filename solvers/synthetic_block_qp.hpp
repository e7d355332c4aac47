// A seeded synthetic BlockQp with many shared parameters, shaped like a design
// QP with per-grasp design variables: every block has n = 12 nonnegative
// unknowns, a fixed total (sum x = 1) and one more random equality row, four
// residual rows, and a B over a few global parameters (4, or P when fewer)
// plus two parameters of its own among the others (block j: global + j mod
// (P - global) and global + (7 j + 3) mod (P - global)). Bounds [-1, 1] on
// every parameter. For benchmarks (bench optimize --params) and tests of the
// interior point's sparse shared system; deterministic for a given seed.
#pragma once

#include <cstdint>

#include "solvers/block_qp.hpp"

namespace eigenhand::solvers {

BlockQp synthetic_many_parameter_qp(int blocks, int params, std::uint64_t seed = 1);

}  // namespace eigenhand::solvers
