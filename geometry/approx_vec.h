#pragma once
// ApproxVec: the nearest doubles of an exact vector, for floating-point filters that
// decide a sign when the computed value is farther from zero than a proven error bound
// and leave the rest to the exact computation.

#include <gmp.h>

#include <cmath>

#include "geometry/exact.h"

namespace pushcert {

/// A vector's nearest doubles. Each component is within a relative 2^-52 of the exact
/// value (filter_double).
struct ApproxVec {
  double x = 0, y = 0, z = 0;
  bool usable = false;  ///< every nonzero component within [1e-100, 1e100]: no underflow or overflow
};

/// q's value as a double within a relative 2^-52: a numerator and denominator below 2^53
/// are converted exactly and divided once (correctly rounded, so within 2^-53), others
/// by GMP (truncated).
inline double filter_double(const Rational& q) {
  mpq_srcptr r = q.mpq();
  mpz_srcptr num = mpq_numref(r), den = mpq_denref(r);
  constexpr mp_limb_t kExact = mp_limb_t(1) << 53;
  if (mpz_size(num) <= 1 && mpz_size(den) == 1) {
    const mp_limb_t n = mpz_size(num) == 0 ? 0 : mpz_getlimbn(num, 0), d = mpz_getlimbn(den, 0);
    if (n < kExact && d < kExact) {
      const double x = static_cast<double>(n) / static_cast<double>(d);
      return mpz_sgn(num) < 0 ? -x : x;
    }
  }
  return mpq_get_d(r);
}

inline ApproxVec approx_vec(const Vec3& v) {
  ApproxVec a{filter_double(v.x), filter_double(v.y), filter_double(v.z), true};
  const double m[3] = {std::abs(a.x), std::abs(a.y), std::abs(a.z)};
  const int s[3] = {sign(v.x), sign(v.y), sign(v.z)};
  for (int k = 0; k < 3; ++k)
    if (s[k] != 0 && !(m[k] >= 1e-100 && m[k] <= 1e100)) a.usable = false;
  return a;
}

/// What a filter returns when its bound cannot decide.
inline constexpr int kFilterUndecided = 2;

/// The sign of det(a, b, c) = a . (b x c) when the double evaluation decides it, else
/// kFilterUndecided. The six triple products and their sum err by at most about
/// 12 * 2^-52 of the sum of the products' magnitudes; 1e-14 of it is a safe bound.
inline int filtered_det_sign(const ApproxVec& a, const ApproxVec& b, const ApproxVec& c) {
  if (!(a.usable && b.usable && c.usable)) return kFilterUndecided;
  const double t1 = a.x * (b.y * c.z), t2 = a.x * (b.z * c.y), t3 = a.y * (b.z * c.x);
  const double t4 = a.y * (b.x * c.z), t5 = a.z * (b.x * c.y), t6 = a.z * (b.y * c.x);
  const double d = (t1 - t2) + (t3 - t4) + (t5 - t6);
  const double bound =
      1e-14 * (std::abs(t1) + std::abs(t2) + std::abs(t3) + std::abs(t4) + std::abs(t5) + std::abs(t6));
  if (d > bound) return 1;
  if (d < -bound) return -1;
  return kFilterUndecided;
}

/// The sign of a . b when the double evaluation decides it, else kFilterUndecided. The
/// three products and their sum err by at most about 6 * 2^-53 of the sum of the
/// products' magnitudes; 1e-14 of it is a safe bound.
inline int filtered_dot_sign(const ApproxVec& a, const ApproxVec& b) {
  if (!(a.usable && b.usable)) return kFilterUndecided;
  const double t1 = a.x * b.x, t2 = a.y * b.y, t3 = a.z * b.z;
  const double d = t1 + t2 + t3;
  const double bound = 1e-14 * (std::abs(t1) + std::abs(t2) + std::abs(t3));
  if (d > bound) return 1;
  if (d < -bound) return -1;
  return kFilterUndecided;
}

/// True when the doubles prove a x b nonzero (a and b not parallel); false when they
/// may be parallel.
inline bool surely_not_parallel(const ApproxVec& a, const ApproxVec& b) {
  if (!(a.usable && b.usable)) return false;
  const double p[3][2] = {{a.y * b.z, a.z * b.y}, {a.z * b.x, a.x * b.z}, {a.x * b.y, a.y * b.x}};
  for (const auto& t : p)
    if (std::abs(t[0] - t[1]) > 1e-14 * (std::abs(t[0]) + std::abs(t[1]))) return true;
  return false;
}

/// a x b = 0 (a or b zero, or the two parallel), exactly: decided by the doubles when they
/// prove the cross product nonzero, else by the exact cross product.
inline bool parallel(const Vec3& a, const Vec3& b) {
  if (surely_not_parallel(approx_vec(a), approx_vec(b))) return false;
  return is_zero(cross(a, b));
}

}  // namespace pushcert
