#pragma once
// Whether the boundaries of two polygons share a point.

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "geometry/exact.h"
#include "geometry/polygon.h"

namespace pushcert {

/// Whether two closed axis-aligned boxes share a point. Exact.
bool boxes_meet(const BoundingBox& a, const BoundingBox& b);

/// An edge of `a` and an edge of `b` (indices; edge i joins vertices i and i+1) whose
/// closed segments share a point, if any: the edges of each polygon that reach into the
/// other's bounding box, tested pairwise. Exact. O(n_a + n_b) plus O(k_a k_b) for the
/// k edges in the boxes' overlap.
std::optional<std::pair<std::size_t, std::size_t>> polygons_meet(const std::vector<Vec2>& a,
                                                                 const std::vector<Vec2>& b);

}  // namespace pushcert
