#include "analysis/pose.h"

#include <algorithm>
#include <cmath>

namespace pushcert {

PlanePoint rotated(double a, const PlanePoint& p) {
  return {std::cos(a) * p.x - std::sin(a) * p.y, std::sin(a) * p.x + std::cos(a) * p.y};
}

PlanePoint world_point(const Pose& q, const PlanePoint& r) {
  const PlanePoint d = rotated(q.theta, r);
  return {q.x + d.x, q.y + d.y};
}

Pose integrate(const Pose& q, const Vec3& v, double t) {
  const double vx = to_double(v.x), vy = to_double(v.y), w = to_double(v.z);
  if (sign(v.z) == 0) {
    const PlanePoint d = rotated(q.theta, {vx * t, vy * t});
    return {q.x + d.x, q.y + d.y, q.theta};
  }
  const PlanePoint r{-vy / w, vx / w};  // the rotation center, slider frame
  const PlanePoint c = world_point(q, r);  // it stays fixed in the world
  Pose out{0, 0, q.theta + w * t};
  const PlanePoint back = rotated(out.theta, r);
  out.x = c.x - back.x;
  out.y = c.y - back.y;
  return out;
}

double wrapped_angle(double a) {
  constexpr double kTwoPi = 2 * M_PI;
  a = std::fmod(a + M_PI, kTwoPi);
  if (a < 0) a += kTwoPi;
  return a - M_PI;
}

double pose_error(const Pose& a, const Pose& b) {
  return std::max(std::hypot(a.x - b.x, a.y - b.y), std::abs(wrapped_angle(a.theta - b.theta)));
}

}  // namespace pushcert
