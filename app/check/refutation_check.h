// pushcert-check: the adversary's refutations (docs/certificates.md, "Refutations";
// "kind": "refutation", written by pushcert probe --json): a support distribution with the
// case's COF under which sticking is impossible for one direction of a line contact.
#pragma once

#include <ostream>

#include "case.h"
#include "json.h"

namespace check {

// Checks a certificate of kind "refutation" against its case, whose fingerprint and name
// the caller has already compared. Prints the verdict line on `out` and returns kOk, or
// throws Failure: kMalformed for a document not of the spec'd form (naming its JSON path),
// kRefuted for a witness that does not refute (naming what fails).
int check_refutation(const Json& root, const Case& c, std::ostream& out);

}  // namespace check
