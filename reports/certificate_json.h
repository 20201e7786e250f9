#pragma once
// Certificates (docs/certificates.md) and the `pushcert certify --json` document.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/case.h"
#include "analysis/controllability/controllability.h"
#include "analysis/controllability/point_contact.h"
#include "analysis/stable_analysis.h"

namespace pushcert {

/// The certificate of one contact set: fingerprint, claims and exact witnesses.
nlohmann::ordered_json certificate_json(const Case& c, const std::vector<ContactStable>& stable,
                                        const SetVerdicts& v);

/// The same certificate as text: format_json(certificate_json(c, stable, v)), byte for
/// byte, written without building the document.
std::string certificate_text(const Case& c, const std::vector<ContactStable>& stable, const SetVerdicts& v);

/// One entry of `certify --json`: the set's contact ids, its verdicts, the theorem
/// checks and the certificate.
nlohmann::ordered_json set_verdicts_json(const Case& c, const std::vector<ContactStable>& stable,
                                         const SetVerdicts& v);

/// The certificate of a set of point-type contacts (docs/certificates.md, "Point-contact
/// sets").
nlohmann::ordered_json point_certificate_json(const Case& c, const PointSetVerdicts& v);

/// One entry of `certify --json` for a point-type set.
nlohmann::ordered_json point_set_verdicts_json(const Case& c, const PointSetVerdicts& v);

/// Theorem 6 for the case's slider: the qualifying convex-hull edges (slider frame).
nlohmann::ordered_json theorem6_json(const Case& c);

/// A file-name-safe label of a contact set: the ids joined by "+" with characters
/// outside [A-Za-z0-9_-] replaced by "_". A label over 160 characters (a large set)
/// becomes "<first>+<k>_more+<last>_<12 hex digits of the SHA-256 of the full label>",
/// so that it stays a valid file name and distinct sets keep distinct names.
std::string set_label(const Case& c, const std::vector<std::size_t>& contacts);

}  // namespace pushcert
