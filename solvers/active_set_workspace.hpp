// The active-set solver's storage (solvers/active_set_lsq.cpp): one
// allocation per solve for the buffers of every passive-set step, the
// updated factorization, and what the multiplier correction keeps from call
// to call. Internal to the solver; not part of its interface.
#pragma once

#include <Eigen/Dense>
#include <cassert>
#include <cstddef>
#include <memory>
#include <vector>

#include "solvers/householder_kernels.hpp"
#include "solvers/passive_qr_update.hpp"

namespace eigenhand::solvers::active_set_internal {

using Eigen::MatrixXd;
using Eigen::VectorXd;
namespace hh = householder;

inline std::size_t sz(Eigen::Index i) { return static_cast<std::size_t>(i); }

// A slice of one of the workspace's buffers (its entries are not initialized).
template <typename T>
struct Buf {
  T* p = nullptr;
  std::size_t n = 0;
  T* data() const { return p; }
  T& operator[](std::size_t i) const { return p[i]; }
  T* begin() const { return p; }
  T* end() const { return p + n; }
};

// Hands out consecutive slices of one allocation: a solve's workspace costs
// three allocations instead of one (zero-filled) per buffer.
template <typename T>
class Arena {
 public:
  explicit Arena(std::size_t total) : store_(new T[total]), total_(total) {}
  Buf<T> take(std::size_t n) {
    Buf<T> b{store_.get() + used_, n};
    used_ += n;
    return b;
  }
  bool exhausted() const { return used_ == total_; }

 private:
  std::unique_ptr<T[]> store_;
  std::size_t total_, used_ = 0;
};

// Storage for the descents of one solve, sized once for its largest
// subproblem (every column passive), so that no passive-set step allocates.
// rows: the most rows of an objective (A in phase 2, E in phase 1), n the
// columns, p the equality rows.
struct Workspace {
  Workspace(Eigen::Index rows, Eigen::Index n, Eigen::Index p)
      : doubles(double_count(sz(rows), sz(n), sz(p))), ints(sz(std::max(n, p)) + 2 * sz(n)), flags(2 * sz(n)),
        AF(doubles.take(sz(rows * n))), EFt(doubles.take(sz(n * p))), AQt(doubles.take(sz(n * rows))),
        N(doubles.take(sz(rows * n))), yF(doubles.take(sz(n))), step(doubles.take(sz(n))), c(doubles.take(sz(n))),
        gz(doubles.take(sz(n))), tau(doubles.take(sz(n))), norms(doubles.take(2 * sz(std::max(n, p)))),
        vm(doubles.take(sz(rows))), vm2(doubles.take(sz(rows))), vp(doubles.take(sz(p))), vp2(doubles.take(sz(p))),
        lsq(doubles.take(lsq_count(sz(rows), sz(n)))), At(doubles.take(sz(rows * n))), Et(doubles.take(sz(p * n))),
        etl(doubles.take(sz(n))), perm(ints.take(sz(std::max(n, p)))), iperm(ints.take(sz(n))), entering(ints.take(sz(n))),
        passive(flags.take(sz(n))), rejected(flags.take(sz(n))), r(rows), g(n), mu(n), lambda(p), step_lambda(p),
        updated(static_cast<int>(p), static_cast<int>(rows), static_cast<int>(n)) {
    free_set.reserve(sz(n));
    assert(doubles.exhausted() && ints.exhausted() && flags.exhausted());
  }
  static std::size_t lsq_count(std::size_t rows, std::size_t n) {
    return sz(hh::min_norm_lsq_scratch(static_cast<int>(rows), static_cast<int>(n)));
  }
  static std::size_t double_count(std::size_t rows, std::size_t n, std::size_t p) {
    return 4 * rows * n + 2 * n * p + 6 * n + 2 * std::max(n, p) + 2 * rows + 2 * p + lsq_count(rows, n);
  }
  Arena<double> doubles;
  Arena<int> ints;
  Arena<char> flags;
  // One passive-set step: A_F (rows x k), E_F' (k x p), (A_F Q)' (k x rows), the null-space block.
  Buf<double> AF, EFt, AQt, N;
  Buf<double> yF, step, c, gz, tau, norms, vm, vm2, vp, vp2, lsq;
  // One descent: the objective's and the equalities' matrices row by row
  // (for the pricing), and E' lambda. at_rows and et_rows point at the rows
  // the descent prices with: At and Et, or the same rows derived once for
  // every solve of the problem (ActiveSetReuse).
  Buf<double> At, Et, etl;
  const double* at_rows = nullptr;
  const double* et_rows = nullptr;
  Buf<int> perm, iperm;
  Buf<int> entering;  // the pricing's candidates to enter
  // One descent: the passive set (flags, and its columns in increasing
  // order), the bounds tried since the last progress, the residual, the
  // gradient, the reduced costs and the multipliers.
  Buf<char> passive, rejected;
  std::vector<int> free_set;
  VectorXd r, g, mu, lambda, step_lambda;
  // Phase 2's factorization of E_F', updated from step to step; whether the
  // last step came from it (otherwise from a new pivoted QR).
  PassiveQr updated;
  bool step_updated = false;
  // correct_multipliers' storage, kept from call to call of one solve (made
  // at the first call): the SVD of E_F' and its input, the null-space basis,
  // the least-distance problem and its descent's workspace.
  Eigen::JacobiSVD<MatrixXd> svd;
  MatrixXd ef, eft, null_basis, nte, ldp;
  VectorXd ef_tau, ef_norms, ldp_target, ldp_u, ldp_w, ldp_nw;
  std::vector<int> ef_perm;
  std::vector<int> bounded;
  std::unique_ptr<Workspace> ldp_ws;
};

}  // namespace eigenhand::solvers::active_set_internal
