#pragma once
// The adversary's discrete LP and its dedicated solver.
//
// With the support restricted to a sample of points x_j and the direction v fixed, the
// pusher wrench is linear in the weights, and per facet of F the question "how small
// can the facet value be" is the LP
//   min sum_j c_j m_j  s.t.  sum_j m_j (1, x_j, y_j) = (1, 0, 0),  m >= 0
// with three equality rows (unit total weight, COF at the origin). Its value is the
// lower convex envelope of the lifted points (x_j, c_j) at the origin; its dual has
// three variables, a supporting plane. Doubles throughout: the LP proposes witnesses,
// and only the exact check (analysis/adversary/exact_witness.h) decides.

#include <array>
#include <cstddef>
#include <vector>

#include "analysis/adversary/wrench.h"

namespace pushcert {

/// The outcome of one LP min sum_j c_j m_j s.t. sum_j m_j (1, x_j, y_j) = (1, 0, 0), m >= 0.
struct OriginLpResult {
  double value = 0;
  std::array<std::size_t, 3> basis{};   ///< sample indices of the optimal vertex
  std::array<double, 3> weights{};      ///< their weights (>= 0 up to rounding)
  std::array<double, 3> dual{};         ///< (lambda0, lambda1, lambda2): the supporting plane
  int pivots = 0;
  bool optimal = false;  ///< false when the pivot limit was hit (value is then an upper bound)
};

/// The dedicated LP solver: a revised primal simplex whose basis is a triangle of
/// sample points containing the origin. The constraint matrix does not depend on the
/// costs, so a basis stays feasible when the direction changes: `solve` warm-starts
/// from the basis given. Pricing is one pass over the sample per pivot; Dantzig's rule,
/// switching to Bland's rule after degenerate pivots (no cycling).
class OriginLp {
 public:
  /// Precondition: the origin lies in the interior of the sample's convex hull
  /// (throws std::invalid_argument otherwise).
  OriginLp(std::vector<double> x, std::vector<double> y);
  std::size_t size() const { return x_.size(); }
  /// A feasible starting basis (computed once).
  const std::array<std::size_t, 3>& initial_basis() const { return initial_; }
  /// Solves for the costs c (size() values) from `start` (a feasible basis).
  OriginLpResult solve(const double* c, const std::array<std::size_t, 3>& start) const;
  /// The same with the costs c_j = n . (gx_j, gy_j, gm_j) computed inside the pricing
  /// pass. Stops early, with *cut = true and `value` a lower bound >= cutoff, once the LP
  /// value is proven to be at least `cutoff` (the minimum over facets is elsewhere).
  OriginLpResult solve_wrenches(const double* gx, const double* gy, const double* gm, const Wrench& n,
                                const std::array<std::size_t, 3>& start, double cutoff, bool* cut) const;

 private:
  std::vector<double> x_, y_;
  std::array<std::size_t, 3> initial_{};
  mutable std::vector<double> buffer_;  // reduced costs of the last pricing pass
};

/// Costs c_j = n . (gx_j, gy_j, gm_j) of unit-mass wrenches g_j, for the solver over
/// caller-owned arrays below.
struct UnitWrenchCosts {
  const double* gx;
  const double* gy;
  const double* gm;
  Wrench n;
};

/// The simplex of OriginLp::solve_wrenches over caller-owned arrays: the n points
/// (x_j, y_j) and their wrench costs, from the feasible basis `start`, with the same
/// `cutoff` and *cut. `r_buf` is scratch space for n reduced costs. For column
/// generation, whose working set changes between solves.
OriginLpResult solve_origin_lp(const double* x, const double* y, std::size_t n, const UnitWrenchCosts& costs,
                               const std::array<std::size_t, 3>& start, double cutoff, double* r_buf, bool* cut);

/// The value, weights and duals of the basis B without pricing (optimal = false); an
/// infinite value and weights -1 when B is singular.
OriginLpResult origin_lp_basis(const double* x, const double* y, const UnitWrenchCosts& costs,
                               const std::array<std::size_t, 3>& B);

}  // namespace pushcert
