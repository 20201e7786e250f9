#define BOOST_TEST_MODULE exact
#include <boost/test/unit_test.hpp>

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
