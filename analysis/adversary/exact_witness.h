#pragma once
// The exact layer of the adversary: a support distribution refutes a direction v only
// if it passes this check. A candidate from any search (the LP vertex, the continuous
// search) is made exact first: rational points and weights with the COF exactly at the
// origin, every point checked exactly against the support region, then the sign of
// each facet value n_k . f(v) decided exactly (analysis/adversary/root_sign.h). No
// solver status is trusted.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "analysis/adversary/slack_facets.h"
#include "analysis/adversary/support_distribution.h"
#include "geometry/exact.h"
#include "geometry/slider.h"

namespace pushcert {

/// Why an exact witness check failed, or that it passed.
enum class WitnessStatus {
  kRefutes,           ///< admissible and some facet value is negative, exactly
  kDoesNotRefute,     ///< admissible, every facet value >= 0 exactly
  kNegativeWeight,
  kZeroWeight,        ///< total weight not positive
  kCofNotAtOrigin,
  kOutsideSupport,
  kAtRotationCenter,  ///< a weighted point at the rotation center (set-valued force)
  kUndecided,         ///< a facet sign could not be decided within the precision cap
};

/// "refutes", "does_not_refute", "negative_weight", ...
const char* to_string(WitnessStatus s);

/// The exact check of a distribution against (region, F, v).
struct WitnessCheck {
  WitnessStatus status = WitnessStatus::kUndecided;
  std::optional<std::size_t> facet;  ///< for kRefutes: a facet with negative value
  std::string detail;                ///< a sentence for messages
};

/// Checks exactly: weights >= 0 with positive total, COF exactly at the origin, every
/// weighted point inside or on the support region (polygon) or equal to a support point
/// (point set), no weighted point at the rotation center, then the sign of each facet
/// value n_k . f(v). Exact throughout. Throws std::invalid_argument for a zero v.
WitnessCheck check_witness(const SupportRegion& region, const SlackFacets& facets, const Vec3& v,
                           const std::vector<PointMass>& masses);

/// The same, with the support test skipped for the masses already known to lie in the
/// region: known_inside[i] != 0 says that masses[i].at passed it (sample_in_region
/// below). Throws std::invalid_argument for a zero v or a size other than masses'.
WitnessCheck check_witness(const SupportRegion& region, const SlackFacets& facets, const Vec3& v,
                           const std::vector<PointMass>& masses, const std::vector<char>& known_inside);

/// The weights, summing to 1, that put the COF of the given 1 to 3 points exactly at the
/// origin, if they exist, are unique and are all >= 0 (exact). For two points the
/// origin must lie on their segment; for three, the points must not be collinear.
std::optional<std::vector<PointMass>> origin_weights(const std::vector<Vec2>& points);

/// For each sample point, 1 if it lies inside or on the support polygon (or is one of the
/// support points), else 0: the exact test of check_witness, done once per sample point.
std::vector<char> sample_in_region(const SupportSample& sample, const SupportRegion& region);

/// Exact distributions near a double three-point candidate (points p = (x1, y1, x2, y2,
/// x3, y3), weights m): the points rounded to dyadic rationals with the exact weights
/// that put their COF at the origin, also scaled slightly towards the COF (which keeps
/// the weights and moves points inward), and two-point forms for a collapsed third
/// weight. Each is admissible as to weights and COF; the support test and the facet
/// signs are left to check_witness.
std::vector<std::vector<PointMass>> exact_distributions_near(const std::array<double, 6>& p,
                                                             const std::array<double, 3>& m);

}  // namespace pushcert
