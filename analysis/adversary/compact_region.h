#pragma once
// A compact certified region: few extreme directions whose conic hull keeps almost all
// of the region (docs/adversary.md, "A compact region").
//
// The region of a line contact is the conic hull of Stable's rays and of certified
// directions; every extreme direction costs the planner a control and the checker a
// certificate. The choice below keeps Stable's rays and adds, one at a time, the
// certified direction whose addition covers the most rotation centers of the window
// (the area of the cone's sections w = +1 and w = -1 inside the window), then swaps
// chosen and unchosen directions while that area grows. The areas are computed in
// doubles: they only rank candidates. What is claimed (the chosen directions, each
// certified, and their exact cone) does not depend on them.

#include <cstddef>
#include <vector>

#include "analysis/adversary/conservatism_map.h"
#include "geometry/exact.h"

namespace pushcert {

/// The area of the sections w = +1 (ccw centers) and w = -1 (cw centers) of the conic
/// hull of `generators` inside the window, in doubles: the measure of a region's size
/// that the compact choice maximises. 0 for a cone of dimension below 3.
double section_area(const std::vector<Vec3>& generators, const MapWindow& window);

struct CompactChoice {
  std::vector<std::size_t> chosen;  ///< indices into the candidates, increasing
  double area_all = 0;              ///< section_area of Stable's rays and every candidate
  double area_chosen = 0;           ///< section_area of Stable's rays and the chosen
  /// area_chosen / area_all (1 when area_all is 0).
  double kept() const { return area_all > 0 ? area_chosen / area_all : 1.0; }
};

/// Chooses at most max_directions - stable.size() of `candidates` (certified directions)
/// to generate, with Stable's rays `stable`, a cone of nearly the section area of all of
/// them. max_directions = 0: every candidate. Deterministic.
CompactChoice choose_extreme_directions(const std::vector<Vec3>& stable, const std::vector<Vec3>& candidates,
                                        const MapWindow& window, std::size_t max_directions);

}  // namespace pushcert
