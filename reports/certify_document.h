#pragma once
// The contact sets `pushcert certify` decides and its `--json` document (docs/cli.md),
// shared by the command line and the Python package.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/case.h"
#include "analysis/controllability/controllability.h"
#include "analysis/controllability/point_contact.h"
#include "analysis/stable_analysis.h"

namespace pushcert {

/// Which sets to certify: one set by contact ids, every nonempty subset of each kind,
/// or (neither) the default sets. The names are what error messages call the two
/// requests ("--set" and "--sets all" on the command line).
struct CertifySetsRequest {
  std::optional<std::vector<std::string>> ids;  ///< one set, by contact id
  bool all = false;                             ///< every nonempty subset of each kind
  std::string ids_name = "--set";
  std::string all_name = "--sets all";
  std::string ids_hint = "--set";  ///< how to ask for one set, in the too-many-subsets message
};

/// The sets of line contacts (Stable's pushes) and of point-type contacts (point
/// pushing, Section 3.2), never mixed; each sorted by contact index.
struct CertifySets {
  std::vector<std::vector<std::size_t>> line, point;
};

/// At most this many contacts of one kind for CertifySetsRequest::all (2^12 - 1 sets).
inline constexpr std::size_t kMaxAllSubsetContacts = 12;

/// The sets `pushcert certify` decides (docs/cli.md): the one set asked for; every
/// nonempty subset of each kind; or by default each line contact alone and all line
/// contacts together, and likewise for the point-type contacts. Point-type sets need a
/// bounded support (Prop. 5). Throws CaseError (reports/case_reader.h) naming the
/// request (an unknown or repeated id, a mixed set, too many contacts for all subsets)
/// or "contacts" (nothing to certify). *notes receives, before anything is thrown, what
/// was left out and why (point contacts of a case whose support is a set of points).
CertifySets choose_certify_sets(const Case& c, const CertifySetsRequest& request, std::vector<std::string>* notes);

/// The `pushcert certify --json` document: {"case", "case_fingerprint", "theorem6",
/// "sets": [set_verdicts_json...], "point_sets": [point_set_verdicts_json...]}.
nlohmann::ordered_json certify_document(const Case& c, const std::vector<ContactStable>& stable,
                                        const std::vector<SetVerdicts>& verdicts,
                                        const std::vector<PointSetVerdicts>& point_verdicts);

}  // namespace pushcert
