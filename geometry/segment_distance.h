#pragma once
// The squared distance from a point to a closed segment, exactly.

#include "geometry/exact.h"

namespace pushcert {

/// min over s in [0, 1] of |a + s (b - a) - p|^2 (a == b allowed). Exact; O(1).
Rational squared_distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b);

}  // namespace pushcert
