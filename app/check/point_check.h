// pushcert-check: the checks of a point-contact certificate (docs/certificates.md,
// "Point-contact sets"; Section 3.2: Prop. 5, Theorems 2 and 3): every force one that
// the pusher of its contact can apply (the wrench pieces, recomputed from the case), and
// each witness of the kind its claim needs. A disk's boundary has no finite set of
// generators: only pure_only is established for it.
#pragma once

#include "case.h"
#include "certificate_reading.h"

namespace check {

// Checks the claims of `cert` (read by read_point_certificate) against the case `c`.
// Returns if every claim holds; throws Failure(kRefuted) naming the first that does not.
void verify_point_certificate(const Case& c, const PointCertificate& cert);

}  // namespace check
