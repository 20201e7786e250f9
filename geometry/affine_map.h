#pragma once
// Exact planar affine maps x -> M x + t, for drawings' transforms (DXF block inserts,
// SVG transform attributes, unit scales, the SVG y-axis flip).

#include "geometry/boundary_piece.h"
#include "geometry/exact.h"

namespace pushcert {

/// x -> (a x + c y + e, b x + d y + f): SVG's matrix(a b c d e f) order. Identity by
/// default.
struct AffineMap {
  Rational a{1}, b{0}, c{0}, d{1}, e{0}, f{0};
  /// The image of a point.
  Vec2 apply(const Vec2& p) const { return Vec2{a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
  /// The image of a vector (no translation).
  Vec2 linear(const Vec2& v) const { return Vec2{a * v.x + c * v.y, b * v.x + d * v.y}; }
  /// Whether this is the identity (then nothing is recomputed).
  bool identity() const;
};

/// The map x -> outer(inner(x)).
AffineMap compose(const AffineMap& outer, const AffineMap& inner);
AffineMap translation(const Rational& dx, const Rational& dy);
AffineMap scaling(const Rational& sx, const Rational& sy);
/// Rotation by `degrees` counterclockwise: exact for multiples of 90; otherwise its
/// cosine and sine are the doubles nearest them, taken exactly (*exact set false).
AffineMap rotation_degrees(const Rational& degrees, bool* exact);
/// (cos, sin) of an angle in degrees, as rotation_degrees takes it.
Vec2 unit_direction_degrees(const Rational& degrees, bool* exact);

/// The piece under the map: end points, control points, a conic's center and axes
/// (the conic's parameter range is unchanged; a reflection reverses its turning sense,
/// which outward_chain reads from the axes). Exact.
BoundaryPiece transformed(const BoundaryPiece& piece, const AffineMap& map);

}  // namespace pushcert
