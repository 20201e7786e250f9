#define BOOST_TEST_MODULE check_case
#include <boost/test/unit_test.hpp>

#include <random>
#include <string>

#include "app/check/case.h"

// The checker's number literals: the machine-integer path against the general parser.

namespace {

std::string digits(std::mt19937& rng, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += static_cast<char>('0' + rng() % 10);
  return s;
}

}  // namespace

BOOST_AUTO_TEST_CASE(SmallLiteralsHaveTheirKnownValues) {
  check::Q q;
  BOOST_TEST_REQUIRE(check::parse_small_rational("-12.50", &q));
  BOOST_TEST(q == check::Q(-25, 2));
  BOOST_TEST_REQUIRE(check::parse_small_rational("6/4", &q));
  BOOST_TEST(q == check::Q(3, 2));
  BOOST_TEST_REQUIRE(check::parse_small_rational("+0007", &q));
  BOOST_TEST(q == check::Q(7));
  BOOST_TEST_REQUIRE(check::parse_small_rational("-0", &q));
  BOOST_TEST(q == check::Q(0));
  BOOST_TEST_REQUIRE(check::parse_small_rational("9999999999999999999", &q));  // 19 digits
  BOOST_TEST(q.get_str() == "9999999999999999999");
  // Left to the general parser: too long, exponents, missing digits, bad characters.
  for (const char* text : {"99999999999999999999", "1e3", "1.", ".5", "", "+", "1/0", "1/", "/2", "--1", "1.2.3",
                           "1/2.5", " 1", "0x10", "1234567890.1234567890"})
    BOOST_TEST(!check::parse_small_rational(text, &q), text);
}

// Random literals of every form around the 19-digit limits, valid and not: whenever
// the fast path accepts one, the general parser accepts it with the same value; and
// the fast path accepts most of the short valid ones (else this compares nothing).
BOOST_AUTO_TEST_CASE(TheFastPathAgreesWithTheGeneralParser) {
  std::mt19937 rng(19);
  int fast = 0, short_valid = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const int form = static_cast<int>(rng() % 5);
    std::string text = rng() % 3 == 0 ? "-" : (rng() % 5 == 0 ? "+" : "");
    const int a = static_cast<int>(rng() % 23), b = static_cast<int>(rng() % 23);
    if (form == 0) text += digits(rng, a);
    if (form == 1) text += digits(rng, a) + "/" + digits(rng, b);
    if (form == 2) text += digits(rng, a) + "." + digits(rng, b);
    if (form == 3) text += digits(rng, a) + "e" + digits(rng, 1 + b % 3);
    if (form == 4) text += digits(rng, a) + (rng() % 2 ? "x" : "/") + digits(rng, b) + (rng() % 2 ? "." : "");
    check::Q small, general;
    const bool by_small = check::parse_small_rational(text, &small);
    const bool by_general = check::parse_rational(text, &general);
    if (by_small) {
      ++fast;
      BOOST_TEST_REQUIRE(by_general, text);
      BOOST_TEST_REQUIRE(small == general, text);
      BOOST_TEST_REQUIRE(small.get_den() > 0, text);
    }
    if (by_general && text.size() <= 12 && form <= 2 && a >= 1 && (form == 0 || b >= 1)) {
      ++short_valid;
      BOOST_TEST(by_small, text);
    }
  }
  BOOST_TEST(fast > 5000);
  BOOST_TEST(short_valid > 1000);
}
