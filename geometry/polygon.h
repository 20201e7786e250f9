#pragma once
// Exact predicates and constructions on planar polygons given as vertex lists.
// Points may be in any frame; results are in the same frame.

#include <optional>
#include <string>
#include <vector>

#include "geometry/exact.h"

namespace pushcert {

/// What makes a vertex list fail to be a simple polygon with positive area.
enum class PolygonDefect {
  kNone,
  kTooFewVertices,    ///< fewer than 3 vertices
  kRepeatedVertex,    ///< two vertices coincide
  kCollinear,         ///< all vertices lie on one line
  kSelfIntersecting,  ///< two non-adjacent edges meet, or adjacent edges overlap
};

/// The defect of a vertex list, with the indices involved (for messages).
struct PolygonCheck {
  PolygonDefect defect = PolygonDefect::kNone;
  int first = -1;   ///< a vertex (repeated) or edge (self-intersecting) index
  int second = -1;  ///< the other vertex or edge index
  /// A sentence naming the defect and indices, e.g. "edges 0 and 2 cross".
  std::string describe() const;
};

/// Checks that `vertices` (either orientation) form a simple polygon of nonzero area.
/// Edge i joins vertices i and i+1 (mod n). Exact; O(n^2).
PolygonCheck check_simple_polygon(const std::vector<Vec2>& vertices);

/// Twice the signed area (positive for counterclockwise order). Exact.
Rational twice_signed_area(const std::vector<Vec2>& vertices);

/// The area centroid of a simple polygon. Precondition: nonzero area (throws).
Vec2 area_centroid(const std::vector<Vec2>& vertices);

/// Convex hull of a point set, counterclockwise, without collinear points on edges,
/// starting at the lexicographically smallest point. Exact (CGAL).
std::vector<Vec2> convex_hull(const std::vector<Vec2>& points);

/// The axis-aligned bounding box of a nonempty point set (throws for an empty one).
struct BoundingBox {
  Rational xlo, xhi, ylo, yhi;
};
BoundingBox bounding_box(const std::vector<Vec2>& points);

/// Where a point lies relative to a closed region.
enum class Location { kInside, kBoundary, kOutside };

/// Location of `p` relative to the simple polygon `vertices` (either orientation).
Location locate_in_polygon(const std::vector<Vec2>& vertices, const Vec2& p);

/// Location of `p` relative to the convex hull of `points` (at least one point). For
/// hulls of dimension < 2 a point on the hull is kBoundary.
Location locate_in_convex_hull(const std::vector<Vec2>& points, const Vec2& p);

/// Orientation of the triple (a, b, c): +1 left turn, -1 right turn, 0 collinear.
int orientation(const Vec2& a, const Vec2& b, const Vec2& c);

/// Whether p lies on the closed segment [a, b].
bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p);

}  // namespace pushcert
