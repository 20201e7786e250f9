#pragma once
// Composite friction cones in wrench space (fx, fy, m), moments about the COF
// (the slider-frame origin).

#include <vector>

#include "geometry/contact.h"
#include "geometry/polyhedral_cone.h"

namespace pushcert {

/// Whether a cone of wrenches contains a pure force (nonzero force, zero moment
/// about the COF) in its interior, only on its boundary, or not at all.
enum class PureForce { kInterior, kBoundary, kNone };

/// "interior", "boundary" or "none".
const char* to_string(PureForce p);

/// The set of wrenches a contact can apply (Section 3.1.2, Fig. 9).
struct CompositeFrictionCone {
  /// Generators: for a line contact (right edge at a, left edge at a, right edge at
  /// b, left edge at b); for a point contact (right edge, left edge). Not primitive:
  /// the force part is the friction-cone edge itself.
  std::vector<Vec3> generators;
  PolyhedralCone cone;  ///< exact rays and facets
  PureForce pure_force = PureForce::kNone;
};

/// The composite friction cone of a line contact: the convex hull of its two
/// end-point friction cones (4 generators). mu >= 0.
CompositeFrictionCone composite_friction_cone(const LineContact& contact, const Rational& mu);

/// The friction cone of a point contact (2 generators). mu >= 0.
CompositeFrictionCone composite_friction_cone(const PointContact& contact, const Rational& mu);

/// Classifies the pure forces of a pointed wrench cone. Exact. A cone of dimension
/// below 3 has no interior, so its pure forces (if any) are on its boundary.
PureForce classify_pure_force(const PolyhedralCone& cone);

/// The same classification from any generators of the cone, without its rays: the
/// interior of a cone of dimension 3 meets m = 0 iff generators of both strict signs
/// of m exist, and an extreme ray has m = 0 iff some generator has. Exact.
PureForce classify_pure_force(const std::vector<Vec3>& generators);

/// The pure-force class of a line contact's composite friction cone (what
/// composite_friction_cone(contact, mu).pure_force is), from its four generators.
PureForce line_contact_pure_force(const LineContact& contact, const Rational& mu);

}  // namespace pushcert
