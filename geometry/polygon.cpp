#include "geometry/polygon.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <algorithm>
#include <stdexcept>

namespace pushcert {

namespace {

using Kernel = CGAL::Simple_cartesian<Rational>;
using Point = Kernel::Point_2;

Point to_cgal(const Vec2& p) { return Point(p.x, p.y); }
Vec2 from_cgal(const Point& p) { return {p.x(), p.y()}; }

std::vector<Point> to_cgal(const std::vector<Vec2>& pts) {
  std::vector<Point> out;
  out.reserve(pts.size());
  for (const Vec2& p : pts) out.push_back(to_cgal(p));
  return out;
}

// Whether closed segments [a,b] and [c,d] share a point.
bool segments_meet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) ||
         (o3 == 0 && on_segment(c, d, a)) || (o4 == 0 && on_segment(c, d, b));
}

}  // namespace

int orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  return sign(cross(b - a, c - a));
}

bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  if (orientation(a, b, p) != 0) return false;
  return sign(dot(p - a, p - b)) <= 0;
}

std::string PolygonCheck::describe() const {
  switch (defect) {
    case PolygonDefect::kNone:
      return "a simple polygon";
    case PolygonDefect::kTooFewVertices:
      return "a polygon needs at least 3 vertices";
    case PolygonDefect::kRepeatedVertex:
      return "vertices " + std::to_string(first) + " and " + std::to_string(second) +
             " are the same point";
    case PolygonDefect::kCollinear:
      return "all vertices lie on one line (the polygon has zero area)";
    case PolygonDefect::kSelfIntersecting:
      return "the polygon is self-intersecting: edges " + std::to_string(first) + " and " +
             std::to_string(second) + " meet";
  }
  return "unknown polygon defect";
}

PolygonCheck check_simple_polygon(const std::vector<Vec2>& v) {
  const int n = static_cast<int>(v.size());
  if (n < 3) return {PolygonDefect::kTooFewVertices, -1, -1};
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (v[i] == v[j]) return {PolygonDefect::kRepeatedVertex, i, j};
  bool all_collinear = true;
  for (int i = 2; i < n && all_collinear; ++i)
    if (orientation(v[0], v[1], v[i]) != 0) all_collinear = false;
  if (all_collinear) return {PolygonDefect::kCollinear, -1, -1};
  for (int i = 0; i < n; ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % n];
    for (int j = i + 1; j < n; ++j) {
      const Vec2& c = v[j];
      const Vec2& d = v[(j + 1) % n];
      const bool adjacent_next = (j == i + 1);
      const bool adjacent_prev = (i == 0 && j == n - 1);
      if (adjacent_next || adjacent_prev) {
        // Adjacent edges share exactly one vertex; they fail only by folding back
        // onto each other (collinear and overlapping beyond the shared vertex).
        const Vec2& shared = adjacent_next ? b : a;
        const Vec2& p = adjacent_next ? a : b;  // far end of edge i
        const Vec2& q = adjacent_next ? d : c;  // far end of edge j
        if (orientation(shared, p, q) == 0 && sign(dot(p - shared, q - shared)) > 0)
          return {PolygonDefect::kSelfIntersecting, i, j};
        continue;
      }
      if (segments_meet(a, b, c, d)) return {PolygonDefect::kSelfIntersecting, i, j};
    }
  }
  if (sign(twice_signed_area(v)) == 0) return {PolygonDefect::kCollinear, -1, -1};
  return {};
}

Rational twice_signed_area(const std::vector<Vec2>& v) {
  Rational a(0);
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i) a += cross(v[i], v[(i + 1) % n]);
  return a;
}

Vec2 area_centroid(const std::vector<Vec2>& v) {
  const Rational a2 = twice_signed_area(v);
  if (sign(a2) == 0) throw std::invalid_argument("area_centroid: the polygon has zero area");
  Rational cx(0), cy(0);
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& p = v[i];
    const Vec2& q = v[(i + 1) % n];
    const Rational c = cross(p, q);
    cx += (p.x + q.x) * c;
    cy += (p.y + q.y) * c;
  }
  // centroid = sum / (6 * area) = sum / (3 * twice_area)
  const Rational d = Rational(3) * a2;
  return {cx / d, cy / d};
}

std::vector<Vec2> convex_hull(const std::vector<Vec2>& points) {
  std::vector<Point> in = to_cgal(points);
  std::vector<Point> out;
  CGAL::convex_hull_2(in.begin(), in.end(), std::back_inserter(out), Kernel());
  std::vector<Vec2> hull;
  hull.reserve(out.size());
  for (const Point& p : out) hull.push_back(from_cgal(p));
  if (hull.empty()) return hull;
  auto smallest = std::min_element(hull.begin(), hull.end(), [](const Vec2& a, const Vec2& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  });
  std::rotate(hull.begin(), smallest, hull.end());
  return hull;
}

Location locate_in_polygon(const std::vector<Vec2>& vertices, const Vec2& p) {
  std::vector<Point> poly = to_cgal(vertices);
  switch (CGAL::bounded_side_2(poly.begin(), poly.end(), to_cgal(p), Kernel())) {
    case CGAL::ON_BOUNDED_SIDE:
      return Location::kInside;
    case CGAL::ON_BOUNDARY:
      return Location::kBoundary;
    default:
      return Location::kOutside;
  }
}

Location locate_in_convex_hull(const std::vector<Vec2>& points, const Vec2& p) {
  const std::vector<Vec2> hull = convex_hull(points);
  if (hull.size() == 1) return hull[0] == p ? Location::kBoundary : Location::kOutside;
  if (hull.size() == 2)
    return on_segment(hull[0], hull[1], p) ? Location::kBoundary : Location::kOutside;
  bool on_edge = false;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const int o = orientation(hull[i], hull[(i + 1) % hull.size()], p);
    if (o < 0) return Location::kOutside;
    if (o == 0) on_edge = true;
  }
  return on_edge ? Location::kBoundary : Location::kInside;
}

BoundingBox bounding_box(const std::vector<Vec2>& points) {
  if (points.empty()) throw std::invalid_argument("bounding_box: no points");
  BoundingBox b{points[0].x, points[0].x, points[0].y, points[0].y};
  for (const Vec2& p : points) {
    if (p.x < b.xlo) b.xlo = p.x;
    if (b.xhi < p.x) b.xhi = p.x;
    if (p.y < b.ylo) b.ylo = p.y;
    if (b.yhi < p.y) b.yhi = p.y;
  }
  return b;
}

}  // namespace pushcert
