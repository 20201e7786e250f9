#define BOOST_TEST_MODULE random_polygon
#include <boost/test/unit_test.hpp>

// The seeded generator and the random polygons of part libraries: known values of
// SplitMix64, and seeded properties of the constructions checked with the exact
// predicates of geometry/polygon.h.

#include <gmp.h>

#include <algorithm>
#include <set>

#include "geometry/polygon.h"
#include "geometry/random_polygon.h"
#include "geometry/seeded_random.h"

using namespace pushcert;

namespace {

bool strictly_convex_ccw(const std::vector<Vec2>& p) {
  const std::size_t n = p.size();
  for (std::size_t k = 0; k < n; ++k)
    if (sign(cross(p[(k + 1) % n] - p[k], p[(k + 2) % n] - p[(k + 1) % n])) <= 0) return false;
  return check_simple_polygon(p).defect == PolygonDefect::kNone;
}

bool same_cycle(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t s = 0; s < a.size(); ++s) {
    bool all = true;
    for (std::size_t k = 0; k < a.size() && all; ++k) all = a[(s + k) % a.size()] == b[k];
    if (all) return true;
  }
  return false;
}

}  // namespace

BOOST_AUTO_TEST_CASE(SplitMix64GivesTheReferenceSequence) {
  // The reference implementation's first outputs from state 0, recomputed by hand with
  // Python's integers.
  SeededRandom r(0);
  BOOST_TEST(r.next() == 0xE220A8397B1DCDAFull);
  BOOST_TEST(r.next() == 0x6E789E6AA1B965F4ull);
  BOOST_TEST(r.next() == 0x06C45D188009454Full);
  SeededRandom s(1234567);
  BOOST_TEST(s.next() == 0x599ED017FB08FC85ull);
  BOOST_TEST(s.next() == 0x2C73F08458540FA5ull);
}

BOOST_AUTO_TEST_CASE(BoundedDrawsStayInRangeAndReachEveryValue) {
  SeededRandom r(7);
  std::set<long long> seen;
  for (int k = 0; k < 2000; ++k) {
    const long long v = r.between(-3, 5);
    BOOST_TEST((v >= -3 && v <= 5));
    seen.insert(v);
  }
  BOOST_TEST(seen.size() == 9u);
  int yes = 0;
  for (int k = 0; k < 10000; ++k) yes += r.percent(30);
  BOOST_TEST((yes > 2700 && yes < 3300), yes);  // 30% within about 6 standard deviations
  BOOST_TEST(derived_seed(1, 0) != derived_seed(1, 1));
  BOOST_TEST(derived_seed(1, 0) != derived_seed(2, 0));
  BOOST_TEST(derived_seed(5, 9) == derived_seed(5, 9));
}

BOOST_AUTO_TEST_CASE(ConvexPolygonsHaveExactlyTheAskedVertexCount) {
  SeededRandom r(11);
  for (int n : {3, 4, 5, 8, 13, 32, 64, 80}) {
    for (int rep = 0; rep < 6; ++rep) {
      const long long range = 1000 + 700 * rep;
      const std::vector<Vec2> p = random_convex_polygon(r, n, range);
      BOOST_TEST_CONTEXT("n " << n << " rep " << rep) {
        BOOST_TEST(p.size() == static_cast<std::size_t>(n));
        BOOST_TEST(strictly_convex_ccw(p));
        BOOST_TEST(convex_hull(p).size() == static_cast<std::size_t>(n));  // no vertex on a hull edge
        for (const Vec2& v : p) BOOST_TEST((Rational(-range) <= v.x && v.x <= Rational(range) &&
                                            Rational(-range) <= v.y && v.y <= Rational(range)));
      }
    }
  }
  SeededRandom a(99), b(99);
  BOOST_TEST(same_cycle(random_convex_polygon(a, 20, 3000), random_convex_polygon(b, 20, 3000)));
  BOOST_CHECK_THROW(random_convex_polygon(a, 2, 3000), std::invalid_argument);
  BOOST_CHECK_THROW(random_convex_polygon(a, 40, 50), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(NotchesKeepThePolygonSimpleAndItsHull) {
  SeededRandom r(5);
  std::size_t notched_total = 0, two_vertex = 0;
  for (int rep = 0; rep < 200; ++rep) {
    const int n = static_cast<int>(r.between(4, 64));
    const std::vector<Vec2> convex = random_convex_polygon(r, n, r.between(1000, 5000));
    const NotchedPolygon np = cut_notches(r, convex, rep % 4 == 0 ? 100 : 33);
    BOOST_TEST_CONTEXT("rep " << rep << " n " << n) {
      BOOST_TEST((check_simple_polygon(np.vertices).defect == PolygonDefect::kNone));
      BOOST_TEST(sign(twice_signed_area(np.vertices)) > 0);  // still counterclockwise
      BOOST_TEST(same_cycle(convex_hull(np.vertices), convex_hull(convex)));
      BOOST_TEST(np.notches >= 1u);
      std::size_t count = 0;
      for (std::size_t k = 0; k < convex.size(); ++k) {
        BOOST_TEST((np.vertices[np.hull_vertex[k]] == convex[k]));
        const std::size_t next = k + 1 < convex.size() ? np.hull_vertex[k + 1] : np.vertices.size();
        const std::size_t inserted = next - np.hull_vertex[k] - 1;
        // A notched edge has one or two vertices inside; the others none.
        if (np.notched[k])
          BOOST_TEST((inserted == 1u || inserted == 2u));
        else
          BOOST_TEST(inserted == 0u);
        count += np.notched[k];
        two_vertex += inserted == 2;
      }
      BOOST_TEST(count == np.notches);
      notched_total += count;
    }
  }
  BOOST_TEST(notched_total > 200u);
  BOOST_TEST(two_vertex > 0u);  // both notch shapes occur
  // Negative controls: a triangle and a clockwise polygon are refused.
  BOOST_CHECK_THROW(cut_notches(r, {{Rational(0), Rational(0)}, {Rational(4), Rational(0)}, {Rational(0), Rational(4)}}, 50),
                    std::invalid_argument);
  std::vector<Vec2> cw = random_convex_polygon(r, 8, 2000);
  std::reverse(cw.begin(), cw.end());
  BOOST_CHECK_THROW(cut_notches(r, cw, 50), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(InteriorPointsAreStrictlyInsideTheHull) {
  SeededRandom r(3);
  for (int rep = 0; rep < 300; ++rep) {
    const std::vector<Vec2> convex = random_convex_polygon(r, static_cast<int>(r.between(3, 40)), 1500);
    const Vec2 p = random_interior_point(r, convex);
    BOOST_TEST((locate_in_convex_hull(convex, p) == Location::kInside));
    // Weights in twentieths: 20 p has integer coordinates.
    const Vec2 scaled = Rational(20) * p;
    BOOST_TEST((mpz_cmp_ui(mpq_denref(scaled.x.mpq()), 1) == 0 && mpz_cmp_ui(mpq_denref(scaled.y.mpq()), 1) == 0));
  }
}
