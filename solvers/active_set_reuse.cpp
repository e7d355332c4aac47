#include "solvers/active_set_reuse_data.hpp"

#include <cstring>

#include "solvers/active_set_pricing.hpp"

namespace eigenhand::solvers {

namespace {

bool same_bits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         (a.size() == 0 ||
          std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0);
}

}  // namespace

bool ActiveSetReuse::Derived::matches(const LsqProblem& pr) const {
  return derivations > 0 && same_bits(pr.A, A) && same_bits(pr.E, E);
}

void ActiveSetReuse::Derived::derive(const LsqProblem& pr) {
  using namespace active_set_internal;
  ++derivations;
  A = pr.A;
  E = pr.E;
  finite = all_finite(A) && all_finite(E);
  at.resize(static_cast<std::size_t>(A.size()));
  et.resize(static_cast<std::size_t>(E.size()));
  rows_of(A, at.data());
  rows_of(E, et.data());
  phase1 = DescentRows{et.data(), nullptr, largest_entry(E)};
  phase2 = DescentRows{at.data(), et.data(), largest_entry(A)};
  ws.reset();
}

ActiveSetReuse::ActiveSetReuse() : d_(std::make_unique<Derived>()) {}
ActiveSetReuse::~ActiveSetReuse() = default;
int ActiveSetReuse::derivations() const { return d_->derivations; }
ActiveSetReuse::Derived& ActiveSetReuse::derived(const LsqProblem& pr) {
  if (!d_->matches(pr)) d_->derive(pr);
  return *d_;
}

}  // namespace eigenhand::solvers
