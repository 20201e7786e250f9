#pragma once
// Collision checking for the push planner (Section 4.2.1).
//
// PS is the slider polygon and the pusher outline, rigidly moving with the pose. The
// workspace is an open rectangle and obstacles are closed polygons, so PS collides when
// it touches an obstacle or a wall.
//
// Every "free" answer below is decided by exact predicates on rationals (filtered: a
// double evaluation with an error margin decides the clear cases, the exact one the
// rest). The vertices of PS at a pose are computed in floating point; the distance
// that their true positions can be off by is bounded by kPoseSlack and added to every
// clearance, so a "free" answer holds for the true pose up to that slack.

#include <vector>

#include "analysis/planning/motion.h"
#include "analysis/planning/scene.h"

namespace pushcert {

/// Bound on the floating-point error of a vertex position at a computed pose: the
/// positions are a few double operations on coordinates of magnitude at most 10^4 (the
/// scene reader enforces it), so their error is below 10^-11.
inline constexpr double kPoseSlack = 1e-9;

/// Collision checks against one scene's walls and obstacles.
class PlanCollider final {
 public:
  PlanCollider(const Scene& scene, const MovingShape& shape);

  /// Whether PS at q, grown by `clearance` >= 0 (plus kPoseSlack), lies strictly inside
  /// the walls and strictly away from every obstacle. Exact (filtered) predicates.
  bool clear(const Pose& q, double clearance) const;

  /// The paper's disk test: the smallest disk enclosing PS at q, grown by `grow` (one
  /// step), lies inside the walls and away from the obstacles. Floating point with a
  /// safety margin; plans found this way are certified by the verifier.
  bool disk_free(const Pose& q, double grow) const;
  /// The same with cos(q.theta) and sin(q.theta) given (the search computes them once).
  bool disk_free(const Pose& q, double cos_theta, double sin_theta, double grow) const;

  /// Sound swept test of the motion from q along body twist t (unit, see motion.h)
  /// for length s: no point of PS moves farther than the arc length, so PS along a
  /// sub-interval of length L lies within L/2 of PS at its midpoint; sub-intervals are
  /// bisected up to `depth` times. True means certified free; false means a collision
  /// or that the bound could not certify the motion at that depth.
  bool sweep_free(const Pose& q, const double t[3], double s, int depth = 6) const;

  /// The step test of the search: for the disk mode disk_free(end, s); for the exact
  /// mode the disk test first (sound and cheap), then sweep_free.
  bool step_free(const Pose& q, const Pose& end, const double t[3], double s) const;
  /// The same with cos and sin of end.theta given.
  bool step_free(const Pose& q, const Pose& end, double cos_end, double sin_end, const double t[3], double s) const;

 private:
  struct Poly {
    std::vector<Vec2> exact;
    std::vector<double> x, y;
    double min_x, min_y, max_x, max_y;
  };
  bool sweep(const Pose& q, const double t[3], double s0, double s1, int depth) const;
  CollisionMode mode_;
  Vec2 wmin_, wmax_;
  double wmin_d_[2], wmax_d_[2];
  std::vector<Poly> obstacles_;
  std::vector<const std::vector<Vec2>*> moving_;  // slider, and the pusher if given
  const MovingShape* shape_;
};

/// Exact squared distance between closed segments [a0, a1] and [b0, b1] (0 if they meet).
Rational squared_segment_distance(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1);

}  // namespace pushcert
