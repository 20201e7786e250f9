// pushcert-check: certified regions (docs/certificates.md, "Certified regions"), the
// fourth kind of certificate, written by `pushcert enlarge`. Part of the independent
// checker: it uses only the checker's own case reader and JSON reader.
#pragma once

#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "case.h"
#include "json.h"

namespace check {

/// Checks a certificate of kind "certified_region" against its case, whose fingerprint and
/// name the caller has already compared. Prints the verdict line on `out` and returns kOk,
/// or throws Failure: kMalformed for a document not of the spec'd form (naming its JSON
/// path), kRefuted for a claim that does not hold (naming the direction, the facet and,
/// for a leaf of a cover, its box).
int check_certified_region(const Json& root, const Case& c, std::ostream& out);

/// Regions already established for one case (--batch: the certificates of one part list
/// each contact's region in every set it belongs to), keyed by the contact's id and an
/// unambiguous text of the region's JSON. The check is a function of the case, the
/// contact and that JSON alone, so a region found here is established as before; only
/// regions that passed are kept.
using RegionMemo = std::map<std::string, std::vector<Vec3>>;

/// The directions of one contact's certified region as a certificate over certified
/// regions lists them (docs/certificates.md, "Certificates over certified regions"): the
/// array at JSON path `path`, each entry checked as in a certified_region certificate for
/// the line contact `contact`. Returns the directions (the region's generators), or
/// throws Failure as check_certified_region does. `memo` (optional) holds the case's
/// regions established before.
std::vector<Vec3> check_region_directions(const Json& directions, const std::string& path, const Case& c,
                                          const CaseContact& contact, RegionMemo* memo = nullptr);

}  // namespace check
