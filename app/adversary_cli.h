#pragma once
// Shared pieces of the adversary commands (probe, map): flag values given as
// "--flag=value" or "--flag value", exact rational lists, the line contact by id.

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "analysis/case.h"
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

}  // namespace pushcert::cli
