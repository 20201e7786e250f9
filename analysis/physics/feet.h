#pragma once
// The feet a simulated slider rests on: a support distribution of point masses
// (analysis/adversary/support_distribution.h), each mass a foot whose weight is its
// share of the normal load. Slider frame (origin at the COF). The engine needs the
// feet to be an admissible distribution: positive weights, weighted mean exactly the
// COF, every foot inside or on the support region (decided exactly).

#include <cstdint>
#include <cstddef>
#include <vector>

#include "analysis/adversary/support_distribution.h"
#include "geometry/slider.h"

namespace pushcert {

/// The most feet a simulation takes (each foot is two bodies' worth of solver work).
inline constexpr std::size_t kMaxFeet = 1000;

/// Checks that `feet` (slider frame) is an admissible set of feet for `slider`: 1 to
/// kMaxFeet feet, every weight > 0, the weighted mean exactly the origin (the COF),
/// every foot inside or on the support polygon (or equal to one of the support points
/// of a point-set support). Throws std::invalid_argument naming the foot ("feet[2]:
/// ...") or the set ("feet: ...") and the reason. Exact; O(n) per foot for a polygon
/// of n vertices.
void validate_feet(const Slider& slider, const std::vector<PointMass>& feet);

/// `count` random feet (1 <= count <= kMaxFeet) admissible for `slider`, from a local
/// generator seeded with `seed` (the same arguments give the same feet). Groups of
/// three points drawn in the support's bounding box on a dyadic grid (each redrawn
/// until it lies in the support), kept when the
/// triangle holds the COF, with the weights that put its mean exactly at the COF
/// (origin_weights); a remainder of two is a pair on a random line through the COF,
/// of one the COF itself; the groups are mixed with random positive weights summing
/// to 1. On a point-set support (legs) the groups are ceil(count/3) random triangles of
/// support points around the COF (two when the COF is on an edge), feet at one point
/// merged (so there may be fewer, or up to two more, feet than `count`). Exact
/// rationals; the result passes validate_feet. Throws std::invalid_argument for a count
/// out of range, or when no group was found in 100,000 draws (a point-set support with
/// no triangle of support points around the COF).
std::vector<PointMass> random_feet(const Slider& slider, std::size_t count, std::uint64_t seed);

}  // namespace pushcert
