#define BOOST_TEST_MODULE positive_span
#include <boost/test/unit_test.hpp>

// PositiveSpan against answers derived by hand, and against the pairwise method
// (every feasible +-(g_i x g_j), O(m^3)) on seeded random sets small and large enough
// to take both of its methods, with small integer coordinates so that degenerate
// configurations (coplanar, opposite, repeated directions) are common.

#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

#include "geometry/polyhedral_cone.h"
#include "geometry/positive_span.h"

using namespace pushcert;

namespace {

Vec3 v(long x, long y, long z) { return {Rational(x), Rational(y), Rational(z)}; }

// -g_t = sum of the terms, every coefficient positive, at most three terms, t not among them.
void check_reversal(const PositiveSpan& s, std::size_t t) {
  const std::vector<ConicTerm> terms = s.reversal(t);
  BOOST_TEST(!terms.empty());
  BOOST_TEST(terms.size() <= 3u);
  for (std::size_t k = 1; k < terms.size(); ++k) BOOST_TEST(terms[k - 1].index < terms[k].index);
  Vec3 sum;
  for (const ConicTerm& term : terms) {
    BOOST_TEST(sign(term.coefficient) > 0);
    BOOST_TEST(term.index != t);
    BOOST_TEST(s.lineality_contains(s.generators()[term.index]));
    sum = sum + term.coefficient * s.generators()[term.index];
  }
  BOOST_TEST((sum == -s.generators()[t]));
}

// The reference: the dual by pairwise crosses for rank 3, its rank for L.
int reference_lineality(const std::vector<Vec3>& g) {
  const int r = rank(g);
  if (r < 3) return -1;  // not compared here
  return 3 - rank(pairwise_feasible_crosses(g));
}

}  // namespace

BOOST_AUTO_TEST_CASE(OctahedronPositivelySpansEverything) {
  const PositiveSpan s({v(1, 0, 0), v(-1, 0, 0), v(0, 1, 0), v(0, -1, 0), v(0, 0, 1), v(0, 0, -1)});
  BOOST_TEST(s.rank() == 3);
  BOOST_TEST(s.lineality_dimension() == 3);
  BOOST_TEST(s.dual().empty());
  BOOST_TEST(s.contains_rotating_plane());
  const std::vector<ConicTerm> r = s.reversal(4);
  BOOST_REQUIRE_EQUAL(r.size(), 1u);  // the opposite generator itself
  BOOST_TEST(r[0].index == 5u);
  BOOST_TEST(r[0].coefficient == Rational(1));
}

BOOST_AUTO_TEST_CASE(OrthantIsPointedWithItsFacetNormals) {
  const PositiveSpan s({v(0, 0, 1), v(1, 0, 0), v(0, 1, 0)});
  BOOST_TEST(s.lineality_dimension() == 0);
  BOOST_REQUIRE_EQUAL(s.dual().size(), 3u);
  BOOST_TEST((s.dual()[0] == v(0, 0, 1)));
  BOOST_TEST((s.dual()[1] == v(0, 1, 0)));
  BOOST_TEST((s.dual()[2] == v(1, 0, 0)));
  BOOST_TEST(!s.contains_rotating_plane());
  BOOST_CHECK_THROW(s.reversal(0), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(HalfSpaceAboveTheTranslationsIsNotARotatingPlane) {
  // Translations positively spanning w = 0, and one rotation: the half-space w >= 0.
  const PositiveSpan s({v(1, 0, 0), v(0, 1, 0), v(-1, -1, 0), v(2, 3, 5)});
  BOOST_TEST(s.lineality_dimension() == 2);
  BOOST_REQUIRE_EQUAL(s.dual().size(), 1u);
  BOOST_TEST((s.dual()[0] == v(0, 0, 1)));
  BOOST_TEST(!s.contains_rotating_plane());
  check_reversal(s, 0);
  BOOST_CHECK_THROW(s.reversal(3), std::invalid_argument);  // (2,3,5) is not in L
}

BOOST_AUTO_TEST_CASE(HalfSpaceBesideARotatingPlane) {
  const PositiveSpan s({v(0, 1, 0), v(0, 0, 1), v(0, -1, -1), v(1, 0, 0)});
  BOOST_TEST(s.lineality_dimension() == 2);
  BOOST_TEST((s.dual().front() == v(1, 0, 0)));
  BOOST_TEST(s.contains_rotating_plane());
  for (std::size_t t = 0; t < 3; ++t) check_reversal(s, t);
}

BOOST_AUTO_TEST_CASE(PlanarSetsByHand) {
  // A triangle positively spanning the plane y = 0.
  const PositiveSpan tri({v(1, 0, 0), v(0, 0, 1), v(-1, 0, -1)});
  BOOST_TEST(tri.rank() == 2);
  BOOST_TEST(tri.lineality_dimension() == 2);
  BOOST_REQUIRE_EQUAL(tri.dual().size(), 2u);
  BOOST_TEST((tri.dual()[0] == v(0, -1, 0)));
  BOOST_TEST((tri.dual()[1] == v(0, 1, 0)));
  BOOST_TEST(tri.contains_rotating_plane());
  for (std::size_t t = 0; t < 3; ++t) check_reversal(tri, t);
  // A closed half-plane of y = 0: the line of e_x, and the in-plane normal e_w.
  const PositiveSpan half({v(1, 0, 0), v(-1, 0, 0), v(0, 0, 1)});
  BOOST_TEST(half.lineality_dimension() == 1);
  BOOST_REQUIRE_EQUAL(half.dual().size(), 3u);
  BOOST_TEST((half.dual()[2] == v(0, 0, 1)));
  BOOST_TEST(!half.contains_rotating_plane());
  // One direction, and nothing.
  const PositiveSpan one({v(0, 0, 2), v(0, 0, 1)});
  BOOST_TEST(one.rank() == 1);
  BOOST_TEST(one.lineality_dimension() == 0);
  const PositiveSpan none({v(0, 0, 0)});
  BOOST_TEST(none.rank() == 0);
  BOOST_TEST(none.lineality_dimension() == 0);
  BOOST_TEST(none.dual().size() == 6u);
}

BOOST_AUTO_TEST_CASE(QuotientReversalOfRotationsAndTranslations) {
  // Pure rotations both ways and three translations spanning w = 0: the positive span
  // is R^3, and -e_x is reached modulo the rotation axis by the other translations.
  const PositiveSpan s({v(0, 0, 1), v(0, 0, -1), v(1, 0, 0), v(0, 1, 0), v(-1, -1, 0)});
  BOOST_TEST(s.lineality_dimension() == 3);
  Rational lambda;
  const std::vector<ConicTerm> terms = s.reversal_modulo(2, 0, &lambda);
  Vec3 sum = lambda * s.generators()[0];
  for (const ConicTerm& t : terms) sum = sum + t.coefficient * s.generators()[t.index];
  BOOST_TEST((sum == -s.generators()[2]));
  BOOST_TEST(sign(lambda) == 0);
  BOOST_CHECK_THROW(s.reversal_modulo(0, 1, &lambda), std::invalid_argument);  // parallel
}

BOOST_AUTO_TEST_CASE(AgreesWithThePairwiseMethodOnRandomSets) {
  std::mt19937_64 rng(20261217);
  std::size_t compared = 0, full = 0, plane = 0, line = 0, pointed = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const int size = 3 + static_cast<int>(rng() % 38);  // both methods: <= 12 and more
    const int spread = 1 + static_cast<int>(rng() % 3);
    // Some trials confine the directions to a half-space or a plane.
    const int shape = static_cast<int>(rng() % 4);
    std::vector<Vec3> g;
    for (int k = 0; k < size; ++k) {
      long x = static_cast<long>(rng() % (2 * spread + 1)) - spread;
      long y = static_cast<long>(rng() % (2 * spread + 1)) - spread;
      long z = static_cast<long>(rng() % (2 * spread + 1)) - spread;
      if (shape == 1 && z < 0) z = -z;       // w >= 0
      if (shape == 2) z = 0;                 // the plane w = 0
      if (shape == 3 && x < 0) x = -x;       // x >= 0
      g.push_back(v(x, y, z));
    }
    const PositiveSpan s(g);
    const int ref = reference_lineality(g);
    if (ref >= 0) {
      BOOST_TEST(s.lineality_dimension() == ref);
      std::vector<Vec3> dual = pairwise_feasible_crosses(g);
      BOOST_TEST((s.dual() == dual));
      ++compared;
    }
    full += s.lineality_dimension() == 3;
    plane += s.lineality_dimension() == 2;
    line += s.lineality_dimension() == 1;
    pointed += s.lineality_dimension() == 0;
    // Every dual vector is feasible; every nonzero generator in L is reversed.
    for (const Vec3& n : s.dual())
      for (const Vec3& x : g) BOOST_TEST(sign(dot(n, x)) >= 0);
    if (s.lineality_dimension() >= 2)
      for (std::size_t t = 0; t < g.size(); ++t)
        if (!is_zero(g[t]) && s.lineality_contains(g[t])) check_reversal(s, t);
    if (s.lineality_dimension() == 3) {
      for (std::size_t t = 1; t < g.size(); ++t) {
        if (is_zero(g[0]) || is_zero(g[t]) || is_zero(cross(g[0], g[t]))) continue;
        Rational lambda;
        const std::vector<ConicTerm> terms = s.reversal_modulo(t, 0, &lambda);
        BOOST_TEST(terms.size() <= 2u);
        Vec3 sum = lambda * g[0];
        for (const ConicTerm& term : terms) {
          BOOST_TEST(sign(term.coefficient) > 0);
          sum = sum + term.coefficient * g[term.index];
        }
        BOOST_TEST((sum == -g[t]));
        break;
      }
    }
  }
  BOOST_TEST_MESSAGE("compared " << compared << " rank-3 sets: L = R^3 " << full << ", plane " << plane << ", line "
                                 << line << ", {0} " << pointed);
  BOOST_TEST(compared > 300u);
  BOOST_TEST(full > 20u);
  BOOST_TEST(plane > 20u);
  BOOST_TEST(pointed > 20u);
}
