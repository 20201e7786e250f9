#pragma once
// Exact predicates and constructions on planar polygons given as vertex lists.
// Points may be in any frame; results are in the same frame.
//
// Every decision is exact. Orientation tests and comparisons are filtered: they are
// first evaluated on doubles with a proven error bound (geometry/bounded.h) and
// recomputed in rationals only when the bound cannot decide, so a large polygon costs
// a few floating-point operations per predicate.

#include <optional>
#include <string>
#include <vector>

#include "geometry/bounded.h"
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

/// The defect of a vertex list, with the indices involved (for messages); for a simple
/// polygon also what the check learnt on the way, so that callers need not sort again.
struct PolygonCheck {
  PolygonDefect defect = PolygonDefect::kNone;
  int first = -1;   ///< a vertex (repeated) or edge (self-intersecting) index
  int second = -1;  ///< the other vertex or edge index
  /// Simple polygons only: +1 if the vertices run counterclockwise, -1 if clockwise.
  int orientation = 0;
  /// Simple polygons only: the convex hull as indices of vertices, in convex_hull's
  /// order (counterclockwise from the lexicographically smallest, no collinear points).
  std::vector<std::size_t> hull;
  /// A sentence naming the defect and indices, e.g. "edges 0 and 2 cross".
  std::string describe() const;
};

/// Checks that `vertices` (either orientation) form a simple polygon of nonzero area.
/// Edge i joins vertices i and i+1 (mod n). The defects are tested in this order: too
/// few vertices; a repeated vertex (the pair (i, j), i < j, with the smallest i, then
/// the smallest j); all vertices on one line; two edges that meet (non-adjacent edges
/// sharing a point, or adjacent edges overlapping beyond their common vertex); zero
/// area. For a self-intersecting polygon the two edges reported (first < second)
/// really meet; which meeting pair is reported when there are several is the sweep's
/// choice. Exact; O(n log n): a sort and a sweep line (Shamos and Hoey) over the
/// vertices in lexicographic order, with filtered predicates; the hull and the
/// orientation come from the same order in O(n).
PolygonCheck check_simple_polygon(const std::vector<Vec2>& vertices);

/// Twice the signed area (positive for counterclockwise order). Exact; O(n) integer
/// operations on a common denominator of the coordinates.
Rational twice_signed_area(const std::vector<Vec2>& vertices);

/// The area centroid of a simple polygon. Precondition: nonzero area (throws). Exact;
/// O(n) integer operations on a common denominator of the coordinates.
Vec2 area_centroid(const std::vector<Vec2>& vertices);

/// Convex hull of a point set, counterclockwise, without collinear points on edges,
/// starting at the lexicographically smallest point. Exact; O(n log n) (Andrew's
/// monotone chain with filtered predicates).
std::vector<Vec2> convex_hull(const std::vector<Vec2>& points);
/// The same hull as indices of `points` (of the first of equal points).
std::vector<std::size_t> convex_hull_indices(const std::vector<Vec2>& points);

/// Double enclosures of exact points, for the filtered scans below: a coordinate with
/// numerator and denominator below 2^53 is their rounded quotient (within 2^-52 of its
/// magnitude), any other Bounded::From. Coordinates beyond the double range give
/// infinite bounds, and the scans then decide in rationals.
struct ApproxPoint {
  Bounded x, y;
};
std::vector<ApproxPoint> approximate_points(const std::vector<Vec2>& points);

/// Indices of a point minimising and of a point maximising d . p over a nonempty point
/// set (throws for an empty one), with `approx` = approximate_points(points). Exact:
/// the doubles keep only the points whose value may be extreme, and those are compared
/// in rationals. O(n) floating-point operations plus exact ones for the candidates
/// (all of them only when all values tie).
struct Extremes {
  std::size_t min = 0, max = 0;
};
Extremes extreme_points(const std::vector<Vec2>& points, const std::vector<ApproxPoint>& approx,
                        const Vec2& d);

/// Index of a point of greatest squared length |p|^2 (nonempty set; throws otherwise).
/// Exact, filtered like extreme_points; O(n).
std::size_t farthest_point(const std::vector<Vec2>& points, const std::vector<ApproxPoint>& approx);

/// The axis-aligned bounding box of a nonempty point set (throws for an empty one).
struct BoundingBox {
  Rational xlo, xhi, ylo, yhi;
};
BoundingBox bounding_box(const std::vector<Vec2>& points);

/// Where a point lies relative to a closed region.
enum class Location { kInside, kBoundary, kOutside };

/// Location of `p` relative to the simple polygon `vertices` (either orientation).
/// Exact; O(n) (CGAL's crossing test).
Location locate_in_polygon(const std::vector<Vec2>& vertices, const Vec2& p);

/// Location of `p` relative to the convex hull of `points` (at least one point). For
/// hulls of dimension < 2 a point on the hull is kBoundary. Exact; O(n log n).
Location locate_in_convex_hull(const std::vector<Vec2>& points, const Vec2& p);

/// Location of `p` relative to a convex polygon given as convex_hull returns it
/// (counterclockwise, any size >= 1). Exact; O(h) filtered orientation tests.
Location locate_in_hull(const std::vector<Vec2>& hull, const Vec2& p);
/// The same for the hull given as indices of `points` (PolygonCheck::hull).
Location locate_in_hull(const std::vector<Vec2>& points, const std::vector<std::size_t>& hull, const Vec2& p);

/// Orientation of the triple (a, b, c): +1 left turn, -1 right turn, 0 collinear.
/// Exact (filtered: doubles decide when their error bound allows).
int orientation(const Vec2& a, const Vec2& b, const Vec2& c);
/// The same with the points' enclosures given (approximate_points), for loops that
/// test the same points many times.
int orientation(const Vec2& a, const Vec2& b, const Vec2& c, const ApproxPoint& aa,
                const ApproxPoint& ab, const ApproxPoint& ac);

/// Whether p lies on the closed segment [a, b]. Exact.
bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p);

/// Whether closed segments [a, b] and [c, d] share a point. Exact.
bool segments_meet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

}  // namespace pushcert
