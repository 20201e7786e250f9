#define BOOST_TEST_MODULE exact
#include <boost/test/unit_test.hpp>

#include <random>

#include "geometry/exact.h"

using namespace pushcert;

BOOST_AUTO_TEST_CASE(RationalsPrintInLowestTermsWithTheSignOnTheNumerator) {
  BOOST_TEST(to_string(Rational(6, 8)) == "3/4");
  BOOST_TEST(to_string(Rational(-6, 8)) == "-3/4");
  BOOST_TEST(to_string(Rational(3, -4)) == "-3/4");
  BOOST_TEST(to_string(Rational(10, 5)) == "2");
  BOOST_TEST(to_string(Rational(0)) == "0");
}

BOOST_AUTO_TEST_CASE(PrimitiveScalesToCoprimeIntegersKeepingTheRay) {
  const Vec3 v{Rational(1, 2), Rational(-3, 4), Rational(0)};
  const Vec3 p = primitive(v);
  BOOST_TEST(to_string(p.x) == "2");
  BOOST_TEST(to_string(p.y) == "-3");
  BOOST_TEST(to_string(p.z) == "0");
  // A positive multiple has the same primitive form, a negative one does not.
  BOOST_TEST((primitive(Rational(7, 3) * v) == p));
  BOOST_TEST((primitive(Rational(-1) * v) == -p));
}

BOOST_AUTO_TEST_CASE(PrimitiveDoesNotAlterItsArgumentOrSharedCopies) {
  // Gmpq shares representations between copies; primitive must not write through.
  const Vec3 v{Rational(2), Rational(4), Rational(6)};
  const Vec3 copy = v;
  primitive(v);
  BOOST_TEST(to_string(v.x) == "2");
  BOOST_TEST(to_string(copy.y) == "4");
}

BOOST_AUTO_TEST_CASE(PrimitiveOfTheZeroVectorIsRejected) {
  BOOST_CHECK_THROW(primitive(Vec3{}), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(CrossAndDeterminantFollowTheRightHandRule) {
  const Vec3 ex{Rational(1), Rational(0), Rational(0)}, ey{Rational(0), Rational(1), Rational(0)};
  const Vec3 ez{Rational(0), Rational(0), Rational(1)};
  BOOST_TEST((cross(ex, ey) == ez));
  BOOST_TEST(to_string(det(ex, ey, ez)) == "1");
  BOOST_TEST(to_string(cross(Vec2{Rational(1), Rational(0)}, Vec2{Rational(0), Rational(1)})) == "1");
  // perp turns counterclockwise, perp_cw clockwise.
  BOOST_TEST((perp(Vec2{Rational(1), Rational(0)}) == Vec2{Rational(0), Rational(1)}));
  BOOST_TEST((perp_cw(Vec2{Rational(0), Rational(1)}) == Vec2{Rational(1), Rational(0)}));
}

BOOST_AUTO_TEST_CASE(PrimitiveCrossIsThePrimitiveOfTheCross) {
  // Integer vectors below 2^41 take the 128-bit path, larger ones GMP integers, vectors
  // with denominators the rational one; all must give primitive(cross(a, b)), and the
  // zero vector for parallel inputs.
  std::mt19937_64 rng(20261217);
  const Rational two36 = Rational(CGAL::Gmpz("68719476736"));  // 2^36: 9 * 2^36 + 9 < 2^41, 128-bit
  const Rational two60 = Rational(CGAL::Gmpz("1152921504606846976"));  // 2^60: GMP integers
  std::uniform_int_distribution<long> small(-9, 9);
  for (int trial = 0; trial < 600; ++trial) {
    const Rational scale = trial % 3 == 0 ? Rational(1) : trial % 3 == 1 ? two36 : two60;
    auto draw = [&] {
      Vec3 v{Rational(small(rng)) * scale + Rational(small(rng)), Rational(small(rng)) * scale,
             Rational(small(rng)) * scale - Rational(small(rng))};
      if (trial % 5 == 4) v.y = v.y / Rational(7);  // a denominator: the rational path
      return v;
    };
    const Vec3 a = draw();
    const Vec3 b = trial % 7 == 0 ? Rational(-3) * a : draw();  // parallel now and then
    const Vec3 c = cross(a, b);
    const Vec3 expected = is_zero(c) ? c : primitive(c);
    BOOST_TEST((primitive_cross(a, b) == expected));
  }
}
