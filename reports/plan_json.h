#pragma once
// The `pushcert plan --json` document (docs/cli.md) and a plain-text summary.

#include <string>

#include <nlohmann/json.hpp>

#include "analysis/plan_search.h"
#include "analysis/plan_verify.h"

namespace pushcert {

/// {"scene", "status", "search", "cost", "expanded", "generated", "time_ms",
///  "reason" (when not found), "verified", "controls": [{"contact", "direction", "role"}],
///  "segments": [{"contact", "twist", "direction",
///  "length", "steps", "start", "end"}]}. Poses are [x, y, theta_deg] with theta in
/// (-180, 180]; "direction" is the exact primitive direction whose normalisation is
/// "twist" (the verifier checks its Stable membership exactly).
nlohmann::ordered_json plan_json(const Planner& planner, const PlanResult& result, SearchOrder order,
                                 const PlanVerdict* verdict);

/// A few lines for people: the outcome, statistics, and one line per segment.
std::string plan_summary(const Planner& planner, const PlanResult& result, SearchOrder order,
                         const PlanVerdict* verdict);

/// Theta in degrees, wrapped to (-180, 180].
double pose_degrees(double theta);

}  // namespace pushcert
