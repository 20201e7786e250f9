#define BOOST_TEST_MODULE stable
#include <boost/test/unit_test.hpp>

#include <algorithm>

#include "geometry/random_polygon.h"
#include "geometry/stable.h"

// Known answers for the procedure Stable, each derived by hand in docs/stable.md
// ("Worked examples"), and exact invariances.

using namespace pushcert;

namespace {

Vec2 P(const Rational& x, const Rational& y) { return {x, y}; }
Vec3 V(long x, long y, long z) { return {Rational(x), Rational(y), Rational(z)}; }

std::vector<Vec3> sorted(std::vector<Vec3> v) {
  std::sort(v.begin(), v.end(), lex_less);
  return v;
}

std::vector<Vec3> rays_of(const StableRegion& r) { return sorted(r.cone.rays()); }

const std::vector<Vec2> kSquare = {P(-1, -1), P(1, -1), P(1, 1), P(-1, 1)};

// A line contact given in the case frame on a hull edge of `s`.
LineContact contact_on(const Slider& s, const Vec2& from_case, const Vec2& to_case) {
  const Vec2 p = s.to_slider_frame(from_case), q = s.to_slider_frame(to_case);
  return make_line_contact(p, q, s.hull_edge_containing(p, q).value().normal);
}

}  // namespace

BOOST_AUTO_TEST_CASE(TheSquarePushedOnItsWholeBottomEdgeMatchesTheHandDerivedAnswer) {
  // mu = 1/2: translations along the friction-cone edges (-1,2) and (1,2); the apexes
  // of the step-1 wedges, ccw about (-3,0) and cw about (3,0). Step 2 cuts nothing.
  const Slider s(kSquare, std::nullopt, std::nullopt);
  const StableRegion r = stable(s, contact_on(s, P(-1, -1), P(1, -1)), Rational(1, 2));
  BOOST_TEST((rays_of(r) == sorted({V(-1, 2, 0), V(1, 2, 0), V(0, 3, 1), V(0, 3, -1)})));
  BOOST_TEST((r.composite.pure_force == PureForce::kInterior));
  BOOST_TEST(r.cone.dimension() == 3);
  BOOST_TEST(!r.empty());
  for (const ExtremalDirection& d : r.extremal) {
    if (d.kind == MotionKind::kCounterclockwise) BOOST_TEST((*d.cor == P(-3, 0)));
    if (d.kind == MotionKind::kClockwise) BOOST_TEST((*d.cor == P(3, 0)));
    if (d.kind == MotionKind::kTranslation) BOOST_TEST(!d.cor.has_value());
  }
  // The binding lines are the four friction-band lines.
  std::vector<std::string> labels;
  for (std::size_t i : r.irredundant) labels.push_back(r.constraints[i].label());
  BOOST_TEST((labels == std::vector<std::string>{"friction_right.low", "friction_right.high",
                                                  "friction_left.low", "friction_left.high"}));
}

BOOST_AUTO_TEST_CASE(AContactShorterThanItsEdgeIsCutByBothTipLines) {
  // Contact [-1/4, 1/4] on the square's bottom edge, mu = 1/2. Pure forces through the
  // contact run along (+-1/4, 1), so translations (-1,4) and (1,4). The ccw part is the
  // wedge of a's bisector (-x/4 - y >= 17/32) and b's tip line (x/4 - y <= -2), apex
  // (-81/16, 47/64); the cw part mirrors it: apex (81/16, 47/64).
  const Slider s(kSquare, std::nullopt, std::nullopt);
  const StableRegion r =
      stable(s, contact_on(s, P(Rational(-1, 4), -1), P(Rational(1, 4), -1)), Rational(1, 2));
  BOOST_TEST((rays_of(r) == sorted({V(-1, 4, 0), V(1, 4, 0), V(47, 324, 64), V(-47, 324, -64)})));
  for (const ExtremalDirection& d : r.extremal) {
    if (d.kind == MotionKind::kCounterclockwise) BOOST_TEST((*d.cor == P(Rational(-81, 16), Rational(47, 64))));
    if (d.kind == MotionKind::kClockwise) BOOST_TEST((*d.cor == P(Rational(81, 16), Rational(47, 64))));
  }
  std::vector<std::string> labels;
  for (std::size_t i : r.irredundant) labels.push_back(r.constraints[i].label());
  BOOST_TEST((labels == std::vector<std::string>{"endpoint_a.tip_line", "endpoint_a.bisector",
                                                  "endpoint_b.tip_line", "endpoint_b.bisector"}));
}

BOOST_AUTO_TEST_CASE(AnOffCentreCofMakesTheRegionAsymmetric) {
  // Rectangle [0,4]x[0,2], COF (1,1), mu = 1, whole bottom edge. Slider frame: a =
  // (-1,-1), b = (3,-1), r^2 = 10. ccw: x+y <= -2, y >= x+2 and b's tip line
  // y >= 3x+10 give centers (-3,1) and (-4,-2); cw: a's tip line x+y >= 10 and
  // y <= x-4 give (7,3); translations (1,1) and (-1,1).
  const Slider s({P(0, 0), P(4, 0), P(4, 2), P(0, 2)}, P(1, 1), std::nullopt);
  const StableRegion r = stable(s, contact_on(s, P(0, 0), P(4, 0)), Rational(1));
  BOOST_TEST(to_string(r.r2) == "10");
  BOOST_TEST((rays_of(r) ==
              sorted({V(1, 1, 0), V(-1, 1, 0), V(1, 3, 1), V(-2, 4, 1), V(-3, 7, -1)})));
}

BOOST_AUTO_TEST_CASE(ATriangleGivesAnUnboundedCwRegionWithTwoVertices) {
  // Triangle (0,0),(6,0),(0,3), centroid (2,1); bottom edge; mu = 1/2. Slider frame:
  // a = (-2,-1), b = (4,-1), r^2 = 17. ccw: the step-1 wedge, apex (-5,1/2). cw: the
  // step-1 wedge (apex (4,-1)) cut by a's tip line 2x + y >= 17 at (32/3,-13/3) and
  // (8,1). Translations along the friction edges (1,2), (-1,2).
  const Slider s({P(0, 0), P(6, 0), P(0, 3)}, std::nullopt, std::nullopt);
  BOOST_TEST((s.cof_case() == P(2, 1)));
  const StableRegion r = stable(s, contact_on(s, P(0, 0), P(6, 0)), Rational(1, 2));
  BOOST_TEST((rays_of(r) ==
              sorted({V(1, 2, 0), V(-1, 2, 0), V(1, 10, 2), V(13, 32, -3), V(-1, 8, -1)})));
}

BOOST_AUTO_TEST_CASE(WithoutFrictionOnlyTheNormalTranslationRemains) {
  // mu = 0: the two friction bands coincide and exclude every rotation center (the
  // slider has extent along the normal); the pure normal force through the COF lies
  // in the planar F, so Stable finds the single translation (0,1).
  const Slider s(kSquare, std::nullopt, std::nullopt);
  const StableRegion r = stable(s, contact_on(s, P(-1, -1), P(1, -1)), Rational(0));
  BOOST_TEST((rays_of(r) == sorted({V(0, 1, 0)})));
  BOOST_TEST(r.cone.dimension() == 1);
  BOOST_TEST((r.composite.pure_force == PureForce::kBoundary));
}

BOOST_AUTO_TEST_CASE(WithoutFrictionAContactBesideTheCofGivesNothing) {
  const Slider s(kSquare, std::nullopt, std::nullopt);
  const StableRegion r = stable(s, contact_on(s, P(Rational(1, 2), -1), P(1, -1)), Rational(0));
  BOOST_TEST(r.empty());
  BOOST_TEST((r.composite.pure_force == PureForce::kNone));
}

BOOST_AUTO_TEST_CASE(ASinglePureForceOnTheBoundaryGivesASingleTranslation) {
  // Contact [1/2, 1], mu = 1/2: F's only pure force is (-1/2, 1), along its left edge.
  const Slider s(kSquare, std::nullopt, std::nullopt);
  const StableRegion r = stable(s, contact_on(s, P(Rational(1, 2), -1), P(1, -1)), Rational(1, 2));
  BOOST_TEST((r.composite.pure_force == PureForce::kBoundary));
  BOOST_TEST((rays_of(r) == sorted({V(-1, 2, 0)})));
}

BOOST_AUTO_TEST_CASE(NoPureForceGivesAnEmptyRegion) {
  // Prop. 6: contact [1/2, 1] with mu = 1/4 cannot push through the COF.
  const Slider s(kSquare, std::nullopt, std::nullopt);
  const StableRegion r = stable(s, contact_on(s, P(Rational(1, 2), -1), P(1, -1)), Rational(1, 4));
  BOOST_TEST((r.composite.pure_force == PureForce::kNone));
  BOOST_TEST(r.empty());
  BOOST_TEST(r.extremal.empty());
}

BOOST_AUTO_TEST_CASE(TheSupportRegionNotTheSliderSetsTheBandsAndR) {
  // Legs at (+-1/2, +-1/2) under the square: r^2 = 1/2 and the friction bands narrow
  // to the legs, so the apexes move in to (-3/2, 0) and (3/2, 0):
  // x/2 + y <= min(x/2 + y over legs) = -3/4 and -x/2 + y >= 3/4.
  SupportRegion legs{SupportRegion::Kind::kPoints,
                     {P(Rational(-1, 2), Rational(-1, 2)), P(Rational(1, 2), Rational(-1, 2)),
                      P(Rational(1, 2), Rational(1, 2)), P(Rational(-1, 2), Rational(1, 2))}};
  const Slider s(kSquare, std::nullopt, legs);
  BOOST_TEST(to_string(s.r2()) == "1/2");
  const StableRegion r = stable(s, contact_on(s, P(-1, -1), P(1, -1)), Rational(1, 2));
  BOOST_TEST((rays_of(r) == sorted({V(-1, 2, 0), V(1, 2, 0), V(0, 3, 2), V(0, 3, -2)})));
}

BOOST_AUTO_TEST_CASE(ASmallSupportRegionCanPutRotationCentersInsideTheorem4sStrip) {
  // Support: the square [-1/10, 1/10]^2 under the 2x2 square, mu = 1. Step 1's ccw
  // wedge is x + y <= -1/5, y >= x + 1/5 (apex (-1/5, 0)); a's bisector x + y <= -1
  // replaces its first side (b's tip line x - y <= -1/50 is weaker than the second),
  // leaving the ccw center (-3/5, -2/5): inside the strip -1 <= x <= 1 of the slider.
  // The region is still computed (Stable uses the support), but it is flagged.
  const Rational t(1, 10);
  SupportRegion small{SupportRegion::Kind::kPolygon, {P(-t, -t), P(t, -t), P(t, t), P(-t, t)}};
  const Slider s(kSquare, std::nullopt, small);
  const StableRegion r = stable(s, contact_on(s, P(-1, -1), P(1, -1)), Rational(1));
  BOOST_TEST(!r.outside_theorem4_strip);
  bool found = false;
  for (const ExtremalDirection& d : r.extremal)
    found |= d.cor && *d.cor == P(Rational(-3, 5), Rational(-2, 5));
  BOOST_TEST(found);
  const Slider full(kSquare, std::nullopt, std::nullopt);
  BOOST_TEST(stable(full, contact_on(full, P(-1, -1), P(1, -1)), Rational(1)).outside_theorem4_strip);
}

BOOST_AUTO_TEST_CASE(RotatingAndTranslatingTheCaseRotatesTheRegionExactly) {
  // R = [[3/5, -4/5], [4/5, 3/5]] (the 3-4-5 triple) and a shift by (7/3, -2): in the
  // slider frame only R acts, v' = (R (vx, vy), w).
  const Rational c(3, 5), sn(4, 5);
  const Vec2 shift = P(Rational(7, 3), -2);
  auto move = [&](const Vec2& p) { return P(c * p.x - sn * p.y, sn * p.x + c * p.y) + shift; };
  const std::vector<Vec2> tri = {P(0, 0), P(6, 0), P(Rational(1, 2), 3), P(-1, 2)};
  std::vector<Vec2> moved;
  for (const Vec2& p : tri) moved.push_back(move(p));
  const Slider s0(tri, std::nullopt, std::nullopt), s1(moved, std::nullopt, std::nullopt);
  for (const Rational& mu : {Rational(1, 3), Rational(1), Rational(0)}) {
    const StableRegion r0 = stable(s0, contact_on(s0, P(1, 0), P(5, 0)), mu);
    const StableRegion r1 = stable(s1, contact_on(s1, move(P(1, 0)), move(P(5, 0))), mu);
    std::vector<Vec3> expected;
    for (const Vec3& v : r0.cone.rays())
      expected.push_back(primitive(Vec3{c * v.x - sn * v.y, sn * v.x + c * v.y, v.z}));
    BOOST_TEST((rays_of(r1) == sorted(expected)));
    BOOST_TEST(!r0.cone.rays().empty());
  }
}

BOOST_AUTO_TEST_CASE(MirroringTheCaseSwapsTheSensesOfRotation) {
  // x -> -x maps v = (vx, vy, w) to (-vx, vy, -w) and swaps the end points a and b.
  const std::vector<Vec2> poly = {P(0, 0), P(6, 0), P(Rational(1, 2), 3), P(-1, 2)};
  std::vector<Vec2> mirrored;
  for (const Vec2& p : poly) mirrored.push_back(P(-p.x, p.y));
  const Slider s0(poly, std::nullopt, std::nullopt), s1(mirrored, std::nullopt, std::nullopt);
  const StableRegion r0 = stable(s0, contact_on(s0, P(1, 0), P(5, 0)), Rational(2, 3));
  const StableRegion r1 = stable(s1, contact_on(s1, P(-1, 0), P(-5, 0)), Rational(2, 3));
  std::vector<Vec3> expected;
  for (const Vec3& v : r0.cone.rays()) expected.push_back(Vec3{-v.x, v.y, -v.z});
  BOOST_TEST((rays_of(r1) == sorted(expected)));
}

BOOST_AUTO_TEST_CASE(NegativeFrictionIsRejected) {
  const Slider s(kSquare, std::nullopt, std::nullopt);
  BOOST_CHECK_THROW(stable(s, contact_on(s, P(-1, -1), P(1, -1)), Rational(-1, 2)), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(AValidatedSliderIsTheCheckedOne) {
  // A reader that has validated the polygon and the COF builds the slider without the
  // checks; everything the slider derives must be what the checked constructor derives.
  SeededRandom rng(20261217);
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Vec2> v = random_convex_polygon(rng, 3 + trial % 20, 1000);
    if (trial % 2) std::reverse(v.begin(), v.end());  // both orientations
    const Slider checked(v, std::nullopt, std::nullopt);
    const Slider trusted(Slider::Validated{}, check_simple_polygon(v), v, checked.cof_case(), std::nullopt);
    BOOST_TEST((trusted.vertices() == checked.vertices()));
    BOOST_TEST(trusted.counterclockwise() == checked.counterclockwise());
    BOOST_TEST((trusted.hull_indices() == checked.hull_indices()));
    std::vector<Vec2> hull_points;
    for (std::size_t k = 0; k < trusted.hull_indices().size(); ++k) hull_points.push_back(trusted.hull_vertex(k));
    BOOST_TEST((hull_points == convex_hull(trusted.vertices())));
    BOOST_TEST((trusted.support().vertices == checked.support().vertices));
    BOOST_TEST((trusted.r2() == checked.r2()));
    BOOST_TEST(trusted.vertices_approx().size() == v.size());
  }
  // A check that found a defect is not a validation.
  const std::vector<Vec2> bow = {P(0, 0), P(2, 2), P(2, 0), P(0, 2)};
  BOOST_CHECK_THROW(Slider(Slider::Validated{}, check_simple_polygon(bow), bow, P(1, 1), std::nullopt),
                    std::invalid_argument);
}
