// Dependent equality rows, found once and dropped. Planar grasps make some
// rows of a block's G x = 0, sum(nu) = F dependent (the out-of-plane force
// and torque rows); Ipopt's restoration phase fails on dependent equality
// rows and the IPM wants a full-row-rank Aeq. The design assembly drops them
// here and marks the block (QpBlock::independent_rows), so that the IPM does
// not test it again; a block that comes unmarked is tested by the IPM with
// the same function.
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace eigenhand::solvers {

// Relative rank threshold: the planar design blocks have exact dependencies
// at ~1e-16 and genuine ones above 1e-5.
constexpr double kDependentRowThreshold = 1e-10;

// A maximal independent subset of the rows of A, in increasing order: the
// first rank(A) pivots of a column-pivoted QR of A' (threshold relative to
// the largest pivot). A without columns has rank 0: no row is kept.
std::vector<Eigen::Index> independent_rows(const Eigen::MatrixXd& A, double threshold = kDependentRowThreshold);

// Keeps only the independent rows of A y = b (independent_rows) and returns
// how many rows were dropped. Whether the dropped rows agree with the kept
// ones is the caller's to check (a feasibility test on all rows before, or
// the kept rows' solution against all of them after).
Eigen::Index drop_dependent_rows(Eigen::MatrixXd& A, Eigen::VectorXd& b, double threshold = kDependentRowThreshold);

}  // namespace eigenhand::solvers
