#pragma once
// A double with a proven error bound: the floating-point filter of pushcert's fast
// exact pipeline (geometry/cone_kernel.h).
//
// A Bounded b stands for an exact real x with |x - b.value| <= b.error. Arithmetic
// propagates the bound (midpoint-radius interval arithmetic in round-to-nearest):
// every operation adds the rounding error of its result, at most 2^-52 of its
// magnitude, plus 2^-1022 against underflow, and the bound is inflated by 2^-48 of
// itself to cover the rounding of its own computation. Overflow gives an infinite or
// NaN value or bound, whose sign is never certain. A sign is certain when the value is
// farther from zero than the bound; an exact zero (value 0, bound 0) arises only from
// structural zeros, such as a component known to be zero by construction.

#include <cfloat>
#include <cmath>

#include "geometry/exact.h"

namespace pushcert {

class Bounded {
 public:
  /// The sign() result for a sign the bound cannot decide.
  static constexpr int kUncertain = 2;

  constexpr Bounded() = default;
  /// An exactly known double (no error): small integers, 0.5, structural zeros.
  static constexpr Bounded Exact(double v) { return Bounded(v, 0.0); }
  /// The nearest double of an exact rational, with its conversion error.
  static Bounded From(const Rational& q);

  double value() const { return value_; }
  double error() const { return error_; }

  /// -1, 0 or +1 when certain for the exact value, kUncertain otherwise.
  int sign() const {
    if (value_ > error_) return 1;
    if (-value_ > error_) return -1;
    if (value_ == 0.0 && error_ == 0.0) return 0;
    return kUncertain;
  }

  friend Bounded operator+(const Bounded& a, const Bounded& b) {
    const double v = a.value_ + b.value_;
    return Bounded(v, Inflate(a.error_ + b.error_ + Rounding(v)));
  }
  friend Bounded operator-(const Bounded& a, const Bounded& b) {
    const double v = a.value_ - b.value_;
    return Bounded(v, Inflate(a.error_ + b.error_ + Rounding(v)));
  }
  friend Bounded operator-(const Bounded& a) { return Bounded(-a.value_, a.error_); }
  friend Bounded operator*(const Bounded& a, const Bounded& b) {
    const double v = a.value_ * b.value_;
    const double e = std::fabs(a.value_) * b.error_ + std::fabs(b.value_) * a.error_ + a.error_ * b.error_;
    // A product of nonzero doubles may underflow to zero: only a zero factor is exact.
    const double rounding = (a.value_ == 0.0 || b.value_ == 0.0) ? 0.0 : std::fabs(v) * 0x1p-52 + DBL_MIN;
    return Bounded(v, Inflate(e + rounding));
  }
  /// The certain sign of a0*b0 + a1*b1 + a2*b2, or kUncertain: the hot predicate of
  /// the cone kernel, cheaper than the operators. With A = |a| + error(a) (and B),
  /// the exact sum differs from the computed one by at most
  /// sum(A*B) - sum(|a*b|) plus 3 rounding units of sum(|a*b|); 16 units of sum(A*B)
  /// cover that and the rounding of the bound itself.
  friend int dot3_sign(const Bounded* a, const Bounded* b) {
    const double p0 = a[0].value_ * b[0].value_, p1 = a[1].value_ * b[1].value_, p2 = a[2].value_ * b[2].value_;
    const double v = (p0 + p1) + p2;
    const double s = (std::fabs(p0) + std::fabs(p1)) + std::fabs(p2);
    const double u = ((std::fabs(a[0].value_) + a[0].error_) * (std::fabs(b[0].value_) + b[0].error_) +
                      (std::fabs(a[1].value_) + a[1].error_) * (std::fabs(b[1].value_) + b[1].error_)) +
                     (std::fabs(a[2].value_) + a[2].error_) * (std::fabs(b[2].value_) + b[2].error_);
    const double bound = (u - s) + u * 0x1p-49 + 4 * DBL_MIN;  // DBL_MIN: products that underflow
    if (v > bound) return 1;
    if (-v > bound) return -1;
    // Zero for certain only when every product has an exactly zero factor.
    for (int c = 0; c < 3; ++c)
      if (!((a[c].value_ == 0.0 && a[c].error_ == 0.0) || (b[c].value_ == 0.0 && b[c].error_ == 0.0)))
        return kUncertain;
    return 0;
  }
  /// An interval enclosing both minima (and both maxima): sound for min and max.
  friend Bounded min(const Bounded& a, const Bounded& b) {
    if (a.error_ == 0.0 && b.error_ == 0.0) return a.value_ <= b.value_ ? a : b;
    return Hull(std::fmin(a.Low(), b.Low()), std::fmin(a.High(), b.High()));
  }
  friend Bounded max(const Bounded& a, const Bounded& b) {
    if (a.error_ == 0.0 && b.error_ == 0.0) return a.value_ >= b.value_ ? a : b;
    return Hull(std::fmax(a.Low(), b.Low()), std::fmax(a.High(), b.High()));
  }

 private:
  constexpr Bounded(double v, double e) : value_(v), error_(e) {}
  // Rounding error of a sum or difference v: at most half an ulp, below 2^-52 |v|; a
  // zero sum of doubles is exact (so are subnormal sums).
  static double Rounding(double v) { return v == 0.0 ? 0.0 : std::fabs(v) * 0x1p-52 + DBL_MIN; }
  static double Inflate(double e) { return e == 0.0 ? 0.0 : e * (1.0 + 0x1p-48) + DBL_MIN; }
  // Ends of the enclosing interval, rounded outward.
  double Low() const { return value_ - error_ - Rounding(value_ - error_); }
  double High() const { return value_ + error_ + Rounding(value_ + error_); }
  // The midpoint-radius form of [lo, hi] (lo < hi, outward-rounded ends).
  static Bounded Hull(double lo, double hi) {
    const double mid = 0.5 * lo + 0.5 * hi;
    const double rad = std::fmax(hi - mid, mid - lo);
    return Bounded(mid, Inflate(rad + Rounding(mid) + Rounding(rad)));
  }

  double value_ = 0.0;
  double error_ = 0.0;
};

}  // namespace pushcert
