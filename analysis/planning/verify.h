#pragma once
// The plan verifier: checks a plan independently of how it was found.

#include <optional>
#include <string>
#include <vector>

#include "analysis/planning/refine.h"
#include "analysis/planning/search.h"

namespace pushcert {

/// What the verifier found.
struct PlanVerdict {
  bool ok = true;
  std::vector<std::string> problems;  ///< one sentence per failed check
  long recomputed_cost = 0;
  long samples = 0;  ///< poses checked by dense sampling
};

/// Verifies a plan of `planner`'s scene:
/// - every segment's direction is an exact direction of the usable set of its contact
///   (Stable's cone, for a car intersected with its feasible directions), checked
///   exactly on the rational direction; its unit twist is that direction normalised;
/// - continuity: the first segment starts at the start pose, each next one where the
///   previous ends, and integrating each segment in closed form lands on its end;
///   the last end lies in the goal neighbourhood;
/// - collision-freedom: PS clear of walls and obstacles at poses sampled densely along
///   every segment (at most step/16 apart) and the sound swept check of every step;
/// - the charged steps and the cost recomputed from the segments equal the claimed ones.
PlanVerdict verify_plan(const Planner& planner, const Plan& plan);

/// A search, its plan refined to land exactly on the goal when asked, and the plan that
/// is returned (the refined one when refinement succeeded) verified: what `pushcert
/// plan` and the Python package run.
struct CheckedPlan {
  PlanResult result;
  std::optional<GoalRefinement> refinement;  ///< with exact_goal, when a plan was found
  std::optional<PlanVerdict> verdict;        ///< when a plan was found
};
CheckedPlan plan_and_verify(const Planner& planner, SearchOrder order, bool exact_goal);

}  // namespace pushcert
