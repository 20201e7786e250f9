#pragma once
// Stable and the composite friction cone for every contact of a case.

#include <optional>
#include <vector>

#include "analysis/case.h"
#include "geometry/composite_friction_cone.h"
#include "geometry/stable.h"

namespace pushcert {

/// Results for one contact, in the order of Case::contacts.
struct ContactStable {
  /// Stable's region; only line contacts have one (Stable is defined for line contact).
  std::optional<StableRegion> region;
  /// The contact's composite friction cone (for a line contact, region->composite).
  CompositeFrictionCone composite;
};

/// Runs Stable on every line contact of `c` and builds every contact's composite
/// friction cone. Exact; O(contacts * support vertices).
std::vector<ContactStable> analyze_stable(const Case& c);

}  // namespace pushcert
