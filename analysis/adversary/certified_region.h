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

struct EnlargeOptions {
  MapOptions map;  ///< the grid, the sample, the threads, the window and the progress reports
  EnvelopeOptions envelope;
};

struct CertifiedRegion {
  ConservatismMap map;  ///< the outer bound (the map's classes)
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
  std::size_t boxes = 0;         ///< boxes bounded by the certifiers
  double seconds_certify = 0;    ///< the certifiers' thread time
  /// certified / not_refuted: how close the inner bound comes to the outer bound.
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
/// per sense, the directions of the hull vertices of the certified (not Stable) centers,
/// each a grid direction with an envelope certificate, outside Theorem 4's strip.
std::vector<Vec3> envelope_generators(const CertifiedRegion& r);

/// The cone generated by the region's extreme directions (Stable's cone when the region
/// adds nothing). Empty ({0}) for a region without directions.
PolyhedralCone certified_cone(const CertifiedRegion& r);

/// Stable's results with the region of every line contact that has an entry in
/// `regions` (indexed as Case::contacts) replaced by its certified cone: `cone` and
/// `extremal` are the certified cone's, and `constraints` its facet half-spaces (labelled
/// as friction bands: certificates over certified cones do not name constraints), so
/// that certify_set, the planner and the minimal-set search use the certified
/// directions. The other fields (bands, composite cone, contact) are Stable's.
std::vector<ContactStable> with_certified_cones(const std::vector<ContactStable>& stable,
                                                const std::vector<const CertifiedRegion*>& regions);

}  // namespace pushcert
