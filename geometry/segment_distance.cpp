#include "geometry/segment_distance.h"

namespace pushcert {

Rational squared_distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const Rational dd = squared_length(d);
  if (sign(dd) == 0) return squared_length(p - a);
  Rational s = dot(p - a, d) / dd;
  if (sign(s) < 0) s = 0;
  if (s > Rational(1)) s = 1;
  return squared_length(p - (a + s * d));
}

}  // namespace pushcert
