#pragma once
// The sliders of the physics campaign (docs/simulate.md, "The validation campaign")
// besides the bundled cases: seeded random convex sliders, and the shapes of a public
// pushing benchmark at their published sizes. Shared by the reproduction item and the
// calibration bench, so that the bench re-runs exactly the item's pushes.

#include <cstdint>
#include <vector>

#include "analysis/case.h"

namespace pushcert::reproduction {

/// The physics item's random sliders: how many, and the stream of the reproduction
/// seed they are drawn from (derived_seed(seed, kPhysicsRandomSliderStream)).
inline constexpr int kPhysicsRandomSliders = 24;
inline constexpr std::uint64_t kPhysicsRandomSliderStream = 401;

/// `count` seeded random sliders named "random_0", "random_1", ...: strictly convex
/// integer polygons of 3 to 6 vertices (coordinates within 24), the COF at the area
/// centroid, mu drawn from {1/4, 1/2, 1, 3/2}, a line contact on every hull edge. The
/// same (seed, count) gives the same cases; the first k of a longer list are the list
/// of k. Precondition: count >= 0.
std::vector<Case> physics_random_sliders(std::uint64_t seed, int count);

/// The shapes of a public pushing benchmark at their published sizes (case units: mm):
/// rectangles 90 x 90, 89.91 x 112.58 and 135.01 x 89.94; right triangles with legs
/// 125.87 / 125.90, 125.87 / 151.00 and 125.61 / 176.5; a regular hexagon of
/// circumradius 60.5 (sqrt(3)/2 rounded to 1e-9); ellipses 105 x 105, 105 x 130.89 and
/// 105 x 157 as 16-gons of exact points on the ellipse. Each with the COF at the
/// centroid and a line contact on every hull edge, once with mu = 1/4 and once with
/// mu = 1 (20 cases, named e.g. "rect_9000x9000_mu1_4": sizes in hundredths of a mm).
std::vector<Case> pushing_benchmark_cases();

}  // namespace pushcert::reproduction
