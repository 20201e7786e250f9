#pragma once
// The stable-pushing planner of Section 4.1: a best-first search over slider poses
// using only the stable pushes of the pusher's contacts, with integral costs in a
// bucket queue (4.2.2), pruning on a configuration grid per contact (4.2.3), a goal
// neighbourhood and a limit on the configurations explored (4.2.4). Two orders:
// the paper's (Dijkstra on the cost, first-in first-out within a cost) and A* with an
// admissible and consistent heuristic (pushing steps still needed, and whether a
// control change is still needed), also first-in first-out within a value.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "analysis/planning/collision.h"
#include "analysis/planning/motion.h"
#include "analysis/planning/scene.h"
#include "analysis/stable_analysis.h"

namespace pushcert {

/// One push of a plan: a control held for `length` (a whole number of steps, except
/// for the final push of a goal refinement).
struct PlanSegment {
  std::size_t contact = 0;  ///< index into Case::contacts
  Vec3 direction;           ///< exact primitive direction (slider frame)
  double twist[3] = {0, 0, 0};  ///< unit twist (motion.h)
  double length = 0;        ///< motion parameter: path length of the fastest point of PS
  long steps = 0;           ///< pushing steps charged: ceil(length / step)
  double step = 0;          ///< the step size of those steps (the scene's, or its fine step near the goal)
  Pose start;
  Pose end;
};

/// A plan and its cost.
struct Plan {
  std::vector<PlanSegment> segments;
  long cost = 0;
};

/// What a search ends with.
enum class PlanStatus { kFound, kNoPath, kInvalidStart, kInvalidGoal };

/// "found", "no_path", "invalid_start" or "invalid_goal".
const char* to_string(PlanStatus s);

/// Which order the search expands configurations in.
enum class SearchOrder {
  kPaper,  ///< Section 4.1: lowest cost first, FIFO within a cost
  kAStar,  ///< lowest cost + heuristic first, FIFO within a value
};

/// The outcome of a search, as a value.
struct PlanResult {
  PlanStatus status = PlanStatus::kNoPath;
  Plan plan;             ///< valid when found
  std::string reason;    ///< why not found (empty when found)
  long expanded = 0;     ///< configurations expanded
  long generated = 0;    ///< successors placed in OPEN
  double time_ms = 0;    ///< wall-clock planning time
};

/// The cost a plan is charged (Section 4.2.2): a per step, b per change of control
/// (direction or contact) between consecutive segments, c per change of contact.
/// Returns -1 if the plan changes contact and c is infinite.
long plan_cost(const PlanCost& cost, const std::vector<PlanSegment>& segments);

/// Whether a pose lies in the goal neighbourhood of the scene.
bool in_goal(const Scene& scene, const Pose& q);

/// A scene prepared for planning: Stable per contact, the controls, the moving shape
/// and the collision checker. Construction throws std::invalid_argument for scenes
/// whose contacts have no usable stable push.
class Planner final {
 public:
  explicit Planner(Scene scene);
  /// The same over given regions per contact (Stable's, or certified cones with the
  /// check of individual directions that plan_controls uses for a car).
  Planner(Scene scene, std::vector<ContactStable> stable, const IndividuallyStable& individually_stable,
          const std::vector<std::vector<Vec3>>& kept = {});
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  /// Runs the search. Deterministic.
  PlanResult plan(SearchOrder order) const;

  const Scene& scene() const { return scene_; }
  const std::vector<ContactStable>& stable() const { return stable_; }
  const std::vector<ContactControls>& controls() const { return controls_; }
  const MovingShape& shape() const { return shape_; }
  const PlanCollider& collider() const { return *collider_; }

 private:
  Scene scene_;
  std::vector<ContactStable> stable_;
  MovingShape shape_;
  std::vector<ContactControls> controls_;
  std::unique_ptr<PlanCollider> collider_;
};

}  // namespace pushcert
