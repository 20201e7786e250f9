#define BOOST_TEST_MODULE root_sign
#include <boost/test/unit_test.hpp>

// The certified double filter in front of the exact sign of root sums
// (filtered_sign_of_root_sum against sign_of_root_sum): whenever the filter decides, it
// agrees with the exact MPFR decision; it abstains on exactly zero sums and on sums
// closer to zero than double precision can resolve; and it does decide ordinary sums
// (negative control: a filter that always abstained would be useless, not wrong).

#include <cmath>
#include <random>
#include <vector>

#include "analysis/adversary/root_sign.h"
#include "geometry/bounded.h"

using namespace pushcert;

namespace {

Rational q(long n, long d = 1) { return Rational(n) / Rational(d); }

int filtered(const std::vector<Rational>& a, const std::vector<Rational>& s) {
  std::vector<Bounded> ba, bs;
  for (const Rational& x : a) ba.push_back(Bounded::From(x));
  for (const Rational& x : s) bs.push_back(Bounded::From(x));
  return filtered_sign_of_root_sum(ba.data(), bs.data(), a.size());
}

}  // namespace

BOOST_AUTO_TEST_CASE(KnownSigns) {
  BOOST_TEST(filtered({q(1), q(-1)}, {q(2), q(3)}) == 1);
  BOOST_TEST(filtered({q(-1), q(1)}, {q(2), q(3)}) == -1);
  BOOST_TEST(filtered({q(3, 7)}, {q(5, 11)}) == 1);
  BOOST_TEST(filtered({q(-3, 7)}, {q(5, 11)}) == -1);
}

BOOST_AUTO_TEST_CASE(AbstainsOnExactlyZeroSums) {
  // 1/sqrt(2) - 2/sqrt(8) = 0, 3/sqrt(5) - 1/sqrt(5/9) = 0, 1/2 - 1/2 = 0 (double sum exactly 0).
  BOOST_TEST(filtered({q(1), q(-2)}, {q(2), q(8)}) == Bounded::kUncertain);
  BOOST_TEST(filtered({q(3), q(-1)}, {q(5), q(5, 9)}) == Bounded::kUncertain);
  BOOST_TEST(filtered({q(1), q(-1)}, {q(4), q(4)}) == Bounded::kUncertain);
  BOOST_TEST(filtered({q(0), q(0)}, {q(4), q(3)}) == Bounded::kUncertain);
  BOOST_TEST(filtered({}, {}) == Bounded::kUncertain);
  // Seeded: a/sqrt(s) - (a k)/sqrt(s k^2) + b/sqrt(r) - b/sqrt(r), all exactly zero.
  std::mt19937 rng(11);
  std::uniform_int_distribution<long> num(-1000000, 1000000), den(1, 10000);
  for (int t = 0; t < 500; ++t) {
    const Rational a = q(num(rng), den(rng)), k = q(den(rng), den(rng)), s = q(den(rng), den(rng));
    const Rational b = q(num(rng), den(rng)), r = q(den(rng), den(rng));
    const std::vector<Rational> as = {a, -a * k, b, -b}, ss = {s, s * k * k, r, r};
    BOOST_TEST(*sign_of_root_sum(as, ss) == 0);
    BOOST_TEST(filtered(as, ss) == Bounded::kUncertain);
  }
}

BOOST_AUTO_TEST_CASE(AgreesWithTheExactSignOnRandomSums) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<long> num(-1000000, 1000000), den(1, 100000), len(1, 6);
  int decided = 0, total = 0;
  for (int t = 0; t < 3000; ++t) {
    std::vector<Rational> a, s;
    for (long i = 0, n = len(rng); i < n; ++i) {
      a.push_back(q(num(rng), den(rng)));
      s.push_back(q(den(rng), den(rng)));
    }
    const int exact = *sign_of_root_sum(a, s);
    const int f = filtered(a, s);
    ++total;
    if (f != Bounded::kUncertain) {
      ++decided;
      BOOST_TEST(f == exact);
    }
  }
  BOOST_TEST_MESSAGE("random sums: filter decided " << decided << " of " << total);
  BOOST_TEST(decided > total * 9 / 10);
}

BOOST_AUTO_TEST_CASE(AgreesWithTheExactSignNearZero) {
  // Sums pushed towards zero: a/sqrt(s) - a (1 + eps)/sqrt(s (1 + delta)^2) for small
  // rational eps and delta (so the exact sum is a(delta - eps)/((1 + delta) sqrt(s)), of
  // either sign or zero), and 1/sqrt(N) - 1/sqrt(N + 1) for large N (positive, tiny).
  std::mt19937 rng(5);
  std::uniform_int_distribution<long> num(-1000000, 1000000), den(1, 100000), tiny(-20, 20), scale(6, 62);  // |eps|, |delta| < 1
  int decided = 0, abstained = 0, checked = 0;
  for (int t = 0; t < 3000; ++t) {
    const Rational a = q(num(rng) | 1, den(rng)), s = q(den(rng), den(rng));
    Rational unit(1);
    for (long e = scale(rng); e > 0; --e) unit = unit / Rational(2);
    const Rational eps = Rational(tiny(rng)) * unit, delta = Rational(tiny(rng)) * unit;
    const Rational one(1);
    const std::vector<Rational> as = {a, -a * (one + eps), q(num(rng), den(rng)) * unit * unit * unit};
    const std::vector<Rational> ss = {s, s * (one + delta) * (one + delta), s};
    const int exact = *sign_of_root_sum(as, ss);
    const int f = filtered(as, ss);
    ++checked;
    if (f == Bounded::kUncertain) {
      ++abstained;
    } else {
      ++decided;
      BOOST_TEST(f == exact);
    }
    if (exact == 0) BOOST_TEST(f == Bounded::kUncertain);
  }
  for (int e = 10; e <= 200; e += 10) {
    Rational big(1);
    for (int i = 0; i < e; ++i) big = big * Rational(2);
    const std::vector<Rational> as = {q(1), q(-1)}, ss = {big, big + Rational(1)};
    const int f = filtered(as, ss);
    ++checked;
    BOOST_TEST(*sign_of_root_sum(as, ss) == 1);
    if (f == Bounded::kUncertain) ++abstained;
    else BOOST_TEST(f == 1);
  }
  BOOST_TEST_MESSAGE("near-zero sums: " << checked << " checked, " << decided << " decided, " << abstained
                                        << " abstained");
  // Both outcomes occur: the bound is neither vacuous nor blind.
  BOOST_TEST(decided > 0);
  BOOST_TEST(abstained > 0);
}

BOOST_AUTO_TEST_CASE(AbstainsWhenARadicandIsNotBoundedAwayFromZero) {
  // s known only as 0 +- 1e-300 (an enclosure of a possibly zero radicand) and a huge magnitude.
  const Bounded tiny_s = Bounded::From(Rational(1e-300)) * Bounded::From(Rational(1e-300));
  const Bounded a[1] = {Bounded::Exact(1.0)};
  const Bounded s1[1] = {tiny_s};
  BOOST_TEST(filtered_sign_of_root_sum(a, s1, 1) == Bounded::kUncertain);
  const Bounded s2[1] = {Bounded::Exact(std::ldexp(1.0, 900))};
  BOOST_TEST(filtered_sign_of_root_sum(a, s2, 1) == Bounded::kUncertain);
}

BOOST_AUTO_TEST_CASE(RootSumSignsAreExact) {
  // 1/sqrt(2) - 1/sqrt(3) > 0; 1/sqrt(3) - 1/sqrt(2) < 0.
  BOOST_TEST(*sign_of_root_sum({q(1), q(-1)}, {q(2), q(3)}) == 1);
  BOOST_TEST(*sign_of_root_sum({q(-1), q(1)}, {q(2), q(3)}) == -1);
  // Exactly zero with nonzero terms: 1/sqrt(2) - 2/sqrt(8) and 3/sqrt(5) - 1/sqrt(5/9).
  BOOST_TEST(*sign_of_root_sum({q(1), q(-2)}, {q(2), q(8)}) == 0);
  BOOST_TEST(*sign_of_root_sum({q(3), q(-1)}, {q(5), q(5, 9)}) == 0);
  // A tiny nonzero value: 1/sqrt(10^12) - 1/sqrt(10^12 + 1) > 0 needs more than doubles.
  const Rational big = Rational(1000000) * Rational(1000000);
  BOOST_TEST(*sign_of_root_sum({q(1), q(-1)}, {big, big + 1}) == 1);
  BOOST_TEST(*sign_of_root_sum({q(1), q(1), q(-1), q(-1)}, {q(2), q(3), q(5), big}) == 1);
  BOOST_CHECK_THROW(sign_of_root_sum({q(1)}, {q(0)}), std::invalid_argument);
}
