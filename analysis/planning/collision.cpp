#include "analysis/planning/collision.h"

#include <algorithm>
#include <cmath>

#include "geometry/polygon.h"

namespace pushcert {

namespace {

// Margin on squared distances within which the double evaluation defers to the exact one.
// Coordinates are at most 10^4 in magnitude (scene reader), so differences are at most
// 2 10^4 and the rounding error of a squared distance is below 10^-7.
constexpr double kFilterMargin = 1e-6;

double seg_point_d2(double ax, double ay, double bx, double by, double px, double py) {
  const double ux = bx - ax, uy = by - ay, l2 = ux * ux + uy * uy;
  double t = l2 > 0 ? ((px - ax) * ux + (py - ay) * uy) / l2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  const double dx = ax + t * ux - px, dy = ay + t * uy - py;
  return dx * dx + dy * dy;
}

double orient(double ax, double ay, double bx, double by, double cx, double cy) {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

double seg_seg_d2(double ax, double ay, double bx, double by, double cx, double cy, double dx, double dy) {
  const double o1 = orient(ax, ay, bx, by, cx, cy), o2 = orient(ax, ay, bx, by, dx, dy);
  const double o3 = orient(cx, cy, dx, dy, ax, ay), o4 = orient(cx, cy, dx, dy, bx, by);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return 0;
  return std::min({seg_point_d2(ax, ay, bx, by, cx, cy), seg_point_d2(ax, ay, bx, by, dx, dy),
                   seg_point_d2(cx, cy, dx, dy, ax, ay), seg_point_d2(cx, cy, dx, dy, bx, by)});
}

bool inside(const std::vector<double>& xs, const std::vector<double>& ys, double px, double py) {
  bool in = false;
  const std::size_t n = xs.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    if ((ys[i] > py) != (ys[j] > py)) {
      const double x = xs[j] + (py - ys[j]) * (xs[i] - xs[j]) / (ys[i] - ys[j]);
      if (px < x) in = !in;
    }
  }
  return in;
}

Rational point_segment_d2(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 u = b - a;
  const Rational l2 = squared_length(u);
  Rational t = dot(p - a, u) / l2;
  if (t < 0) t = 0;
  if (t > 1) t = 1;
  return squared_length(a + t * u - p);
}

}  // namespace

Rational squared_segment_distance(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1) {
  const int o1 = orientation(a0, a1, b0), o2 = orientation(a0, a1, b1);
  const int o3 = orientation(b0, b1, a0), o4 = orientation(b0, b1, a1);
  if (o1 * o2 < 0 && o3 * o4 < 0) return Rational(0);
  if ((o1 == 0 && on_segment(a0, a1, b0)) || (o2 == 0 && on_segment(a0, a1, b1)) ||
      (o3 == 0 && on_segment(b0, b1, a0)) || (o4 == 0 && on_segment(b0, b1, a1)))
    return Rational(0);
  Rational best = point_segment_d2(a0, a1, b0);
  for (const Rational& d : {point_segment_d2(a0, a1, b1), point_segment_d2(b0, b1, a0), point_segment_d2(b0, b1, a1)})
    if (d < best) best = d;
  return best;
}

PlanCollider::PlanCollider(const Scene& scene, const MovingShape& shape)
    : mode_(scene.collision), wmin_(scene.workspace_min), wmax_(scene.workspace_max), shape_(&shape) {
  wmin_d_[0] = to_double(wmin_.x);
  wmin_d_[1] = to_double(wmin_.y);
  wmax_d_[0] = to_double(wmax_.x);
  wmax_d_[1] = to_double(wmax_.y);
  for (const auto& o : scene.obstacles) {
    Poly p;
    p.exact = o;
    for (const Vec2& v : o) {
      p.x.push_back(to_double(v.x));
      p.y.push_back(to_double(v.y));
    }
    p.min_x = *std::min_element(p.x.begin(), p.x.end());
    p.max_x = *std::max_element(p.x.begin(), p.x.end());
    p.min_y = *std::min_element(p.y.begin(), p.y.end());
    p.max_y = *std::max_element(p.y.begin(), p.y.end());
    obstacles_.push_back(std::move(p));
  }
  moving_.push_back(&shape.slider);
  if (!shape.pusher.empty()) moving_.push_back(&shape.pusher);
}

bool PlanCollider::clear(const Pose& q, double clearance) const {
  const double grow = clearance + kPoseSlack;
  const double c = std::cos(q.theta), s = std::sin(q.theta);
  const Rational grow_exact(grow);
  const Rational grow2 = grow_exact * grow_exact;
  const double thr = grow * grow;
  for (const std::vector<Vec2>* poly : moving_) {
    const std::size_t n = poly->size();
    std::vector<double> xs(n), ys(n);
    double lo_x = INFINITY, lo_y = INFINITY, hi_x = -INFINITY, hi_y = -INFINITY;
    for (std::size_t i = 0; i < n; ++i) {
      const double px = to_double((*poly)[i].x), py = to_double((*poly)[i].y);
      xs[i] = q.x + c * px - s * py;
      ys[i] = q.y + s * px + c * py;
      lo_x = std::min(lo_x, xs[i]);
      hi_x = std::max(hi_x, xs[i]);
      lo_y = std::min(lo_y, ys[i]);
      hi_y = std::max(hi_y, ys[i]);
    }
    // Walls: the open workspace shrunk by `grow` must contain every vertex.
    for (std::size_t i = 0; i < n; ++i) {
      const double g[4] = {xs[i] - wmin_d_[0], ys[i] - wmin_d_[1], wmax_d_[0] - xs[i], wmax_d_[1] - ys[i]};
      for (int k = 0; k < 4; ++k) {
        if (g[k] > grow + 1e-7) continue;
        if (g[k] < grow - 1e-7) return false;
        const Rational X(xs[i]), Y(ys[i]);
        const Rational ge[4] = {X - wmin_.x, Y - wmin_.y, wmax_.x - X, wmax_.y - Y};
        if (!(ge[k] > grow_exact)) return false;
      }
    }
    for (const Poly& o : obstacles_) {
      if (o.min_x > hi_x + grow + 1e-7 || o.max_x < lo_x - grow - 1e-7 || o.min_y > hi_y + grow + 1e-7 ||
          o.max_y < lo_y - grow - 1e-7)
        continue;
      const std::size_t m = o.x.size();
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t i2 = (i + 1) % n;
        for (std::size_t j = 0; j < m; ++j) {
          const std::size_t j2 = (j + 1) % m;
          const double d2 = seg_seg_d2(xs[i], ys[i], xs[i2], ys[i2], o.x[j], o.y[j], o.x[j2], o.y[j2]);
          if (d2 > thr + kFilterMargin) continue;
          if (d2 < thr - kFilterMargin) return false;
          const Rational e = squared_segment_distance({Rational(xs[i]), Rational(ys[i])},
                                                      {Rational(xs[i2]), Rational(ys[i2])}, o.exact[j], o.exact[j2]);
          if (!(e > grow2)) return false;
        }
      }
      // No edge within `grow`: the boundaries are disjoint and at least `grow` apart, so
      // the regions meet only if one contains the other (decided robustly away from edges).
      if (inside(o.x, o.y, xs[0], ys[0]) || inside(xs, ys, o.x[0], o.y[0])) return false;
    }
  }
  return true;
}

bool PlanCollider::disk_free(const Pose& q, double grow) const {
  return disk_free(q, std::cos(q.theta), std::sin(q.theta), grow);
}

bool PlanCollider::disk_free(const Pose& q, double c, double s, double grow) const {
  const double cx = q.x + c * shape_->disk_center[0] - s * shape_->disk_center[1];
  const double cy = q.y + s * shape_->disk_center[0] + c * shape_->disk_center[1];
  const double r = shape_->disk_radius + grow + 1e-7;
  if (cx - r <= wmin_d_[0] || cy - r <= wmin_d_[1] || cx + r >= wmax_d_[0] || cy + r >= wmax_d_[1]) return false;
  const double r2 = r * r;
  for (const Poly& o : obstacles_) {
    if (o.min_x > cx + r || o.max_x < cx - r || o.min_y > cy + r || o.max_y < cy - r) continue;
    const std::size_t m = o.x.size();
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t j2 = (j + 1) % m;
      if (seg_point_d2(o.x[j], o.y[j], o.x[j2], o.y[j2], cx, cy) <= r2) return false;
    }
    if (inside(o.x, o.y, cx, cy)) return false;
  }
  return true;
}

bool PlanCollider::sweep(const Pose& q, const double t[3], double s0, double s1, int depth) const {
  const double mid = (s0 + s1) / 2, half = (s1 - s0) / 2;
  const Pose m = advance(q, t, mid);
  if (clear(m, half)) return true;
  if (depth <= 0 || !clear(m, 0)) return false;
  return sweep(q, t, s0, mid, depth - 1) && sweep(q, t, mid, s1, depth - 1);
}

bool PlanCollider::sweep_free(const Pose& q, const double t[3], double s, int depth) const {
  return sweep(q, t, 0, s, depth);
}

bool PlanCollider::step_free(const Pose& q, const Pose& end, const double t[3], double s) const {
  return step_free(q, end, std::cos(end.theta), std::sin(end.theta), t, s);
}

bool PlanCollider::step_free(const Pose& q, const Pose& end, double ce, double se, const double t[3], double s) const {
  if (disk_free(end, ce, se, s)) return true;
  if (mode_ == CollisionMode::kDisk) return false;
  return sweep_free(q, t, s);
}

}  // namespace pushcert
