#pragma once
// The plot of a simulated push (docs/simulate.md): slip and separation (case units) and
// rotation (radians) of the slider relative to the rigid stuck motion, against the
// distance pushed, with the stuck tolerance marked.

#include <string>

#include "analysis/physics/push_simulation.h"

namespace pushcert {

/// An SVG figure of result.trajectory's slip, separation and rotation against its
/// distance. Deterministic text.
std::string simulation_plot_svg(const PushSimulation& result);

}  // namespace pushcert
