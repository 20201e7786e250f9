#include "geometry/exact.h"

#include <gmp.h>

#include <memory>
#include <stdexcept>
#include <vector>

namespace pushcert {

int sign(const Rational& q) { return mpq_sgn(q.mpq()); }

std::string to_string(const Rational& q) {
  // mpq_get_str prints lowest terms ("p" or "p/q") because Gmpq is canonical.
  std::unique_ptr<char, void (*)(void*)> text(mpq_get_str(nullptr, 10, q.mpq()), free);
  return std::string(text.get());
}

double to_double(const Rational& q) { return mpq_get_d(q.mpq()); }

Rational unshared(const Rational& q) { return Rational(q.mpq()); }

bool operator==(const Vec2& a, const Vec2& b) { return a.x == b.x && a.y == b.y; }
bool operator!=(const Vec2& a, const Vec2& b) { return !(a == b); }
Vec2 operator+(const Vec2& a, const Vec2& b) { return {a.x + b.x, a.y + b.y}; }
Vec2 operator-(const Vec2& a, const Vec2& b) { return {a.x - b.x, a.y - b.y}; }
Vec2 operator-(const Vec2& a) { return {-a.x, -a.y}; }
Vec2 operator*(const Rational& s, const Vec2& a) { return {s * a.x, s * a.y}; }
Rational dot(const Vec2& a, const Vec2& b) { return a.x * b.x + a.y * b.y; }
Rational cross(const Vec2& a, const Vec2& b) { return a.x * b.y - a.y * b.x; }
Vec2 perp(const Vec2& a) { return {-a.y, a.x}; }
Vec2 perp_cw(const Vec2& a) { return {a.y, -a.x}; }
Rational squared_length(const Vec2& a) { return dot(a, a); }

bool operator==(const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
bool operator!=(const Vec3& a, const Vec3& b) { return !(a == b); }
Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
Vec3 operator*(const Rational& s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
Rational dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
bool is_zero(const Vec3& a) { return sign(a.x) == 0 && sign(a.y) == 0 && sign(a.z) == 0; }
Rational det(const Vec3& a, const Vec3& b, const Vec3& c) { return dot(a, cross(b, c)); }

namespace {

// The components scaled to coprime integers with their signs kept. Works on fresh
// mpz values: Gmpq shares its representation between copies, so it is never
// mutated in place here.
std::vector<Rational> make_primitive(const std::vector<const Rational*>& parts) {
  mpz_t lcm, gcd, tmp;
  mpz_init_set_ui(lcm, 1);
  mpz_init_set_ui(gcd, 0);
  mpz_init(tmp);
  for (const Rational* q : parts) mpz_lcm(lcm, lcm, mpq_denref(q->mpq()));
  std::vector<__mpz_struct> scaled(parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) {
    mpz_init(&scaled[i]);
    mpz_divexact(&scaled[i], lcm, mpq_denref(parts[i]->mpq()));
    mpz_mul(&scaled[i], &scaled[i], mpq_numref(parts[i]->mpq()));
    mpz_gcd(gcd, gcd, &scaled[i]);
  }
  std::vector<Rational> out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    mpz_divexact(tmp, &scaled[i], gcd);
    out.emplace_back(CGAL::Gmpz(tmp));
    mpz_clear(&scaled[i]);
  }
  mpz_clear(lcm);
  mpz_clear(gcd);
  mpz_clear(tmp);
  return out;
}

}  // namespace

Vec3 primitive(const Vec3& a) {
  if (is_zero(a)) throw std::invalid_argument("primitive: the zero vector spans no ray");
  std::vector<Rational> c = make_primitive({&a.x, &a.y, &a.z});
  return {c[0], c[1], c[2]};
}

Vec2 primitive(const Vec2& a) {
  if (sign(a.x) == 0 && sign(a.y) == 0)
    throw std::invalid_argument("primitive: the zero vector spans no ray");
  std::vector<Rational> c = make_primitive({&a.x, &a.y});
  return {c[0], c[1]};
}

bool lex_less(const Vec3& a, const Vec3& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

}  // namespace pushcert
