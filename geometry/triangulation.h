#pragma once
// Exact triangulation of simple polygons (ear clipping with exact orientation tests on
// the Rational type). Used to integrate over non-convex polygons, e.g. uniform
// pressure over an L-shaped support (analysis/adversary/support_distribution.h).

#include <array>
#include <vector>

#include "geometry/exact.h"

namespace pushcert {

/// A triangle of a triangulation, counterclockwise, with positive area.
using Triangle = std::array<Vec2, 3>;

/// Triangulates the simple polygon `vertices` (either orientation; consecutive collinear
/// vertices allowed) by ear clipping, exactly. Every triangle's corners are vertices of
/// the polygon, the triangles have pairwise disjoint interiors and their union is the
/// polygon, so their areas sum exactly to its area. At most n - 2 triangles: a vertex
/// that is (or, after ears are cut, becomes) a straight angle between its neighbours is
/// dropped without a triangle (it adds no area), so a convex polygon without straight
/// angles gives exactly n - 2. O(n^3) exact predicates in the worst case (it is used
/// for the adversary's support cells, not on the path of `stable`, `certify` or
/// `design`).
/// Throws std::invalid_argument if `vertices` is not a simple polygon of nonzero area
/// (check_simple_polygon in geometry/polygon.h).
std::vector<Triangle> triangulate_polygon(const std::vector<Vec2>& vertices);

}  // namespace pushcert
