#include "analysis/controllability/control_system.h"

#include <stdexcept>

namespace pushcert {

namespace {

void require_unit(const Rational& c, const Rational& s) {
  if (c * c + s * s != Rational(1))
    throw std::invalid_argument("control system: (cos, sin) must satisfy c^2 + s^2 = 1");
}

// dX/dtheta for body velocity v at orientation (c, s).
Vec3 d_theta(const Vec3& v, const Rational& c, const Rational& s) {
  return {-v.x * s - v.y * c, v.x * c - v.y * s, Rational(0)};
}

}  // namespace

Vec3 vector_field(const Vec3& v, const Rational& c, const Rational& s) {
  require_unit(c, s);
  return {c * v.x - s * v.y, s * v.x + c * v.y, v.z};
}

Vec3 lie_bracket(const Vec3& v1, const Vec3& v2, const Rational& c, const Rational& s) {
  require_unit(c, s);
  // [X, Y] = (dY/dq) X - (dX/dq) Y; only the theta column of dX/dq is nonzero and the
  // theta component of X_u is w_u.
  return v1.z * d_theta(v2, c, s) - v2.z * d_theta(v1, c, s);
}

Rational accessibility_determinant(const Vec3& v1, const Vec3& v2) {
  const Rational a = v2.z * v1.x - v1.z * v2.x;
  const Rational b = v2.z * v1.y - v1.z * v2.y;
  return a * a + b * b;
}

}  // namespace pushcert
