#pragma once
// Pushing plans drawn in the style of Figs. 13 to 18.

#include <string>

#include "analysis/planning/search.h"

namespace pushcert {

/// A self-contained SVG of a scene and (when found) its plan: the workspace, the
/// obstacles, the goal neighbourhood, the slider at the start and goal and drawn at
/// intervals along the path, the path of the COF, and the pusher at its contact
/// (a thick bar on the pushed edge; the pusher outline where one is given). Doubles for
/// drawing only; deterministic output.
std::string plan_svg(const Planner& planner, const PlanResult& result);

}  // namespace pushcert
