#pragma once
// Reader for case files, format v1 (docs/case-format.md).

#include <stdexcept>
#include <string>

#include "analysis/case.h"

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

/// Parses and validates the text of a case file. Numbers are read as exact rationals.
/// Throws CaseError naming the first offending field.
Case read_case(const std::string& json_text);

/// Reads a case file from disk. Throws CaseError (path empty) if it cannot be read.
Case read_case_file(const std::string& file_path);

}  // namespace pushcert
