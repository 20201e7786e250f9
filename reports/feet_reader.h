#pragma once
// Readers of the feet a simulated slider rests on (docs/simulate.md): a feet file
// {"feet": [[x, y, weight], ...]} in the case frame, numbers exact (JSON numbers or
// strings such as "1/3"), and the worst-case distribution of a refutation certificate
// (docs/certificates.md, "Refutations"), whose points are in the slider frame. Both
// return the feet in the slider frame, validated against the slider
// (analysis/physics/feet.h).

#include <cstddef>
#include <string>
#include <vector>

#include "analysis/adversary/support_distribution.h"
#include "analysis/case.h"
#include "reports/case_reader.h"

namespace pushcert {

/// The largest feet file or certificate read (16 MiB).
inline constexpr std::size_t kMaxFeetFileBytes = 16u << 20;

/// Parses a feet file's text for the case `c`. Throws CaseError naming the JSON path
/// ("feet[2][1]") and the reason, including the feet's admissibility (weights > 0,
/// weighted mean the COF, every foot inside the support region).
std::vector<PointMass> read_feet(const std::string& json_text, const Case& c);

/// The witness of a refutation certificate's text as feet for `c`. Throws CaseError
/// naming the JSON path and the reason: not a refutation certificate, a certificate of
/// another case (its case_fingerprint), a malformed or inadmissible witness.
std::vector<PointMass> read_witness_feet(const std::string& json_text, const Case& c);

/// Reads a file whole for the readers above. Throws CaseError (path empty) if it cannot
/// be read or is larger than kMaxFeetFileBytes.
std::string read_feet_file(const std::string& file_path);

}  // namespace pushcert
