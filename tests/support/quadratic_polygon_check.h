#pragma once
// The reference for check_simple_polygon: the plain O(n^2) test of every pair of
// edges, in rationals, with no filter and no sweep. It was the library's check before
// the sweep line; tests compare the two on random polygons (same defect; for a
// repeated vertex the same pair; for a self-intersection a pair that really meets).

#include <vector>

#include "geometry/exact.h"
#include "geometry/polygon.h"

namespace pushcert::test {

inline int reference_orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  return sign(cross(b - a, c - a));
}

inline bool reference_on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  if (reference_orientation(a, b, p) != 0) return false;
  return sign(dot(p - a, p - b)) <= 0;
}

// Whether closed segments [a,b] and [c,d] share a point.
inline bool reference_segments_meet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int o1 = reference_orientation(a, b, c), o2 = reference_orientation(a, b, d);
  const int o3 = reference_orientation(c, d, a), o4 = reference_orientation(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && reference_on_segment(a, b, c)) || (o2 == 0 && reference_on_segment(a, b, d)) ||
         (o3 == 0 && reference_on_segment(c, d, a)) || (o4 == 0 && reference_on_segment(c, d, b));
}

/// Whether edges i < j of the polygon v meet as a simple polygon forbids: adjacent
/// edges folding back onto each other, other edges sharing any point.
inline bool reference_edges_meet(const std::vector<Vec2>& v, int i, int j) {
  const int n = static_cast<int>(v.size());
  const Vec2& a = v[i];
  const Vec2& b = v[(i + 1) % n];
  const Vec2& c = v[j];
  const Vec2& d = v[(j + 1) % n];
  const bool adjacent_next = (j == i + 1);
  const bool adjacent_prev = (i == 0 && j == n - 1);
  if (adjacent_next || adjacent_prev) {
    const Vec2& shared = adjacent_next ? b : a;
    const Vec2& p = adjacent_next ? a : b;
    const Vec2& q = adjacent_next ? d : c;
    return reference_orientation(shared, p, q) == 0 && sign(dot(p - shared, q - shared)) > 0;
  }
  return reference_segments_meet(a, b, c, d);
}

inline PolygonCheck reference_defect(PolygonDefect defect, int first = -1, int second = -1) {
  PolygonCheck c;
  c.defect = defect;
  c.first = first;
  c.second = second;
  return c;
}

/// The O(n^2) check: the same defects in the same order as check_simple_polygon, and
/// for a self-intersection the lexicographically first meeting pair; for a simple
/// polygon the orientation from the sign of its area (the hull is left empty).
inline PolygonCheck quadratic_check_simple_polygon(const std::vector<Vec2>& v) {
  const int n = static_cast<int>(v.size());
  if (n < 3) return reference_defect(PolygonDefect::kTooFewVertices);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (v[i] == v[j]) return reference_defect(PolygonDefect::kRepeatedVertex, i, j);
  bool all_collinear = true;
  for (int i = 2; i < n && all_collinear; ++i)
    if (reference_orientation(v[0], v[1], v[i]) != 0) all_collinear = false;
  if (all_collinear) return reference_defect(PolygonDefect::kCollinear);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (reference_edges_meet(v, i, j)) return reference_defect(PolygonDefect::kSelfIntersecting, i, j);
  Rational area(0);
  for (int i = 0; i < n; ++i) area += cross(v[i], v[(i + 1) % n]);
  if (sign(area) == 0) return reference_defect(PolygonDefect::kCollinear);
  PolygonCheck ok;
  ok.orientation = sign(area);
  return ok;
}

}  // namespace pushcert::test
