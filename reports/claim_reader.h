#pragma once
// Reader for claim files of `pushcert audit` (docs/cli.md): a claimed set of pushing
// directions, as half-spaces {"halfspaces": [[A, B, C], ...]} (A*vx + B*vy + C*w >= 0)
// or as rotation-center polygons per sense plus translation directions
// {"rotation_centers": {"ccw": [[x, y], ...], "cw": [...]}, "translations": [[dx, dy], ...]},
// slider frame, numbers exact (JSON numbers or strings such as "1/3").

#include <cstddef>
#include <string>

#include "analysis/adversary/audit.h"
#include "reports/case_reader.h"

namespace pushcert {

/// The claim format's limits: beyond them a claim is refused, naming the field.
inline constexpr std::size_t kMaxClaimFileBytes = 64u << 20;  ///< the claim file (64 MiB)
inline constexpr std::size_t kMaxClaimItems = 100000;         ///< half-spaces, translations, or one sense's centers

/// Parses and validates a claim. Throws CaseError naming the JSON path (e.g.
/// "halfspaces[2][1]") and the reason.
ClaimedRegion read_claim(const std::string& json_text);

/// Reads a claim file. Throws CaseError (path empty) if it cannot be read.
ClaimedRegion read_claim_file(const std::string& file_path);

}  // namespace pushcert
