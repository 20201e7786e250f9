#pragma once
// The `map.json` document of `pushcert map` (docs/cli.md).

#include <string>

#include <nlohmann/json.hpp>

#include "analysis/adversary/conservatism_map.h"
#include "analysis/case.h"

namespace pushcert {

/// The map's numbers, its class rows ("ccw_rows", "cw_rows": top row, largest y, first;
/// S in Stable, G not refuted but missed by Stable, R refuted, X in Stable and refuted)
/// and `stable_refutations`, the refutation certificates of any refuted Stable direction
/// (reports/refutation_json.h), which the caller has had checked.
nlohmann::ordered_json map_json(const Case& c, const std::string& contact, const ConservatismMap& map,
                                const nlohmann::ordered_json& stable_refutations);

}  // namespace pushcert
