// The span of the passive columns of E in the active-set solver
// (active_set_lsq.cpp): a rank certificate with a basis of what they leave
// out, and the bounds whose release could only make a step of rounding
// noise. Internal to the solver.
#pragma once

#include <Eigen/Dense>

#include "solvers/active_set_workspace.hpp"

namespace eigenhand::solvers::active_set_internal {

// The rank r of E's passive columns (ws.free_set) when the QR's bounds
// certify it, with an orthonormal basis of null(E_F') in ws.null_basis
// (when r < p); -1 when they decide nothing (see active_set_span.cpp).
int certified_null_basis(const Eigen::MatrixXd& E, Workspace& ws);

// Marks ws.rejected for every candidate bound (not passive, mu_j < -tol)
// whose column of E leaves the span of the passive ones (norm2: the squared
// column norms of E), where the rank is certified below E's rows.
void reject_outside_span(const Eigen::MatrixXd& E, Workspace& ws, const Eigen::Ref<const Eigen::VectorXd>& mu,
                         double tol, const Eigen::VectorXd& norm2);

}  // namespace eigenhand::solvers::active_set_internal
