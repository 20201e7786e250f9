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

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// The common literals, "-12.34", "7", "3/8", with at most 18 digits in each integer
// read: straight into machine integers and one canonicalised mpq, without the string
// copies and big-integer steps of the general reader. Anything else (exponents, long
// digit strings, malformed text) is left to the general reader (nullopt).
std::optional<Rational> parse_short_literal(const std::string& text) {
  const char* c = text.data();
  const char* const end = c + text.size();
  bool negative = false;
  if (c < end && (*c == '+' || *c == '-')) negative = *c++ == '-';
  unsigned long long whole = 0;
  int digits = 0;
  while (c < end && is_digit(*c)) {
    whole = whole * 10 + static_cast<unsigned long long>(*c++ - '0');
    if (++digits > 18) return std::nullopt;
  }
  Rational q;
  if (c < end && *c == '/') {
    if (digits == 0) return std::nullopt;
    ++c;
    unsigned long long den = 0;
    int den_digits = 0;
    while (c < end && is_digit(*c)) {
      den = den * 10 + static_cast<unsigned long long>(*c++ - '0');
      if (++den_digits > 18) return std::nullopt;
    }
    if (c != end || den_digits == 0 || den == 0) return std::nullopt;
    mpz_set_ui(mpq_numref(q.mpq()), whole);
    mpz_set_ui(mpq_denref(q.mpq()), den);
  } else {
    unsigned long long scale = 1;
    if (c < end && *c == '.') {
      ++c;
      while (c < end && is_digit(*c)) {
        whole = whole * 10 + static_cast<unsigned long long>(*c++ - '0');
        scale *= 10;
        if (++digits > 18) return std::nullopt;
      }
    }
    if (c != end || digits == 0) return std::nullopt;
    mpz_set_ui(mpq_numref(q.mpq()), whole);
    mpz_set_ui(mpq_denref(q.mpq()), scale);
  }
  mpq_canonicalize(q.mpq());
  if (negative) mpq_neg(q.mpq(), q.mpq());
  return q;
}

// The text for a message: whole when short, else its start, an ellipsis and its length.
std::string quoted(const std::string& text) {
  if (text.size() <= 40) return "'" + text + "'";
  return "'" + text.substr(0, 24) + "...' (" + std::to_string(text.size()) + " characters)";
}

// The general reader: signs, exponents, long digit strings, and the reasons for
// refusing malformed text.
std::optional<Rational> parse_long_literal(const std::string& text, std::string* why) {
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
      return fail(quoted(text) + " is not a number (a fraction is p/q with integers p and q)");
    const Rational den = integer_from_digits(q);
    if (sign(den) == 0) return fail(quoted(text) + " divides by zero");
    value = integer_from_digits(p) / den;
  } else {
    std::size_t e = body.find_first_of("eE");
    const std::string mantissa = body.substr(0, e);
    const std::size_t dot = mantissa.find('.');
    const std::string int_part = mantissa.substr(0, dot);
    const std::string frac_part = dot == std::string::npos ? "" : mantissa.substr(dot + 1);
    if ((int_part.empty() && frac_part.empty()) || (!int_part.empty() && !all_digits(int_part)) ||
        (!frac_part.empty() && !all_digits(frac_part)))
      return fail(quoted(text) + " is not a number");
    long exponent = 0;
    if (e != std::string::npos) {
      std::string ex = body.substr(e + 1);
      bool ex_negative = false;
      if (!ex.empty() && (ex[0] == '+' || ex[0] == '-')) {
        ex_negative = ex[0] == '-';
        ex = ex.substr(1);
      }
      if (!all_digits(ex)) return fail(quoted(text) + " has a malformed exponent");
      if (ex.size() > 5 || std::stol(ex) > 10000)
        return fail(quoted(text) + " has an exponent beyond +-10000");
      exponent = ex_negative ? -std::stol(ex) : std::stol(ex);
    }
    exponent -= static_cast<long>(frac_part.size());
    value = integer_from_digits(int_part + frac_part);
    if (exponent > 0) value = value * power_of_ten(exponent);
    if (exponent < 0) value = value / power_of_ten(-exponent);
  }
  return negative ? -value : value;
}

}  // namespace

std::optional<Rational> parse_rational_literal(const std::string& text, std::string* why) {
  if (std::optional<Rational> q = parse_short_literal(text)) return q;
  if (text.size() > kMaxLiteralLength) {
    if (why)
      *why = quoted(text) + " is longer than " + std::to_string(kMaxLiteralLength) + " characters";
    return std::nullopt;
  }
  std::optional<Rational> q = parse_long_literal(text, why);
  if (q && (mpz_sizeinbase(mpq_numref(q->mpq()), 2) > kMaxLiteralBits ||
            mpz_sizeinbase(mpq_denref(q->mpq()), 2) > kMaxLiteralBits)) {
    if (why)
      *why = quoted(text) + " is too large: its numerator or denominator has more than " +
             std::to_string(kMaxLiteralBits) + " bits";
    return std::nullopt;
  }
  return q;
}

}  // namespace pushcert
