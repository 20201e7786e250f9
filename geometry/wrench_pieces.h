#pragma once
// The wrenches a point pusher can apply (Section 3.2), as a union of convex pieces.
// A point pusher applies one force at a time; where it may touch (a point, an edge,
// the whole boundary) and which forces it may apply there (the friction cone of the
// contact normal, or any normal between the adjacent edge normals at a vertex) give a
// set of wrenches (fx, fy, m) about the COF that is a union of convex cones.

#include <utility>
#include <vector>

#include "geometry/composite_friction_cone.h"
#include "geometry/slider.h"

namespace pushcert {

/// Forces along a planar cone of directions applied at any point of a segment
/// [from, to] (from == to for a fixed point). Slider frame.
struct WrenchPiece {
  Vec2 from;
  Vec2 to;
  std::vector<Vec2> forces;     ///< the force cone's edges (one or two directions)
  CompositeFrictionCone cone;   ///< generators (f, p x f), p in {from, to}, f in forces
};

/// The friction cone FC(normal) applied at p.
WrenchPiece point_piece(const Vec2& p, const Vec2& normal, const Rational& mu);

/// FC(normal) applied anywhere on the segment [a, b].
WrenchPiece segment_piece(const Vec2& a, const Vec2& b, const Vec2& normal, const Rational& mu);

/// Forces along any normal between n1 and n2 (the shorter arc; both inward normals of
/// the edges meeting at vertex v) applied at v. Friction widens this by FC(n1) and
/// FC(n2), which the adjacent edges' pieces already contain at their ends.
WrenchPiece normal_range_piece(const Vec2& v, const Vec2& n1, const Vec2& n2);

/// The pieces of a point pusher anywhere on the slider boundary (Theorem 3): every
/// polygon edge with its inward normal, and every vertex with the normals between
/// its adjacent edge normals.
std::vector<WrenchPiece> boundary_pieces(const Slider& slider, const Rational& mu);

/// A point of application and a force realizing wrench w of the piece:
/// w = (f, p x f) with p on the piece's segment. Precondition: w is a nonzero element
/// of piece.cone (throws std::invalid_argument otherwise).
std::pair<Vec2, Vec2> realize(const WrenchPiece& piece, const Vec3& w);

}  // namespace pushcert
