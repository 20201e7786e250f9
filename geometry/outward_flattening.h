#pragma once
// Curved boundary pieces replaced by polygon pieces that contain them: "outward"
// flattening, so that a part's polygon contains the part as drawn.

#include <vector>

#include "geometry/boundary_piece.h"
#include "geometry/exact.h"

namespace pushcert {

/// The vertices strictly between piece.from and piece.to of a polygonal chain from
/// piece.from to piece.to that replaces the curved `piece` on the side away from the
/// material: with the material on the left of the piece's direction
/// (`material_on_left`), the curve lies on the left of (or on) the chain, so the
/// polygon the chain belongs to contains the region the curve bounds. For a closed piece
/// the chain runs from `from` around back to `from`. A segment gives no vertices.
///
/// Guarantees, each established exactly on the rational result (not assumed from the
/// double arithmetic that places the vertices):
/// - conic arcs, in the frame where the conic is the unit circle (x = c + a u + b v):
///   with the center of curvature on the material side every vertex lies outside the
///   unit disk and every segment of the chain misses the open disk (a circumscribed,
///   tangent-line chain); otherwise every vertex lies in the closed disk (an inscribed
///   chain, the disk being convex). Segments joining an end point that is not exactly on
///   the curve (piece.exact_ends false) are exempt: the end is within rounding of the
///   curve;
/// - Bezier curves: the curve lies in the convex hull of each sub-curve's control
///   points (positive weights), and the chain is that hull's boundary on the side away
///   from the material;
/// - every point of the chain is within `chord_tolerance` of the curve.
/// Straight pieces are never changed. Throws std::invalid_argument naming piece.source
/// when `chord_tolerance` is not positive, the conic is degenerate (u, v parallel), a
/// weight is not positive, or the tolerance is too small for the curve (below 2^-50 of
/// its size). O(L / sqrt(tolerance)) vertices for a curve of length L.
std::vector<Vec2> outward_chain(const BoundaryPiece& piece, bool material_on_left, const Rational& chord_tolerance);

}  // namespace pushcert
