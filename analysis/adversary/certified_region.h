#pragma once
// The certified region of a line contact: the directions proved stable for every
// support distribution with the case's COF, Stable's included (docs/adversary.md,
// "Certified directions").
//
// The conservatism map (conservatism_map.h) classifies a grid of rotation centers and a
// fan of translations against the adversary: in Stable's region, refuted with an exact
// witness, or not refuted. Every rotation of the grid that is not refuted and not in
// Stable's region is then given to the envelope certifier (envelope.h): certified when
// its certificate is built and its center lies outside Theorem 4's strip; "strip" when
// the certificate is built but the center lies inside the strip (f(v) in F for every
// distribution, but Theorem 4 does not make sticking the only mode); undecided
// otherwise. Translations: f(v) does not depend on the distribution, and Stable's
// translations are exactly those in F, so the map's classes are final.
//
// The region is the conic hull of Stable's cone and the certified directions: by Prop. 3
// every direction of it is available to a pusher that switches between its extreme
// directions, each of which is stable on its own (a ray of Stable's cone, or a certified
// grid direction with its certificate).

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "analysis/adversary/conservatism_map.h"
#include "analysis/adversary/envelope.h"
#include "analysis/stable_analysis.h"

namespace pushcert {

/// The class of one grid direction.
enum class RegionClass : unsigned char {
  kStable,     ///< in Stable's region
  kCertified,  ///< outside Stable's region, with an envelope certificate, outside the strip
  kStrip,      ///< an envelope certificate, but the center inside Theorem 4's strip
  kRefuted,    ///< refuted with an exactly verified witness
  kUndecided,  ///< not refuted, not certified
};
const char* to_string(RegionClass c);

/// An extreme direction of the certified region: a ray of Stable's cone, or a certified
/// grid direction with its envelope certificate.
struct RegionDirection {
  Vec3 v;  ///< primitive
  std::optional<EnvelopeCertificate> envelope;  ///< empty for a ray of Stable's cone
};

/// How the region is found.
enum class RegionMethod : unsigned char {
  /// From Stable's region outward: rays of rotation centers bisected on the boundary of
  /// the certified set, plus a coarse scan of seeds (region_boundary.h). The default.
  kBoundary,
  /// The full conservatism map, every rotation it does not refute certified or not:
  /// the reference the boundary method is measured against.
  kReferenceMap,
};

/// The boundary method's settings (region_boundary.h).
struct BoundaryOptions {
  int rays = 32;        ///< rays of rotation centers per sense, out from a center of the region
  int bisections = 8;   ///< halvings of each ray: the boundary to 1/256 of the ray's length
  int seed_grid = 8;    ///< a seed_grid x seed_grid scan of the window per sense
  int rounds = 6;       ///< refinement rounds from the hull's vertices at most
};

struct EnlargeOptions {
  /// The window, the threads and the progress reports; the grid, the sample and the
  /// translations are the reference map's only.
  MapOptions map;
  EnvelopeOptions envelope;
  RegionMethod method = RegionMethod::kBoundary;
  BoundaryOptions boundary;
  /// At most this many extreme directions, Stable's rays included (compact_region.h);
  /// 0 keeps every extreme direction found. Stable's rays are always kept.
  std::size_t max_directions = 12;
};

/// One rotation center the boundary method tested, with its class (kStable: in
/// Stable's cone, not given to the certifier; never kRefuted).
struct RegionProbe {
  Vec2 center;
  int sense = 1;  ///< +1 ccw, -1 cw
  RegionClass cls = RegionClass::kUndecided;
};

struct CertifiedRegion {
  RegionMethod method = RegionMethod::kReferenceMap;
  /// The reference method: the outer bound (the map's classes). The boundary method:
  /// only the window (xmin, ymin, side) and samples (the certifier's LP sample); grid
  /// 0 and no cells.
  ConservatismMap map;
  /// Classes parallel to map.ccw, map.cw and map.translations.
  std::vector<RegionClass> ccw, cw, translations;
  std::size_t directions = 0, stable = 0, certified = 0, strip = 0, refuted = 0, undecided = 0;
  std::size_t not_refuted = 0;  ///< certified (Stable's included) + strip + undecided
  /// Why the undecided grid rotations stayed undecided, by EnvelopeFailure.
  std::array<std::size_t, 5> failures{};
  /// The extreme rays of the region, Stable's first then the certified, each sorted.
  std::vector<RegionDirection> extreme;
  /// Per sense, the convex hull (counterclockwise) of the grid's certified centers,
  /// Stable's included: the certified region as seen in the window.
  std::vector<Vec2> ccw_polygon, cw_polygon;
  /// The boundary method's tested centers, in the order tested per ray (empty for the
  /// reference method).
  std::vector<RegionProbe> probes;
  /// The extreme directions of the cone of everything certified, before the compact
  /// choice kept `extreme` (each with its certificate, as in `extreme`), their count,
  /// and the section areas of the two cones (compact_region.h).
  std::vector<RegionDirection> found;
  std::size_t extreme_found = 0;
  double area_found = 0, area_kept = 0;
  std::size_t boxes = 0;         ///< boxes bounded by the certifiers
  double seconds_certify = 0;    ///< the certifiers' thread time
  /// certified / not_refuted: how close the inner bound comes to the outer bound (the
  /// reference method; for the boundary method a share of its probes only).
  double share_certified() const {
    return not_refuted == 0 ? 0.0 : static_cast<double>(certified) / static_cast<double>(not_refuted);
  }
};

/// Computes the certified region of `region` (Stable's result for a line contact of
/// `slider`). Deterministic for any number of threads. Throws std::invalid_argument as
/// conservatism_map does, and for a contact whose composite friction cone is {0}.
CertifiedRegion certified_region(const Slider& slider, const StableRegion& region, const EnlargeOptions& options);

/// The certified regions of the listed contacts, indexed as `stable` (Case::contacts):
/// one for each listed contact with Stable's region and a composite friction cone other
/// than {0}, each computed once; nothing for the others. `progress`, when set, gets the
/// reports of options.map.progress with the contact's index.
using RegionProgress = std::function<void(std::size_t contact, const char* phase, std::size_t done, std::size_t total)>;
std::vector<std::optional<CertifiedRegion>> certified_regions(const Slider& slider,
                                                              const std::vector<ContactStable>& stable,
                                                              const std::vector<std::size_t>& contacts,
                                                              const EnlargeOptions& options,
                                                              const RegionProgress& progress = {});

/// Pointers to the regions that are set (null for the others), as with_certified_cones
/// takes them.
std::vector<const CertifiedRegion*> region_pointers(const std::vector<std::optional<CertifiedRegion>>& regions);

/// The certified directions beyond Stable that generate the region with Stable's cone:
/// the extreme directions with an envelope certificate.
std::vector<Vec3> envelope_generators(const CertifiedRegion& r);

/// How much of a reference region's not-refuted directions (its map's cells and
/// translations) a cone contains, and how many refuted ones (a cone is usable through
/// Prop. 3 wherever it reaches, but a refuted direction inside it says the certified set
/// is not convex there).
struct RegionCoverage {
  std::size_t not_refuted = 0, covered = 0, refuted_inside = 0;
  double share() const {
    return not_refuted == 0 ? 1.0 : static_cast<double>(covered) / static_cast<double>(not_refuted);
  }
};
/// Precondition: reference.method is kReferenceMap. Exact membership tests.
RegionCoverage coverage(const CertifiedRegion& reference, const PolyhedralCone& cone);

/// The section of a cone at w = sense (its rotation centers of that sense) inside the
/// window, a convex polygon counterclockwise (fewer than 3 points when it has no area).
/// Exact.
std::vector<Vec2> cone_section(const PolyhedralCone& cone, int sense, const MapWindow& window);

/// The cone generated by the region's extreme directions (Stable's cone when the region
/// adds nothing). Empty ({0}) for a region without directions.
PolyhedralCone certified_cone(const CertifiedRegion& r);
/// The cone of every extreme direction found, before the compact choice.
PolyhedralCone found_cone(const CertifiedRegion& r);

/// Stable's results with the region of every line contact that has an entry in
/// `regions` (indexed as Case::contacts) replaced by its certified cone: `cone` and
/// `extremal` are the certified cone's, and `constraints` its facet half-spaces (labelled
/// as friction bands: certificates over certified cones do not name constraints), so
/// that certify_set, the planner and the minimal-set search use the certified
/// directions. The other fields (bands, composite cone, contact) are Stable's.
std::vector<ContactStable> with_certified_cones(const std::vector<ContactStable>& stable,
                                                const std::vector<const CertifiedRegion*>& regions);

}  // namespace pushcert
