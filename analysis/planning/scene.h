#pragma once
// A planning scene for the stable-pushing planner of Section 4 (Lynch and Mason 1996):
// a case (slider, friction, candidate contacts), a rectangular workspace with polygonal
// obstacles, start and goal poses, a pusher, a cost function and search parameters.
// A value type; readers in reports/ build it from scene files (docs/scenes.md).
//
// Frames: the world frame of the workspace. A pose (x, y, theta) is that of the slider
// frame (origin at the COF, axes of the case frame) in the world; it follows
// q' = R(theta) v for a body twist v (docs/conventions.md).

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "analysis/case.h"
#include "analysis/pose.h"
#include "geometry/exact.h"

namespace pushcert {

/// Which robot pushes (Section 4.4).
enum class PusherKind {
  kOmni,  ///< omnidirectional mobile robot: every stable push of its contact
  kCar,   ///< car-like robot: rolling constraint and a minimum turning radius (Fig. 14)
  kArm,   ///< arm that lifts and changes contacts; its extent is negligible
};

/// "omni", "car" or "arm".
const char* to_string(PusherKind k);

/// The pusher of a scene.
struct PusherSpec {
  PusherKind kind = PusherKind::kOmni;
  std::vector<std::size_t> contacts;  ///< indices into Case::contacts (line contacts)
  /// Car only: the minimum turning radius (> 0) of its axle midpoint.
  Rational min_turning_radius{0};
  /// Car only: the midpoint of the rear (parallel-wheel) axle, slider frame.
  Vec2 axle;
  /// Car only: the direction the car drives in, slider frame (by default the inward
  /// normal of its single contact); the axle is perpendicular to it.
  Vec2 heading;
  /// Omni and car only: the pusher's outline, slider frame (empty: negligible extent).
  std::vector<Vec2> polygon;
};

/// Integer costs of Section 4.2.2: a per pushing step, b per control change, c per
/// change of pushing contact (nullopt: contact changes are not allowed).
struct PlanCost {
  long a = 1;
  long b = 0;
  std::optional<long> c;
};

/// How collisions are checked during the search.
enum class CollisionMode {
  kDisk,   ///< the paper's: the disk enclosing pusher and slider, grown by one step
  kExact,  ///< the polygons swept along each step, bounded soundly (exact predicates)
};

/// "disk" or "exact".
const char* to_string(CollisionMode m);

/// Search parameters (Section 4.2.4).
struct SearchParams {
  double step = 0.5;                 ///< distance the fastest point of PS moves per step
  double grid[3] = {0.25, 0.25, 2};  ///< cell size: x, y, theta (degrees)
  long max_configurations = 2000000; ///< expansions before giving up
  long max_cost = 100000;            ///< MAXCOST
  /// Section 4.5: from configurations whose COF is within `near_goal_radius` of the
  /// goal position, steps and grid cells are divided by `near_goal_divisor` (1: off).
  double near_goal_radius = 0;
  int near_goal_divisor = 1;
};

/// A validated scene. Workspace and obstacles are exact (world frame); poses are
/// doubles (theta in radians), as every pose along a plan is.
struct Scene {
  explicit Scene(Case c) : slider_case(std::move(c)) {}
  std::string name;
  std::string case_path;  ///< as given (for reports)
  Case slider_case;
  Vec2 workspace_min;
  Vec2 workspace_max;
  std::vector<std::vector<Vec2>> obstacles;  ///< closed simple polygons, world frame
  Pose start;
  Pose goal;
  double goal_position_tolerance = 1;
  double goal_angle_tolerance = 0.035;  ///< radians
  PusherSpec pusher;
  PlanCost cost;
  SearchParams search;
  CollisionMode collision = CollisionMode::kDisk;
};

}  // namespace pushcert
