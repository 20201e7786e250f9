#define BOOST_TEST_MODULE probe
#include <boost/test/unit_test.hpp>

// The adversary's three layers together (probe, verify_discrete): known answers derived
// by hand on the square and on legs, Stable's rays never refuted, and the exact check of
// the LP vertex with the sample located once deciding as locating every point.

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "analysis/adversary/probe.h"
#include "geometry/velocity.h"
#include "tests/support/adversary_shapes.h"

using namespace pushcert;
using pushcert::test::q;
using pushcert::test::Square;

namespace {

ProbeOptions quick() {
  ProbeOptions o;
  o.samples = 1500;
  o.global_evaluations = 3000;
  return o;
}

}  // namespace

BOOST_AUTO_TEST_CASE(TranslationsDemandTheSameForceFromEveryDistribution) {
  // Under a translation every point moves alike, so f = (d/|d|, 0) for every
  // distribution with its COF at the origin (the moment is (sum m p) x d = 0).
  // (1, 1) lies outside the friction cone (+-1/2, 1): refuted, with slack
  // n . f = (-2, 1, 0)/sqrt(5) . (1, 1, 0)/sqrt(2) = -1/sqrt(10) at the facet of the
  // left friction edge.
  Square s;
  const ProbeResult r = probe(s.slider, s.region.composite, {q(1), q(1), q(0)}, quick());
  BOOST_TEST(r.refuted);
  BOOST_TEST(std::abs(r.slack + 1 / std::sqrt(10.0)) < 1e-12);
  BOOST_TEST(std::abs(r.discrete_bound + 1 / std::sqrt(10.0)) < 1e-12);
  BOOST_TEST((s.region.composite.cone.halfspaces()[*r.facet] == Vec3{q(-2), q(1), q(0)}));
  BOOST_TEST((check_witness(s.slider.support(), s.facets, {q(1), q(1), q(0)}, r.witness).status ==
              WitnessStatus::kRefutes));
  // (0, 1): f = (0, 1, 0), slack min_k n_k . (0,1,0) / |n_k| for any distribution; the
  // closest facets are the friction edges (+-2, 1, 0): 1/sqrt(5).
  const ProbeResult up = probe(s.slider, s.region.composite, {q(0), q(1), q(0)}, quick());
  BOOST_TEST(!up.refuted);
  BOOST_TEST(std::abs(up.discrete_bound - 1 / std::sqrt(5.0)) < 1e-12);
  BOOST_TEST(std::abs(up.slack - 1 / std::sqrt(5.0)) < 1e-12);
  // The friction-edge translation (1, 2) is on F's boundary for every distribution:
  // slack exactly 0, which the exact check recognises (not refuted, not undecided).
  const ProbeResult edge = probe(s.slider, s.region.composite, {q(1), q(2), q(0)}, quick());
  BOOST_TEST(!edge.refuted);
  BOOST_TEST((check_witness(s.slider.support(), s.facets, {q(1), q(2), q(0)}, edge.witness).status ==
              WitnessStatus::kDoesNotRefute));
}

BOOST_AUTO_TEST_CASE(LegsHaveTwoExtremeDistributions) {
  // Legs at (+-1/2, +-1/2): weights with COF at the origin are (t, 1/2 - t, t, 1/2 - t)
  // around the square, so the wrench is linear in t and the worst distribution is one
  // of the two diagonals with weight 1/2 each. The discrete LP over the legs is exact.
  const std::vector<Vec2> legs = {{q(-1, 2), q(-1, 2)}, {q(1, 2), q(-1, 2)}, {q(1, 2), q(1, 2)}, {q(-1, 2), q(1, 2)}};
  const Slider slider({{q(-1), q(-1)}, {q(1), q(-1)}, {q(1), q(1)}, {q(-1), q(1)}}, std::nullopt,
                      SupportRegion{SupportRegion::Kind::kPoints, legs});
  const LineContact contact = make_line_contact({q(-1), q(-1)}, {q(1), q(-1)}, {q(0), q(1)});
  const StableRegion region = stable(slider, contact, q(1, 2));
  const SlackFacets facets = slack_facets(region.composite);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(-12, 12);
  for (int trial = 0; trial < 200; ++trial) {
    Vec3 v{q(coord(rng), 4), q(coord(rng), 4), q(coord(rng), 4)};
    if (is_zero(v)) continue;
    const double d1 = slack_of(facets, pusher_wrench({{legs[0], q(1, 2)}, {legs[2], q(1, 2)}}, v));
    const double d2 = slack_of(facets, pusher_wrench({{legs[1], q(1, 2)}, {legs[3], q(1, 2)}}, v));
    const ProbeResult r = probe(slider, region.composite, v, quick());
    BOOST_TEST(std::abs(r.discrete_bound - std::min(d1, d2)) < 1e-12);
    if (std::min(d1, d2) < -1e-9) BOOST_TEST(r.refuted);
    if (std::min(d1, d2) > 1e-9) BOOST_TEST(!r.refuted);
  }
}

BOOST_AUTO_TEST_CASE(StableOnTheSquareIsNotRefutedAndTightTurnsAre) {
  // Stable's rays (-1,2,0), (1,2,0), (0,3,1), (0,3,-1) are not refuted. The
  // ccw rotation about (-3/2, 0), inside the step-1 friction band, is: the
  // distribution on the two far corners of the square pulls the force outside F.
  Square s;
  for (const ExtremalDirection& e : s.region.extremal) {
    const ProbeResult r = probe(s.slider, s.region.composite, e.v, quick());
    BOOST_TEST(!r.refuted);
  }
  const Vec3 tight{q(0), q(3), q(2)};
  const ProbeResult r = probe(s.slider, s.region.composite, tight, quick());
  BOOST_TEST(r.refuted);
  BOOST_TEST(r.slack < 0);
  BOOST_TEST((check_witness(s.slider.support(), s.facets, tight, r.witness).status == WitnessStatus::kRefutes));
}

BOOST_AUTO_TEST_CASE(SampleLocatedOnceDecidesAsLocatingEachTime) {
  // verify_discrete with sample_in_region (each sample point located once) gives the
  // same verdicts, facets and witnesses as locating every witness point each time.
  const Square sq;
  const SupportSample sample = sample_support(sq.slider.support(), 1500);
  const std::vector<char> in_region = sample_in_region(sample, sq.slider.support());
  BOOST_TEST(std::count(in_region.begin(), in_region.end(), 1) == static_cast<long>(sample.size()));
  // Negative control: a smaller square leaves part of the sample outside.
  SupportRegion small;
  small.vertices = {{q(-1, 2), q(-1, 2)}, {q(1, 2), q(-1, 2)}, {q(1, 2), q(1, 2)}, {q(-1, 2), q(1, 2)}};
  const std::vector<char> in_small = sample_in_region(sample, small);
  const long inside_small = std::count(in_small.begin(), in_small.end(), 1);
  BOOST_TEST(inside_small > 0);
  BOOST_TEST(inside_small < static_cast<long>(sample.size()) / 2);
  DiscreteAdversary adversary(sample, sq.facets);
  const std::vector<char> wrong(sample.size() + 1, 1);
  int refuted = 0, compared = 0;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j)
      for (int sense : {1, -1}) {
        const Vec3 v = rotation_about({q(2 * j - 11, 2), q(2 * i - 11, 2)}, Rational(sense));
        const DiscreteAdversary::Result d = adversary.solve(to_double(v.x), to_double(v.y), to_double(v.z));
        const ProbeResult plain = verify_discrete(adversary, sq.slider.support(), v, d);
        const ProbeResult once = verify_discrete(adversary, sq.slider.support(), v, d, &in_region);
        ++compared;
        BOOST_TEST(plain.refuted == once.refuted);
        BOOST_TEST((plain.facet == once.facet));
        BOOST_TEST(plain.witness.size() == once.witness.size());
        for (std::size_t k = 0; k < plain.witness.size() && k < once.witness.size(); ++k) {
          BOOST_TEST((plain.witness[k].at == once.witness[k].at));
          BOOST_TEST((plain.witness[k].weight == once.witness[k].weight));
        }
        if (once.refuted) {
          ++refuted;
          BOOST_TEST((check_witness(sq.slider.support(), sq.facets, v, once.witness).status ==
                      WitnessStatus::kRefutes));
        }
        if (i == 0 && j == 0)
          BOOST_CHECK_THROW(verify_discrete(adversary, sq.slider.support(), v, d, &wrong), std::invalid_argument);
      }
  BOOST_TEST_MESSAGE("sample located once: " << compared << " directions, " << refuted << " refuted, same verdicts");
  BOOST_TEST(refuted > 0);
  BOOST_TEST(refuted < compared);
}
