// pushcert-check: the checks of a line-contact certificate (docs/certificates.md, "Line-
// contact sets"): every direction in Stable's region of its contact (the eight band
// half-spaces, recomputed from the case), every bound a Farkas combination of those
// half-spaces, and each witness of the kind its claim needs (Props. 1 to 4). Over
// certified regions the directions and bounds are checked against each contact's
// region instead (region_check.h).
#pragma once

#include <cstddef>
#include <map>

#include "case.h"
#include "certificate_reading.h"
#include "region_check.h"

namespace check {

// The line geometry of a case's contacts, by position in the case, computed when first
// needed: the certificates of one part share it (--batch). A contact whose geometry
// is refuted is not kept, so it is refuted again each time.
using LineGeometryCache = std::map<std::size_t, LineGeometry>;

// Checks the claims of `cert` (read by read_line_certificate) against the case `c`.
// Returns if every claim holds; throws Failure(kRefuted) naming the first that does not,
// or Failure(kMalformed) for a certified region that is not of the spec'd form.
// `cache` holds the case's line geometry (filled as needed), `regions` (optional) the
// case's certified regions established before (filled as they are).
void verify_line_certificate(const Case& c, const LineCertificate& cert, LineGeometryCache& cache,
                             RegionMemo* regions = nullptr);

}  // namespace check
