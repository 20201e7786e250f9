#pragma once
// Robustness of contact sets to friction uncertainty (Section 4.5: "propagating this
// uncertainty through the procedure Stable ... shrink[s] the set returned by Stable").

#include <cstddef>
#include <vector>

#include "analysis/case.h"
#include "analysis/controllability/controllability.h"
#include "analysis/stable_analysis.h"
#include "geometry/cone_kernel.h"

namespace pushcert {

/// Stable's directions that are stable for every friction coefficient in
/// [mu - delta, mu] (0 <= delta <= mu), for every line contact of `c`: the
/// intersection of the Stable cones over the interval. Exact: each friction-band
/// constraint is concave in mu for a fixed direction (a minimum of linear functions
/// minus a linear one), so its minimum over the interval is at an end, and the
/// end-point bands do not depend on mu: the intersection is Stable(mu) cut by the
/// friction-band half-spaces of Stable(mu - delta). Point contacts keep no region.
/// Throws std::invalid_argument unless 0 <= delta <= mu.
/// With `only`, for the listed contacts alone (the other entries are left empty).
std::vector<ContactStable> robust_stable(const Case& c, const Rational& delta,
                                         const std::vector<std::size_t>* only = nullptr);

/// Stable's directions guaranteed for every center of friction in the square of
/// half-width eps around the nominal COF (which contains the disk of radius eps), for
/// every line contact of `c`, as twists about the nominal COF. A sound polyhedral inner
/// bound of the intersection over the square: the friction bands do not depend on the
/// COF (in fixed coordinates); each end-point half-space, written for the COF at e, is
/// A(e; v) + c(e) w with A affine in e and c convex in e, and is replaced by two
/// half-spaces per corner of the square, bounding c from below by an affine minorant
/// (for the sense of rotation where that is the worst case) and from above by its
/// largest corner value (for the other). Exact. Throws std::invalid_argument for
/// eps < 0 or a square that leaves the interior of the support's convex hull.
/// With `only`, for the listed contacts alone (the other entries are left empty).
std::vector<ContactStable> robust_stable_cof(const Case& c, const Rational& eps,
                                             const std::vector<std::size_t>* only = nullptr);

/// The largest half-width of a square around the COF inside the support's hull.
Rational cof_square_limit(const Case& c);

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

/// The largest COF displacement for which `property` still holds for the set with the
/// guaranteed directions of robust_stable_cof: `radius` is certified (the property
/// holds for every COF within that distance, even within the square of that
/// half-width), and fails for `upper` (or upper = radius when the property holds up to
/// the hull limit). Bisection to limit / 2^bits. This is a lower bound of the true
/// margin: robust_stable_cof is conservative.
struct CofMargin {
  Rational radius;
  Rational upper;
};
CofMargin cof_margin(const Case& c, const std::vector<std::size_t>& contacts, DesignProperty property, int bits);

/// The margins' guess of a cone's extreme rays: unit vectors of the rays of
/// {v : n . v >= 0 for every n of `normals`} in doubles, values within 1e-9 of zero
/// taken as zero and components below 1e-10 as zero. Steers the margins' searches,
/// never decides: every margin returned is decided exactly. By clipping, O(k r) for k
/// normals and r rays, when three normals are clearly independent and the cone stays
/// 3-dimensional; otherwise by pairs of normals, O(k^3), as
/// approximate_cone_rays_by_pairs does always. `by_clipping` (optional) says which.
std::vector<Vec3T<double>> approximate_cone_rays(const std::vector<Vec3T<double>>& normals,
                                                 bool* by_clipping = nullptr);
std::vector<Vec3T<double>> approximate_cone_rays_by_pairs(const std::vector<Vec3T<double>>& normals);

/// The largest friction uncertainty for which `property` still holds for the set, to
/// a resolution of mu / 2^bits. Precondition: the property holds at delta = 0 and
/// mu > 0 (throws std::invalid_argument otherwise).
FrictionMargin friction_margin(const Case& c, const std::vector<std::size_t>& contacts, DesignProperty property,
                               int bits);

/// The same two margins given the case's Stable regions (analyze_stable(c), at least
/// for the set's contacts), which they would otherwise compute again.
CofMargin cof_margin(const Case& c, const std::vector<ContactStable>& stable, const std::vector<std::size_t>& contacts,
                     DesignProperty property, int bits);
FrictionMargin friction_margin(const Case& c, const std::vector<ContactStable>& stable,
                               const std::vector<std::size_t>& contacts, DesignProperty property, int bits);

}  // namespace pushcert
