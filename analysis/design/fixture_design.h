#pragma once
// Fixture design as `pushcert design` reports it (docs/cli.md): the minimum-size
// controllable and STLC sets, each with its friction and COF margins, ranked.

#include <cstddef>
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

}  // namespace pushcert
