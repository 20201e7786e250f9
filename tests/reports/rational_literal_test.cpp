#define BOOST_TEST_MODULE rational_literal
#include <boost/test/unit_test.hpp>

#include "reports/rational_literal.h"

using namespace pushcert;

namespace {
std::string parsed(const std::string& s) {
  std::string why;
  const std::optional<Rational> q = parse_rational_literal(s, &why);
  return q ? to_string(*q) : "error: " + why;
}
}  // namespace

BOOST_AUTO_TEST_CASE(DecimalsAreReadExactlyNotThroughADouble) {
  BOOST_TEST(parsed("0.1") == "1/10");  // 0.1 has no exact double
  BOOST_TEST(parsed("-0.1") == "-1/10");
  BOOST_TEST(parsed("2.50") == "5/2");
  BOOST_TEST(parsed(".5") == "1/2");
  BOOST_TEST(parsed("5.") == "5");
  BOOST_TEST(parsed("1e-3") == "1/1000");
  BOOST_TEST(parsed("1.25E2") == "125");
  BOOST_TEST(parsed("+3") == "3");
  BOOST_TEST(parsed("0.30000000000000000000000000001") == "30000000000000000000000000001/100000000000000000000000000000");
}

BOOST_AUTO_TEST_CASE(FractionsAreReducedToLowestTerms) {
  BOOST_TEST(parsed("1/3") == "1/3");
  BOOST_TEST(parsed("-4/6") == "-2/3");
  BOOST_TEST(parsed("12345678901234567890/5") == "2469135780246913578");
}

BOOST_AUTO_TEST_CASE(NonNumbersAreRejectedWithAReason) {
  for (const char* bad : {"", "NaN", "nan", "inf", "-Infinity", "1/0", "1/-3", "1.2.3", "1e", "e5",
                          "1/2/3", " 1", "1 ", "0x10", "--1", "1e99999"}) {
    BOOST_TEST_CONTEXT("literal '" << bad << "'") {
      BOOST_TEST(parsed(bad).rfind("error: ", 0) == 0u);
    }
  }
  BOOST_TEST(parsed("1/0") == "error: '1/0' divides by zero");
  BOOST_TEST(parsed("NaN") == "error: 'NaN' is not a number");
}

BOOST_AUTO_TEST_CASE(HugeLiteralsAreRefusedAndQuotedShort) {
  BOOST_TEST(parsed(std::string(100, 'x')) == "error: 'xxxxxxxxxxxxxxxxxxxxxxxx...' (100 characters) is not a number");
  BOOST_TEST(parsed("1e4900").rfind("error: ", 0) != 0u);  // 16,278 bits: within the limit
  BOOST_TEST(parsed("1e5000") == "error: '1e5000' is too large: its numerator or denominator has more than 16384 bits");
  BOOST_TEST(parsed("1e-5000") == "error: '1e-5000' is too large: its numerator or denominator has more than 16384 bits");
  BOOST_TEST(parsed(std::string(10001, '1')).find("is longer than 10000 characters") != std::string::npos);
  BOOST_TEST(parsed(std::string(4900, '1')).rfind("error: ", 0) != 0u);
}
