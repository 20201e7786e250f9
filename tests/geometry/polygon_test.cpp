#define BOOST_TEST_MODULE polygon
#include <boost/test/unit_test.hpp>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "geometry/polygon.h"
#include "tests/support/quadratic_polygon_check.h"

using namespace pushcert;

namespace {
Vec2 P(long x, long y) { return {Rational(x), Rational(y)}; }
Vec2 Q(long x, long dx, long y, long dy) { return {Rational(x) / Rational(dx), Rational(y) / Rational(dy)}; }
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

namespace {

// A random polygon for the comparison with the quadratic reference: its kind decides
// how degenerate it is.
std::vector<Vec2> random_test_polygon(std::mt19937& rng, int kind) {
  std::uniform_int_distribution<int> count(3, 14);
  const int n = count(rng);
  std::vector<Vec2> v;
  if (kind == 0) {
    // Vertices on a tiny grid: repeated vertices, collinear runs, touching and
    // overlapping edges, vertical edges, crossings.
    std::uniform_int_distribution<int> c(0, 4);
    for (int i = 0; i < n; ++i) v.push_back(P(c(rng), c(rng)));
    return v;
  }
  if (kind == 6) {
    // Distinct vertices of a small grid: the same degeneracies without repeats, so
    // that the sweep decides.
    std::vector<Vec2> grid;
    for (int x = 0; x < 5; ++x)
      for (int y = 0; y < 4; ++y) grid.push_back(P(x, y));
    std::shuffle(grid.begin(), grid.end(), rng);
    grid.resize(std::min<std::size_t>(grid.size(), static_cast<std::size_t>(n)));
    return grid;
  }
  // A star-shaped polygon (simple unless angles tie), with rational coordinates.
  std::uniform_real_distribution<double> jitter(0.1, 0.9), radius(2.0, 12.0);
  std::uniform_int_distribution<int> den(1, 3);
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * (i + jitter(rng)) / n, r = radius(rng);
    const long d = den(rng);
    v.push_back(Q(std::lround(d * r * std::cos(t)), d, std::lround(d * r * std::sin(t)), d));
  }
  std::uniform_int_distribution<int> pick(0, n - 1);
  const int i = pick(rng), j = pick(rng);
  switch (kind) {
    case 2:  // a vertex moved onto another vertex
      v[i] = v[j];
      break;
    case 3: {  // a vertex moved onto the midpoint of another edge: touching
      const Vec2 m = Rational(1, 2) * (v[j] + v[(j + 1) % n]);
      v[i] = m;
      break;
    }
    case 4:  // two vertices swapped: usually a crossing
      std::swap(v[i], v[j]);
      break;
    case 5: {  // a vertex moved onto the line of an adjacent edge, beyond it: a fold
      const Vec2& a = v[(i + 1) % n];
      const Vec2& b = v[(i + 2) % n];
      v[i] = b + Rational(1, 2) * (a - b);
      break;
    }
    default:  // 1: left as it is
      break;
  }
  return v;
}

std::vector<Vec2> cgal_hull(const std::vector<Vec2>& points) {
  using K = CGAL::Simple_cartesian<Rational>;
  std::vector<K::Point_2> in, out;
  for (const Vec2& p : points) in.push_back(K::Point_2(p.x, p.y));
  CGAL::convex_hull_2(in.begin(), in.end(), std::back_inserter(out), K());
  std::vector<Vec2> hull;
  for (const K::Point_2& p : out) hull.push_back({p.x(), p.y()});
  if (hull.empty()) return hull;
  auto smallest = std::min_element(hull.begin(), hull.end(), [](const Vec2& a, const Vec2& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  });
  std::rotate(hull.begin(), smallest, hull.end());
  return hull;
}

// A regular-ish convex n-gon on the integer grid (radius 10^6).
std::vector<Vec2> big_polygon(int n) {
  std::vector<Vec2> pts;
  for (int k = 0; k < n; ++k)
    pts.push_back(P(std::lround(1e6 * std::cos(2 * M_PI * k / n)), std::lround(1e6 * std::sin(2 * M_PI * k / n))));
  return convex_hull(pts);
}

}  // namespace

BOOST_AUTO_TEST_CASE(TheSweepAgreesWithTheQuadraticCheckOnRandomPolygons) {
  std::mt19937 rng(20261217);
  int counts[5] = {0, 0, 0, 0, 0};
  for (int trial = 0; trial < 40000; ++trial) {
    const std::vector<Vec2> v = random_test_polygon(rng, trial % 7);
    const PolygonCheck fast = check_simple_polygon(v);
    const PolygonCheck slow = test::quadratic_check_simple_polygon(v);
    ++counts[static_cast<int>(slow.defect)];
    BOOST_TEST_REQUIRE((fast.defect == slow.defect), "trial " << trial << ": " << fast.describe() << " vs "
                                                              << slow.describe());
    if (slow.defect == PolygonDefect::kRepeatedVertex) {
      BOOST_TEST(fast.first == slow.first);
      BOOST_TEST(fast.second == slow.second);
    }
    if (slow.defect == PolygonDefect::kSelfIntersecting) {
      BOOST_TEST(fast.first < fast.second);
      BOOST_TEST(test::reference_edges_meet(v, fast.first, fast.second), "trial " << trial);
    }
    if (slow.defect == PolygonDefect::kNone) {
      BOOST_TEST(fast.orientation == slow.orientation, "trial " << trial);
      // The hull by index: strictly convex, counterclockwise, every vertex on its
      // inner side, and the same points as convex_hull.
      const std::size_t h = fast.hull.size();
      BOOST_TEST_REQUIRE(h >= 3u);
      std::vector<Vec2> points;
      for (std::size_t k = 0; k < h; ++k) {
        const Vec2& a = v[fast.hull[k]];
        const Vec2& b = v[fast.hull[(k + 1) % h]];
        const Vec2& c = v[fast.hull[(k + 2) % h]];
        BOOST_TEST(sign(cross(b - a, c - b)) > 0, "trial " << trial);
        for (const Vec2& p : v) BOOST_TEST(sign(cross(b - a, p - a)) >= 0, "trial " << trial);
        points.push_back(a);
      }
      BOOST_TEST((points == convex_hull(v)), "trial " << trial);
    }
  }
  // Every kind of verdict occurred often (the comparison is not vacuous).
  BOOST_TEST(counts[static_cast<int>(PolygonDefect::kNone)] > 5000);
  BOOST_TEST(counts[static_cast<int>(PolygonDefect::kRepeatedVertex)] > 2000);
  BOOST_TEST(counts[static_cast<int>(PolygonDefect::kCollinear)] > 10);
  BOOST_TEST(counts[static_cast<int>(PolygonDefect::kSelfIntersecting)] > 5000);
  BOOST_TEST_MESSAGE("simple " << counts[0] << ", repeated " << counts[2] << ", collinear " << counts[3]
                               << ", self-intersecting " << counts[4]);
}

BOOST_AUTO_TEST_CASE(DegenerateMeetingsAreReportedWithTheirEdges) {
  // A vertex on the interior of a non-adjacent edge: vertex 3 (2,0) lies on edge 0.
  PolygonCheck c = check_simple_polygon({P(0, 0), P(4, 0), P(4, 4), P(2, 0), P(0, 4)});
  BOOST_TEST((c.defect == PolygonDefect::kSelfIntersecting));
  BOOST_TEST(test::reference_edges_meet({P(0, 0), P(4, 0), P(4, 4), P(2, 0), P(0, 4)}, c.first, c.second));
  // Two collinear non-adjacent edges overlapping along y = 0: edges 0 [(0,0),(4,0)] and
  // 4 [(3,0),(1,0)], the only meeting pair.
  const std::vector<Vec2> overlap = {P(0, 0), P(4, 0), P(4, 2), P(3, 2), P(3, 0), P(1, 0), P(1, 3), P(0, 3)};
  c = check_simple_polygon(overlap);
  BOOST_TEST((c.defect == PolygonDefect::kSelfIntersecting));
  BOOST_TEST(c.first == 0);
  BOOST_TEST(c.second == 4);
  // A fold on a vertical edge: (0,0) -> (0,2) -> (0,1) turns back on edges 0 and 1.
  c = check_simple_polygon({P(1, 0), P(0, 0), P(0, 2), P(0, 1), P(1, 3)});
  BOOST_TEST((c.defect == PolygonDefect::kSelfIntersecting));
  BOOST_TEST(test::reference_edges_meet({P(1, 0), P(0, 0), P(0, 2), P(0, 1), P(1, 3)}, c.first, c.second));
  // Straight angles are allowed: a square with a midpoint on every side.
  BOOST_TEST((check_simple_polygon({P(0, 0), P(1, 0), P(2, 0), P(2, 1), P(2, 2), P(1, 2), P(0, 2), P(0, 1)}).defect ==
              PolygonDefect::kNone));
  // A repeated vertex is named by its first two indices even when a crossing exists.
  c = check_simple_polygon({P(0, 0), P(2, 2), P(2, 0), P(0, 2), P(2, 2)});
  BOOST_TEST((c.defect == PolygonDefect::kRepeatedVertex));
  BOOST_TEST(c.first == 1);
  BOOST_TEST(c.second == 4);
}

BOOST_AUTO_TEST_CASE(OneCrossingInALargePolygonIsTheReportedPair) {
  std::vector<Vec2> v = big_polygon(5000);
  const int n = static_cast<int>(v.size());
  BOOST_TEST(n > 4000);
  BOOST_TEST((check_simple_polygon(v).defect == PolygonDefect::kNone));
  std::vector<Vec2> reversed(v.rbegin(), v.rend());
  BOOST_TEST((check_simple_polygon(reversed).defect == PolygonDefect::kNone));
  // Swapping vertices k and k+1 of a convex polygon makes edges k-1 and k+1 cross
  // (and nothing else).
  const int k = n / 3;
  std::swap(v[k], v[k + 1]);
  const PolygonCheck c = check_simple_polygon(v);
  BOOST_TEST((c.defect == PolygonDefect::kSelfIntersecting));
  BOOST_TEST(c.first == k - 1);
  BOOST_TEST(c.second == k + 1);
}

BOOST_AUTO_TEST_CASE(TheHullIsCgalsHullOnRandomPointSets) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 3000; ++trial) {
    std::uniform_int_distribution<int> count(1, 20), c(-3, 3), den(1, 4);
    std::vector<Vec2> pts;
    const int n = count(rng);
    for (int i = 0; i < n; ++i) pts.push_back(Q(c(rng), den(rng), c(rng), trial % 2 ? 1 : den(rng)));
    const std::vector<Vec2> expected = cgal_hull(pts), got = convex_hull(pts);
    BOOST_TEST_REQUIRE(got.size() == expected.size(), "trial " << trial);
    for (std::size_t i = 0; i < got.size(); ++i) BOOST_TEST((got[i] == expected[i]));
  }
  // All points on one line: the two ends; one point repeated: that point.
  const std::vector<Vec2> line = convex_hull({P(2, 2), P(0, 0), P(1, 1), P(3, 3), P(1, 1)});
  BOOST_TEST(line.size() == 2u);
  BOOST_TEST((line[0] == P(0, 0) && line[1] == P(3, 3)));
  BOOST_TEST(convex_hull({P(5, 1), P(5, 1)}).size() == 1u);
  BOOST_TEST(convex_hull({}).empty());
}

BOOST_AUTO_TEST_CASE(AreaAndCentroidOnACommonDenominatorMatchPlainRationalSums) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<Vec2> v = random_test_polygon(rng, 1);
    Rational a(0), cx(0), cy(0);
    const std::size_t n = v.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2& p = v[i];
      const Vec2& q = v[(i + 1) % n];
      const Rational c = cross(p, q);
      a += c;
      cx += (p.x + q.x) * c;
      cy += (p.y + q.y) * c;
    }
    BOOST_TEST((twice_signed_area(v) == a));
    if (sign(a) == 0) continue;
    const Vec2 centroid = area_centroid(v);
    BOOST_TEST((centroid.x == cx / (Rational(3) * a)));
    BOOST_TEST((centroid.y == cy / (Rational(3) * a)));
  }
  BOOST_CHECK_THROW(area_centroid({P(0, 0), P(1, 1), P(2, 2)}), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(ExtremePointsAreExactEvenBeyondTheDoubles) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 2000; ++trial) {
    std::uniform_int_distribution<int> count(1, 12), c(-4, 4);
    std::vector<Vec2> pts;
    const int n = count(rng);
    for (int i = 0; i < n; ++i) pts.push_back(Q(c(rng), 3, c(rng), 1));
    if (trial % 3 == 0) {
      // Near-ties far below the double resolution, and coordinates beyond its range.
      const Rational tiny = Rational(1) / Rational(CGAL::Gmpz("1" + std::string(400, '0')));
      pts.push_back({pts[0].x + tiny, pts[0].y});
      pts.push_back({Rational(CGAL::Gmpz("1" + std::string(330, '0'))) * (trial % 2 ? 1 : -1), Rational(0)});
    }
    const Vec2 d = Q(c(rng), 1, c(rng), 2);
    const Extremes e = extreme_points(pts, approximate_points(pts), d);
    Rational lo = dot(pts[0], d), hi = lo, far = squared_length(pts[0]);
    for (const Vec2& p : pts) {
      if (dot(p, d) < lo) lo = dot(p, d);
      if (hi < dot(p, d)) hi = dot(p, d);
      if (far < squared_length(p)) far = squared_length(p);
    }
    BOOST_TEST((dot(pts[e.min], d) == lo));
    BOOST_TEST((dot(pts[e.max], d) == hi));
    // On ties (frequent with these small coordinates) the first point attaining each.
    std::size_t first_lo = 0, first_hi = 0;
    while (dot(pts[first_lo], d) != lo) ++first_lo;
    while (dot(pts[first_hi], d) != hi) ++first_hi;
    BOOST_TEST(e.min == first_lo);
    BOOST_TEST(e.max == first_hi);
    BOOST_TEST((squared_length(pts[farthest_point(pts, approximate_points(pts))]) == far));
  }
  BOOST_CHECK_THROW(extreme_points({}, {}, P(1, 0)), std::invalid_argument);
}
