#define BOOST_TEST_MODULE robustness
#include <boost/test/unit_test.hpp>

#include <random>

#include "analysis/robustness.h"
#include "reports/case_reader.h"

using namespace pushcert;

namespace {

Case square(const std::string& mu, const std::string& contacts) {
  return read_case(R"({"name": "sq", "slider": {"vertices": [[-1,-1],[1,-1],[1,1],[-1,1]]}, "mu": )" + mu +
                   R"(, "contacts": [)" + contacts + "]}");
}

}  // namespace

BOOST_AUTO_TEST_CASE(TheRobustRegionIsStableAtBothEndsOfTheFrictionInterval) {
  // Seeded check of the endpoint argument: the robust cone lies in Stable(mu') for
  // mu' at the ends and at sampled points between them.
  const Case c = square("\"1/2\"", R"({"id": "b", "type": "line", "from": ["-1/4", -1], "to": [1, -1]})");
  const Rational delta(1, 4);
  const std::vector<ContactStable> robust = robust_stable(c, delta);
  for (int k = 0; k <= 8; ++k) {
    const Rational mu = c.mu - delta * Rational(k, 8);
    const StableRegion s = stable(c.slider, c.contacts[0].line, mu);
    for (const Vec3& ray : robust[0].region->cone.rays()) BOOST_TEST(s.cone.contains(ray));
  }
  // It is exactly the smaller friction coefficient's region here: Stable shrinks as
  // mu drops, since every band line turns towards the normal.
  BOOST_TEST((robust[0].region->cone.rays() == stable(c.slider, c.contacts[0].line, c.mu - delta).cone.rays()));
}

BOOST_AUTO_TEST_CASE(TheSquaresOpposingEdgesStayStlcForAnyFrictionAboveZero) {
  // Pure normal forces through the COF exist at every mu' > 0 (interior of F), so
  // {bottom, top} stays STLC down to mu' -> 0: the margin converges to mu from below.
  const Case c = square("\"1/2\"", R"({"id": "b", "type": "line", "edge": 0}, {"id": "t", "type": "line", "edge": 2})");
  const FrictionMargin m = friction_margin(c, {0, 1}, DesignProperty::kStlc, 12);
  BOOST_TEST((m.upper == c.mu));
  BOOST_TEST((m.delta == c.mu - c.mu / Rational(4096)));
}

BOOST_AUTO_TEST_CASE(AnOffCentreContactLosesItsPureForceBelowAKnownFriction) {
  // Contact [1/4, 1] on the square's bottom edge: the pure force through the COF along
  // the left friction edge reaches the contact's end (1/4, -1) when mu' = 1/4; below,
  // F has no pure force and nothing is stable. With mu = 1/2 the controllability margin
  // is 1/4: held at delta < 1/4, lost beyond.
  const Case c = square("\"1/2\"", R"({"id": "r", "type": "line", "from": ["1/4", -1], "to": [1, -1]})");
  const FrictionMargin m = friction_margin(c, {0}, DesignProperty::kControllable, 16);
  BOOST_TEST((m.delta < Rational(1, 4)));
  BOOST_TEST((m.upper >= Rational(1, 4)));
  BOOST_TEST((m.upper - m.delta == c.mu / Rational(65536)));
}

BOOST_AUTO_TEST_CASE(MarginsNeedThePropertyAtTheNominalFriction) {
  const Case c = square("\"1/2\"", R"({"id": "b", "type": "line", "edge": 0})");
  BOOST_CHECK_THROW(friction_margin(c, {0}, DesignProperty::kStlc, 8), std::invalid_argument);
  BOOST_CHECK_THROW(robust_stable(c, Rational(1)), std::invalid_argument);
}
