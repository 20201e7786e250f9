#pragma once
// The line contacts a drawn part offers a flat pusher: the parts of its convex hull's
// edges that a pusher face can lie on and touch along a segment or at two points.

#include <cstddef>
#include <optional>
#include <vector>

#include "geometry/exact.h"

namespace pushcert {

/// A line contact on a hull edge of an outline (outline's frame). `edge` is the
/// outline edge index when the contact is exactly one whole outline edge.
struct HullLineContact {
  Vec2 from, to;
  std::optional<std::size_t> edge;
};

/// The line contacts of a simple counterclockwise `outline` (edge i joins vertices i
/// and i+1; `straight[i]` says whether edge i is a straight segment of the drawing,
/// rather than a piece of a flattened curve). For each edge of the convex hull, from
/// the lexicographically smallest vertex on, counterclockwise:
/// - where the outline runs along the hull edge, each maximal run of straight edges on
///   it is a contact (a flattened curve's pieces on the hull are not: a flat pusher
///   touches a convex curve at one point, so a chord or tangent of one curve is no line
///   contact);
/// - where the outline leaves the hull edge (a notch), the whole hull edge is a contact
///   (the pusher face bridges the notch, touching the boundary on both sides) if the
///   notch holds a straight edge or reaches deeper than `chord_tolerance` from the
///   hull edge; a shallower dent made only of curve pieces is the flattening of one
///   curve (e.g. the joint of two spline pieces) and gives none.
/// Exact (filtered orientation tests; squared distances). O(n log n) for the hull plus
/// O(n).
std::vector<HullLineContact> hull_line_contacts(const std::vector<Vec2>& outline, const std::vector<bool>& straight,
                                                const Rational& chord_tolerance);

}  // namespace pushcert
