#pragma once
// The conservatism map as an SVG heat map, in the style of Fig. 11 (rotation-center
// plane, slider frame, ccw and cw panels side by side).

#include <string>

#include "analysis/adversary/conservatism_map.h"
#include "analysis/case.h"

namespace pushcert {

/// A self-contained SVG document: per sense a panel with every grid cell coloured by
/// class (inside Stable; not refuted but missed by Stable; refuted; a refuted Stable
/// direction in black) and shaded by the adversary's slack, the slider, its support
/// region, the contact and the COF drawn over it, a legend and the map's numbers.
/// Doubles for drawing only. Deterministic output.
std::string map_svg(const Case& c, const std::string& contact_id, const StableRegion& region,
                    const ConservatismMap& map);

}  // namespace pushcert
