#pragma once
// Fixture design as `pushcert design` reports it (docs/cli.md): the minimum-size
// controllable and STLC sets, each with its friction and COF margins, ranked.

#include <cstddef>
#include <functional>
#include <vector>

#include "analysis/case.h"
#include "analysis/design/minimal_sets.h"
#include "analysis/design/robustness.h"

namespace pushcert {

/// One minimum-size set (contact indices of the case, increasing) with its margins.
struct RankedSet {
  std::vector<std::size_t> set;
  FrictionMargin margin;
  CofMargin cof;
  bool has_cof = true;  ///< false when the directions give no COF margin (DesignDirections)
};

/// The minimal sets of both properties, each list ranked by friction margin (larger
/// first), then COF margin (larger first), then size; ties keep lexicographic order.
struct FixtureDesign {
  MinimalSets minimal;  ///< sizes and counts; empty when mu = 0 (nothing is controllable)
  std::vector<RankedSet> controllable, stlc;
};

/// The design of case `c`: at most `cap` sets per property (minimal_sets), margins by
/// exact bisection to 1/2^bits of their range. Throws std::invalid_argument as
/// minimal_sets does (the case's line contacts cannot be designed over).
FixtureDesign design_fixtures(const Case& c, std::size_t cap, int bits);

/// Where a design's directions come from when they are not Stable's: the certified
/// regions of pushcert design --directions certified (analysis/adversary/
/// certified_region.h), given as
/// - `nominal`: each line contact's directions at the case's mu (with_certified_cones),
///   over which the minimal sets are searched;
/// - `robust(set, delta)`: for each contact of the set, generators of directions that
///   are stable for every mu' in [mu - delta, mu], whose conic hull shrinks as delta grows;
///   the friction margin is bisected over them.
/// - `robust_subset(set, delta)` (optional): generators of a subcone of robust's for each
///   contact, cheaper to compute (Stable's robust directions alone): where the property
///   holds with them it holds with robust's, which are then not computed. The margin
///   is the same with it or without it.
/// - `cof_robust(set, eps)` (optional): for each contact of the set, generators of
///   directions that are stable for every center of friction within eps of the nominal
///   one, shrinking as eps grows; the COF margin is bisected over them on
///   [0, cof_square_limit]. Without it COF margins are not computed (has_cof is false).
struct DesignDirections {
  std::vector<ContactStable> nominal;
  std::function<std::vector<std::vector<Vec3>>(const std::vector<std::size_t>& set, const Rational& delta)> robust;
  std::function<std::vector<std::vector<Vec3>>(const std::vector<std::size_t>& set, const Rational& delta)> robust_subset;
  std::function<std::vector<std::vector<Vec3>>(const std::vector<std::size_t>& set, const Rational& eps)> cof_robust;
};
FixtureDesign design_fixtures(const Case& c, std::size_t cap, int bits, const DesignDirections& directions);

/// `sets` with their margins, ranked as design_fixtures ranks them: by friction margin
/// (larger first), then COF margin (larger first), then size; ties keep the order given.
/// Over Stable's directions (`stable`: analyze_stable(c)), or over given ones.
std::vector<RankedSet> rank_sets(const Case& c, const std::vector<ContactStable>& stable,
                                 const std::vector<std::vector<std::size_t>>& sets, DesignProperty property, int bits);
std::vector<RankedSet> rank_sets(const Case& c, const DesignDirections& directions,
                                 const std::vector<std::vector<std::size_t>>& sets, DesignProperty property, int bits);

/// The two margins of one set over given directions, as design_fixtures ranks by:
/// the largest delta = mu k / 2^bits for which the property holds with
/// directions.robust(set, delta) (mu itself when it holds there), and the largest
/// eps = cof_square_limit k / 2^bits with directions.cof_robust(set, eps) (0 when the
/// nominal directions alone fail; precondition: cof_robust is set). Each value returned
/// is one where the property was seen to hold.
FrictionMargin friction_margin_over(const Case& c, const DesignDirections& directions, const std::vector<std::size_t>& set,
                                    DesignProperty property, int bits);
CofMargin cof_margin_over(const Case& c, const DesignDirections& directions, const std::vector<std::size_t>& set,
                          DesignProperty property, int bits);

}  // namespace pushcert
