#pragma once
// A probe result as a refutation certificate (docs/certificates.md, "Refutations"): what
// `pushcert probe --json` prints and what map and audit list, checked by pushcert-check.

#include <string>

#include <nlohmann/json.hpp>

#include "analysis/adversary/probe.h"
#include "analysis/case.h"
#include "geometry/composite_friction_cone.h"
#include "geometry/exact.h"

namespace pushcert {

/// The certificate of a probe result for direction v at the line contact `contact`: the
/// case's fingerprint, the verdict, the witness, whether Stable's region contains v, and
/// for a refutation the violated facet of F (the contact's composite friction cone).
nlohmann::ordered_json refutation_document(const Case& c, const std::string& contact, const Vec3& v,
                                           const ProbeResult& r, bool in_stable, const CompositeFrictionCone& F);

}  // namespace pushcert
