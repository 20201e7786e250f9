#define BOOST_TEST_MODULE triangulation
#include <boost/test/unit_test.hpp>

// Exact ear-clipping triangulation (geometry/triangulation.h): known answers on the
// L-shape, the C-shape and the comb of the bundled cases, and the invariants on seeded
// random simple polygons (star-shaped, and orthogonal "histograms" with many straight
// angles): the triangle areas sum exactly to the polygon area, the area-weighted
// triangle centroids give the polygon's centroid exactly, every triangle is inside the
// polygon, and no two triangles overlap.

#include <algorithm>
#include <iostream>
#include <random>

#include "geometry/polygon.h"
#include "geometry/triangulation.h"
#include "tests/support/random_sliders.h"

using namespace pushcert;

namespace {

Rational q(long n, long d = 1) { return Rational(n) / Rational(d); }
Rational absq(const Rational& r) { return sign(r) < 0 ? -r : r; }
std::vector<Vec2> pts(std::initializer_list<std::pair<long, long>> l) {
  std::vector<Vec2> out;
  for (const auto& p : l) out.push_back({q(p.first), q(p.second)});
  return out;
}

Rational twice_area(const Triangle& t) { return cross(t[1] - t[0], t[2] - t[0]); }
Vec2 centroid(const Triangle& t) { return (Rational(1) / Rational(3)) * (t[0] + t[1] + t[2]); }

// Whether the open segments (a, b) and (c, d) cross at a single interior point.
bool properly_cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d), o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  return o1 * o2 < 0 && o3 * o4 < 0;
}

bool strictly_inside(const Triangle& t, const Vec2& p) {
  return orientation(t[0], t[1], p) > 0 && orientation(t[1], t[2], p) > 0 && orientation(t[2], t[0], p) > 0;
}

// All invariants; returns the number of triangles.
std::size_t check_triangulation(const std::vector<Vec2>& poly) {
  const std::vector<Triangle> tris = triangulate_polygon(poly);
  Rational sum(0);
  Vec2 moment;
  for (const Triangle& t : tris) {
    BOOST_TEST(sign(twice_area(t)) > 0);  // counterclockwise, nondegenerate
    sum += twice_area(t);
    moment = moment + twice_area(t) * centroid(t);
    for (const Vec2& c : t) BOOST_TEST((std::find(poly.begin(), poly.end(), c) != poly.end()));
    // Inside: the centroid strictly inside, the edge midpoints not outside, and no
    // triangle edge crossing a polygon edge.
    BOOST_TEST((locate_in_polygon(poly, centroid(t)) == Location::kInside));
    for (int e = 0; e < 3; ++e) {
      const Vec2 &a = t[e], &b = t[(e + 1) % 3];
      BOOST_TEST((locate_in_polygon(poly, (Rational(1) / Rational(2)) * (a + b)) != Location::kOutside));
      for (std::size_t i = 0; i < poly.size(); ++i)
        BOOST_TEST(!properly_cross(a, b, poly[i], poly[(i + 1) % poly.size()]));
    }
  }
  // Pairwise disjoint interiors.
  for (std::size_t i = 0; i < tris.size(); ++i)
    for (std::size_t j = i + 1; j < tris.size(); ++j) {
      BOOST_TEST(!strictly_inside(tris[i], centroid(tris[j])));
      BOOST_TEST(!strictly_inside(tris[j], centroid(tris[i])));
      for (int e = 0; e < 3; ++e)
        for (int f = 0; f < 3; ++f)
          BOOST_TEST(!properly_cross(tris[i][e], tris[i][(e + 1) % 3], tris[j][f], tris[j][(f + 1) % 3]));
    }
  const Rational area2 = absq(twice_signed_area(poly));
  BOOST_TEST((sum == area2));
  BOOST_TEST(((Rational(1) / sum) * moment == area_centroid(poly)));
  return tris.size();
}

}  // namespace

BOOST_AUTO_TEST_CASE(LShapeKnownAnswers) {
  // [0,2]x[0,1] and [0,1]x[1,2] (cases/l_shape.json): area 3, and centroid
  // (2*(1,1/2) + 1*(1/2,3/2))/3 = (5/6, 5/6) by hand.
  const std::vector<Vec2> L = pts({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  const std::vector<Triangle> tris = triangulate_polygon(L);
  BOOST_TEST(tris.size() == 4u);  // 6 vertices, no straight angle
  Rational sum(0);
  Vec2 moment;
  for (const Triangle& t : tris) {
    sum += twice_area(t) / Rational(2);
    moment = moment + (twice_area(t) / Rational(2)) * centroid(t);
  }
  BOOST_TEST((sum == q(3)));
  BOOST_TEST(((Rational(1) / sum) * moment == Vec2{q(5, 6), q(5, 6)}));
  BOOST_TEST(check_triangulation(L) == 4u);
  // Clockwise input: the same region.
  std::vector<Vec2> cw(L.rbegin(), L.rend());
  BOOST_TEST(check_triangulation(cw) == 4u);
  // The reflex vertex (1,1) first.
  std::vector<Vec2> rotated = L;
  std::rotate(rotated.begin(), rotated.begin() + 3, rotated.end());
  BOOST_TEST(check_triangulation(rotated) == 4u);
}

BOOST_AUTO_TEST_CASE(LibraryShapes) {
  // cases/library/c_shape.json: [0,4]^2 minus [1,4]x[1,3]: area 16 - 6 = 10, centroid
  // (17/10, 2) (its comment). cases/library/comb.json: base [0,12]x[0,2] and three teeth
  // 2 x 4: area 24 + 24 = 48, centroid (6, 5/2).
  const std::vector<Vec2> c = pts({{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {4, 3}, {4, 4}, {0, 4}});
  BOOST_TEST(check_triangulation(c) <= 6u);
  BOOST_TEST((absq(twice_signed_area(c)) == q(20)));
  BOOST_TEST((area_centroid(c) == Vec2{q(17, 10), q(2)}));
  const std::vector<Vec2> comb = pts(
      {{0, 0}, {12, 0}, {12, 6}, {10, 6}, {10, 2}, {7, 2}, {7, 6}, {5, 6}, {5, 2}, {2, 2}, {2, 6}, {0, 6}});
  BOOST_TEST(check_triangulation(comb) <= 10u);  // straight angles arise as ears are cut
  BOOST_TEST((area_centroid(comb) == Vec2{q(6), q(5, 2)}));
  // Straight angles: the square with a midpoint on every edge is two triangles' worth
  // of area in at least 2 triangles.
  const std::vector<Vec2> sq = pts({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}});
  BOOST_TEST(check_triangulation(sq) >= 2u);
  // Not simple: rejected.
  BOOST_CHECK_THROW(triangulate_polygon(pts({{0, 0}, {2, 2}, {2, 0}, {0, 2}})), std::invalid_argument);
  BOOST_CHECK_THROW(triangulate_polygon(pts({{0, 0}, {1, 1}, {2, 2}})), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(SeededRandomSimplePolygons) {
  std::mt19937 rng(20261213);
  // Star-shaped integer polygons, convex or not (the property tests' generator).
  std::size_t star = 0, nonconvex = 0, triangles = 0;
  for (int i = 0; i < 300; ++i) {
    const std::vector<Vec2> poly = test::random_polygon(rng, i % 5 == 0);
    if (convex_hull(poly).size() != poly.size()) ++nonconvex;
    triangles += check_triangulation(poly);
    ++star;
  }
  // Orthogonal histograms: columns of random heights on a base with extra points, so
  // many vertices are straight angles; area and centroid known in closed form.
  std::size_t hist = 0;
  std::uniform_int_distribution<int> height(1, 4), cols(2, 9);
  std::bernoulli_distribution coin(0.4);
  for (int i = 0; i < 200; ++i) {
    const int k = cols(rng);
    std::vector<int> h(static_cast<std::size_t>(k));
    for (int& v : h) v = height(rng);
    std::vector<Vec2> poly;
    for (int x = 0; x < k; ++x)
      if (x == 0 || coin(rng)) poly.push_back({q(x), q(0)});
    poly.push_back({q(k), q(0)});
    for (int x = k - 1; x >= 0; --x) {
      const Vec2 right{q(x + 1), q(h[static_cast<std::size_t>(x)])}, left{q(x), q(h[static_cast<std::size_t>(x)])};
      if (poly.back() != right) poly.push_back(right);
      poly.push_back(left);
    }
    long area = 0;
    Rational mx(0), my(0);
    for (int x = 0; x < k; ++x) {
      const long hx = h[static_cast<std::size_t>(x)];
      area += hx;
      mx += Rational(hx) * (q(x) + q(1, 2));
      my += Rational(hx * hx) / Rational(2);
    }
    BOOST_TEST((absq(twice_signed_area(poly)) == Rational(2 * area)));
    BOOST_TEST((area_centroid(poly) == Vec2{mx / Rational(area), my / Rational(area)}));
    triangles += check_triangulation(poly);
    ++hist;
  }
  std::cout << "triangulation: " << star << " star-shaped polygons (" << nonconvex << " non-convex), " << hist
            << " histograms, " << triangles << " triangles checked\n";
  BOOST_TEST(nonconvex > 100u);
}
