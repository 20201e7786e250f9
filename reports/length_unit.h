#pragma once
// Length units of drawings (DXF $INSUNITS, SVG width/height, --units), exactly.

#include <optional>
#include <string>

#include "geometry/exact.h"

namespace pushcert {

/// A length unit: its name as the command line and the docs write it, and its length
/// in millimetres, exactly (1 in = 25.4 mm by definition).
struct LengthUnit {
  std::string name;
  Rational millimetres;
};

/// The unit of a name: "mm", "cm", "m", "in", and for drawings also "ft", "yd", "um",
/// "km", "pt" (1/72 in), "pc" (1/6 in), "px" (1/96 in, CSS). Nullopt for anything else.
std::optional<LengthUnit> length_unit_named(const std::string& name);

/// The unit of a DXF $INSUNITS code: 1 in, 2 ft, 4 mm, 5 cm, 6 m, 7 km, 10 yd, 13 um;
/// nullopt for 0 (unitless) and for codes without an exact metric length here (the
/// caller refuses those: `known` is set false).
std::optional<LengthUnit> length_unit_of_insunits(long code, bool* known);

}  // namespace pushcert
