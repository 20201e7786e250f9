#pragma once
// Reader for case files, format v1 (docs/case-format.md).

#include <cstddef>
#include <stdexcept>
#include <string>

#include "analysis/case.h"
#include "reports/json_document.h"

namespace pushcert {

/// A case file that cannot be used: `path` is the JSON path of the offending field
/// (e.g. "contacts[1].edge"; empty for the document as a whole), `reason` says why.
class CaseError : public std::runtime_error {
 public:
  CaseError(std::string path, std::string reason);
  const std::string& path() const { return path_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string path_;
  std::string reason_;
};

/// Throws CaseError(path, "expected <t>, got <n's type>") unless `n` has type `t`: the
/// type check of the readers whose errors are CaseErrors (cases, claims, feet).
void expect_json_type(const JsonNode& n, JsonNode::Type t, const std::string& path);

/// The case format's size limits (docs/case-format.md): beyond them a case is
/// refused with a message rather than computed for minutes.
inline constexpr std::size_t kMaxCaseVertices = 1000000;       ///< slider vertices, and support points
inline constexpr std::size_t kMaxCaseContacts = 4096;          ///< entries of "contacts"
inline constexpr std::size_t kMaxCaseFileBytes = 256u << 20;   ///< the case file (256 MiB)

/// The case format's exact number reader, for other readers of the same conventions
/// (claim files): a JSON number or a number in a string ("1/3"), exactly. Throws
/// CaseError naming `path`.
Rational read_exact_number(const JsonNode& n, const std::string& path);
/// A point [x, y] of exact numbers. Throws CaseError naming `path` (or its element).
Vec2 read_exact_point(const JsonNode& n, const std::string& path);

/// Parses and validates the text of a case file. Numbers are read as exact rationals.
/// Throws CaseError naming the first offending field. O(L + n log n) for a text of
/// length L and a slider of n vertices (the polygon checks and hulls are sweeps and
/// sorts; the canonical text and its SHA-256 are linear), plus O(n) per point contact
/// located on the outline and per support point checked against the polygon.
Case read_case(const std::string& json_text);

/// Reads a case file from disk. Throws CaseError (path empty) if it cannot be read or
/// is larger than kMaxCaseFileBytes.
Case read_case_file(const std::string& file_path);

}  // namespace pushcert
