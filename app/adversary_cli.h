#pragma once
// Shared pieces of the adversary commands (probe, audit, map): flag values given as
// "--flag=value" or "--flag value", exact rational lists, the line contact by id, and
// refutations as certificates that pushcert-check re-checks.

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/adversary.h"
#include "analysis/case.h"
#include "geometry/composite_friction_cone.h"
#include "geometry/exact.h"

namespace pushcert::cli {

/// Splits "--flag=value" into ("--flag", "value"); other arguments come back unchanged
/// with no inline value.
struct FlagArg {
  std::string flag;
  std::optional<std::string> inline_value;
};
FlagArg split_flag(const std::string& arg);

/// Parses "a,b" (count 2) or "a,b,c" (count 3) of exact rational literals ("-3", "1/2",
/// "0.25"). On failure returns nullopt and sets *why.
std::optional<std::vector<Rational>> parse_rational_list(const std::string& text, std::size_t count,
                                                         std::string* why);

/// The index of the line contact with this id in the case, or nullopt after printing
/// a message to `err` (unknown id, or not a line contact).
std::optional<std::size_t> find_line_contact(const Case& c, const std::string& id, const std::string& command,
                                             std::ostream& err);

/// The certificate of a probe result for direction v at the line contact `contact`
/// (docs/certificates.md, "Refutations"): the case's fingerprint, the verdict, the
/// witness, whether Stable's region contains v, and for a refutation the violated facet
/// of F (the contact's composite friction cone).
nlohmann::ordered_json refutation_document(const Case& c, const std::string& contact, const Vec3& v,
                                           const ProbeResult& r, bool in_stable, const CompositeFrictionCone& F);

/// Runs pushcert-check on a refutation document (through a temporary file) against the
/// case file. Returns nothing when the checker establishes it (its verdict line in
/// *verdict), else its complaint.
std::optional<std::string> check_refutation(const nlohmann::ordered_json& doc, const std::string& case_file,
                                            std::string* verdict);

}  // namespace pushcert::cli
