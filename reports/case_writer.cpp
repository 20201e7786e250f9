#include "reports/case_writer.h"

#include <gmp.h>

#include <nlohmann/json.hpp>

namespace pushcert {

namespace {

std::string mpz_text(const mpz_t z) {
  std::string s(mpz_sizeinbase(z, 10) + 2, '\0');
  mpz_get_str(s.data(), 10, z);
  s.resize(std::char_traits<char>::length(s.c_str()));
  return s;
}

std::string quoted(const std::string& s) { return nlohmann::json(s).dump(); }

std::string point(const Vec2& p) {
  return "[" + quoted(case_number_literal(p.x)) + ", " + quoted(case_number_literal(p.y)) + "]";
}

}  // namespace

std::string case_number_literal(const Rational& q) {
  const mpz_srcptr num = mpq_numref(q.mpq()), den = mpq_denref(q.mpq());
  // den = 2^i 5^j exactly when dividing out the twos and fives leaves 1.
  mpz_t rest;
  mpz_init_set(rest, den);
  const unsigned long twos = mpz_scan1(rest, 0);
  mpz_tdiv_q_2exp(rest, rest, twos);
  unsigned long fives = 0;
  while (mpz_divisible_ui_p(rest, 5)) {
    mpz_divexact_ui(rest, rest, 5);
    ++fives;
  }
  const bool decimal = mpz_cmp_ui(rest, 1) == 0;
  mpz_clear(rest);
  if (!decimal) return to_string(q);
  // q = num * 10^k / den / 10^k with k = max(i, j), the fewest digits that are exact.
  const unsigned long k = twos > fives ? twos : fives;
  mpz_t scaled, factor;
  mpz_init(scaled);
  mpz_init(factor);
  mpz_ui_pow_ui(factor, 10, k);
  mpz_mul(scaled, num, factor);
  mpz_divexact(scaled, scaled, den);
  const bool negative = mpz_sgn(scaled) < 0;
  mpz_abs(scaled, scaled);
  std::string digits = mpz_text(scaled);
  mpz_clear(scaled);
  mpz_clear(factor);
  if (k > 0) {
    if (digits.size() <= k) digits.insert(0, k + 1 - digits.size(), '0');
    digits.insert(digits.size() - k, ".");
  }
  return (negative ? "-" : "") + digits;
}

std::string case_document_json(const CaseDocument& doc) {
  std::string s = "{\n  \"name\": " + quoted(doc.name) + ",\n";
  if (!doc.comment.empty()) s += "  \"comment\": " + quoted(doc.comment) + ",\n";
  s += "  \"slider\": {\n    \"vertices\": [";
  for (std::size_t k = 0; k < doc.vertices.size(); ++k) s += (k ? ", " : "") + point(doc.vertices[k]);
  s += "]";
  if (doc.center_of_friction) s += ",\n    \"center_of_friction\": " + point(*doc.center_of_friction);
  s += "\n  },\n  \"mu\": " + quoted(to_string(doc.mu)) + ",\n  \"contacts\": [";
  for (std::size_t k = 0; k < doc.contacts.size(); ++k) {
    const CaseDocumentContact& c = doc.contacts[k];
    s += std::string(k ? "," : "") + "\n    {\"id\": " + quoted(c.id) + ", \"type\": \"line\", ";
    if (c.edge)
      s += "\"edge\": " + std::to_string(*c.edge) + "}";
    else
      s += "\"from\": " + point(c.from) + ", \"to\": " + point(c.to) + "}";
  }
  s += "\n  ]\n}\n";
  return s;
}

}  // namespace pushcert
