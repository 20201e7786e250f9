#include "geometry/composite_friction_cone.h"

namespace pushcert {

const char* to_string(PureForce p) {
  switch (p) {
    case PureForce::kInterior:
      return "interior";
    case PureForce::kBoundary:
      return "boundary";
    case PureForce::kNone:
      return "none";
  }
  return "unknown";
}

PureForce classify_pure_force(const PolyhedralCone& cone) {
  // The extreme rays generate the cone, and their rank is its dimension.
  return classify_pure_force(cone.rays());
}

PureForce classify_pure_force(const std::vector<Vec3>& generators) {
  bool pos = false, neg = false, zero = false;
  for (const Vec3& g : generators) {
    if (is_zero(g)) continue;
    const int s = sign(g.z);
    pos |= s > 0;
    neg |= s < 0;
    zero |= s == 0;
  }
  // The interior of a 3-dimensional cone is the set of strictly positive combinations
  // of its generators: it meets m = 0 iff generators of both strict signs exist.
  if (pos && neg) return rank(generators) == 3 ? PureForce::kInterior : PureForce::kBoundary;
  return zero ? PureForce::kBoundary : PureForce::kNone;
}

PureForce line_contact_pure_force(const LineContact& c, const Rational& mu) {
  const FrictionEdges e = friction_edges(c.normal, mu);
  return classify_pure_force(
      std::vector<Vec3>{wrench(c.a, e.right), wrench(c.a, e.left), wrench(c.b, e.right), wrench(c.b, e.left)});
}

namespace {

CompositeFrictionCone finish(std::vector<Vec3> generators) {
  CompositeFrictionCone f;
  f.cone = PolyhedralCone::FromGenerators(generators);
  f.generators = std::move(generators);
  f.pure_force = classify_pure_force(f.cone);
  return f;
}

}  // namespace

CompositeFrictionCone composite_friction_cone(const LineContact& c, const Rational& mu) {
  const FrictionEdges e = friction_edges(c.normal, mu);
  return finish({wrench(c.a, e.right), wrench(c.a, e.left), wrench(c.b, e.right),
                 wrench(c.b, e.left)});
}

CompositeFrictionCone composite_friction_cone(const PointContact& c, const Rational& mu) {
  const FrictionEdges e = friction_edges(c.normal, mu);
  return finish({wrench(c.at, e.right), wrench(c.at, e.left)});
}

}  // namespace pushcert
