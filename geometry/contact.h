#pragma once
// Pushing contacts in the slider frame.

#include "geometry/exact.h"

namespace pushcert {

/// A line contact: a segment of a convex-hull edge pushed by a straight pusher.
///
/// Canonical labelling: `normal` = perp(b - a) points into the slider, so looking
/// along the normal (the pusher pushing "up"), `a` is the left end point and `b` the
/// right one. Points in the slider frame.
struct LineContact {
  Vec2 a;
  Vec2 b;
  Vec2 normal;  ///< perp(b - a); not unit length
};

/// A line contact from two distinct end points (slider frame) and any vector pointing
/// into the slider (not parallel to the segment). Orders the end points canonically.
/// Throws std::invalid_argument for coincident end points or a parallel `inward`.
LineContact make_line_contact(const Vec2& p, const Vec2& q, const Vec2& inward);

/// A point contact at `at` with inward contact normal `normal` (slider frame).
struct PointContact {
  Vec2 at;
  Vec2 normal;  ///< not unit length
};

/// The two edges of the planar friction cone about an inward normal n, for friction
/// coefficient mu >= 0: right = n + mu * perp_cw(n), left = n - mu * perp_cw(n)
/// ("right" and "left" as seen looking along n). Equal when mu = 0.
struct FrictionEdges {
  Vec2 right;
  Vec2 left;
};
FrictionEdges friction_edges(const Vec2& normal, const Rational& mu);

/// The wrench (fx, fy, m) about the slider-frame origin (the COF) of force f applied
/// at point p: m = p x f.
Vec3 wrench(const Vec2& p, const Vec2& f);

}  // namespace pushcert
