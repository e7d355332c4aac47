// Ipopt backend of the block-diagonal design QP (block_qp.hpp): the
// reference the structure-exploiting IPM (block_qp_ipm.hpp) is checked against.
#pragma once

#include "solvers/block_qp.hpp"
#include "solvers/ipopt_qp.hpp"

namespace eigenhand::solvers {

// Ipopt on the sparse assembly (triplets, never densified). The residuals
// r_j = M_j x_j - B_j p - a_j become variables with equality rows, so the
// Hessian is 2 I on r and the Jacobian keeps the blocks' sparsity.
BlockQpResult solve_block_qp_ipopt(const BlockQp& qp, const IpoptSettings& settings = {});

}  // namespace eigenhand::solvers
