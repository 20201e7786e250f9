#pragma once
// The minimal contact sets of a fixture: the smallest sets of a case's candidate line
// contacts whose Stable pushes make the slider controllable, or STLC.

#include <cstddef>
#include <vector>

#include "analysis/case.h"

namespace pushcert {

/// The inclusion-minimal sets of line contacts that make the slider controllable, and
/// those that make it STLC, smaller sets first, each set increasing (indices into
/// Case::contacts).
struct MinimalSets {
  std::vector<std::vector<std::size_t>> controllable;
  std::vector<std::vector<std::size_t>> stlc;
};

/// The minimal sets of `c`. Both properties only grow when contacts are added, so a set
/// is minimal when it contains no smaller set found before. Exhaustive over the 2^n
/// subsets, decided by the fast exact pipeline
/// (analysis/controllability/verdict_pipeline.h): throws std::invalid_argument for more
/// than `max_line_contacts` line contacts.
MinimalSets minimal_sets(const Case& c, std::size_t max_line_contacts = 12);

}  // namespace pushcert
