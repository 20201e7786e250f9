#define BOOST_TEST_MODULE exact
#include <boost/test/unit_test.hpp>

#include <gmp.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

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

namespace {

// A random integer of exactly `bits` bits (or 0), with a random sign.
Rational random_integer(std::mt19937_64& rng, int bits) {
  mpz_t z;
  mpz_init(z);
  if (bits > 0) {
    mpz_set_ui(z, 1);
    for (int i = 1; i < bits; ++i) {
      mpz_mul_2exp(z, z, 1);
      if (rng() & 1) mpz_add_ui(z, z, 1);
    }
    if (rng() & 1) mpz_neg(z, z);
  }
  Rational q{CGAL::Gmpz(z)};
  mpz_clear(z);
  return q;
}

// Sizes around every limit of the machine-integer paths (30, 41, 62 and 64 bits) and
// far beyond them.
int random_bits(std::mt19937_64& rng) {
  static const int sizes[] = {0, 1, 2, 7, 29, 30, 31, 40, 41, 42, 60, 61, 62, 63, 64, 65, 100};
  return sizes[rng() % (sizeof sizes / sizeof sizes[0])];
}

Rational random_rational(std::mt19937_64& rng, bool integral) {
  const Rational num = random_integer(rng, random_bits(rng));
  if (integral) return num;
  Rational den = random_integer(rng, std::max(1, random_bits(rng)));
  if (sign(den) < 0) den = -den;
  return num / den;
}

Vec3 random_vec3(std::mt19937_64& rng) {
  const bool integral = rng() % 2 == 0;
  return {random_rational(rng, integral), random_rational(rng, integral), random_rational(rng, integral)};
}

// The plain GMP evaluations that the machine-integer paths must agree with.
Rational plain_dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 plain_cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// The primitive form by its definition: scaled by the lcm of the denominators, then
// divided by the gcd of the numerators.
Vec3 plain_primitive(const Vec3& v) {
  mpz_t l, g;
  mpz_init_set_ui(l, 1);
  mpz_init_set_ui(g, 0);
  for (const Rational* c : {&v.x, &v.y, &v.z}) mpz_lcm(l, l, mpq_denref(c->mpq()));
  Vec3 scaled{v.x * Rational(CGAL::Gmpz(l)), v.y * Rational(CGAL::Gmpz(l)), v.z * Rational(CGAL::Gmpz(l))};
  for (const Rational* c : {&scaled.x, &scaled.y, &scaled.z}) mpz_gcd(g, g, mpq_numref(c->mpq()));
  const Rational d{CGAL::Gmpz(g)};
  mpz_clear(l);
  mpz_clear(g);
  return {scaled.x / d, scaled.y / d, scaled.z / d};
}

bool same_text(const Vec3& a, const Vec3& b) {
  return to_string(a.x) == to_string(b.x) && to_string(a.y) == to_string(b.y) && to_string(a.z) == to_string(b.z);
}

}  // namespace

BOOST_AUTO_TEST_CASE(MachineIntegerPathsAgreeWithGmpAcrossTheirLimits) {
  // Seeded: dot, cross, det and primitive of vectors, dot and cross of planar vectors, and
  // the printed text of rationals, on numbers whose sizes straddle every limit of the
  // 128-bit paths. Equal values and the same canonical text (lowest terms, sign on top).
  std::mt19937_64 rng(20261220);
  for (int trial = 0; trial < 20000; ++trial) {
    const Vec3 a = random_vec3(rng), b = random_vec3(rng), c = random_vec3(rng);
    BOOST_TEST_CONTEXT("trial " << trial) {
      BOOST_TEST(to_string(dot(a, b)) == to_string(plain_dot(a, b)));
      BOOST_TEST(same_text(cross(a, b), plain_cross(a, b)));
      BOOST_TEST(to_string(det(a, b, c)) == to_string(plain_dot(a, plain_cross(b, c))));
      if (!is_zero(a)) BOOST_TEST(same_text(primitive(a), plain_primitive(a)));
      const Vec2 p{a.x, a.y}, q{b.x, b.y};
      BOOST_TEST(to_string(dot(p, q)) == to_string(a.x * b.x + a.y * b.y));
      BOOST_TEST(to_string(cross(p, q)) == to_string(a.x * b.y - a.y * b.x));
      std::unique_ptr<char, void (*)(void*)> text(mpq_get_str(nullptr, 10, a.x.mpq()), free);
      BOOST_TEST(to_string(a.x) == std::string(text.get()));
    }
  }
}

BOOST_AUTO_TEST_CASE(SmallPathsHandleTheirEdgeCases) {
  // Zero results, equal denominators, a product that needs the full 128 bits, and one
  // more bit than fits.
  const Rational big = random_integer(*std::make_unique<std::mt19937_64>(7), 62);
  BOOST_TEST(to_string(dot(Vec2{Rational(1, 3), Rational(1, 3)}, Vec2{Rational(1), Rational(-1)})) == "0");
  BOOST_TEST(to_string(dot(Vec2{Rational(1, 6), Rational(1, 6)}, Vec2{Rational(1), Rational(2)})) == "1/2");
  BOOST_TEST(to_string(cross(Vec2{big, Rational(0)}, Vec2{Rational(0), big})) == to_string(big * big));
  const Vec3 v{Rational(2, 3), Rational(-4, 9), Rational(0)};
  BOOST_TEST(same_text(primitive(v), Vec3{Rational(3), Rational(-2), Rational(0)}));  // 9 v / 2
  const Vec3 w{big, big * Rational(2), Rational(0)};
  BOOST_TEST(same_text(primitive(w), Vec3{Rational(1), Rational(2), Rational(0)}));
}

// Angles are reduced in rationals before they meet doubles: the remainder lies in
// [0, period) and differs from q by a whole number of periods, for every size and sign.
BOOST_AUTO_TEST_CASE(ReductionModuloAPeriodIsExactAtAnySize) {
  const Rational p(360);
  BOOST_TEST(reduced_modulo(Rational(725), p) == Rational(5));
  BOOST_TEST(reduced_modulo(Rational(-30), p) == Rational(330));
  BOOST_TEST(reduced_modulo(Rational(-720), p) == Rational(0));
  BOOST_TEST(reduced_modulo(Rational(1, 3), p) == Rational(1, 3));
  BOOST_TEST(reduced_modulo(Rational(-1, 3), Rational(1, 2)) == Rational(1, 6));
  // 10^400 + 7/2 degrees: beyond every double, and its remainder is still exact.
  mpz_t big;
  mpz_init(big);
  mpz_ui_pow_ui(big, 10, 400);
  mpq_t q;
  mpq_init(q);
  mpq_set_z(q, big);
  const Rational huge = Rational(q) + Rational(7, 2);
  mpq_clear(q);
  mpz_clear(big);
  BOOST_TEST(!std::isfinite(to_double(huge)));
  const Rational r = reduced_modulo(huge, p);
  BOOST_TEST(sign(r) >= 0);
  BOOST_TEST((r < p));
  const Rational turns = (huge - r) / p;
  BOOST_TEST(mpz_cmp_ui(mpq_denref(turns.mpq()), 1) == 0);
  // 10^400 mod 360: a multiple of 8 and of 5 that is 1 mod 9 (10 = 1 mod 9), so 280.
  BOOST_TEST(r == Rational(280) + Rational(7, 2));
}

BOOST_AUTO_TEST_CASE(ADoubleBecomesItsExactRationalAndInfinityIsRefusedByName) {
  BOOST_TEST(rational_of_double(0.375, "x") == Rational(3, 8));
  BOOST_TEST(rational_of_double(-1e-300, "x") < Rational(0));
  BOOST_CHECK_EXCEPTION(rational_of_double(HUGE_VAL, "the arc's center"), std::invalid_argument,
                        [](const std::invalid_argument& e) {
                          return std::string(e.what()) == "the arc's center is out of the range of doubles";
                        });
  BOOST_CHECK_THROW(rational_of_double(std::nan(""), "x"), std::invalid_argument);
}
