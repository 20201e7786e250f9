#pragma once
// Planar twists in the slider frame (origin at the center of friction).
//
// Convention (used everywhere in pushcert): a velocity is v = (vx, vy, w) with
// v.x = vx, v.y = vy, v.z = w; the slider point x moves with (vx - w*y, vy + w*x);
// w > 0 is counterclockwise; w = 0 is a translation. The rotation center of a
// rotation is (-vy/w, vx/w), in the slider frame.

#include "geometry/exact.h"

namespace pushcert {

/// How a velocity direction moves the slider.
enum class MotionKind { kCounterclockwise, kClockwise, kTranslation };

/// Kind of a velocity direction. Precondition: v nonzero (throws otherwise).
MotionKind motion_kind(const Vec3& v);

/// Short name of a kind: "ccw", "cw" or "translation".
const char* to_string(MotionKind kind);

/// Rotation center (-vy/w, vx/w), slider frame. Precondition: w != 0 (throws).
Vec2 rotation_center(const Vec3& v);

/// The velocity direction of a rotation about `center` (slider frame) with angular
/// velocity w (w != 0): (w*cy, -w*cx, w).
Vec3 rotation_about(const Vec2& center, const Rational& w);

/// Velocity in the slider frame of the slider point x under twist v:
/// (vx - w*y, vy + w*x).
Vec2 point_velocity(const Vec3& v, const Vec2& x);

}  // namespace pushcert
