#define BOOST_TEST_MODULE point_contact
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>

#include "analysis/controllability/point_contact.h"
#include "geometry/polygon.h"
#include "reports/case_reader.h"

// Section 3.2: Prop. 5 and Theorems 2 and 3 on force directions, with witnesses
// re-verified here from their definitions.

using namespace pushcert;

namespace {

Case make_case(const std::string& vertices, const std::string& mu, const std::string& contacts) {
  return read_case(R"({"name": "p", "slider": {"vertices": )" + vertices + R"(}, "mu": )" + mu +
                   R"(, "contacts": [)" + contacts + "]}");
}
const std::string kSquare = "[[-1,-1],[1,-1],[1,1],[-1,1]]";

// The push lies in one of its contact's pieces: at on the piece's segment, and the
// wrench in the piece's cone.
bool valid(const Case& c, const ForcePush& p) {
  for (const WrenchPiece& piece : contact_pieces(c, p.contact))
    if (on_segment(piece.from, piece.to, p.at) && piece.cone.cone.contains(p.wrench())) return true;
  return false;
}

void verify(const Case& c, const PointSetVerdicts& v) {
  if (v.controllable) {
    BOOST_TEST(valid(c, v.f1));
    BOOST_TEST(valid(c, v.f2));
    BOOST_TEST((sign(v.f1.wrench().z) != 0 || sign(v.f2.wrench().z) != 0));
    BOOST_TEST(!is_zero(cross(v.f1.wrench(), v.f2.wrench())));
  }
  if (v.stlc == true) {
    BOOST_REQUIRE(v.pairs.size() == 2u);
    for (const auto& pair : v.pairs) {
      BOOST_TEST(valid(c, pair.plus));
      BOOST_TEST(valid(c, pair.minus));
      BOOST_TEST(is_zero(cross(pair.plus.wrench(), pair.minus.wrench())));
      BOOST_TEST(sign(dot(pair.plus.wrench(), pair.minus.wrench())) < 0);
    }
    BOOST_TEST(!is_zero(cross(v.pairs[0].plus.wrench(), v.pairs[1].plus.wrench())));
    const bool both_pure = sign(v.pairs[0].plus.wrench().z) == 0 && sign(v.pairs[1].plus.wrench().z) == 0;
    BOOST_TEST(v.spin.size() == (both_pure ? 2u : 0u));
    if (both_pure) {
      BOOST_TEST(valid(c, v.spin[0]));
      BOOST_TEST(valid(c, v.spin[1]));
      BOOST_TEST(sign(v.spin[0].wrench().z) > 0);
      BOOST_TEST(sign(v.spin[1].wrench().z) < 0);
    }
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(Prop5AFrictionlessPushThroughTheCofCannotRotate) {
  // The frictionless normal push at (0,-1) passes through the COF: one pure wrench.
  const Case c = make_case(kSquare, "0", R"({"id": "p", "type": "point", "at": [0, -1]})");
  const PointSetVerdicts v = certify_point_set(c, {0});
  BOOST_TEST(!v.controllable);
  BOOST_TEST((v.control_kind == PointSetVerdicts::ControlKind::kPureOnly));
  BOOST_TEST((v.stlc == false));
  // Off the axis the same push rotates, but alone it is one wrench direction.
  const Case off = make_case(kSquare, "0", R"({"id": "p", "type": "point", "at": ["1/2", -1]})");
  const PointSetVerdicts w = certify_point_set(off, {0});
  BOOST_TEST(!w.controllable);
  BOOST_TEST((w.control_kind == PointSetVerdicts::ControlKind::kOneLine));
  BOOST_TEST((w.stlc == false));  // and it turns one way only
  BOOST_TEST((w.stlc_kind == PointSetVerdicts::StlcKind::kOneSense));
}

BOOST_AUTO_TEST_CASE(FrictionlessPushesAlongOneLineAreNeitherControllableNorStlc) {
  // (0,1) at (1/2,-1) and (0,-1) at (1/2,1): the wrenches (0,1,1/2) and (0,-1,-1/2) are
  // opposite, so the slider can only go back and forth along one velocity line.
  const Case c = make_case(kSquare, "0",
                           R"({"id": "p", "type": "point", "at": ["1/2", -1]}, {"id": "q", "type": "point", "at": ["1/2", 1]})");
  const PointSetVerdicts v = certify_point_set(c, {0, 1});
  BOOST_TEST(!v.controllable);
  BOOST_TEST((v.control_kind == PointSetVerdicts::ControlKind::kOneLine));
  BOOST_TEST((v.stlc == false));
  BOOST_TEST((v.stlc_kind == PointSetVerdicts::StlcKind::kOneLine));
}

BOOST_AUTO_TEST_CASE(Theorem2AnyEdgeAndAnyFrictionalVertexAreControllable) {
  const Case c = make_case(kSquare, "\"1/3\"",
                           R"({"id": "e", "type": "point", "edge": 2}, {"id": "v", "type": "point", "at": [1, 1], "normal": [-1, -2]})");
  for (std::size_t i : {0u, 1u}) {
    const PointSetVerdicts v = certify_point_set(c, {i});
    BOOST_TEST(v.controllable);
    verify(c, v);
  }
  // Even frictionless, an edge gives forces with different moments (Theorem 2).
  const Case f = make_case(kSquare, "0", R"({"id": "e", "type": "point", "edge": 0})");
  BOOST_TEST(certify_point_set(f, {0}).controllable);
}

BOOST_AUTO_TEST_CASE(TwoFacingPointsAreControllableButTheirStlcIsUndetermined) {
  // Points (0,-1) and (0,1) with mu = 1/2: the only common line of action of a push
  // at one and the reverse push at the other is the normal through both, a pure pair;
  // a second independent opposite pair does not exist, so STLC is not decided by
  // these data (it depends on the support distribution), while Prop. 5 holds.
  const Case c = make_case(kSquare, "\"1/2\"",
                           R"({"id": "p", "type": "point", "at": [0, -1]}, {"id": "q", "type": "point", "at": [0, 1]})");
  const PointSetVerdicts v = certify_point_set(c, {0, 1});
  BOOST_TEST(v.controllable);
  BOOST_TEST(!v.stlc.has_value());
  BOOST_TEST((v.stlc_kind == PointSetVerdicts::StlcKind::kUndetermined));
  verify(c, v);
  // Adding a pusher anywhere on the right edge gives a second, rotating opposite pair
  // with a fourth point on the left edge.
  const Case more = make_case(kSquare, "\"1/2\"",
                              R"({"id": "p", "type": "point", "at": [0, -1]}, {"id": "q", "type": "point", "at": [0, 1]},
                                 {"id": "r", "type": "point", "edge": 1}, {"id": "l", "type": "point", "edge": 3})");
  const PointSetVerdicts w = certify_point_set(more, {0, 1, 2, 3});
  BOOST_TEST((w.stlc == true));
  verify(more, w);
}

BOOST_AUTO_TEST_CASE(Theorem3TheWholeBoundaryOfAPolygonIsStlc) {
  // Theorem 3: every slider but the frictionless disk centered at its COF is STLC by
  // point pushing on its whole boundary. Seeded random polygons, convex and not,
  // frictionless and not.
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> count(3, 8);
  std::uniform_real_distribution<double> jitter(0.2, 0.8), radius(3.0, 12.0);
  const char* mus[] = {"0", "\"1/5\"", "1"};
  int checked = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = count(rng);
    std::vector<Vec2> pts;
    for (int k = 0; k < n; ++k) {
      const double t = 2 * M_PI * (k + jitter(rng)) / n, r = radius(rng);
      pts.push_back({Rational(static_cast<long>(std::lround(r * std::cos(t)))),
                     Rational(static_cast<long>(std::lround(r * std::sin(t))))});
    }
    if (trial % 2) pts = convex_hull(pts);
    if (check_simple_polygon(pts).defect != PolygonDefect::kNone) continue;
    std::string vertices;
    for (std::size_t k = 0; k < pts.size(); ++k)
      vertices += (k ? "," : "") + std::string("[") + to_string(pts[k].x) + "," + to_string(pts[k].y) + "]";
    const Case c = make_case("[" + vertices + "]", mus[trial % 3], R"({"id": "all", "type": "boundary"})");
    const PointSetVerdicts v = certify_point_set(c, {0});
    BOOST_TEST(v.controllable);
    BOOST_TEST((v.stlc == true), "polygon " << vertices << " mu " << mus[trial % 3]);
    verify(c, v);
    ++checked;
  }
  BOOST_TEST(checked > 30);
}

BOOST_AUTO_TEST_CASE(PointVerdictsNeedABoundedSupportDistribution) {
  const Case legs = read_case(R"({"name": "l", "slider": {"vertices": [[-1,-1],[1,-1],[1,1],[-1,1]],
      "support": {"points": [["-1/2","-1/2"],["1/2","-1/2"],["0","1/2"]]}}, "mu": 1,
      "contacts": [{"id": "all", "type": "boundary"}, {"id": "b", "type": "line", "edge": 0}]})");
  BOOST_CHECK_THROW(certify_point_set(legs, {0}), std::invalid_argument);
  BOOST_CHECK_THROW(certify_point_set(make_case(kSquare, "1", R"({"id": "b", "type": "line", "edge": 0})"), {0}),
                    std::invalid_argument);
}
