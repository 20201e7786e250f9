#include "geometry/velocity.h"

#include <stdexcept>

namespace pushcert {

MotionKind motion_kind(const Vec3& v) {
  if (is_zero(v)) throw std::invalid_argument("motion_kind: the zero twist has no direction");
  const int s = sign(v.z);
  return s > 0 ? MotionKind::kCounterclockwise
               : (s < 0 ? MotionKind::kClockwise : MotionKind::kTranslation);
}

const char* to_string(MotionKind kind) {
  switch (kind) {
    case MotionKind::kCounterclockwise:
      return "ccw";
    case MotionKind::kClockwise:
      return "cw";
    case MotionKind::kTranslation:
      return "translation";
  }
  return "unknown";
}

Vec2 rotation_center(const Vec3& v) {
  if (sign(v.z) == 0) throw std::invalid_argument("rotation_center: a translation has no center");
  return {-v.y / v.z, v.x / v.z};
}

Vec3 rotation_about(const Vec2& center, const Rational& w) {
  if (sign(w) == 0) throw std::invalid_argument("rotation_about: w must be nonzero");
  return {w * center.y, -w * center.x, w};
}

Vec2 point_velocity(const Vec3& v, const Vec2& x) {
  return {v.x - v.z * x.y, v.y + v.z * x.x};
}

}  // namespace pushcert
