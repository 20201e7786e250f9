#pragma once
// JSON and plain-text renderings of Stable's results for a case.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/case.h"
#include "analysis/stable_analysis.h"

namespace pushcert {

/// Exact text of a rational for JSON ("3", "-1/2").
nlohmann::ordered_json exact_json(const Rational& q);
nlohmann::ordered_json exact_json(const Vec2& p);
nlohmann::ordered_json exact_json(const Vec3& v);

/// The `pushcert stable --json` document (docs/cli.md): the case name, the COF in the
/// case frame, and per contact the Stable half-spaces, extremal directions, pure-force
/// class and composite friction cone. All numbers exact strings; all geometry in the
/// slider frame. Deterministic: the same case gives byte-identical text. Its size and
/// cost depend on the contacts only, not on the number of slider vertices.
nlohmann::ordered_json stable_json(const Case& c, const std::vector<ContactStable>& results);

/// A short human summary of the same results.
std::string stable_summary(const Case& c, const std::vector<ContactStable>& results);

}  // namespace pushcert

namespace pushcert {

/// Pretty-prints JSON with two-space indentation, keeping arrays of scalars on one
/// line ("v": ["1", "2", "0"]). Deterministic; ends without a newline.
std::string format_json(const nlohmann::ordered_json& doc);

}  // namespace pushcert
