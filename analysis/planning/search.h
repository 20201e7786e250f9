#pragma once
// The stable-pushing planner of Section 4.1: a best-first search over slider poses
// using only the stable pushes of the pusher's contacts, with integral costs in a
// bucket queue (4.2.2), pruning on a configuration grid per contact (4.2.3), a goal
// neighbourhood and a limit on the configurations explored (4.2.4). Two orders:
// the paper's (Dijkstra on the cost, first-in first-out within a cost) and A* with an
// admissible and consistent heuristic (pushing steps still needed, and whether a
// control change is still needed), also first-in first-out within a value.
//
// The duplicate test. Poses are not snapped to their cells (a plan is the exact motion
// of its pushes), so two poses in one cell continue differently, and a rule that keeps
// one pose per cell makes the result depend on which poses reach the cell: with more
// controls, a cheaper arrival can take a cell whose continuation then fails or costs
// more. Controls therefore carry tiers (PlanControl::tier), and the tier of a pose is
// the highest tier among the controls of its path. An arrival of tier t is dropped when
// its cell (in the layer of its contact) was reached by an arrival of tier t or lower at
// the same or lower cost, and a pose leaving OPEN is skipped when such an arrival was
// cheaper. The poses of tiers up to t are then pruned only by each other, expanded in
// the same relative order and given the same heuristic (the one of the controls of
// their tiers) as in the search of those controls alone. Hence, for the controls U of
// tiers up to t and all controls U' (docs/planning.md, "Monotone in the controls"):
// if the search over U finds a plan and the search over U' does not stop at
// max_configurations, the search over U' finds a plan costing at most as much; and
// one that uses U only is that very plan. With one tier this is the search of the paper
// with the cheaper arrival kept.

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
  /// Of them, those of each tier (PlanControl::tier; one entry for a plain control set).
  std::vector<long> expanded_per_tier;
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
  /// The same over given controls, in the order of PusherSpec::contacts, with their
  /// tiers (tiered_controls), and the regions per contact that the verifier checks their
  /// directions in (Stable's, or certified cones containing Stable's). Throws
  /// std::invalid_argument for controls of other contacts than the pusher's, a contact
  /// without controls or a negative tier.
  Planner(Scene scene, std::vector<ContactStable> stable, std::vector<ContactControls> controls);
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
