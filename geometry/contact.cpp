#include "geometry/contact.h"

#include <stdexcept>

namespace pushcert {

LineContact make_line_contact(const Vec2& p, const Vec2& q, const Vec2& inward) {
  if (p == q) throw std::invalid_argument("make_line_contact: the contact has zero length");
  const Vec2 n = perp(q - p);
  const int s = sign(dot(n, inward));
  if (s == 0) throw std::invalid_argument("make_line_contact: inward direction is parallel to the contact");
  if (s > 0) return {p, q, n};
  return {q, p, perp(p - q)};
}

FrictionEdges friction_edges(const Vec2& normal, const Rational& mu) {
  if (sign(mu) < 0) throw std::invalid_argument("friction_edges: mu must be >= 0");
  const Vec2 t = mu * perp_cw(normal);
  return {normal + t, normal - t};
}

Vec3 wrench(const Vec2& p, const Vec2& f) { return {f.x, f.y, cross(p, f)}; }

}  // namespace pushcert
