#define BOOST_TEST_MODULE outward_flattening
#include <boost/test/unit_test.hpp>

// Curves flattened outward: the polygon piece contains the curve (sampled points of
// the true curve lie on the material side of the chain, decided exactly) and deviates
// from it by at most the chord tolerance; B-splines become exact Bezier pieces.

#include <cmath>
#include <random>

#include "geometry/b_spline.h"
#include "geometry/outward_flattening.h"
#include "geometry/polygon.h"

using namespace pushcert;

namespace {

constexpr double kPi = 3.14159265358979323846;

Vec2 P(long x, long y) { return {Rational(x), Rational(y)}; }

// A conic arc piece with exact ends only where they are exact (t multiples of pi/2 with
// u, v exact), else the nearest doubles, as readers make them.
BoundaryPiece arc(const Vec2& c, const Vec2& u, const Vec2& v, double t0, double t1) {
  BoundaryPiece p;
  p.kind = BoundaryPiece::Kind::kConicArc;
  p.source = "test arc";
  p.center = c;
  p.u = u;
  p.v = v;
  p.t_from = t0;
  p.t_to = t1;
  auto at = [&](double t) { return c + Rational(std::cos(t)) * u + Rational(std::sin(t)) * v; };
  p.from = at(t0);
  p.to = at(t1);
  p.exact_ends = false;
  return p;
}

// The fan from the center through the piece's chain: star-shaped from the center, it
// holds the curve exactly when the chain runs outside it (the center on the material
// side) and leaves it out when the chain runs inside (the center on the other side).
std::vector<Vec2> fan(const BoundaryPiece& p, const std::vector<Vec2>& chain) {
  std::vector<Vec2> q{p.from};
  q.insert(q.end(), chain.begin(), chain.end());
  if (!p.closed()) {
    q.push_back(p.to);
    q.push_back(p.center);
  }
  return q;
}

}  // namespace

// A quarter circle of radius 5 about (35, 15) from (40, 15) to (35, 20) (a rounded
// corner, material toward the center): every vertex lies outside the circle, within
// the tolerance, and the first and last vertices lie on the tangents at the ends (the
// lines x = 40 and y = 20), so the straight sides continue along the chain.
BOOST_AUTO_TEST_CASE(AQuarterCircleIsReplacedByATangentChainOutsideIt) {
  BoundaryPiece p = arc(P(35, 15), P(5, 0), P(0, 5), 0, kPi / 2);
  p.from = P(40, 15);
  p.to = P(35, 20);
  p.exact_ends = true;
  const Rational tol(1, 100);
  const std::vector<Vec2> chain = outward_chain(p, true, tol);
  BOOST_REQUIRE(chain.size() >= 2u);
  BOOST_TEST(chain.front().x == Rational(40));
  BOOST_TEST(chain.back().y == Rational(20));
  for (const Vec2& v : chain) {
    const Rational d2 = squared_length(v - p.center);
    BOOST_TEST(d2 > Rational(25));
    BOOST_TEST(d2 <= (Rational(5) + tol) * (Rational(5) + tol));
  }
  // The other side (a concave fillet, material away from the center): every vertex
  // inside the closed disk.
  const std::vector<Vec2> inscribed = outward_chain(p, false, tol);
  for (const Vec2& v : inscribed) BOOST_TEST(squared_length(v - p.center) <= Rational(25));
  // The fan test of the property below tells the two apart: the arc's midpoint, a hair
  // toward the center, is inside the tangent chain's fan and outside the inscribed one's.
  const double m = 5 * (1 - 1e-9) * std::sqrt(0.5);
  const Vec2 mid{Rational(35 + m), Rational(15 + m)};
  BOOST_TEST((locate_in_polygon(fan(p, chain), mid) == Location::kInside));
  BOOST_TEST((locate_in_polygon(fan(p, inscribed), mid) == Location::kOutside));
}

// Seeded: circles and ellipses of random exact centers and axes, random parameter
// ranges and both material sides. Points of the true curve (201 per chain), moved 10^-9 of its size
// into the material, are never outside the fan of the chain (outside chains) or never
// strictly inside it (inside chains); circle chains' vertices are within the chord
// tolerance of the circle.
BOOST_AUTO_TEST_CASE(SampledPointsOfTrueCurvesLieOnTheMaterialSideWithinTheTolerance) {
  std::mt19937_64 rng(20261222);
  std::uniform_int_distribution<int> coord(-50, 50), len(1, 40), pick(0, 3);
  std::uniform_real_distribution<double> angle(0, 2 * kPi), span(0.05, 2 * kPi - 0.05);
  int checked = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const Vec2 c{Rational(coord(rng), 4), Rational(coord(rng), 4)};
    const bool circle = trial % 2 == 0;
    Vec2 u{Rational(len(rng), 2), Rational(len(rng) - 20, 3)}, v = perp(u);
    if (!circle) v = Rational(len(rng), 40) * v;
    if (pick(rng) == 0) v = -v;  // a mirrored conic: it turns the other way
    const bool full = trial % 5 == 0;
    const double t0 = angle(rng), t1 = full ? t0 + 2 * kPi : t0 + span(rng);
    BoundaryPiece p = arc(c, u, v, t0, t1);
    if (full) p.to = p.from = c + u, p.t_from = 0, p.t_to = 2 * kPi;
    const Rational tol = Rational(len(rng), 400);
    const bool center_on_left = sign(cross(u, v)) > 0;
    for (bool material_on_left : {true, false}) {
      const std::vector<Vec2> chain = outward_chain(p, material_on_left, tol);
      const bool outside = center_on_left == material_on_left;
      const std::vector<Vec2> region = fan(p, chain);
      const double size = std::sqrt(to_double(squared_length(u) + squared_length(v)));
      // Samples strictly inside the parameter range: the fan's radial sides through the
      // ends (which these readers-like pieces round to doubles) are no part of the claim.
      for (int k = 0; k <= 200; ++k) {
        const double t = p.t_from + (p.t_to - p.t_from) * (k + 0.5) / 201.0;
        // Toward the center for outside chains (into the fan), away from it otherwise.
        const double shrink = outside ? 1 - 1e-9 : 1 + 1e-9;
        const double x = to_double(c.x) + shrink * (std::cos(t) * to_double(u.x) + std::sin(t) * to_double(v.x));
        const double y = to_double(c.y) + shrink * (std::cos(t) * to_double(u.y) + std::sin(t) * to_double(v.y));
        const Location where = locate_in_polygon(region, Vec2{Rational(x), Rational(y)});
        if (outside)
          BOOST_TEST((where != Location::kOutside), "trial " << trial << " sample " << k);
        else
          BOOST_TEST((where != Location::kInside), "trial " << trial << " sample " << k);
        ++checked;
      }
      if (circle) {
        const double r = std::sqrt(to_double(squared_length(u)));
        for (const Vec2& w : chain)
          BOOST_TEST(std::fabs(std::sqrt(to_double(squared_length(w - c))) - r) <= to_double(tol) * (1 + 1e-9) + 1e-12 * size,
                     "trial " << trial);
      }
    }
  }
  BOOST_TEST(checked == 120 * 2 * 201);
}

// A quadratic Bezier (0,0), (1,1), (2,0) within a loose tolerance is its hull triangle:
// with the material on the left of its direction (above, where it bulges) the chord is
// outward and no vertex is added; with the material below, the control point is.
BOOST_AUTO_TEST_CASE(AFlatBezierIsReplacedByItsHullOnTheOutsideOfTheMaterial) {
  BoundaryPiece b;
  b.kind = BoundaryPiece::Kind::kBezier;
  b.source = "test bezier";
  b.control = {P(0, 0), P(1, 1), P(2, 0)};
  b.weights.assign(3, Rational(1));
  b.from = b.control.front();
  b.to = b.control.back();
  BOOST_TEST(outward_chain(b, true, Rational(10)).empty());
  const std::vector<Vec2> right = outward_chain(b, false, Rational(10));
  BOOST_REQUIRE(right.size() == 1u);
  BOOST_TEST((right[0] == P(1, 1)));
  // A tight tolerance subdivides: vertices within 1/100 of the parabola y = x (2 - x) / 2.
  for (const Vec2& w : outward_chain(b, false, Rational(1, 100))) {
    const Rational on_curve = w.x * (Rational(2) - w.x) / Rational(2);
    BOOST_TEST(w.y >= on_curve);
    BOOST_TEST(w.y - on_curve <= Rational(1, 50));  // vertical gap; the distance is smaller
  }
}

BOOST_AUTO_TEST_CASE(ANonPositiveChordToleranceIsRefusedNamingThePiece) {
  const BoundaryPiece c = circle_piece(P(0, 0), Rational(1), "CIRCLE 2A (line 9)");
  BOOST_CHECK_EXCEPTION(outward_chain(c, true, Rational(0)), std::invalid_argument,
                        [](const std::invalid_argument& e) { return std::string(e.what()).find("CIRCLE 2A") == 0; });
}

// Knots 0 0 0 1 2 2 2 (a clamped quadratic spline of four control points) are two
// Bezier pieces meeting at the curve's point at 1, (P1 + P2) / 2 (knot insertion at a
// knot of multiplicity one, alpha = 1/2 for these uniform inner knots).
BOOST_AUTO_TEST_CASE(AClampedQuadraticSplineIsTwoBezierPiecesSharingAnExactPoint) {
  const std::vector<Vec2> ctrl = {P(0, -5), P(8, -5), P(8, 5), P(0, 5)};
  std::vector<Rational> knots;
  for (int k : {0, 0, 0, 1, 2, 2, 2}) knots.push_back(Rational(k));
  const std::vector<BoundaryPiece> b = bezier_pieces(2, knots, ctrl, {}, "SPLINE");
  BOOST_REQUIRE(b.size() == 2u);
  BOOST_TEST((b[0].from == P(0, -5)));
  BOOST_TEST((b[0].control[1] == P(8, -5)));
  BOOST_TEST((b[0].to == P(8, 0)));
  BOOST_TEST((b[1].from == P(8, 0)));
  BOOST_TEST((b[1].to == P(0, 5)));
}

// An unclamped uniform cubic B-spline over four control points has one piece, which
// starts at (P0 + 4 P1 + P2) / 6 and ends at (P1 + 4 P2 + P3) / 6 (the uniform cubic
// basis at a knot is 1/6, 4/6, 1/6).
BOOST_AUTO_TEST_CASE(AnUnclampedUniformCubicStartsWhereTheBasisSaysSo) {
  const std::vector<Vec2> ctrl = {P(0, 0), P(6, 0), P(6, 6), P(0, 6)};
  std::vector<Rational> knots;
  for (int k = 0; k < 8; ++k) knots.push_back(Rational(k));
  const std::vector<BoundaryPiece> b = bezier_pieces(3, knots, ctrl, {}, "SPLINE");
  BOOST_REQUIRE(b.size() == 1u);
  BOOST_TEST((b[0].from == Vec2{Rational(5), Rational(1)}));
  BOOST_TEST((b[0].to == Vec2{Rational(5), Rational(5)}));
}

BOOST_AUTO_TEST_CASE(SplinesWithTooFewKnotsAreRefusedNamingTheEntity) {
  const std::vector<Vec2> ctrl = {P(0, 0), P(1, 0), P(1, 1)};
  BOOST_CHECK_EXCEPTION(bezier_pieces(2, {Rational(0), Rational(1)}, ctrl, {}, "SPLINE 3F"), std::invalid_argument,
                        [](const std::invalid_argument& e) { return std::string(e.what()).find("SPLINE 3F: 2 knots") == 0; });
}
