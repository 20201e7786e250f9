#pragma once
// The certified region of `pushcert enlarge` as an SVG figure, in the style of the
// conservatism map (rotation-center plane, slider frame, ccw and cw panels).

#include <string>

#include "analysis/adversary/certified_region.h"
#include "analysis/case.h"

namespace pushcert {

/// A self-contained SVG document: per sense a panel with every grid cell coloured by its
/// class (in Stable; certified beyond Stable; certified for V_F but inside Theorem 4's
/// strip; refuted; undecided), the polygon of certified centers, the region's extreme
/// directions, Theorem 4's strip, the slider, its support, the contact and the COF, a
/// legend and the numbers. Deterministic output.
std::string region_svg(const Case& c, const std::string& contact_id, const StableRegion& region,
                       const CertifiedRegion& r);

}  // namespace pushcert
