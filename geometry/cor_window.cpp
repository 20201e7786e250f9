#include "geometry/cor_window.h"

namespace pushcert {

namespace {

Rational rmin(const Rational& a, const Rational& b) { return b < a ? b : a; }
Rational rmax(const Rational& a, const Rational& b) { return a < b ? b : a; }

/// A closed half-plane { p : a*p.x + b*p.y + c >= 0 } of the COR plane.
struct HalfPlane {
  Rational a, b, c;
  Rational eval(const Vec2& p) const { return a * p.x + b * p.y + c; }
};

/// One Sutherland-Hodgman step: the part of the convex polygon `poly` in `h`. Exact,
/// so the clipped region's vertices are exactly Stable's rotation centers.
std::vector<Vec2> clip(const std::vector<Vec2>& poly, const HalfPlane& h) {
  std::vector<Vec2> out;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& p = poly[i];
    const Vec2& q = poly[(i + 1) % n];
    const Rational fp = h.eval(p), fq = h.eval(q);
    if (sign(fp) >= 0) out.push_back(p);
    if (sign(fp) * sign(fq) < 0) out.push_back(p + (fp / (fp - fq)) * (q - p));
  }
  return out;
}

/// Twice the signed area of a polygon; zero for the degenerate clips (a segment or a
/// point where the region only touches the window), which have no area to draw.
Rational twice_area(const std::vector<Vec2>& poly) {
  Rational s(0);
  for (std::size_t i = 0; i < poly.size(); ++i) s += cross(poly[i], poly[(i + 1) % poly.size()]);
  return s;
}

}  // namespace

SliderBox slider_box(const Slider& slider) {
  SliderBox box;
  const Vec2 ex{Rational(1), Rational(0)}, ey{Rational(0), Rational(1)};
  // The COF (the origin) is inside the box from the start.
  box.xmin = box.xmax = box.ymin = box.ymax = Rational(0);
  for (const auto* set : {&slider.vertices(), &slider.support().vertices}) {
    const std::vector<ApproxPoint>& approx =
        set == &slider.vertices() ? slider.vertices_approx() : slider.support_approx();
    const Extremes x = extreme_points(*set, approx, ex), y = extreme_points(*set, approx, ey);
    box.xmin = rmin(box.xmin, (*set)[x.min].x);
    box.xmax = rmax(box.xmax, (*set)[x.max].x);
    box.ymin = rmin(box.ymin, (*set)[y.min].y);
    box.ymax = rmax(box.ymax, (*set)[y.max].y);
  }
  box.radius2 =
      rmax(Rational(0), squared_length(slider.vertices()[farthest_point(slider.vertices(), slider.vertices_approx())]));
  return box;
}

bool is_far_center(const Vec2& cor, const Rational& radius2) { return Rational(36) * radius2 < squared_length(cor); }

CorWindow stable_cor_window(const SliderBox& box, const StableRegion& region) {
  Rational xmin = box.xmin, xmax = box.xmax, ymin = box.ymin, ymax = box.ymax;
  for (const ExtremalDirection& d : region.extremal)
    if (d.cor && !is_far_center(*d.cor, box.radius2)) {
      xmin = rmin(xmin, d.cor->x);
      xmax = rmax(xmax, d.cor->x);
      ymin = rmin(ymin, d.cor->y);
      ymax = rmax(ymax, d.cor->y);
    }
  const Rational extent = rmax(xmax - xmin, ymax - ymin);  // > 0: the slider has area
  CorWindow w;
  w.side = Rational(3, 2) * extent;
  const Rational half(1, 2);
  w.xmin = half * (xmin + xmax) - half * w.side;
  w.ymin = half * (ymin + ymax) - half * w.side;
  return w;
}

bool in_window(const CorWindow& w, const Vec2& p) {
  return !(p.x < w.xmin) && !(w.xmax() < p.x) && !(p.y < w.ymin) && !(w.ymax() < p.y);
}

std::vector<Vec2> rotation_centers_in_window(const PolyhedralCone& cone, const CorWindow& w, bool ccw) {
  if (cone.dimension() < 3) return {};
  std::vector<Vec2> poly = {{w.xmin, w.ymin}, {w.xmax(), w.ymin}, {w.xmax(), w.ymax()}, {w.xmin, w.ymax()}};
  for (const Vec3& n : cone.halfspaces()) {
    HalfPlane h{-n.y, n.x, n.z};
    if (!ccw) h = {-h.a, -h.b, -h.c};
    poly = clip(poly, h);
    if (poly.empty()) return {};
  }
  if (sign(twice_area(poly)) == 0) return {};
  return poly;
}

}  // namespace pushcert
