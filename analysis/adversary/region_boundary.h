#pragma once
// The certified region without the full map (docs/adversary.md, "The boundary method").
//
// Per sense, the certified rotation centers around Stable's region are found by rays:
// from a center of the region (the middle of Stable's section of that sense, or of the
// certified seeds of a coarse scan where Stable has none), each ray is bisected on the
// boundary of the set of centers that are in Stable's cone or carry an envelope
// certificate outside Theorem 4's strip. The last certified point of each ray, the
// certified seeds and Stable's rays generate the region; the compact choice
// (compact_region.h) keeps at most EnlargeOptions::max_directions of its extreme
// directions. Each kept direction is a ray of Stable's cone or has its own envelope
// certificate, exactly as in the reference method: what changes is only which
// directions are tried (a few hundred instead of the map's 80,000).
//
// A ray whose certified set is not star-shaped around the start may stop at an inner
// boundary: that loses area, never soundness (only certified points are kept); the
// reference map measures the loss (tests, docs/performance.md).

#include <utility>
#include <vector>

#include "analysis/adversary/region_types.h"
#include "geometry/stable.h"

namespace pushcert {

/// The region by the boundary method. Deterministic for any number of threads (every
/// ray and every row of the seed scan is certified from a restarted certifier).
CertifiedRegion boundary_region(const Slider& slider, const StableRegion& region, const EnlargeOptions& options);

/// Sets r.extreme, r.extreme_found, r.area_found and r.area_kept from Stable's rays and
/// the certified directions (each with its certificate): the extreme rays of their
/// cone, reduced to at most max_directions by the compact choice. Shared by both
/// methods.
void set_extreme_directions(CertifiedRegion& r, const StableRegion& region,
                            std::vector<std::pair<Vec3, EnvelopeCertificate>> certified, const MapWindow& window,
                            std::size_t max_directions);

/// The section of a cone at w = sense (its rotation centers of that sense) inside the
/// window: geometry/cor_window.h's rotation_centers_in_window for a map's window (a
/// convex polygon counterclockwise; empty when it has no area). Exact.
std::vector<Vec2> cone_section(const PolyhedralCone& cone, int sense, const MapWindow& window);

/// Adds one direction of class c to r's tallies (directions, stable, certified, ...,
/// not_refuted).
void count_direction(CertifiedRegion& r, RegionClass c);

/// Certifies each envelope direction of r.extreme again with alpha_k half the LP's
/// margin (EnvelopeOptions::alpha_share), so that it holds for centers of friction
/// displaced by up to alpha_k / |beta_k| (the COF margins of designs over the region);
/// a direction whose cover fails with that alpha keeps its certificate with alpha = 0.
void strengthen_for_cof(CertifiedRegion& r, EnvelopeCertifier& certifier);

}  // namespace pushcert
