#pragma once
// The minimal contact sets of a fixture: the smallest sets of a case's candidate line
// contacts whose Stable pushes make the slider controllable, or STLC.

#include <cstddef>
#include <vector>

#include "analysis/case.h"
#include "analysis/controllability/controllability.h"
#include "analysis/stable_analysis.h"

namespace pushcert {

/// The minimum-size sets of line contacts (indices into Case::contacts, each set
/// increasing) that make the slider controllable, and those that make it STLC.
struct MinimalSets {
  /// Minimum-size controllable sets, lexicographic, at most `cap` of them; empty when
  /// no set is controllable (then the set of all line contacts is not controllable).
  std::vector<std::vector<std::size_t>> controllable;
  /// The same for STLC.
  std::vector<std::vector<std::size_t>> stlc;
  std::size_t controllable_size = 0;   ///< their size; 0 when there is none
  std::size_t stlc_size = 0;           ///< their size; 0 when there is none
  std::size_t controllable_count = 0;  ///< how many sets of that size there are (may exceed the cap)
  std::size_t stlc_count = 0;
};

/// The minimum-size controllable and STLC sets of `c`, for any number of line contacts.
/// Both properties only grow when contacts are added, so none exists unless the set
/// of all line contacts has it (decided first, exactly). A controllable set has a
/// controllable subset of at most two contacts (Prop. 2: a rotation and a direction
/// not parallel to it); an STLC set has an STLC subset of at most as many contacts as
/// the directions of its witness (at most five, analysis/controllability/
/// controllability.h). Sizes are searched upwards to that bound, every set of a size
/// decided by the fast exact pipeline (analysis/controllability/verdict_pipeline.h);
/// all sets of the minimum size are counted and the first `cap` (lexicographic) kept.
/// Cost: C(n, k) set verdicts for the sizes k searched, n line contacts.
MinimalSets minimal_sets(const Case& c, std::size_t cap = 20);

/// The same with the Stable results of analyze_stable(c) already at hand (entries for
/// the line contacts suffice).
MinimalSets minimal_sets(const Case& c, const std::vector<ContactStable>& stable, std::size_t cap = 20);

/// The same with the whole set's verdicts, certify_set(c, stable, line contacts), at
/// hand: they decide which searches run and bound the STLC one.
MinimalSets minimal_sets(const Case& c, const SetVerdicts& whole, std::size_t cap = 20);

/// The same with both at hand: the fast pipeline then takes each contact's bands from
/// its region (the same sets).
MinimalSets minimal_sets(const Case& c, const std::vector<ContactStable>& stable, const SetVerdicts& whole,
                         std::size_t cap = 20);

}  // namespace pushcert
