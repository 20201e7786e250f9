#pragma once
// The exact sign of a sum of rationals divided by square roots of rationals,
//   sum_i a_i / sqrt(s_i),   s_i > 0,
// decided with MPFR interval arithmetic at growing precision. Such sums are the facet
// values n . f of a pusher wrench of point masses (analysis/adversary/exact_witness.h).

#include <optional>
#include <vector>

#include "geometry/bounded.h"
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

/// The floating-point filter in front of sign_of_root_sum: the sign of
/// sum_i a[i] / sqrt(s[i]) for exact reals a[i], s[i] known only as Bounded enclosures
/// (geometry/bounded.h). Returns -1 or +1 when the double sum is farther from zero than
/// its proven error bound, and Bounded::kUncertain otherwise, never 0 (an exactly zero
/// sum always abstains). It also abstains when an enclosure of s[i] is not bounded away
/// from zero or a magnitude leaves [2^-500, 2^500] (no underflow or overflow on the way).
/// The bound, per term t = a / sqrt(s) with a in [av -+ ae], s in [sv -+ se], slo = sv - se:
///   |t - av/sqrt(sv)| <= ae / sqrt(slo) + |av| se / (2 slo sqrt(slo))   (mean value theorem)
/// plus 4 units (2^-51) of the computed term for the sqrt and the division, and the
/// recursive sum of n terms adds at most (n - 1) 2^-53 sum |term|. The bound itself is
/// computed with a few dozen positive operations and inflated by 2^-40 against their rounding.
int filtered_sign_of_root_sum(const Bounded* a, const Bounded* s, std::size_t n);

}  // namespace pushcert
