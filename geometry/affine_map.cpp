#include "geometry/affine_map.h"

#include <gmp.h>

#include <cmath>

namespace pushcert {

bool AffineMap::identity() const {
  return a == Rational(1) && d == Rational(1) && sign(b) == 0 && sign(c) == 0 && sign(e) == 0 && sign(f) == 0;
}

AffineMap compose(const AffineMap& o, const AffineMap& i) {
  AffineMap m;
  m.a = o.a * i.a + o.c * i.b;
  m.b = o.b * i.a + o.d * i.b;
  m.c = o.a * i.c + o.c * i.d;
  m.d = o.b * i.c + o.d * i.d;
  m.e = o.a * i.e + o.c * i.f + o.e;
  m.f = o.b * i.e + o.d * i.f + o.f;
  return m;
}

AffineMap translation(const Rational& dx, const Rational& dy) {
  AffineMap m;
  m.e = dx;
  m.f = dy;
  return m;
}

AffineMap scaling(const Rational& sx, const Rational& sy) {
  AffineMap m;
  m.a = sx;
  m.d = sy;
  return m;
}

Vec2 unit_direction_degrees(const Rational& degrees, bool* exact) {
  // degrees / 90 an integer k: (cos, sin) = (1,0), (0,1), (-1,0), (0,-1) for k mod 4.
  const Rational quarter = degrees / Rational(90);
  if (mpz_cmp_ui(mpq_denref(quarter.mpq()), 1) == 0) {
    *exact = true;
    const long k = mpz_fdiv_ui(mpq_numref(quarter.mpq()), 4);
    const int cs[4] = {1, 0, -1, 0}, sn[4] = {0, 1, 0, -1};
    return Vec2{Rational(cs[k]), Rational(sn[k])};
  }
  *exact = false;
  // Reduced exactly first: a huge angle would turn into an infinite double.
  const double rad = to_double(reduced_modulo(degrees, Rational(360))) * 3.14159265358979323846 / 180.0;
  return Vec2{Rational(std::cos(rad)), Rational(std::sin(rad))};
}

AffineMap rotation_degrees(const Rational& degrees, bool* exact) {
  const Vec2 u = unit_direction_degrees(degrees, exact);
  AffineMap m;
  m.a = u.x;
  m.b = u.y;
  m.c = -u.y;
  m.d = u.x;
  return m;
}

BoundaryPiece transformed(const BoundaryPiece& piece, const AffineMap& map) {
  if (map.identity()) return piece;
  BoundaryPiece p = piece;
  p.from = map.apply(piece.from);
  p.to = map.apply(piece.to);
  if (piece.kind == BoundaryPiece::Kind::kConicArc) {
    p.center = map.apply(piece.center);
    p.u = map.linear(piece.u);
    p.v = map.linear(piece.v);
  }
  for (Vec2& q : p.control) q = map.apply(q);
  return p;
}

}  // namespace pushcert
