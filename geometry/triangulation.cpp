#include "geometry/triangulation.h"

#include <algorithm>
#include <stdexcept>

#include "geometry/polygon.h"

namespace pushcert {

namespace {

// Whether p lies in the closed triangle (a, b, c), given counterclockwise.
bool in_closed_triangle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& p) {
  return orientation(a, b, p) >= 0 && orientation(b, c, p) >= 0 && orientation(c, a, p) >= 0;
}

}  // namespace

std::vector<Triangle> triangulate_polygon(const std::vector<Vec2>& vertices) {
  const PolygonCheck check = check_simple_polygon(vertices);
  if (check.defect != PolygonDefect::kNone)
    throw std::invalid_argument("triangulate_polygon: not a simple polygon: " + check.describe());
  // Counterclockwise working copy.
  std::vector<Vec2> poly = vertices;
  if (sign(twice_signed_area(poly)) < 0) std::reverse(poly.begin(), poly.end());
  std::vector<Triangle> out;
  out.reserve(poly.size());
  // Invariant: poly is a simple counterclockwise polygon whose region is the original
  // one minus the triangles already in `out`.
  while (poly.size() > 3) {
    const std::size_t n = poly.size();
    bool progressed = false;
    // A straight-angle vertex (between its neighbours on their segment) is dropped: the
    // region stays the same. (A spike, the vertex beyond a neighbour, cannot occur in a
    // simple polygon.)
    for (std::size_t i = 0; i < n && !progressed; ++i) {
      const Vec2 &p = poly[(i + n - 1) % n], &q = poly[i], &r = poly[(i + 1) % n];
      if (orientation(p, q, r) == 0) {
        if (!on_segment(p, r, q)) throw std::logic_error("triangulate_polygon: spike in a simple polygon");
        poly.erase(poly.begin() + static_cast<long>(i));
        progressed = true;
      }
    }
    if (progressed) continue;
    // An ear: a strictly convex vertex whose closed triangle holds no other vertex. Then
    // the segment between its neighbours is a diagonal (no edge can enter the triangle
    // without a vertex inside it: it cannot cross the two polygon edges, and a segment
    // crosses the third side at most once), so cutting the ear leaves a simple polygon.
    for (std::size_t i = 0; i < n && !progressed; ++i) {
      const std::size_t ip = (i + n - 1) % n, in = (i + 1) % n;
      const Vec2 &p = poly[ip], &q = poly[i], &r = poly[in];
      if (orientation(p, q, r) <= 0) continue;
      bool empty = true;
      for (std::size_t j = 0; j < n && empty; ++j) {
        if (j == ip || j == i || j == in) continue;
        if (in_closed_triangle(p, q, r, poly[j])) empty = false;
      }
      if (!empty) continue;
      out.push_back({p, q, r});
      poly.erase(poly.begin() + static_cast<long>(i));
      progressed = true;
    }
    // Two-ears theorem: a simple polygon with more than three vertices and no straight
    // angles has an ear.
    if (!progressed) throw std::logic_error("triangulate_polygon: no ear found in a simple polygon");
  }
  if (orientation(poly[0], poly[1], poly[2]) > 0) out.push_back({poly[0], poly[1], poly[2]});
  return out;
}

}  // namespace pushcert
