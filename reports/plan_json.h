#pragma once
// The `pushcert plan --json` document (docs/cli.md) and a plain-text summary.

#include <string>

#include <nlohmann/json.hpp>

#include "analysis/planning/refine.h"
#include "analysis/planning/search.h"
#include "analysis/planning/verify.h"

namespace pushcert {

/// {"scene", "status", "search", "cost", "expanded", "generated", "time_ms",
///  "reason" (when not found), "verified", "controls": [{"contact", "direction", "role"}],
///  "segments": [{"contact", "twist", "direction",
///  "length", "steps", "start", "end"}]}. Poses are [x, y, theta_deg] with theta in
/// (-180, 180]; "direction" is the exact primitive direction whose normalisation is
/// "twist" (the verifier checks its Stable membership exactly).
/// With a goal refinement (Section 4.5), "exact_goal": {"refined", "backed_up_steps",
/// "landing_error"} or {"refined": false, "reason"}; the segments are then the refined plan's.
nlohmann::ordered_json plan_json(const Planner& planner, const PlanResult& result, SearchOrder order,
                                 const PlanVerdict* verdict, const GoalRefinement* refinement = nullptr);

/// A few lines for people: the outcome, statistics, and one line per segment.
std::string plan_summary(const Planner& planner, const PlanResult& result, SearchOrder order,
                         const PlanVerdict* verdict, const GoalRefinement* refinement = nullptr);

/// Theta in degrees, wrapped to (-180, 180].
double pose_degrees(double theta);

}  // namespace pushcert
