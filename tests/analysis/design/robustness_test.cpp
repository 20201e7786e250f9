#define BOOST_TEST_MODULE robustness
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>

#include "analysis/design/minimal_sets.h"
#include "analysis/design/robustness.h"
#include "reports/random_case.h"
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
  BOOST_CHECK_THROW(cof_margin(c, {0}, DesignProperty::kStlc, 8), std::invalid_argument);  // one contact is never STLC
  BOOST_CHECK_THROW(robust_stable(c, Rational(1)), std::invalid_argument);
  // A property that does hold at the nominal values is accepted by both.
  BOOST_CHECK_NO_THROW(cof_margin(c, {0}, DesignProperty::kControllable, 8));
  BOOST_CHECK_NO_THROW(friction_margin(c, {0}, DesignProperty::kControllable, 8));
}

namespace {

Case square_with_cof(const Vec2& cof, const std::string& contacts) {
  return read_case(R"({"name": "sq", "slider": {"vertices": [[-1,-1],[1,-1],[1,1],[-1,1]], "center_of_friction": [")" +
                   to_string(cof.x) + R"(", ")" + to_string(cof.y) + R"("]}, "mu": "1/2", "contacts": [)" + contacts + "]}");
}

}  // namespace

BOOST_AUTO_TEST_CASE(WithoutCofUncertaintyTheRobustRegionIsStable) {
  const Case c = square("\"1/2\"", R"({"id": "b", "type": "line", "from": ["-1/2", -1], "to": [1, -1]})");
  BOOST_TEST((robust_stable_cof(c, Rational(0))[0].region->cone.rays() == analyze_stable(c)[0].region->cone.rays()));
}

BOOST_AUTO_TEST_CASE(TheCofRobustRegionIsStableForEveryCofInTheSquare) {
  // Soundness, checked exactly: a twist v about the nominal COF is the twist
  // (vx - w ey, vy + w ex, w) about a displaced COF e; it must lie in Stable computed
  // with the COF at e, for e at the corners, the center and seeded points of the square.
  const std::string contacts = R"({"id": "b", "type": "line", "from": ["-1/2", -1], "to": [1, -1]})";
  const Rational eps(1, 5);
  const Case nominal = square_with_cof({Rational(0), Rational(0)}, contacts);
  const std::vector<Vec3> rays = robust_stable_cof(nominal, eps)[0].region->cone.rays();
  BOOST_REQUIRE(!rays.empty());
  std::vector<Vec2> samples = {{eps, eps}, {-eps, eps}, {-eps, -eps}, {eps, -eps}, {Rational(0), Rational(0)}};
  std::mt19937 rng(23);
  std::uniform_int_distribution<int> k(-20, 20);
  for (int t = 0; t < 12; ++t) samples.push_back({eps * Rational(k(rng), 20), eps * Rational(k(rng), 20)});
  for (const Vec2& e : samples) {
    const Case moved = square_with_cof(e, contacts);
    const PolyhedralCone cone = analyze_stable(moved)[0].region->cone;
    for (const Vec3& v : rays) BOOST_TEST(cone.contains(Vec3{v.x - v.z * e.y, v.y + v.z * e.x, v.z}));
  }
  // It is smaller than Stable at the nominal COF.
  const PolyhedralCone nominal_cone = analyze_stable(nominal)[0].region->cone;
  for (const Vec3& v : rays) BOOST_TEST(nominal_cone.contains(v));
}

BOOST_AUTO_TEST_CASE(TheSquaresOpposingEdgesHaveAPositiveCofMargin) {
  const Case c = square("\"1/2\"", R"({"id": "b", "type": "line", "edge": 0}, {"id": "t", "type": "line", "edge": 2})");
  BOOST_TEST(to_string(cof_square_limit(c)) == "1");  // the square [-t, t]^2 stays inside for t < 1
  const CofMargin m = cof_margin(c, {0, 1}, DesignProperty::kStlc, 10);
  BOOST_TEST(sign(m.radius) > 0);
  BOOST_TEST((m.upper - m.radius == cof_square_limit(c) / Rational(1024)));
  BOOST_CHECK_THROW(robust_stable_cof(c, Rational(1)), std::invalid_argument);
}

namespace {

// Exact reference for the margins: plain bisection on the robust regions themselves
// (robust_stable and robust_stable_cof), their cones' rays and the set's properties.
bool reference_stlc(const std::vector<ContactStable>& regions, const std::vector<std::size_t>& set) {
  std::vector<Vec3> g;
  for (std::size_t i : set) g.insert(g.end(), regions[i].region->cone.rays().begin(), regions[i].region->cone.rays().end());
  return direction_properties(std::move(g)).stlc;
}

}  // namespace

BOOST_AUTO_TEST_CASE(TheGuidedMarginsAreWhatExactBisectionFinds) {
  // The margins' search is steered by a floating-point guess and settled by two exact
  // evaluations; on generated parts of 8 to 24 edges its answers must be those of
  // plain exact bisection, interval ends included.
  RandomCaseOptions options;
  options.max_edges = 24;
  int compared = 0;
  for (std::size_t index = 0; index < 40 && compared < 12; ++index) {
    const Case c = read_case(random_case(20261217, index, options).text);
    const MinimalSets minimal = minimal_sets(c);
    if (minimal.stlc.empty()) continue;
    const std::vector<std::size_t>& set = minimal.stlc.front();
    const int bits = 6;
    BOOST_TEST_CONTEXT("part " << index) {
      const CofMargin e = cof_margin(c, set, DesignProperty::kStlc, bits);
      Rational lo(0), hi = cof_square_limit(c);
      for (int k = 0; k < bits; ++k) {
        const Rational mid = (lo + hi) / Rational(2);
        (reference_stlc(robust_stable_cof(c, mid, &set), set) ? lo : hi) = mid;
      }
      BOOST_TEST((e.radius == lo));
      BOOST_TEST((e.upper == hi));
      const FrictionMargin f = friction_margin(c, set, DesignProperty::kStlc, bits);
      lo = Rational(0);
      hi = c.mu;
      if (reference_stlc(robust_stable(c, c.mu, &set), set)) {
        lo = c.mu;
      } else {
        for (int k = 0; k < bits; ++k) {
          const Rational mid = (lo + hi) / Rational(2);
          (reference_stlc(robust_stable(c, mid, &set), set) ? lo : hi) = mid;
        }
      }
      BOOST_TEST((f.delta == lo));
      BOOST_TEST((f.upper == hi));
      BOOST_TEST_MESSAGE("part " << index << ": epsilon " << to_string(e.radius) << ", delta " << to_string(f.delta));
    }
    ++compared;
  }
  BOOST_TEST(compared >= 8);
}

namespace {

using D3 = Vec3T<double>;

// The same rays as sets, each within 1e-7 of one of the other's.
bool same_rays(const std::vector<D3>& a, const std::vector<D3>& b) {
  auto covered = [](const std::vector<D3>& x, const std::vector<D3>& y) {
    for (const D3& p : x) {
      bool found = false;
      for (const D3& q : y) found = found || std::abs(p.x - q.x) + std::abs(p.y - q.y) + std::abs(p.z - q.z) < 1e-7;
      if (!found) return false;
    }
    return true;
  };
  return covered(a, b) && covered(b, a);
}

}  // namespace

BOOST_AUTO_TEST_CASE(TheGuessedRaysOfTheOctantAreItsAxes) {
  const std::vector<D3> axes{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  BOOST_TEST(same_rays(approximate_cone_rays(axes), axes));
  // A redundant normal and a scaled copy change nothing.
  BOOST_TEST(same_rays(approximate_cone_rays({{1, 0, 0}, {0, 1, 0}, {1, 1, 1}, {0, 0, 5}}), axes));
  BOOST_TEST(approximate_cone_rays(axes).size() == 3u);
}

// Clipping against pairs on seeded random pointed cones (normals spread around an axis,
// some nearly parallel, some redundant): the same rays, nearly always by the clipping
// itself. The comparison can fail: without one of its irredundant normals a cone has
// other rays.
BOOST_AUTO_TEST_CASE(ClippingFindsTheRaysThatPairsFind) {
  std::mt19937 rng(36);
  std::uniform_real_distribution<double> u(-1, 1);
  int compared = 0, differ_without_one = 0, clipped_count = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const D3 axis{u(rng), u(rng), u(rng)};
    std::vector<D3> n;
    const int k = 4 + static_cast<int>(rng() % 33);
    for (int i = 0; i < k; ++i) {
      const double spread = trial % 4 == 0 ? 0.05 : 0.8;
      n.push_back({axis.x + spread * u(rng), axis.y + spread * u(rng), axis.z + spread * u(rng)});
      if (i % 7 == 3) n.push_back({n.back().x * 3, n.back().y * 3, n.back().z * 3 + 1e-4});  // nearly parallel
    }
    const std::vector<D3> by_pairs = approximate_cone_rays_by_pairs(n);
    if (by_pairs.size() < 3) continue;
    bool clipped = false;
    BOOST_TEST_REQUIRE(same_rays(approximate_cone_rays(n, &clipped), by_pairs), "trial " << trial);
    ++compared;
    clipped_count += clipped;
    std::vector<D3> fewer = n;
    fewer.erase(fewer.begin());
    differ_without_one += !same_rays(approximate_cone_rays(fewer), by_pairs);
  }
  BOOST_TEST(compared > 300);
  BOOST_TEST(clipped_count * 10 > compared * 9);  // the clipping itself, not its fallback
  BOOST_TEST(differ_without_one > 30);
}
