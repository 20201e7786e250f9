#include "geometry/exact.h"

#include <gmp.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <memory>
#include <utility>
#include <stdexcept>
#include <vector>

namespace pushcert {

int sign(const Rational& q) { return mpq_sgn(q.mpq()); }

namespace {

// Appends the decimal digits of |z| when it fits in one limb; false (nothing appended)
// when it does not.
bool append_small(mpz_srcptr z, char** at) {
  if (mpz_size(z) > 1) return false;
  const std::uint64_t m = mpz_size(z) == 0 ? 0 : mpz_getlimbn(z, 0);
  if (mpz_sgn(z) < 0) *(*at)++ = '-';
  *at = std::to_chars(*at, *at + 20, m).ptr;
  return true;
}

}  // namespace

std::string to_string(const Rational& q) {
  // Lowest terms ("p" or "p/q"), because Gmpq is canonical. A numerator and denominator of
  // one limb each (nearly every number the reports print) are written without GMP's
  // allocation; the digits are the same as mpq_get_str's.
  char buffer[2 * 21 + 2];
  char* at = buffer;
  if (append_small(mpq_numref(q.mpq()), &at)) {
    const bool integer = mpz_cmp_ui(mpq_denref(q.mpq()), 1) == 0;
    if (integer) return std::string(buffer, at);
    *at++ = '/';
    if (append_small(mpq_denref(q.mpq()), &at)) return std::string(buffer, at);
  }
  std::unique_ptr<char, void (*)(void*)> text(mpq_get_str(nullptr, 10, q.mpq()), free);
  return std::string(text.get());
}

double to_double(const Rational& q) { return mpq_get_d(q.mpq()); }

Rational rational_of_double(double x, const char* what) {
  if (!std::isfinite(x)) throw std::invalid_argument(std::string(what) + " is out of the range of doubles");
  return Rational(x);
}

Rational reduced_modulo(const Rational& q, const Rational& period) {
  const Rational ratio = q / period;
  mpz_t whole;
  mpz_init(whole);
  mpz_fdiv_q(whole, mpq_numref(ratio.mpq()), mpq_denref(ratio.mpq()));
  mpq_t w;
  mpq_init(w);
  mpq_set_z(w, whole);
  const Rational floor_ratio(w);
  mpq_clear(w);
  mpz_clear(whole);
  return q - period * floor_ratio;
}

Rational unshared(const Rational& q) { return Rational(q.mpq()); }

namespace {

__extension__ using UWide = unsigned __int128;

int trailing_zeros(UWide x) {
  const auto low = static_cast<unsigned long long>(x);
  return low ? __builtin_ctzll(low) : 64 + __builtin_ctzll(static_cast<unsigned long long>(x >> 64));
}

// Binary gcd (Stein): shifts and subtractions, no 128-bit division.
UWide gcd(UWide a, UWide b) {
  if (a == 0) return b;
  if (b == 0) return a;
  const int shift = trailing_zeros(a | b);
  a >>= trailing_zeros(a);
  do {
    b >>= trailing_zeros(b);
    if (a > b) std::swap(a, b);
    b -= a;
  } while (b != 0);
  return a << shift;
}

// z = v.
void set_wide(mpz_ptr z, Wide v) {
  const bool negative = v < 0;
  const UWide m = negative ? -static_cast<UWide>(v) : static_cast<UWide>(v);
  const unsigned long long words[2] = {static_cast<unsigned long long>(m), static_cast<unsigned long long>(m >> 64)};
  mpz_import(z, 2, -1, sizeof words[0], 0, 0, words);  // least significant word first
  if (negative) mpz_neg(z, z);
}

Rational from_wide(Wide v) {
  Rational q;  // a representation of its own, so it may be set in place
  set_wide(mpq_numref(q.mpq()), v);
  return q;
}

UWide magnitude(Wide v) { return v < 0 ? -static_cast<UWide>(v) : static_cast<UWide>(v); }

}  // namespace

bool operator==(const Vec2& a, const Vec2& b) { return a.x == b.x && a.y == b.y; }
bool operator!=(const Vec2& a, const Vec2& b) { return !(a == b); }
Vec2 operator+(const Vec2& a, const Vec2& b) { return {a.x + b.x, a.y + b.y}; }
Vec2 operator-(const Vec2& a, const Vec2& b) { return {a.x - b.x, a.y - b.y}; }
Vec2 operator-(const Vec2& a) { return {-a.x, -a.y}; }
Vec2 operator*(const Rational& s, const Vec2& a) { return {s * a.x, s * a.y}; }
namespace {

// A rational whose numerator and denominator are below 2^62 in magnitude, as machine
// integers; the arithmetic on them below is in 128 bits with every step checked for
// overflow, falling back to GMP when one would overflow.
struct Small {
  std::int64_t num, den;
};
bool small(const Rational& q, Small* out) {
  mpz_srcptr n = mpq_numref(q.mpq()), d = mpq_denref(q.mpq());
  if (mpz_sizeinbase(n, 2) > 62 || mpz_sizeinbase(d, 2) > 62) return false;
  *out = {mpz_get_si(n), mpz_get_si(d)};
  return true;
}

bool mul(Wide a, Wide b, Wide* out) { return !__builtin_mul_overflow(a, b, out); }
bool add(Wide a, Wide b, Wide* out) { return !__builtin_add_overflow(a, b, out); }

// p/q in lowest terms (q > 0) as a Rational.
Rational reduced(Wide p, Wide q) {
  const UWide g = gcd(magnitude(p), magnitude(q));
  p /= static_cast<Wide>(g);
  q /= static_cast<Wide>(g);
  Rational out;  // a representation of its own: set in place, already canonical
  set_wide(mpq_numref(out.mpq()), p);
  if (q != 1) set_wide(mpq_denref(out.mpq()), q);
  return out;
}

// a b + s c d (s = +-1) exactly in 128-bit integers, when no step overflows.
bool small_sum_of_products(const Rational& a, const Rational& b, int s, const Rational& c, const Rational& d,
                           Rational* out) {
  Small x, y, z, w;
  if (!(small(a, &x) && small(b, &y) && small(c, &z) && small(d, &w))) return false;
  // Products of two 63-bit values fit: |n1|, d1, |n2|, d2 < 2^124.
  const Wide n1 = static_cast<Wide>(x.num) * y.num, d1 = static_cast<Wide>(x.den) * y.den;
  const Wide n2 = static_cast<Wide>(z.num) * w.num * s, d2 = static_cast<Wide>(z.den) * w.den;
  Wide p1, p2, p, q;
  if (d1 == d2) {  // common when both come from one set of points
    if (!add(n1, n2, &p)) return false;
    *out = reduced(p, d1);
    return true;
  }
  if (!(mul(n1, d2, &p1) && mul(n2, d1, &p2) && add(p1, p2, &p) && mul(d1, d2, &q))) return false;
  *out = reduced(p, q);
  return true;
}

// The primitive form of a vector of small rationals in 128-bit integers: l the lcm of
// the denominators, z_k = num_k (l / den_k), divided by their gcd. False when a step
// would overflow.
bool small_primitive(const Rational* const* parts, std::size_t n, Rational* out) {
  Small q[3];
  for (std::size_t i = 0; i < n; ++i)
    if (!small(*parts[i], &q[i])) return false;
  Wide l = 1;
  for (std::size_t i = 0; i < n; ++i) {
    const Wide d = q[i].den;
    if (!mul(l / static_cast<Wide>(gcd(magnitude(l), magnitude(d))), d, &l)) return false;
  }
  Wide z[3];
  UWide g = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!mul(q[i].num, l / q[i].den, &z[i])) return false;
    g = gcd(g, magnitude(z[i]));
  }
  if (g == 0) return false;  // the zero vector: left to the general path
  for (std::size_t i = 0; i < n; ++i) out[i] = from_wide(z[i] / static_cast<Wide>(g));
  return true;
}

}  // namespace

// Small rationals (decimal coordinates, mu, the COF) are multiplied and added in 128-bit
// integers and reduced once, instead of a reduction after each GMP operation.
Rational dot(const Vec2& a, const Vec2& b) {
  Rational out;
  if (small_sum_of_products(a.x, b.x, 1, a.y, b.y, &out)) return out;
  return a.x * b.x + a.y * b.y;
}
Rational cross(const Vec2& a, const Vec2& b) {
  Rational out;
  if (small_sum_of_products(a.x, b.y, -1, a.y, b.x, &out)) return out;
  return a.x * b.y - a.y * b.x;
}
Vec2 perp(const Vec2& a) { return {-a.y, a.x}; }
Vec2 perp_cw(const Vec2& a) { return {a.y, -a.x}; }
Rational squared_length(const Vec2& a) { return dot(a, a); }

bool operator==(const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
bool operator!=(const Vec3& a, const Vec3& b) { return !(a == b); }
Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
Vec3 operator*(const Rational& s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
// dot, cross and det of integral vectors (the primitive rays and normals that the cones
// are made of) are computed on integers: 128-bit ones below 2^kWideBits, else GMP
// integers, in both cases without the rational reductions (gcds) of mpq arithmetic.
Rational dot(const Vec3& a, const Vec3& b) {
  if (is_integral(a) && is_integral(b)) {
    Wide wa[3], wb[3];
    if (to_wide(a, wa) && to_wide(b, wb)) return from_wide(wa[0] * wb[0] + wa[1] * wb[1] + wa[2] * wb[2]);
    mpz_t t;
    mpz_init(t);
    mpz_mul(t, mpq_numref(a.x.mpq()), mpq_numref(b.x.mpq()));
    mpz_addmul(t, mpq_numref(a.y.mpq()), mpq_numref(b.y.mpq()));
    mpz_addmul(t, mpq_numref(a.z.mpq()), mpq_numref(b.z.mpq()));
    Rational q{CGAL::Gmpz(t)};
    mpz_clear(t);
    return q;
  }
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
Vec3 cross(const Vec3& a, const Vec3& b) {
  if (is_integral(a) && is_integral(b)) {
    Wide wa[3], wb[3];
    if (to_wide(a, wa) && to_wide(b, wb))
      return {from_wide(wa[1] * wb[2] - wa[2] * wb[1]), from_wide(wa[2] * wb[0] - wa[0] * wb[2]),
              from_wide(wa[0] * wb[1] - wa[1] * wb[0])};
    const mpz_srcptr ax = mpq_numref(a.x.mpq()), ay = mpq_numref(a.y.mpq()), az = mpq_numref(a.z.mpq());
    const mpz_srcptr bx = mpq_numref(b.x.mpq()), by = mpq_numref(b.y.mpq()), bz = mpq_numref(b.z.mpq());
    mpz_t t;
    mpz_init(t);
    auto minor = [&](mpz_srcptr p, mpz_srcptr q, mpz_srcptr r, mpz_srcptr u) {  // p q - r u
      mpz_mul(t, p, q);
      mpz_submul(t, r, u);
      return Rational{CGAL::Gmpz(t)};
    };
    Vec3 out{minor(ay, bz, az, by), minor(az, bx, ax, bz), minor(ax, by, ay, bx)};
    mpz_clear(t);
    return out;
  }
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
bool is_zero(const Vec3& a) { return sign(a.x) == 0 && sign(a.y) == 0 && sign(a.z) == 0; }
Rational det(const Vec3& a, const Vec3& b, const Vec3& c) {
  if (is_integral(a) && is_integral(b) && is_integral(c)) {
    Wide wa[3], wb[3], wc[3];
    if (to_wide(a, wa) && to_wide(b, wb) && to_wide(c, wc))  // each term below 2^123: the sum fits
      return from_wide(wa[0] * (wb[1] * wc[2] - wb[2] * wc[1]) + wa[1] * (wb[2] * wc[0] - wb[0] * wc[2]) +
                       wa[2] * (wb[0] * wc[1] - wb[1] * wc[0]));
  }
  return dot(a, cross(b, c));
}

namespace {

// The components scaled to coprime integers with their signs kept, into out[0..n).
// Works on fresh mpz values: Gmpq shares its representation between copies, so it is
// never mutated in place here. Stack storage for at most three components: this runs
// for every ray and normal the cones compute.
void make_primitive(const Rational* const* parts, std::size_t n, Rational* out) {
  if (small_primitive(parts, n, out)) return;
  mpz_t lcm, gcd, scaled[3];
  mpz_init_set_ui(lcm, 1);
  mpz_init_set_ui(gcd, 0);
  for (std::size_t i = 0; i < n; ++i) mpz_lcm(lcm, lcm, mpq_denref(parts[i]->mpq()));
  for (std::size_t i = 0; i < n; ++i) {
    mpz_init(scaled[i]);
    mpz_divexact(scaled[i], lcm, mpq_denref(parts[i]->mpq()));
    mpz_mul(scaled[i], scaled[i], mpq_numref(parts[i]->mpq()));
    mpz_gcd(gcd, gcd, scaled[i]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    mpz_divexact(scaled[i], scaled[i], gcd);
    out[i] = Rational(CGAL::Gmpz(scaled[i]));
    mpz_clear(scaled[i]);
  }
  mpz_clear(lcm);
  mpz_clear(gcd);
}

}  // namespace

bool is_integral(const Vec3& v) {
  return mpz_cmp_ui(mpq_denref(v.x.mpq()), 1) == 0 && mpz_cmp_ui(mpq_denref(v.y.mpq()), 1) == 0 &&
         mpz_cmp_ui(mpq_denref(v.z.mpq()), 1) == 0;
}

bool to_wide(const Vec3& v, Wide out[3]) {
  const Rational* in[3] = {&v.x, &v.y, &v.z};
  for (int i = 0; i < 3; ++i) {
    const mpz_srcptr num = mpq_numref(in[i]->mpq());
    if (mpz_sizeinbase(num, 2) > kWideBits) return false;
    out[i] = mpz_get_si(num);
  }
  return true;
}

Vec3 primitive(const Vec3& a) {
  if (is_zero(a)) throw std::invalid_argument("primitive: the zero vector spans no ray");
  Wide w[3];
  if (is_integral(a) && to_wide(a, w)) {
    // Small integers: the gcd on machine integers, and a copy sharing a's storage when
    // it is 1.
    const UWide g = gcd(gcd(magnitude(w[0]), magnitude(w[1])), magnitude(w[2]));
    if (g == 1) return a;
    for (Wide& x : w) x /= static_cast<Wide>(g);
    return {from_wide(w[0]), from_wide(w[1]), from_wide(w[2])};
  }
  if (is_integral(a)) {
    // Already integers (the common case: rays and normals computed here are primitive):
    // only the gcd is needed, and a copy shares a's storage when it is 1.
    mpz_t g;
    mpz_init(g);
    mpz_gcd(g, mpq_numref(a.x.mpq()), mpq_numref(a.y.mpq()));
    mpz_gcd(g, g, mpq_numref(a.z.mpq()));
    const bool one = mpz_cmp_ui(g, 1) == 0;
    mpz_clear(g);
    if (one) return a;
  }
  const Rational* parts[3] = {&a.x, &a.y, &a.z};
  Rational c[3];
  make_primitive(parts, 3, c);
  return {c[0], c[1], c[2]};
}

Vec2 primitive(const Vec2& a) {
  if (sign(a.x) == 0 && sign(a.y) == 0)
    throw std::invalid_argument("primitive: the zero vector spans no ray");
  const Rational* parts[2] = {&a.x, &a.y};
  Rational c[2];
  make_primitive(parts, 2, c);
  return {c[0], c[1]};
}

Vec3 primitive_cross(const Vec3& a, const Vec3& b) {
  if (is_integral(a) && is_integral(b)) {
    Wide wa[3], wb[3];
    if (to_wide(a, wa) && to_wide(b, wb)) {
      Wide c[3] = {wa[1] * wb[2] - wa[2] * wb[1], wa[2] * wb[0] - wa[0] * wb[2], wa[0] * wb[1] - wa[1] * wb[0]};
      const UWide g = gcd(gcd(magnitude(c[0]), magnitude(c[1])), magnitude(c[2]));
      if (g == 0) return Vec3{};
      for (Wide& x : c) x /= static_cast<Wide>(g);
      return {from_wide(c[0]), from_wide(c[1]), from_wide(c[2])};
    }
    // GMP integers: no rational canonicalization on the way.
    mpz_t c[3], g, t;
    for (mpz_t& x : c) mpz_init(x);
    mpz_init(g);
    mpz_init(t);
    const mpz_srcptr ax = mpq_numref(a.x.mpq()), ay = mpq_numref(a.y.mpq()), az = mpq_numref(a.z.mpq());
    const mpz_srcptr bx = mpq_numref(b.x.mpq()), by = mpq_numref(b.y.mpq()), bz = mpq_numref(b.z.mpq());
    mpz_mul(c[0], ay, bz);
    mpz_submul(c[0], az, by);
    mpz_mul(c[1], az, bx);
    mpz_submul(c[1], ax, bz);
    mpz_mul(c[2], ax, by);
    mpz_submul(c[2], ay, bx);
    mpz_gcd(g, c[0], c[1]);
    mpz_gcd(g, g, c[2]);
    Vec3 out;
    if (mpz_sgn(g) != 0) {
      Rational* o[3] = {&out.x, &out.y, &out.z};
      for (int i = 0; i < 3; ++i) {
        mpz_divexact(t, c[i], g);
        *o[i] = Rational(CGAL::Gmpz(t));
      }
    }
    for (mpz_t& x : c) mpz_clear(x);
    mpz_clear(g);
    mpz_clear(t);
    return out;
  }
  const Vec3 c = cross(a, b);
  return is_zero(c) ? c : primitive(c);
}

bool lex_less(const Vec3& a, const Vec3& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

}  // namespace pushcert
