#define BOOST_TEST_MODULE composite_friction_cone
#include <boost/test/unit_test.hpp>

#include "geometry/composite_friction_cone.h"

using namespace pushcert;

namespace {
Vec2 P(const Rational& x, const Rational& y) { return {x, y}; }
Vec3 W(const Rational& x, const Rational& y, const Rational& z) { return {x, y, z}; }
const Rational kHalf(1, 2);
// A contact on the line y = -1 with the slider above it (normal (0,1)).
LineContact bottom(const Rational& x0, const Rational& x1) {
  return make_line_contact(P(x0, -1), P(x1, -1), P(0, 1));
}
}  // namespace

BOOST_AUTO_TEST_CASE(TheFullBottomEdgeOfTheSquareHasFourGeneratorsAndAnInteriorPureForce) {
  const CompositeFrictionCone f = composite_friction_cone(bottom(-1, 1), kHalf);
  // The normal is perp(b - a) = (0, 2), so the friction edges are (0,2) +- (1,0);
  // moments x*fy - y*fx of (1, 2) and (-1, 2) at (-1,-1) and (1,-1).
  BOOST_TEST(f.generators.size() == 4u);
  BOOST_TEST((f.generators[0] == W(1, 2, -1)));
  BOOST_TEST((f.generators[1] == W(-1, 2, -3)));
  BOOST_TEST((f.generators[2] == W(1, 2, 3)));
  BOOST_TEST((f.generators[3] == W(-1, 2, 1)));
  BOOST_TEST(f.cone.dimension() == 3);
  BOOST_TEST(f.cone.rays().size() == 4u);
  BOOST_TEST(f.cone.halfspaces().size() == 4u);
  BOOST_TEST((f.pure_force == PureForce::kInterior));
  BOOST_TEST(f.cone.contains_in_interior(W(0, 1, 0)));
  // The normal force at the left end point is on the boundary (a facet), not inside.
  BOOST_TEST(f.cone.contains(W(0, 1, -1)));
  BOOST_TEST(!f.cone.contains_in_interior(W(0, 1, -1)));
  BOOST_TEST(!f.cone.contains(W(0, -1, 0)));  // pulling is impossible
}

BOOST_AUTO_TEST_CASE(APureForceOnlyAlongAFrictionEdgeIsOnTheBoundary) {
  // Contact [1/2, 1] at y = -1, mu = 1/2: the only line of force through the COF
  // within the friction cone is the left edge (-1/2, 1) through (1/2, -1).
  const CompositeFrictionCone f = composite_friction_cone(bottom(kHalf, 1), kHalf);
  BOOST_TEST((f.pure_force == PureForce::kBoundary));
  BOOST_TEST(f.cone.contains(W(-kHalf, 1, 0)));
  BOOST_TEST(!f.cone.contains(W(0, 1, 0)));
}

BOOST_AUTO_TEST_CASE(AContactThatCannotPushThroughTheCofHasNoPureForce) {
  const CompositeFrictionCone f = composite_friction_cone(bottom(kHalf, 1), Rational(1, 4));
  BOOST_TEST((f.pure_force == PureForce::kNone));
}

BOOST_AUTO_TEST_CASE(WithoutFrictionTheConeIsPlanarAndItsPureForceOnTheBoundary) {
  const CompositeFrictionCone f = composite_friction_cone(bottom(-1, 1), Rational(0));
  BOOST_TEST(f.cone.dimension() == 2);
  BOOST_TEST((f.pure_force == PureForce::kBoundary));
  BOOST_TEST(f.cone.contains(W(0, 1, 0)));
  BOOST_TEST(!f.cone.contains(W(Rational(1, 100), 1, 0)));
}

BOOST_AUTO_TEST_CASE(APointContactsConeIsItsFrictionConeAndHasNoInterior) {
  const CompositeFrictionCone f = composite_friction_cone(PointContact{P(0, -1), P(0, 1)}, kHalf);
  BOOST_TEST(f.generators.size() == 2u);
  BOOST_TEST(f.cone.dimension() == 2);
  BOOST_TEST((f.pure_force == PureForce::kBoundary));
  const CompositeFrictionCone off = composite_friction_cone(PointContact{P(1, -1), P(0, 1)}, Rational(0));
  BOOST_TEST((off.pure_force == PureForce::kNone));
}

BOOST_AUTO_TEST_CASE(ThePureForceClassFromGeneratorsIsTheConesClass) {
  // line_contact_pure_force classifies from the four generators without building the
  // cone; on a grid of contacts through, beside and at the COF, with mu = 0, small and
  // large, both must agree with the cone's rays.
  int seen[3] = {0, 0, 0};
  for (int x0 = -3; x0 <= 3; ++x0)
    for (int len = 0; len <= 3; ++len)
      for (int y : {-1, 0, 2})
        for (const Rational& mu : {Rational(0), Rational(1, 3), Rational(2)}) {
          const Vec2 a = P(x0, y), b = P(x0 + len, y);
          if (len == 0) continue;
          const LineContact c = make_line_contact(a, b, P(0, 1));
          const PureForce expected = composite_friction_cone(c, mu).pure_force;
          BOOST_TEST((line_contact_pure_force(c, mu) == expected));
          ++seen[static_cast<int>(expected)];
        }
  for (int k = 0; k < 3; ++k) BOOST_TEST(seen[k] > 0);  // every class occurs
}
