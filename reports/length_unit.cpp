#include "reports/length_unit.h"

namespace pushcert {

std::optional<LengthUnit> length_unit_named(const std::string& name) {
  const Rational inch(254, 10);
  if (name == "mm") return LengthUnit{name, Rational(1)};
  if (name == "cm") return LengthUnit{name, Rational(10)};
  if (name == "m") return LengthUnit{name, Rational(1000)};
  if (name == "km") return LengthUnit{name, Rational(1000000)};
  if (name == "um") return LengthUnit{name, Rational(1, 1000)};
  if (name == "in") return LengthUnit{name, inch};
  if (name == "ft") return LengthUnit{name, Rational(12) * inch};
  if (name == "yd") return LengthUnit{name, Rational(36) * inch};
  if (name == "pt") return LengthUnit{name, inch / Rational(72)};
  if (name == "pc") return LengthUnit{name, inch / Rational(6)};
  if (name == "px") return LengthUnit{name, inch / Rational(96)};
  return std::nullopt;
}

std::optional<LengthUnit> length_unit_of_insunits(long code, bool* known) {
  *known = true;
  switch (code) {
    case 0: return std::nullopt;
    case 1: return length_unit_named("in");
    case 2: return length_unit_named("ft");
    case 4: return length_unit_named("mm");
    case 5: return length_unit_named("cm");
    case 6: return length_unit_named("m");
    case 7: return length_unit_named("km");
    case 10: return length_unit_named("yd");
    case 13: return length_unit_named("um");
    default: *known = false; return std::nullopt;
  }
}

}  // namespace pushcert
