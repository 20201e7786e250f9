#pragma once
// Stable and the composite friction cone for every contact of a case.

#include <cstddef>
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
  /// The contact's composite friction cone: for a line contact region->composite, for
  /// a point contact its friction cone, for a point pusher on an edge the edge's
  /// composite cone; none for the whole boundary (a union of cones, not one cone).
  std::optional<CompositeFrictionCone> composite;
  /// Whether the contact can apply a pure force (its wrench set meets m = 0) in the
  /// interior of its cone, only on its boundary, or not at all. For the whole boundary:
  /// the best class over its edges and vertices.
  PureForce pure_force = PureForce::kNone;
};

/// Runs Stable on every line contact of `c` and builds every contact's composite
/// friction cone. Exact; O(contacts * support vertices).
std::vector<ContactStable> analyze_stable(const Case& c);

/// The same for the contacts listed in `only` (indices into Case::contacts); the
/// other entries are left empty (no region, no composite cone). For the analyses of one
/// contact set of a case with many contacts.
std::vector<ContactStable> analyze_stable(const Case& c, const std::vector<std::size_t>& only);

}  // namespace pushcert
