#pragma once
// The adversary's tests' square: the 2x2 square with its COF at the centre, pushed on
// its whole bottom edge at mu = 1/2 (Stable's region and F's facets worked by hand in
// docs/stable.md).

#include <optional>

#include "analysis/adversary/slack_facets.h"
#include "geometry/contact.h"
#include "geometry/exact.h"
#include "geometry/slider.h"
#include "geometry/stable.h"

namespace pushcert::test {

inline Rational q(long n, long d = 1) { return Rational(n) / Rational(d); }

struct Square {
  Slider slider{{{q(-1), q(-1)}, {q(1), q(-1)}, {q(1), q(1)}, {q(-1), q(1)}}, std::nullopt, std::nullopt};
  LineContact contact = make_line_contact({q(-1), q(-1)}, {q(1), q(-1)}, {q(0), q(1)});
  StableRegion region = stable(slider, contact, q(1, 2));
  SlackFacets facets = slack_facets(region.composite);
};

}  // namespace pushcert::test
