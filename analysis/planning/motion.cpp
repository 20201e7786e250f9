#include "analysis/planning/motion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pushcert {

const char* to_string(PusherKind k) {
  switch (k) {
    case PusherKind::kOmni: return "omni";
    case PusherKind::kCar: return "car";
    case PusherKind::kArm: return "arm";
  }
  return "?";
}

const char* to_string(CollisionMode m) { return m == CollisionMode::kDisk ? "disk" : "exact"; }

double wrap_angle(double a) {
  a = std::fmod(a, 2 * M_PI);
  if (a > M_PI) a -= 2 * M_PI;
  if (a <= -M_PI) a += 2 * M_PI;
  return a;
}

namespace {

struct Circle2 {
  double x, y, r;
};

bool encloses(const Circle2& c, const std::vector<double>& xs, const std::vector<double>& ys) {
  for (std::size_t i = 0; i < xs.size(); ++i)
    if (std::hypot(xs[i] - c.x, ys[i] - c.y) > c.r * (1 + 1e-12) + 1e-12) return false;
  return true;
}

// The smallest disk enclosing a handful of points: the best circle through two or three
// of them that encloses all (O(n^4), n is the vertex count of slider and pusher).
Circle2 smallest_disk(const std::vector<double>& xs, const std::vector<double>& ys) {
  const std::size_t n = xs.size();
  Circle2 best{xs[0], ys[0], INFINITY};
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      Circle2 c{(xs[i] + xs[j]) / 2, (ys[i] + ys[j]) / 2, std::hypot(xs[i] - xs[j], ys[i] - ys[j]) / 2};
      if (c.r < best.r && encloses(c, xs, ys)) best = c;
      for (std::size_t k = j + 1; k < n; ++k) {
        const double ax = xs[i], ay = ys[i], bx = xs[j], by = ys[j], cx = xs[k], cy = ys[k];
        const double d = 2 * (ax * (by - cy) + bx * (cy - ay) + cx * (ay - by));
        if (std::abs(d) < 1e-12) continue;
        const double a2 = ax * ax + ay * ay, b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
        Circle2 t{(a2 * (by - cy) + b2 * (cy - ay) + c2 * (ay - by)) / d,
                  (a2 * (cx - bx) + b2 * (ax - cx) + c2 * (bx - ax)) / d, 0};
        t.r = std::hypot(ax - t.x, ay - t.y);
        if (t.r < best.r && encloses(t, xs, ys)) best = t;
      }
    }
  if (n == 1) best.r = 0;
  return best;
}

// A rational q with 0 < q <= sqrt(s) and q close to it (s > 0).
Rational sqrt_lower_bound(const Rational& s) {
  Rational q(std::sqrt(to_double(s)) * (1 - 1e-12));
  while (q * q > s) q = q * Rational(999999, 1000000);
  return q;
}

}  // namespace

MovingShape moving_shape(const Scene& scene) {
  MovingShape m;
  m.slider = scene.slider_case.slider.vertices();
  m.pusher = scene.pusher.polygon;
  for (const auto* poly : {&m.slider, &m.pusher})
    for (const Vec2& p : *poly) {
      m.hull_x.push_back(to_double(p.x));
      m.hull_y.push_back(to_double(p.y));
    }
  const Circle2 c = smallest_disk(m.hull_x, m.hull_y);
  m.disk_center[0] = c.x;
  m.disk_center[1] = c.y;
  m.disk_radius = c.r * (1 + 1e-9) + 1e-9;
  return m;
}

void unit_twist(const Vec3& d, const MovingShape& shape, double out[3]) {
  const double vx = to_double(d.x), vy = to_double(d.y), w = to_double(d.z);
  double fastest = 0;
  for (std::size_t i = 0; i < shape.hull_x.size(); ++i)
    fastest = std::max(fastest, std::hypot(vx - w * shape.hull_y[i], vy + w * shape.hull_x[i]));
  if (!(fastest > 0)) throw std::invalid_argument("unit_twist: zero direction");
  out[0] = vx / fastest;
  out[1] = vy / fastest;
  out[2] = w / fastest;
}

std::vector<ContactControls> plan_controls(const Scene& scene, const std::vector<ContactStable>& stable,
                                           const MovingShape& shape, const IndividuallyStable& individually_stable) {
  std::vector<ContactControls> out;
  for (std::size_t k : scene.pusher.contacts) {
    const ContactSpec& spec = scene.slider_case.contacts.at(k);
    if (spec.type != ContactSpec::Type::kLine || !stable.at(k).region)
      throw std::invalid_argument("contact \"" + spec.id + "\" is not a line contact");
    const StableRegion& region = *stable[k].region;
    if (region.empty()) throw std::invalid_argument("Stable finds no pushing direction for contact \"" + spec.id + "\"");
    ContactControls cc;
    cc.contact = k;
    std::vector<Vec3> extra;
    if (scene.pusher.kind == PusherKind::kCar) {
      const Vec2& n = scene.pusher.heading;
      const Vec2& a = scene.pusher.axle;
      const Rational k_turn = sqrt_lower_bound(squared_length(n)) / scene.pusher.min_turning_radius;
      const Vec3 left{n.x + k_turn * a.y, n.y - k_turn * a.x, k_turn};
      const Vec3 right{n.x - k_turn * a.y, n.y + k_turn * a.x, -k_turn};
      const Vec3 straight = primitive(Vec3{n.x, n.y, Rational(0)});
      if (individually_stable) {
        // The family (n.x + t a.y, n.y - t a.x, t), t from -k_turn to k_turn: the
        // extreme individually stable members span the usable set.
        std::vector<Vec3> members;
        for (int j = 0; j <= kCarFamilySamples; ++j) {
          const Rational t = k_turn * Rational(2 * j - kCarFamilySamples) / Rational(kCarFamilySamples);
          const Vec3 d{n.x + t * a.y, n.y - t * a.x, t};
          if (individually_stable(k, d)) members.push_back(d);
        }
        if (!members.empty()) cc.usable = PolyhedralCone::FromGenerators({members.front(), members.back()});
        if (individually_stable(k, straight)) extra.push_back(straight);
      } else {
        std::vector<Vec3> h = region.cone.halfspaces();
        const PolyhedralCone sector = PolyhedralCone::FromGenerators({left, right});
        for (const Vec3& s : sector.halfspaces()) h.push_back(s);
        cc.usable = PolyhedralCone::FromHalfspaces(h);
        if (region.cone.contains(straight)) extra.push_back(straight);
      }
      if (cc.usable.empty())
        throw std::invalid_argument("the car cannot push stably from contact \"" + spec.id +
                                    "\" (no stable direction within its turning radius)");
    } else {
      cc.usable = region.cone;
    }
    for (const Vec3& r : cc.usable.rays()) {
      PlanControl c;
      c.contact = k;
      c.direction = r;
      unit_twist(r, shape, c.twist);
      cc.controls.push_back(c);
    }
    for (const Vec3& e : extra) {
      if (std::any_of(cc.controls.begin(), cc.controls.end(), [&](const PlanControl& c) { return c.direction == e; }))
        continue;
      PlanControl c;
      c.contact = k;
      c.direction = e;
      c.role = "straight";
      unit_twist(e, shape, c.twist);
      cc.controls.push_back(c);
    }
    out.push_back(std::move(cc));
  }
  return out;
}

std::vector<ContactControls> tiered_controls(const std::vector<ContactControls>& lower,
                                             const std::vector<ContactControls>& upper) {
  if (lower.size() != upper.size())
    throw std::invalid_argument("tiered_controls: the two control sets are of different contacts");
  int top = 0;
  for (const ContactControls& cc : lower)
    for (const PlanControl& c : cc.controls) top = std::max(top, c.tier);
  std::vector<ContactControls> out;
  for (std::size_t i = 0; i < lower.size(); ++i) {
    if (lower[i].contact != upper[i].contact)
      throw std::invalid_argument("tiered_controls: the two control sets are of different contacts");
    ContactControls cc = lower[i];
    std::vector<Vec3> rays = lower[i].usable.rays();
    for (const Vec3& r : upper[i].usable.rays()) rays.push_back(r);
    cc.usable = PolyhedralCone::FromGenerators(rays);
    for (const PlanControl& u : upper[i].controls) {
      if (std::any_of(lower[i].controls.begin(), lower[i].controls.end(),
                      [&](const PlanControl& c) { return c.direction == u.direction; }))
        continue;
      PlanControl c = u;
      c.tier = top + 1;
      cc.controls.push_back(c);
    }
    out.push_back(std::move(cc));
  }
  return out;
}

StepDisplacement step_displacement(const double t[3], double s) {
  const double vx = t[0], vy = t[1], w = t[2];
  StepDisplacement d;
  d.dtheta = w * s;
  if (std::abs(d.dtheta) < 1e-14) {
    d.dx = vx * s;
    d.dy = vy * s;
    return d;
  }
  const double sn = std::sin(d.dtheta), h = std::sin(d.dtheta / 2), omc = 2 * h * h;  // 1 - cos
  d.dx = (vx * sn - vy * omc) / w;
  d.dy = (vx * omc + vy * sn) / w;
  return d;
}

Pose apply(const Pose& q, const StepDisplacement& d) {
  const double c = std::cos(q.theta), s = std::sin(q.theta);
  return {q.x + c * d.dx - s * d.dy, q.y + s * d.dx + c * d.dy, q.theta + d.dtheta};
}

Pose advance(const Pose& q, const double t[3], double s) { return apply(q, step_displacement(t, s)); }

}  // namespace pushcert
