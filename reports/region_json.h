#pragma once
// The documents of `pushcert enlarge` (docs/cli.md): the certified region's certificate
// (docs/certificates.md, "Certified regions"), which pushcert-check re-checks, and the
// region's summary with its class rows.

#include <string>

#include <nlohmann/json.hpp>

#include "analysis/adversary/certified_region.h"
#include "analysis/case.h"
#include "analysis/controllability/controllability.h"
#include "analysis/stable_analysis.h"

namespace pushcert {

/// "ccw", "cw" or "translation", by the sign of w.
const char* direction_kind(const Vec3& v);

/// One direction as the documents write it: {"v", "kind", "cor"} (exact strings; cor
/// null for a translation).
nlohmann::ordered_json direction_json(const Vec3& v);

/// The certificate of kind "certified_region": every extreme direction of the region
/// with its source ("stable" or "envelope") and, for the envelope ones, the envelope
/// certificate; the counts, grid and sample size as information.
nlohmann::ordered_json region_certificate(const Case& c, const std::string& contact, const CertifiedRegion& r);

/// The extreme directions of a region as the certificates list them: {"v", "kind",
/// "cor", "source"} and, for "envelope", the envelope certificate.
nlohmann::ordered_json region_directions_json(const CertifiedRegion& r);

/// The certificate of a contact set whose directions are the certified regions of its
/// contacts (docs/certificates.md, "Certificates over certified regions"): that of
/// certificate_json over `certified` (with_certified_cones), with "direction_set":
/// "certified", its bounds without multipliers (the checker checks a bound on each
/// listed direction of the contact's region) and "regions": per contact of the set, its
/// region's directions. `regions` is indexed as Case::contacts.
nlohmann::ordered_json certified_set_certificate(const Case& c, const std::vector<ContactStable>& certified,
                                                 const SetVerdicts& v,
                                                 const std::vector<const CertifiedRegion*>& regions);

/// The summary: {"contact", "directions", "counts", ...}, the per-sense polygons of
/// certified centers, the reasons for the undecided cells and the class rows (top row
/// first; S in Stable, C certified beyond Stable, T certified for V_F but inside
/// Theorem 4's strip, R refuted, U undecided).
nlohmann::ordered_json enlarge_json(const Case& c, const std::string& contact, const CertifiedRegion& r);

/// The reference map's numbers beside a region: its counts and share, and how much of
/// its not-refuted set the region's cone (`region`; before the compact choice
/// `region_found`) and the map region's own cone (`own`, `own_found`) cover.
nlohmann::ordered_json reference_json(const CertifiedRegion& reference, const RegionCoverage& region,
                                      const RegionCoverage& region_found, const RegionCoverage& own,
                                      const RegionCoverage& own_found);

}  // namespace pushcert
