#pragma once
// One piece of a drawn part's boundary: a straight segment, an arc of a conic (circle or
// ellipse) or a rational Bezier curve, as a drawing describes it, before it is chained
// into loops and flattened. Coordinates are in the drawing's frame and units.

#include <string>
#include <vector>

#include "geometry/exact.h"

namespace pushcert {

/// A boundary piece. `from` and `to` are its end points, exact rationals, in the
/// direction the drawing gives; a closed piece (a full circle or ellipse, a closed
/// Bezier) has from == to.
///
/// - kSegment: the straight segment [from, to] (from != to).
/// - kConicArc: E(t) = center + cos(t) u + sin(t) v for t from t_from to t_to
///   (t_from < t_to <= t_from + 2 pi; radians, doubles: the parameter range only
///   chooses where the flattening's vertices go, every containment check is exact).
///   u and v are exact and linearly independent: a circle of radius r has |u| = |v| = r
///   and u . v = 0; an ellipse has u its major and v its minor semi-axis (or any
///   conjugate pair, after an affine transform). `from`/`to` are E(t_from)/E(t_to)
///   exactly when `exact_ends`, else rational points within a rounding error of them.
/// - kBezier: the rational Bezier curve of the control points (exact) and weights
///   (exact, positive; all 1 for a polynomial curve), from == control.front() and
///   to == control.back(). Degree = control.size() - 1 >= 1.
struct BoundaryPiece {
  enum class Kind { kSegment, kConicArc, kBezier };
  Kind kind = Kind::kSegment;
  /// Names the drawing entity for messages (e.g. "LINE 1F (line 120)").
  std::string source;
  Vec2 from, to;
  // kConicArc
  Vec2 center, u, v;
  double t_from = 0, t_to = 0;
  bool exact_ends = true;
  // kBezier
  std::vector<Vec2> control;
  std::vector<Rational> weights;

  /// Whether this piece is closed by itself (a full circle, ellipse or closed curve).
  bool closed() const { return kind != Kind::kSegment && from == to; }
  /// Whether the piece is a curve (flattened) rather than a straight segment.
  bool curved() const { return kind != Kind::kSegment; }
};

/// A straight segment piece.
BoundaryPiece segment_piece(const Vec2& from, const Vec2& to, std::string source);

/// A full circle of the given center and radius (> 0), as a closed conic piece that
/// starts and ends at center + (radius, 0).
BoundaryPiece circle_piece(const Vec2& center, const Rational& radius, std::string source);

/// The circular arc from `from` to `to` (distinct) whose bulge is `bulge` (nonzero):
/// the tangent of a quarter of its included angle, positive for a counterclockwise arc
/// (DXF polylines). Its center, u = from - center and v = +-perp(u) are exact, and so
/// are its ends.
BoundaryPiece bulge_arc_piece(const Vec2& from, const Vec2& to, const Rational& bulge, std::string source);

/// The same piece traversed the other way (a conic arc keeps its parameterization with
/// v negated and the parameter range mirrored; a Bezier curve reverses its control
/// points).
BoundaryPiece reversed(const BoundaryPiece& piece);

}  // namespace pushcert
