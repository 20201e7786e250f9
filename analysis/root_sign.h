#pragma once
// The exact sign of a sum of rationals divided by square roots of rationals,
//   sum_i a_i / sqrt(s_i),   s_i > 0,
// decided with MPFR interval arithmetic at growing precision. Such sums are the facet
// values n . f of a pusher wrench of point masses (analysis/adversary.h).

#include <optional>
#include <vector>

#include "geometry/exact.h"

namespace pushcert {

/// -1, 0 or +1: the sign of sum_i a[i] / sqrt(s[i]). Exact: the sum is enclosed in an
/// interval with outward rounding at 64, 128, ... bits until the interval excludes 0.
/// Terms whose radicands differ by a rational square factor are merged first; the
/// remaining square roots are linearly independent over the rationals, so an exactly
/// zero sum is recognised exactly (0) and a nonzero one is decided at finite precision.
/// nullopt only if `max_bits` is reached first (the caller must then claim no sign). Precondition: a.size() == s.size() and every s[i] > 0 (throws
/// std::invalid_argument otherwise).
std::optional<int> sign_of_root_sum(const std::vector<Rational>& a, const std::vector<Rational>& s,
                                    int max_bits = 8192);

}  // namespace pushcert
