// pushcert-check: exact vectors of wrench and velocity space (GMP rationals), shared by
// the checks of line-contact certificates, point-contact certificates and refutations.
// Inline: the line checks call dot_sign once per half-space and direction.
#pragma once

#include "case.h"

namespace check {

inline Q dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {Q(a[1] * b[2] - a[2] * b[1]), Q(a[2] * b[0] - a[0] * b[2]), Q(a[0] * b[1] - a[1] * b[0])};
}
inline Vec3 neg(const Vec3& a) { return {Q(-a[0]), Q(-a[1]), Q(-a[2])}; }
// The sign of a . b; integer vectors (the half-spaces and the directions of a
// certificate) without the rationals' gcds.
inline int dot_sign(const Vec3& a, const Vec3& b) {
  for (int k = 0; k < 3; ++k)
    if (mpz_cmp_ui(a[k].get_den_mpz_t(), 1) != 0 || mpz_cmp_ui(b[k].get_den_mpz_t(), 1) != 0) return sgn(dot(a, b));
  static mpz_class t;
  mpz_mul(t.get_mpz_t(), a[0].get_num_mpz_t(), b[0].get_num_mpz_t());
  mpz_addmul(t.get_mpz_t(), a[1].get_num_mpz_t(), b[1].get_num_mpz_t());
  mpz_addmul(t.get_mpz_t(), a[2].get_num_mpz_t(), b[2].get_num_mpz_t());
  return mpz_sgn(t.get_mpz_t());
}
inline bool is_zero(const Vec3& a) { return sgn(a[0]) == 0 && sgn(a[1]) == 0 && sgn(a[2]) == 0; }
inline bool equal(const Vec3& a, const Vec3& b) { return a[0] == b[0] && a[1] == b[1] && a[2] == b[2]; }

}  // namespace check
