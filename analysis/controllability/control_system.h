#pragma once
// The pushing control system of Section 2.1: q' = X_u(q) = R(theta) v_u, with
// q = (x_w, y_w, theta_w) the pose of the slider frame in the world and v_u a body
// velocity direction (vx, vy, w) in the slider frame.
//
// Exact evaluation needs exact cos and sin: configurations are given by a rational
// unit vector (c, s) = (cos theta, sin theta), c^2 + s^2 = 1 (Pythagorean angles).

#include "geometry/exact.h"

namespace pushcert {

/// X_u at a configuration with orientation (c, s): (c*vx - s*vy, s*vx + c*vy, w).
/// Precondition: c^2 + s^2 = 1 (throws std::invalid_argument otherwise).
Vec3 vector_field(const Vec3& v, const Rational& c, const Rational& s);

/// The Lie bracket [X1, X2] at orientation (c, s), in the closed form of Section 2.3:
/// w1 * dX2/dtheta - w2 * dX1/dtheta, with dX/dtheta = (-vx*s - vy*c, vx*c - vy*s, 0).
/// The brackets do not depend on the position, only on theta.
Vec3 lie_bracket(const Vec3& v1, const Vec3& v2, const Rational& c, const Rational& s);

/// det(X1, X2, [X1, X2]) = (w2*v1x - w1*v2x)^2 + (w2*v1y - w1*v2y)^2 (Section 2.3),
/// independent of the configuration. Nonzero iff v1, v2 are not both translations
/// and not parallel: the Lie Algebra Rank Condition of Prop. 1.
Rational accessibility_determinant(const Vec3& v1, const Vec3& v2);

}  // namespace pushcert
