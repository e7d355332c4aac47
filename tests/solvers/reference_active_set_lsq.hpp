// A second implementation of solvers/active_set_lsq.hpp for the tests: the
// passive-set method step by step through Eigen's decompositions (see the
// .cpp). lowest_index_ties: the solver's rule for equal reduced costs (within
// the pricing tolerance the lowest index enters); false: the previous rule,
// under which the computed rounding of an exact tie chose the bound.
#pragma once

#include "solvers/active_set_lsq.hpp"

namespace eigenhand::test {

solvers::QpResult reference_active_set(const solvers::LsqProblem& problem, bool lowest_index_ties,
                                       const solvers::ActiveSetSettings& settings = {},
                                       const Eigen::VectorXd* warm_start = nullptr);

}  // namespace eigenhand::test
