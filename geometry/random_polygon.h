#pragma once
// Seeded random polygons for part libraries: strictly convex polygons with an exact
// number of vertices, notches cut into chosen hull edges (a non-convex part with the
// same hull), and points strictly inside the hull. Integer coordinates wherever the
// construction allows, everything exact; the same generator state gives the same
// polygon on every platform (geometry/seeded_random.h).

#include <cstddef>
#include <vector>

#include "geometry/exact.h"
#include "geometry/seeded_random.h"

namespace pushcert {

/// A random strictly convex polygon with exactly `n` vertices, counterclockwise, with
/// integer coordinates in [-range, range] (Valtr's construction: two random chains of
/// x steps and of y steps, paired at random and sorted by angle, so no rounding can
/// spoil convexity; a draw with two parallel steps, which would give a collinear
/// vertex, is drawn again). Preconditions: 3 <= n, 2 * n <= range <= 10^8. Expected
/// O(n log n); throws std::invalid_argument on bad arguments.
std::vector<Vec2> random_convex_polygon(SeededRandom& rng, int n, long long range);

/// A simple polygon with the hull `convex` and notches in some of its edges.
struct NotchedPolygon {
  std::vector<Vec2> vertices;              ///< counterclockwise; starts at convex[0]
  std::vector<std::size_t> hull_vertex;    ///< index in `vertices` of convex[k]
  std::vector<bool> notched;               ///< per hull edge convex[k] -> convex[k+1]
  std::size_t notches = 0;                 ///< how many edges are notched
};

/// Cuts a notch of one or two vertices into each edge of `convex` with probability
/// `percent`/100 (at least one edge when percent > 0). The notch of edge (p, q) lies in
/// the open triangle (p, q, o), o the midpoint of the diagonal convex[0] convex[n/2]
/// (strictly inside), so notches of different edges never meet, the polygon stays
/// simple and its hull stays `convex` exactly. Notch vertices are rounded to integers
/// when the rounded point still lies in that open triangle, else kept exact.
/// Preconditions: `convex` strictly convex, counterclockwise, at least 4 vertices
/// (throws std::invalid_argument otherwise). O(n).
NotchedPolygon cut_notches(SeededRandom& rng, const std::vector<Vec2>& convex, unsigned percent);

/// A point strictly inside the triangle of three distinct vertices of the strictly
/// convex polygon `convex` (so strictly inside its hull): a combination with positive
/// integer weights summing to 20, so its denominators divide 20 times the vertices'.
/// Precondition: at least 3 vertices, strictly convex. O(n).
Vec2 random_interior_point(SeededRandom& rng, const std::vector<Vec2>& convex);

}  // namespace pushcert
