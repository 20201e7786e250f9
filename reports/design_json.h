#pragma once
// The `pushcert design --json` document (docs/cli.md).

#include <nlohmann/json.hpp>

#include "analysis/case.h"
#include "analysis/design/fixture_design.h"

namespace pushcert {

/// {"case", "mu", "controllable": [{"contacts", "friction_margin",
/// "friction_margin_fails_by", "cof_margin", "cof_margin_fails_by"}], "controllable_size",
/// "controllable_count", "stlc": [...], "stlc_size", "stlc_count", "cof_limit", "bits"};
/// exact numbers as strings.
nlohmann::ordered_json design_json(const Case& c, const FixtureDesign& d, int bits);

}  // namespace pushcert
