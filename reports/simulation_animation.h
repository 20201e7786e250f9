#pragma once
// The animation of a simulated push (docs/simulate.md): a self-contained HTML page
// whose SVG replays the trajectory frame by frame with SVG's own animation elements
// (no script): the slider with its feet and COF, the pusher, and the COF's path.

#include <string>

#include "analysis/case.h"
#include "analysis/physics/push_simulation.h"
#include "reports/simulation_json.h"

namespace pushcert {

/// The page for `result` of the request on case `c`. World frame of the trajectory
/// (the slider frame at t = 0, case units), y up. Deterministic text.
std::string simulation_animation_html(const Case& c, const SimulationRequest& request, const PushSimulation& result);

}  // namespace pushcert
