// pushcert-check: certified regions (docs/certificates.md, "Certified regions"), the
// fourth kind of certificate, written by `pushcert enlarge`. Part of the independent
// checker: it uses only the checker's own case reader and JSON reader.
#pragma once

#include <ostream>

#include "case.h"
#include "json.h"

namespace check {

/// Checks a certificate of kind "certified_region" against its case, whose fingerprint and
/// name the caller has already compared. Prints the verdict line on `out` and returns kOk,
/// or throws Failure: kMalformed for a document not of the spec'd form (naming its JSON
/// path), kRefuted for a claim that does not hold (naming the direction, the facet and,
/// for a leaf of a cover, its box).
int check_certified_region(const Json& root, const Case& c, std::ostream& out);

}  // namespace check
