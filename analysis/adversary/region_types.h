#pragma once
// The types of a certified region (certified_region.h): the classes of directions, the
// extreme directions with their certificates, the options of both methods, the region
// and its coverage of a reference map. Apart from the functions so that the methods'
// own files (region_boundary.h) and certified_region.cpp can share them without
// including each other.

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "analysis/adversary/conservatism_map.h"
#include "analysis/adversary/envelope.h"

namespace pushcert {

/// The class of one grid direction.
enum class RegionClass : unsigned char {
  kStable,     ///< in Stable's region
  kCertified,  ///< outside Stable's region, with an envelope certificate, outside the strip
  kStrip,      ///< an envelope certificate, but the center inside Theorem 4's strip
  kRefuted,    ///< refuted with an exactly verified witness
  kUndecided,  ///< not refuted, not certified
};
inline const char* to_string(RegionClass c) {
  switch (c) {
    case RegionClass::kStable: return "stable";
    case RegionClass::kCertified: return "certified";
    case RegionClass::kStrip: return "strip";
    case RegionClass::kRefuted: return "refuted";
    case RegionClass::kUndecided: return "undecided";
  }
  return "?";
}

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
}  // namespace pushcert
