#define BOOST_TEST_MODULE polygon
#include <boost/test/unit_test.hpp>

#include "geometry/polygon.h"

using namespace pushcert;

namespace {
Vec2 P(long x, long y) { return {Rational(x), Rational(y)}; }
const std::vector<Vec2> kSquare = {P(-1, -1), P(1, -1), P(1, 1), P(-1, 1)};
}  // namespace

BOOST_AUTO_TEST_CASE(ASquareIsSimpleInBothOrientations) {
  BOOST_TEST((check_simple_polygon(kSquare).defect == PolygonDefect::kNone));
  std::vector<Vec2> cw(kSquare.rbegin(), kSquare.rend());
  BOOST_TEST((check_simple_polygon(cw).defect == PolygonDefect::kNone));
  BOOST_TEST(to_string(twice_signed_area(kSquare)) == "8");
  BOOST_TEST(to_string(twice_signed_area(cw)) == "-8");
}

BOOST_AUTO_TEST_CASE(DefectsAreNamedWithTheirIndices) {
  BOOST_TEST((check_simple_polygon({P(0, 0), P(1, 0)}).defect == PolygonDefect::kTooFewVertices));
  const PolygonCheck rep = check_simple_polygon({P(0, 0), P(1, 0), P(0, 0), P(0, 1)});
  BOOST_TEST((rep.defect == PolygonDefect::kRepeatedVertex));
  BOOST_TEST(rep.first == 0);
  BOOST_TEST(rep.second == 2);
  BOOST_TEST((check_simple_polygon({P(0, 0), P(1, 1), P(2, 2)}).defect == PolygonDefect::kCollinear));
  // A bow tie: edges 0 (0,0)-(2,2) and 2 (2,0)-(0,2) cross at (1,1).
  const PolygonCheck bow = check_simple_polygon({P(0, 0), P(2, 2), P(2, 0), P(0, 2)});
  BOOST_TEST((bow.defect == PolygonDefect::kSelfIntersecting));
  BOOST_TEST(bow.describe() == "the polygon is self-intersecting: edges 0 and 2 meet");
  // A spike folding back along its own edge.
  BOOST_TEST((check_simple_polygon({P(0, 0), P(2, 0), P(1, 0), P(1, 1)}).defect ==
              PolygonDefect::kSelfIntersecting));
  // A vertex touching a non-adjacent edge.
  BOOST_TEST((check_simple_polygon({P(0, 0), P(4, 0), P(4, 4), P(2, 0), P(0, 4)}).defect ==
              PolygonDefect::kSelfIntersecting));
}

BOOST_AUTO_TEST_CASE(TheAreaCentroidOfAnLShapeIsTheAreaWeightedMean) {
  // L = [0,2]x[0,1] (area 2, centroid (1, 1/2)) plus [0,1]x[1,2] (area 1, centroid
  // (1/2, 3/2)): centroid (5/6, 5/6).
  const std::vector<Vec2> l = {P(0, 0), P(2, 0), P(2, 1), P(1, 1), P(1, 2), P(0, 2)};
  const Vec2 c = area_centroid(l);
  BOOST_TEST(to_string(c.x) == "5/6");
  BOOST_TEST(to_string(c.y) == "5/6");
  std::vector<Vec2> reversed(l.rbegin(), l.rend());
  BOOST_TEST((area_centroid(reversed) == c));
}

BOOST_AUTO_TEST_CASE(TheHullDropsReflexAndCollinearPoints) {
  const std::vector<Vec2> l = {P(0, 0), P(1, 0), P(2, 0), P(2, 1), P(1, 1), P(1, 2), P(0, 2)};
  const std::vector<Vec2> h = convex_hull(l);
  const std::vector<Vec2> expected = {P(0, 0), P(2, 0), P(2, 1), P(1, 2), P(0, 2)};
  BOOST_TEST(h.size() == expected.size());
  for (std::size_t i = 0; i < h.size() && i < expected.size(); ++i) BOOST_TEST((h[i] == expected[i]));
}

BOOST_AUTO_TEST_CASE(LocationIsDecidedExactlyOnTheBoundary) {
  BOOST_TEST((locate_in_polygon(kSquare, P(0, 0)) == Location::kInside));
  BOOST_TEST((locate_in_polygon(kSquare, P(1, 0)) == Location::kBoundary));
  BOOST_TEST((locate_in_polygon(kSquare, Vec2{Rational(1) + Rational(1, 1000000000), Rational(0)}) ==
              Location::kOutside));
  BOOST_TEST((locate_in_convex_hull({P(0, 0), P(2, 0)}, P(1, 0)) == Location::kBoundary));
  BOOST_TEST((locate_in_convex_hull({P(0, 0), P(2, 0)}, P(1, 1)) == Location::kOutside));
  BOOST_TEST((locate_in_convex_hull(kSquare, P(0, 0)) == Location::kInside));
}
