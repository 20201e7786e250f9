#pragma once
// Poses of the slider in the plane and the motion a body twist gives them, shared by
// the steering construction of Prop. 2 and the push planner of Section 4.
//
// A pose (x, y, theta) is that of the slider frame (origin at the COF) in the world,
// theta in radians, counterclockwise. Following a body twist v (slider frame) the pose
// moves with q' = R(theta) v (docs/conventions.md). Poses are doubles: the angles of a
// plan are transcendental, so motions are evaluated in closed form (arcs and segments)
// and callers measure how close they land.

#include "geometry/exact.h"

namespace pushcert {

/// A pose of the slider frame in the world (theta in radians).
struct Pose {
  double x = 0;
  double y = 0;
  double theta = 0;
};

/// A point or a displacement of the plane in doubles; the frame is the caller's.
struct PlanePoint {
  double x = 0;
  double y = 0;
};

/// p rotated counterclockwise by the angle a (radians).
PlanePoint rotated(double a, const PlanePoint& p);

/// The world position of the point r of the slider frame when the slider is at pose q.
PlanePoint world_point(const Pose& q, const PlanePoint& r);

/// The pose after following body twist v from `start` for time t (closed form: a
/// segment for w = 0, else an arc about the rotation center, which stays fixed).
Pose integrate(const Pose& start, const Vec3& v, double t);

/// The angle a wrapped to [-pi, pi).
double wrapped_angle(double a);

/// Largest of the position error and the angle error (radians, wrapped) between two
/// poses; for checking that a plan lands on its goal.
double pose_error(const Pose& a, const Pose& b);

}  // namespace pushcert
