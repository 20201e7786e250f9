#pragma once
// The shapes of the adversary's tests: the 2x2 square with its COF at the centre, pushed
// on its whole bottom edge at mu = 1/2 (Stable's region and F's facets worked by hand
// in docs/stable.md), and the offset-COF rectangle of cases/offset_cof.json (the
// benchmark's shape: no symmetry hides a wrong optimum).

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

struct OffsetRectangle {
  Slider slider{{{q(0), q(0)}, {q(4), q(0)}, {q(4), q(2)}, {q(0), q(2)}}, Vec2{q(1), q(1)}, std::nullopt};
  LineContact contact =
      make_line_contact(slider.to_slider_frame({q(0), q(0)}), slider.to_slider_frame({q(4), q(0)}), {q(0), q(1)});
};

}  // namespace pushcert::test
