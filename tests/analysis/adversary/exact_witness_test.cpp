#define BOOST_TEST_MODULE exact_witness
#include <boost/test/unit_test.hpp>

// The exact layer of the adversary: negative controls (a distribution that is not
// admissible never refutes), exact origin weights, the distributions made exact from a
// double candidate, and the check that trusts the caller's support test.

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "analysis/adversary/exact_witness.h"
#include "tests/support/adversary_shapes.h"

using namespace pushcert;
using pushcert::test::q;
using pushcert::test::Square;

BOOST_AUTO_TEST_CASE(WitnessCheckRejectsFakes) {
  Square s;
  const Vec3 v{q(1), q(1), q(0)};  // refuted by every admissible distribution
  const SupportRegion& region = s.slider.support();
  // A genuine witness: two opposite corners with weight 1/2.
  BOOST_TEST((check_witness(region, s.facets, v, {{{q(-1), q(-1)}, q(1, 2)}, {{q(1), q(1)}, q(1, 2)}}).status ==
              WitnessStatus::kRefutes));
  // COF off the origin.
  BOOST_TEST((check_witness(region, s.facets, v, {{{q(-1), q(-1)}, q(1, 2)}, {{q(1), q(0)}, q(1, 2)}}).status ==
              WitnessStatus::kCofNotAtOrigin));
  // A point outside the support square (COF still at the origin).
  BOOST_TEST((check_witness(region, s.facets, v, {{{q(-2), q(0)}, q(1, 2)}, {{q(2), q(0)}, q(1, 2)}}).status ==
              WitnessStatus::kOutsideSupport));
  // A negative weight.
  BOOST_TEST((check_witness(region, s.facets, v,
                            {{{q(1, 2), q(0)}, q(2)}, {{q(1), q(0)}, q(-1)}}).status == WitnessStatus::kNegativeWeight));
  // A weighted point at the rotation center (-3, 0) of (0, 3, 1): its force is set-valued.
  BOOST_TEST((check_witness(region, s.facets, {q(0), q(3), q(1)},
                            {{{q(0), q(0)}, q(1)}}).status == WitnessStatus::kDoesNotRefute));
  BOOST_TEST((check_witness(region, s.facets, {q(0), q(0), q(1)}, {{{q(0), q(0)}, q(1)}}).status ==
              WitnessStatus::kAtRotationCenter));
  // origin_weights: exact barycentric weights, refused when the origin is outside.
  const auto w = origin_weights({{q(-1), q(-1)}, {q(1), q(-1)}, {q(0), q(1)}});
  BOOST_REQUIRE(w);
  BOOST_TEST(((*w)[0].weight == q(1, 4) && (*w)[1].weight == q(1, 4) && (*w)[2].weight == q(1, 2)));
  BOOST_TEST(!origin_weights({{q(1), q(-1)}, {q(2), q(-1)}, {q(1), q(1)}}));
  BOOST_TEST(!origin_weights({{q(1), q(0)}, {q(2), q(0)}}));
}

BOOST_AUTO_TEST_CASE(DistributionsNearACandidateHaveTheirCofExactlyAtTheOrigin) {
  // Random triangles around the origin with their double barycentric weights: every
  // exact distribution made from them has nonnegative weights summing to 1 and its COF
  // exactly at the origin; the three-point ones keep their points within 2^-9 of the
  // candidate's (rounding, and scaling by at least 1 - 2^-10 towards the COF).
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(-1, 1);
  int made = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::array<double, 6> p;
    for (double& c : p) c = u(rng);
    const double d = (p[2] - p[0]) * (p[5] - p[1]) - (p[3] - p[1]) * (p[4] - p[0]);
    const std::array<double, 3> m = {(p[2] * p[5] - p[3] * p[4]) / d, (p[4] * p[1] - p[5] * p[0]) / d,
                                     (p[0] * p[3] - p[1] * p[2]) / d};
    if (m[0] < 0.01 || m[1] < 0.01 || m[2] < 0.01) continue;  // the origin must be well inside
    const std::vector<std::vector<PointMass>> near = exact_distributions_near(p, m);
    BOOST_TEST(!near.empty());
    for (const std::vector<PointMass>& masses : near) {
      Rational total(0);
      Vec2 moment;
      for (const PointMass& pm : masses) {
        BOOST_TEST(sign(pm.weight) >= 0);
        total += pm.weight;
        moment = moment + pm.weight * pm.at;
        if (masses.size() == 3) {
          double closest = 1e300;
          for (int i = 0; i < 3; ++i)
            closest =
                std::min(closest, std::hypot(to_double(pm.at.x) - p[2 * i], to_double(pm.at.y) - p[2 * i + 1]));
          BOOST_TEST(closest < 0x1p-9);
        }
      }
      BOOST_TEST((total == q(1)));
      BOOST_TEST((is_zero(moment.x) && is_zero(moment.y)));
      ++made;
    }
  }
  BOOST_TEST(made > 100);
}

BOOST_AUTO_TEST_CASE(KnownInsidePointsAreNotLocatedAgain) {
  // The overload with known_inside trusts the caller's support test: a point flagged as
  // inside is not located again (here, falsely flagged, the check goes on to the facet
  // signs), an unflagged one is. A flag vector of the wrong size is refused.
  Square s;
  const SupportRegion& region = s.slider.support();
  const Vec3 v{q(1), q(1), q(0)};
  const std::vector<PointMass> outside = {{{q(-2), q(0)}, q(1, 2)}, {{q(2), q(0)}, q(1, 2)}};
  BOOST_TEST((check_witness(region, s.facets, v, outside, {0, 0}).status == WitnessStatus::kOutsideSupport));
  BOOST_TEST((check_witness(region, s.facets, v, outside, {1, 0}).status == WitnessStatus::kOutsideSupport));
  BOOST_TEST((check_witness(region, s.facets, v, outside, {1, 1}).status == WitnessStatus::kRefutes));
  BOOST_CHECK_THROW(check_witness(region, s.facets, v, outside, {1}), std::invalid_argument);
  BOOST_CHECK_THROW(check_witness(region, s.facets, Vec3{}, outside, {1, 1}), std::invalid_argument);
}

// A support region with a hole [1/4, 3/4] x [-3/4, -1/4] in the square: the genuine
// witness moved halfway in, masses 1/2 at (1/2, -1/2) and (-1/2, 1/2), still refutes
// (1, 1, 0) in the square without the hole and is outside the support with it; the
// support sample has no point strictly inside the hole and has the hole's corners.
BOOST_AUTO_TEST_CASE(AWitnessWithMassInAHoleIsOutsideTheSupportAndSamplesAvoidHoles) {
  Square s;
  const Vec3 v{q(1), q(1), q(0)};
  const std::vector<PointMass> inner = {{{q(1, 2), q(-1, 2)}, q(1, 2)}, {{q(-1, 2), q(1, 2)}, q(1, 2)}};
  SupportRegion region = s.slider.support();
  BOOST_TEST((check_witness(region, s.facets, v, inner).status == WitnessStatus::kRefutes));
  const std::vector<Vec2> hole = {{q(1, 4), q(-3, 4)}, {q(3, 4), q(-3, 4)}, {q(3, 4), q(-1, 4)}, {q(1, 4), q(-1, 4)}};
  region.holes.push_back(hole);
  BOOST_TEST((check_witness(region, s.facets, v, inner).status == WitnessStatus::kOutsideSupport));
  const SupportSample sample = sample_support(region, 2000);
  std::size_t corners = 0;
  for (const Vec2& p : sample.points) {
    BOOST_TEST((locate_in_polygon(hole, p) != Location::kInside), p.x << " " << p.y);
    corners += std::count(hole.begin(), hole.end(), p);
  }
  BOOST_TEST(corners == 4u);
  BOOST_TEST(sample.size() > 1000u);
}
