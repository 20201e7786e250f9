#pragma once
// The constructive proof of Prop. 2: a push sequence between any two poses in the
// obstacle-free plane from two velocity directions that are not both translations and
// not parallel (Figs. 4 and 5).
//
// Poses and their motion are those of analysis/pose.h: a push follows q' = R(theta) v
// for a time t >= 0, v a body twist (slider frame). The angles of the construction are
// transcendental, so plans are computed in floating point; `integrate` evaluates them
// in closed form, and callers measure how close a plan lands on its goal
// (pose_error).

#include <cstddef>
#include <vector>

#include "analysis/pose.h"
#include "geometry/exact.h"

namespace pushcert {

/// One push: follow body twist `v` (exact, from a Stable region) for time `t` >= 0.
struct PushSegment {
  std::size_t control = 0;  ///< 0 for the first direction given to steer, 1 for the second
  Vec3 v;
  double t = 0;
};

/// The pose after a whole plan.
Pose integrate(const Pose& start, const std::vector<PushSegment>& plan);

/// A plan from `start` to `goal` using only the body twists v1 and v2 forward, as in
/// the proof of Prop. 2: with one rotation and one translation, rotate, translate,
/// rotate (X1, X2, X1); with two rotations, translations built from the circles of
/// Fig. 5, then one rotation to the goal orientation. Segments of zero time are left
/// out. Throws std::invalid_argument when v1, v2 are both translations or parallel.
std::vector<PushSegment> steer(const Vec3& v1, const Vec3& v2, const Pose& start, const Pose& goal);

}  // namespace pushcert
