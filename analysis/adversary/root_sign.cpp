#include "analysis/adversary/root_sign.h"

#include <mpfr.h>

#include <cfloat>
#include <cmath>
#include <stdexcept>

namespace pushcert {

namespace {

// RAII for one mpfr_t.
struct Mp {
  mpfr_t v;
  explicit Mp(mpfr_prec_t bits) { mpfr_init2(v, bits); }
  ~Mp() { mpfr_clear(v); }
  Mp(const Mp&) = delete;
  Mp& operator=(const Mp&) = delete;
};

// Encloses a / sqrt(s) in [lo, hi] (s > 0), outward rounding.
void enclose_term(const Rational& a, const Rational& s, mpfr_prec_t bits, mpfr_t lo, mpfr_t hi) {
  Mp a_lo(bits), a_hi(bits), s_lo(bits), s_hi(bits), r_lo(bits), r_hi(bits);
  mpfr_set_q(a_lo.v, a.mpq(), MPFR_RNDD);
  mpfr_set_q(a_hi.v, a.mpq(), MPFR_RNDU);
  mpfr_set_q(s_lo.v, s.mpq(), MPFR_RNDD);
  mpfr_set_q(s_hi.v, s.mpq(), MPFR_RNDU);
  // sqrt(s) in [r_lo, r_hi], r_lo > 0 (s > 0 and s_lo is the largest double-like value <= s,
  // which is positive for positive s at any precision since mpfr has a huge exponent range).
  mpfr_sqrt(r_lo.v, s_lo.v, MPFR_RNDD);
  mpfr_sqrt(r_hi.v, s_hi.v, MPFR_RNDU);
  if (sign(a) >= 0) {
    // a / sqrt(s) in [a_lo / r_hi, a_hi / r_lo]
    mpfr_div(lo, a_lo.v, r_hi.v, MPFR_RNDD);
    mpfr_div(hi, a_hi.v, r_lo.v, MPFR_RNDU);
  } else {
    // negative: [a_lo / r_lo, a_hi / r_hi]
    mpfr_div(lo, a_lo.v, r_lo.v, MPFR_RNDD);
    mpfr_div(hi, a_hi.v, r_hi.v, MPFR_RNDU);
  }
}

// The rational square root of a nonnegative rational, if it has one.
std::optional<Rational> rational_sqrt(const Rational& q) {
  mpq_srcptr m = q.mpq();
  if (mpz_sgn(mpq_numref(m)) < 0) return std::nullopt;
  if (!mpz_perfect_square_p(mpq_numref(m)) || !mpz_perfect_square_p(mpq_denref(m))) return std::nullopt;
  mpq_t r;
  mpq_init(r);
  mpz_sqrt(mpq_numref(r), mpq_numref(m));
  mpz_sqrt(mpq_denref(r), mpq_denref(m));
  Rational out(r);
  mpq_clear(r);
  return out;
}

}  // namespace

std::optional<int> sign_of_root_sum(const std::vector<Rational>& a, const std::vector<Rational>& s,
                                    int max_bits) {
  if (a.size() != s.size()) throw std::invalid_argument("sign_of_root_sum: sizes differ");
  bool all_zero = true;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (sign(s[i]) <= 0) throw std::invalid_argument("sign_of_root_sum: a radicand is not positive");
    if (sign(a[i]) != 0) all_zero = false;
  }
  if (all_zero) return 0;
  // Merge terms whose radicands differ by a rational square factor: a_j / sqrt(s_j) =
  // (a_j * sqrt(s_i / s_j)) / sqrt(s_i). The square roots of positive rationals in
  // distinct square classes are linearly independent over the rationals, so after the
  // merge the sum is zero exactly when every merged numerator is zero, and otherwise
  // the interval iteration below terminates at a finite precision.
  std::vector<Rational> ma, ms;
  for (std::size_t j = 0; j < a.size(); ++j) {
    bool merged = false;
    for (std::size_t i = 0; i < ms.size() && !merged; ++i) {
      if (std::optional<Rational> q = rational_sqrt(ms[i] / s[j])) {
        ma[i] += a[j] * *q;
        merged = true;
      }
    }
    if (!merged) {
      ma.push_back(a[j]);
      ms.push_back(s[j]);
    }
  }
  bool merged_zero = true;
  for (const Rational& x : ma)
    if (sign(x) != 0) merged_zero = false;
  if (merged_zero) return 0;
  for (int bits = 64; bits <= max_bits; bits *= 2) {
    Mp lo(bits), hi(bits), t_lo(bits), t_hi(bits);
    mpfr_set_zero(lo.v, 1);
    mpfr_set_zero(hi.v, 1);
    for (std::size_t i = 0; i < ma.size(); ++i) {
      enclose_term(ma[i], ms[i], bits, t_lo.v, t_hi.v);
      mpfr_add(lo.v, lo.v, t_lo.v, MPFR_RNDD);
      mpfr_add(hi.v, hi.v, t_hi.v, MPFR_RNDU);
    }
    if (mpfr_sgn(lo.v) > 0) return 1;
    if (mpfr_sgn(hi.v) < 0) return -1;
  }
  return std::nullopt;
}

int filtered_sign_of_root_sum(const Bounded* a, const Bounded* s, std::size_t n) {
  constexpr double kTiny = 0x1p-500, kHuge = 0x1p500;
  double sum = 0.0, abs_sum = 0.0, err = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double av = a[i].value(), ae = a[i].error(), sv = s[i].value(), se = s[i].error();
    if (!(std::fabs(av) <= kHuge) || !(ae <= kHuge) || !(sv <= kHuge) || !(se <= kHuge)) return Bounded::kUncertain;
    // A lower bound of s: sv - se rounded, minus its own rounding (below 2^-52 of it).
    const double d = sv - se;
    const double slo = d - std::fabs(d) * 0x1p-52;
    if (!(slo >= kTiny)) return Bounded::kUncertain;
    if (av == 0.0 && ae == 0.0) continue;  // an exactly zero numerator
    if (av != 0.0 && std::fabs(av) < kTiny) return Bounded::kUncertain;
    const double t = av / std::sqrt(sv);
    const double rs = std::sqrt(slo);
    sum += t;
    abs_sum += std::fabs(t);
    err += ae / rs + std::fabs(av) * se / (2.0 * slo * rs) + std::fabs(t) * 0x1p-51;
  }
  // Recursive summation: at most (n - 1) 2^-53 sum|t|; n 2^-52 covers it and the
  // rounding of abs_sum. The inflation covers the rounding of err (all terms positive).
  const double bound = (err + static_cast<double>(n) * 0x1p-52 * abs_sum) * (1.0 + 0x1p-40) + 4 * DBL_MIN;
  if (!(bound <= kHuge)) return Bounded::kUncertain;
  if (sum > bound) return 1;
  if (-sum > bound) return -1;
  return Bounded::kUncertain;
}

}  // namespace pushcert
