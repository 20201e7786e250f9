#include "geometry/slider.h"

#include <gmp.h>

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "geometry/polygon.h"

namespace pushcert {

Slider::Slider(const std::vector<Vec2>& vertices_case, const std::optional<Vec2>& cof_case,
               const std::optional<SupportRegion>& support_case) {
  const PolygonCheck check = check_simple_polygon(vertices_case);
  if (check.defect != PolygonDefect::kNone)
    throw std::invalid_argument("Slider: " + check.describe());
  build(vertices_case, cof_case ? *cof_case : area_centroid(vertices_case), support_case, nullptr);
}

Slider::Slider(Validated, const PolygonCheck& check, std::vector<Vec2> vertices_case, const Vec2& cof_case,
               const std::optional<SupportRegion>& support_case) {
  if (check.defect != PolygonDefect::kNone || check.hull.empty())
    throw std::invalid_argument("Slider: the polygon check given is not of a simple polygon");
  build(std::move(vertices_case), cof_case, support_case, &check);
}

namespace {

// The points moved by -offset, each coordinate one mpq_sub into a fresh Rational: a
// Rational's storage may be shared with copies elsewhere (reference counted), so it
// is never changed in place. The storage each old value frees is what the next new
// one takes.
void shift(std::vector<Vec2>* points, const Vec2& offset) {
  for (Vec2& p : *points) {
    Rational x, y;
    mpq_sub(x.mpq(), p.x.mpq(), offset.x.mpq());
    mpq_sub(y.mpq(), p.y.mpq(), offset.y.mpq());
    p.x = std::move(x);
    p.y = std::move(y);
  }
}

}  // namespace

bool in_support_region(const SupportRegion& region, const Vec2& p) {
  if (region.kind == SupportRegion::Kind::kPoints)
    return std::find(region.vertices.begin(), region.vertices.end(), p) != region.vertices.end();
  if (locate_in_polygon(region.vertices, p) == Location::kOutside) return false;
  for (const std::vector<Vec2>& h : region.holes)
    if (locate_in_polygon(h, p) == Location::kInside) return false;
  return true;
}

void Slider::build(std::vector<Vec2> vertices_case, const Vec2& cof_case,
                   const std::optional<SupportRegion>& support_case, const PolygonCheck* check) {
  const bool checked = check != nullptr;
  cof_case_ = cof_case;
  ccw_ = checked ? check->orientation > 0 : sign(twice_signed_area(vertices_case)) > 0;
  support_is_slider_ = !support_case;
  std::vector<Vec2>& vertices = support_is_slider_ ? support_.vertices : vertices_;
  std::vector<ApproxPoint>& approx = support_is_slider_ ? support_approx_ : vertices_approx_;
  vertices = std::move(vertices_case);
  shift(&vertices, cof_case_);
  approx = approximate_points(vertices);
  hull_ = checked ? check->hull : convex_hull_indices(vertices);
  if (support_case) {
    support_.kind = support_case->kind;
    support_.vertices = support_case->vertices;
    shift(&support_.vertices, cof_case_);
    support_.holes = support_case->holes;
    for (std::vector<Vec2>& h : support_.holes) shift(&h, cof_case_);
    if (support_.vertices.empty()) throw std::invalid_argument("Slider: the support region is empty");
    if (support_.kind == SupportRegion::Kind::kPolygon && !checked) {
      const PolygonCheck sc = check_simple_polygon(support_.vertices);
      if (sc.defect != PolygonDefect::kNone)
        throw std::invalid_argument("Slider: support polygon: " + sc.describe());
    }
    support_approx_ = approximate_points(support_.vertices);
  } else {
    support_.kind = SupportRegion::Kind::kPolygon;
  }
  // On the hull's boundary all support friction would act on one line (Theorem 6's
  // proof): a degenerate distribution Stable does not model.
  if (!checked) {
    const Location cof_where =
        support_case ? locate_in_convex_hull(support_.vertices, Vec2{}) : locate_in_hull(vertices, hull_, Vec2{});
    if (cof_where != Location::kInside)
      throw std::invalid_argument(
          "Slider: the center of friction must lie inside the support region's convex hull");
  }
  r2_ = squared_length(support_.vertices[farthest_point(support_.vertices, support_approx_)]);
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

Extremes Slider::support_extremes(const Vec2& d) const {
  return extreme_points(support_.vertices, support_approx_, d);
}
Rational Slider::support_min(const Vec2& d) const {
  return dot(support_.vertices[support_extremes(d).min], d);
}
Rational Slider::support_max(const Vec2& d) const {
  return dot(support_.vertices[support_extremes(d).max], d);
}
Rational Slider::slider_min(const Vec2& d) const {
  return dot(vertices()[extreme_points(vertices(), vertices_approx(), d).min], d);
}
Rational Slider::slider_max(const Vec2& d) const {
  return dot(vertices()[extreme_points(vertices(), vertices_approx(), d).max], d);
}

Vec2 Slider::edge_inward_normal(int i) const {
  const std::vector<Vec2>& v = vertices();
  const int n = static_cast<int>(v.size());
  if (i < 0 || i >= n) throw std::invalid_argument("Slider: edge index out of range");
  const Vec2 e = v[(i + 1) % n] - v[i];
  return ccw_ ? perp(e) : -perp(e);
}

std::optional<HullEdge> Slider::hull_edge_containing(const Vec2& p, const Vec2& q) const {
  const std::size_t n = hull_.size();
  const std::vector<Vec2>& v = vertices();
  const std::vector<ApproxPoint>& va = vertices_approx();
  const ApproxPoint ap{Bounded::From(p.x), Bounded::From(p.y)}, aq{Bounded::From(q.x), Bounded::From(q.y)};
  // An end that is the very vertex a or b (an edge contact's ends are the slider's own
  // vertices) is on the line and on the segment without arithmetic.
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const Vec2& a = v[hull_[i]];
    const Vec2& b = v[hull_[j]];
    auto end = [&](const Vec2& x) { return &x == &a || &x == &b; };
    if ((!end(p) && orientation(a, b, p, va[hull_[i]], va[hull_[j]], ap) != 0) ||
        (!end(q) && orientation(a, b, q, va[hull_[i]], va[hull_[j]], aq) != 0))
      continue;
    if ((end(p) || sign(dot(p - a, p - b)) <= 0) && (end(q) || sign(dot(q - a, q - b)) <= 0))
      return HullEdge{a, b, perp(b - a)};
  }
  return std::nullopt;
}

}  // namespace pushcert
