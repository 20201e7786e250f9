#pragma once
// Motion primitives of the push planner: the stable pushing controls of each contact
// (Prop. 3: the extremal directions of Stable suffice) and their exact closed-form
// integration as constant body twists (arcs and straight lines).
//
// Normalisation: a control's unit twist is its exact direction scaled so that the
// fastest point of PS (slider and pusher outline) moves at unit speed. A motion of
// length s then moves no point of PS farther than s along its path, which is what the
// collision bounds use.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "analysis/planning/scene.h"
#include "analysis/stable_analysis.h"
#include "geometry/polyhedral_cone.h"

namespace pushcert {

/// One pushing control: a stable direction of one contact.
struct PlanControl {
  std::size_t contact = 0;  ///< index into Case::contacts
  Vec3 direction;           ///< exact primitive direction (vx, vy, w), slider frame
  double twist[3] = {0, 0, 0};  ///< the unit twist (see the file comment)
  /// Why it is a control: "extremal" (a ray of the usable set) or "straight" (the car's
  /// straight-ahead push, added when stable, Section 4.4).
  std::string role = "extremal";
  /// The control's tier (0 for a plain control set). The search's duplicate test lets
  /// an arrival be pruned only by arrivals whose controls are all of its own tier or
  /// lower, so that the controls of tiers up to t are searched exactly as if they were
  /// all there is (search.h: the monotonicity of the cost in the control set).
  int tier = 0;
};

/// The usable set of pushing directions of one contact of the pusher: Stable's cone,
/// for a car intersected with its feasible directions (Fig. 14). Exact.
struct ContactControls {
  std::size_t contact = 0;
  PolyhedralCone usable;
  std::vector<PlanControl> controls;
};

/// The shape that moves: the slider polygon and the pusher outline (slider frame),
/// with the disk that encloses both.
struct MovingShape {
  std::vector<Vec2> slider;  ///< exact, slider frame
  std::vector<Vec2> pusher;  ///< exact, slider frame; may be empty
  std::vector<double> hull_x, hull_y;  ///< all vertices in doubles (for speeds)
  double disk_center[2] = {0, 0};  ///< smallest enclosing disk, slider frame (drawing/disk mode)
  double disk_radius = 0;          ///< slightly enlarged to be safe in floating point
};

/// The moving shape of a scene.
MovingShape moving_shape(const Scene& scene);

/// Whether a direction of a contact is stable on its own (not only in the conic hull of
/// stable directions): how the planner picks a car's controls from a certified region,
/// whose hull is not stable direction by direction.
using IndividuallyStable = std::function<bool(std::size_t contact, const Vec3& v)>;

/// The controls of every contact of the scene's pusher, in the order of
/// PusherSpec::contacts. For a car the usable set is Stable intersected with the
/// directions whose axle midpoint moves forward along the heading with turning radius
/// at least the minimum (a planar sector), and the straight-ahead direction is added
/// when it lies in Stable. Throws std::invalid_argument if a contact is not a line
/// contact or Stable is empty for it.
///
/// With `individually_stable` (the regions of `stable` are then certified cones,
/// analysis/adversary/certified_region.h), a car's usable set is instead the cone of the
/// individually stable directions of its feasible family (the rotation centers on its
/// axle line at least the minimum turning radius away, and straight ahead), sampled at
/// kCarFamilySamples + 1 evenly spaced curvatures: its two extreme rays are each stable,
/// and switching between them (Prop. 3) stays within what the car can drive. The
/// straight push is added when it is individually stable. All controls are of tier 0.
std::vector<ContactControls> plan_controls(const Scene& scene, const std::vector<ContactStable>& stable,
                                           const MovingShape& shape,
                                           const IndividuallyStable& individually_stable = {});
inline constexpr int kCarFamilySamples = 64;

/// The controls of `lower` with those of `upper` added one tier above: per contact (both
/// list the same contacts in the same order, as plan_controls of one scene does), the
/// controls of `lower` first, with their tiers and in their order, then each control of
/// `upper` whose direction `lower` lacks, at one more than the highest tier of `lower`.
/// The usable set is the conic hull of both usable sets: each is spanned by directions
/// stable on their own, so Prop. 3 makes the hull available by switching. Throws
/// std::invalid_argument if the contacts differ. What the search makes of the tiers:
/// search.h.
std::vector<ContactControls> tiered_controls(const std::vector<ContactControls>& lower,
                                             const std::vector<ContactControls>& upper);

/// The unit twist (see the file comment) of an exact nonzero direction.
void unit_twist(const Vec3& direction, const MovingShape& shape, double out[3]);

/// The pose after following the body twist `t` (any scale) from `q` for parameter s,
/// in closed form (an arc about the fixed rotation center or a straight line).
Pose advance(const Pose& q, const double t[3], double s);

/// The body-frame displacement (dx, dy, dtheta) of a motion of length s: the pose
/// after it is q + (R(theta) (dx, dy), dtheta). Precomputed once per control.
struct StepDisplacement {
  double dx = 0, dy = 0, dtheta = 0;
};
StepDisplacement step_displacement(const double t[3], double s);
/// The pose after a precomputed displacement.
Pose apply(const Pose& q, const StepDisplacement& d);

/// Angle wrapped into (-pi, pi].
double wrap_angle(double a);

}  // namespace pushcert
