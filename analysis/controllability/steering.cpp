#include "analysis/controllability/steering.h"

#include <cmath>
#include <stdexcept>

namespace pushcert {

namespace {

constexpr double kTwoPi = 2 * M_PI;

// The nonnegative angle that turns by `delta` (mod 2 pi) in the sense s = +-1.
double turn(double delta, int s) {
  double a = std::fmod(s > 0 ? delta : -delta, kTwoPi);
  if (a < 0) a += kTwoPi;
  return a;
}

struct Twist {
  Vec3 exact;
  double vx, vy, w;
  PlanePoint cor() const { return {-vy / w, vx / w}; }
  int sense() const { return w > 0 ? 1 : -1; }
};

Twist twist(const Vec3& v) { return {v, to_double(v.x), to_double(v.y), to_double(v.z)}; }

class PlanBuilder {
 public:
  explicit PlanBuilder(const Twist (&t)[2]) : t_(t) {}
  // Turns by the signed angle delta (mod 2 pi) with rotation control k.
  void rotate(std::size_t k, double delta) {
    const double angle = turn(delta, t_[k].sense());
    add(k, angle, angle / std::abs(t_[k].w));
  }
  void translate(std::size_t k, double distance) { add(k, distance, distance / std::hypot(t_[k].vx, t_[k].vy)); }
  std::vector<PushSegment> take() { return std::move(plan_); }

 private:
  // A push that turns or moves the slider by a negligible `amount` (an angle or a
  // distance) is left out. Its time is no measure of that: directions are not
  // normalised, and a twist with large components covers a whole turn in a tiny time.
  void add(std::size_t k, double amount, double t) {
    if (!(amount > 1e-12)) return;
    if (!plan_.empty() && plan_.back().control == k) {
      plan_.back().t += t;
      return;
    }
    plan_.push_back({k, t_[k].exact, t});
  }
  const Twist (&t_)[2];
  std::vector<PushSegment> plan_;
};

}  // namespace

Pose integrate(const Pose& start, const std::vector<PushSegment>& plan) {
  Pose q = start;
  for (const PushSegment& s : plan) q = integrate(q, s.v, s.t);
  return q;
}

std::vector<PushSegment> steer(const Vec3& v1, const Vec3& v2, const Pose& start, const Pose& goal) {
  if (sign(v1.z) == 0 && sign(v2.z) == 0)
    throw std::invalid_argument("steer: both directions are translations (Prop. 2 needs a rotation)");
  if (is_zero(cross(v1, v2))) throw std::invalid_argument("steer: the two directions are parallel");
  const Twist t[2] = {twist(v1), twist(v2)};
  PlanBuilder plan(t);
  if (sign(v1.z) == 0 || sign(v2.z) == 0) {
    // Fig. 4: in the frame at R = COR(rotation) the rotation spins in place: turn until
    // the translation points at the goal's R, translate, turn to the goal orientation.
    const std::size_t k = sign(v1.z) != 0 ? 0 : 1, j = 1 - k;
    const PlanePoint r = t[k].cor();
    const PlanePoint from = world_point(start, r), to = world_point(goal, r);
    const double dx = to.x - from.x, dy = to.y - from.y, dist = std::hypot(dx, dy);
    if (dist == 0) {
      plan.rotate(k, goal.theta - start.theta);
      return plan.take();
    }
    const double heading = std::atan2(dy, dx) - std::atan2(t[j].vy, t[j].vx);
    plan.rotate(k, heading - start.theta);
    plan.translate(j, dist);
    plan.rotate(k, goal.theta - heading);
    return plan.take();
  }
  // Fig. 5: rotating about R1 by a and then about R2 by -a translates the slider by
  // u - R(a) u, u = R(theta)(R1 - R2): a circle through the start. The reverse order
  // gives -u + R(b) u; one of each reaches any offset w with |w| <= 2|u|, so the offset
  // that brings R1 over the goal's R1 is split into n such steps. A last rotation about
  // R1 reaches the goal orientation.
  const PlanePoint r1 = t[0].cor(), r2 = t[1].cor();
  const PlanePoint from = world_point(start, r1), to = world_point(goal, r1);
  const PlanePoint tau{to.x - from.x, to.y - from.y};
  const PlanePoint u = rotated(start.theta, {r1.x - r2.x, r1.y - r2.y});
  const double rho = std::hypot(u.x, u.y), len = std::hypot(tau.x, tau.y);
  if (len > 0) {
    const int n = std::max(1, static_cast<int>(std::ceil(len / (2 * rho))));
    const PlanePoint w{tau.x / n, tau.y / n};
    const double l = len / n;
    const double h = std::sqrt(std::max(0.0, rho * rho - l * l / 4));
    const PlanePoint m{-w.y / l * h, w.x / l * h};  // midpoint of A and B, perpendicular to w
    const double base = std::atan2(u.y, u.x);
    const double a = std::atan2(m.y - w.y / 2, m.x - w.x / 2) - base;  // A = R(a) u
    const double b = std::atan2(m.y + w.y / 2, m.x + w.x / 2) - base;  // B = R(b) u
    for (int step = 0; step < n; ++step) {
      plan.rotate(0, a);
      plan.rotate(1, -a);
      plan.rotate(1, b);
      plan.rotate(0, -b);
    }
  }
  plan.rotate(0, goal.theta - start.theta);
  return plan.take();
}

}  // namespace pushcert
