#include "geometry/slider.h"

#include <stdexcept>

#include "geometry/polygon.h"

namespace pushcert {

namespace {

Rational min_dot(const std::vector<Vec2>& pts, const Vec2& d) {
  Rational best = dot(pts.front(), d);
  for (const Vec2& p : pts) {
    const Rational v = dot(p, d);
    if (v < best) best = v;
  }
  return best;
}

Rational max_dot(const std::vector<Vec2>& pts, const Vec2& d) {
  Rational best = dot(pts.front(), d);
  for (const Vec2& p : pts) {
    const Rational v = dot(p, d);
    if (v > best) best = v;
  }
  return best;
}

}  // namespace

Slider::Slider(const std::vector<Vec2>& vertices_case, const std::optional<Vec2>& cof_case,
               const std::optional<SupportRegion>& support_case) {
  const PolygonCheck check = check_simple_polygon(vertices_case);
  if (check.defect != PolygonDefect::kNone)
    throw std::invalid_argument("Slider: " + check.describe());
  cof_case_ = cof_case ? *cof_case : area_centroid(vertices_case);
  ccw_ = sign(twice_signed_area(vertices_case)) > 0;
  for (const Vec2& p : vertices_case) vertices_.push_back(p - cof_case_);
  hull_ = convex_hull(vertices_);
  if (support_case) {
    support_.kind = support_case->kind;
    for (const Vec2& p : support_case->vertices) support_.vertices.push_back(p - cof_case_);
    if (support_.vertices.empty()) throw std::invalid_argument("Slider: the support region is empty");
    if (support_.kind == SupportRegion::Kind::kPolygon) {
      const PolygonCheck sc = check_simple_polygon(support_.vertices);
      if (sc.defect != PolygonDefect::kNone)
        throw std::invalid_argument("Slider: support polygon: " + sc.describe());
    }
  } else {
    support_.kind = SupportRegion::Kind::kPolygon;
    support_.vertices = vertices_;
  }
  // On the hull's boundary all support friction would act on one line (Theorem 6's
  // proof): a degenerate distribution Stable does not model.
  if (locate_in_convex_hull(support_.vertices, Vec2{}) != Location::kInside)
    throw std::invalid_argument(
        "Slider: the center of friction must lie inside the support region's convex hull");
  r2_ = Rational(0);
  for (const Vec2& p : support_.vertices) {
    const Rational d = squared_length(p);
    if (d > r2_) r2_ = d;
  }
  if (sign(r2_) == 0)
    throw std::invalid_argument("Slider: the support region is the center of friction alone");
}

Slider::Slider(const Circle& circle_case, const std::optional<Vec2>& cof_case) {
  if (sign(circle_case.radius) <= 0) throw std::invalid_argument("Slider: the radius must be positive");
  cof_case_ = cof_case ? *cof_case : circle_case.center;
  const Circle c{circle_case.center - cof_case_, circle_case.radius};
  if (!(squared_length(c.center) < c.radius * c.radius))
    throw std::invalid_argument("Slider: the center of friction must lie inside the disk");
  circle_ = c;
}

const Rational& Slider::r2() const {
  if (circle_) throw std::logic_error("Slider: r^2 is not defined for a disk slider");
  return r2_;
}

Rational Slider::support_min(const Vec2& d) const { return min_dot(support_.vertices, d); }
Rational Slider::support_max(const Vec2& d) const { return max_dot(support_.vertices, d); }
Rational Slider::slider_min(const Vec2& d) const { return min_dot(vertices_, d); }
Rational Slider::slider_max(const Vec2& d) const { return max_dot(vertices_, d); }

Vec2 Slider::edge_inward_normal(int i) const {
  const int n = static_cast<int>(vertices_.size());
  if (i < 0 || i >= n) throw std::invalid_argument("Slider: edge index out of range");
  const Vec2 e = vertices_[(i + 1) % n] - vertices_[i];
  return ccw_ ? perp(e) : -perp(e);
}

std::optional<HullEdge> Slider::hull_edge_containing(const Vec2& p, const Vec2& q) const {
  const std::size_t n = hull_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = hull_[i];
    const Vec2& b = hull_[(i + 1) % n];
    if (on_segment(a, b, p) && on_segment(a, b, q)) return HullEdge{a, b, perp(b - a)};
  }
  return std::nullopt;
}

}  // namespace pushcert
