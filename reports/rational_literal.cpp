#include "reports/rational_literal.h"

#include <gmp.h>

#include <cctype>

namespace pushcert {

namespace {

bool all_digits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

Rational integer_from_digits(const std::string& digits) {
  mpz_t z;
  mpz_init_set_str(z, digits.c_str(), 10);
  Rational q{CGAL::Gmpz(z)};
  mpz_clear(z);
  return q;
}

Rational power_of_ten(long e) {
  mpz_t z;
  mpz_init(z);
  mpz_ui_pow_ui(z, 10, static_cast<unsigned long>(e));
  Rational q{CGAL::Gmpz(z)};
  mpz_clear(z);
  return q;
}

}  // namespace

std::optional<Rational> parse_rational_literal(const std::string& text, std::string* why) {
  auto fail = [&](const std::string& reason) -> std::optional<Rational> {
    if (why) *why = reason;
    return std::nullopt;
  };
  if (text.empty()) return fail("empty number");
  std::size_t i = 0;
  bool negative = false;
  if (text[i] == '+' || text[i] == '-') {
    negative = text[i] == '-';
    ++i;
  }
  const std::string body = text.substr(i);
  const std::size_t slash = body.find('/');
  Rational value;
  if (slash != std::string::npos) {
    const std::string p = body.substr(0, slash), q = body.substr(slash + 1);
    if (!all_digits(p) || !all_digits(q))
      return fail("'" + text + "' is not a number (a fraction is p/q with integers p and q)");
    const Rational den = integer_from_digits(q);
    if (sign(den) == 0) return fail("'" + text + "' divides by zero");
    value = integer_from_digits(p) / den;
  } else {
    std::size_t e = body.find_first_of("eE");
    const std::string mantissa = body.substr(0, e);
    const std::size_t dot = mantissa.find('.');
    const std::string int_part = mantissa.substr(0, dot);
    const std::string frac_part = dot == std::string::npos ? "" : mantissa.substr(dot + 1);
    if ((int_part.empty() && frac_part.empty()) || (!int_part.empty() && !all_digits(int_part)) ||
        (!frac_part.empty() && !all_digits(frac_part)))
      return fail("'" + text + "' is not a number");
    long exponent = 0;
    if (e != std::string::npos) {
      std::string ex = body.substr(e + 1);
      bool ex_negative = false;
      if (!ex.empty() && (ex[0] == '+' || ex[0] == '-')) {
        ex_negative = ex[0] == '-';
        ex = ex.substr(1);
      }
      if (!all_digits(ex)) return fail("'" + text + "' has a malformed exponent");
      if (ex.size() > 5 || std::stol(ex) > 10000)
        return fail("'" + text + "' has an exponent beyond +-10000");
      exponent = ex_negative ? -std::stol(ex) : std::stol(ex);
    }
    exponent -= static_cast<long>(frac_part.size());
    value = integer_from_digits(int_part + frac_part);
    if (exponent > 0) value = value * power_of_ten(exponent);
    if (exponent < 0) value = value / power_of_ten(-exponent);
  }
  return negative ? -value : value;
}

}  // namespace pushcert
