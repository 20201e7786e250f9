#pragma once
// Robustness of contact sets to friction uncertainty (Section 4.5: "propagating this
// uncertainty through the procedure Stable ... shrink[s] the set returned by Stable").

#include <cstddef>
#include <vector>

#include "analysis/case.h"
#include "analysis/controllability.h"
#include "analysis/stable_analysis.h"

namespace pushcert {

/// Stable's directions that are stable for every friction coefficient in
/// [mu - delta, mu] (0 <= delta <= mu), for every line contact of `c`: the
/// intersection of the Stable cones over the interval. Exact: each friction-band
/// constraint is concave in mu for a fixed direction (a minimum of linear functions
/// minus a linear one), so its minimum over the interval is at an end, and the
/// end-point bands do not depend on mu: the intersection is Stable(mu) cut by the
/// friction-band half-spaces of Stable(mu - delta). Point contacts keep no region.
/// Throws std::invalid_argument unless 0 <= delta <= mu.
std::vector<ContactStable> robust_stable(const Case& c, const Rational& delta);

/// The property a margin is measured for.
enum class DesignProperty { kControllable, kStlc };

/// A friction margin found by exact bisection: the property holds with the robust
/// directions for every mu' in [mu - delta, mu]; it fails for [mu - upper, mu] (or
/// upper = mu when it holds on the whole range, which no property here does: at
/// mu' = 0 Stable only translates). upper - delta = mu / 2^bits.
struct FrictionMargin {
  Rational delta;
  Rational upper;
};

/// The largest friction uncertainty for which `property` still holds for the set, to
/// a resolution of mu / 2^bits. Precondition: the property holds at delta = 0 and
/// mu > 0 (throws std::invalid_argument otherwise).
FrictionMargin friction_margin(const Case& c, const std::vector<std::size_t>& contacts, DesignProperty property,
                               int bits);

}  // namespace pushcert
