#define BOOST_TEST_MODULE adversary_campaign
#include <boost/test/unit_test.hpp>

// The soundness campaign: on seeded random sliders and contacts
// the adversary never refutes a direction of Stable (extreme rays and interior
// directions), and it refutes, with exactly verified witnesses, claimed regions that
// are deliberately too large. The discrete LP over a support sample does the search;
// every refutation is decided exactly (check_witness).

#include <iostream>
#include <random>

#include "analysis/adversary/probe.h"
#include "geometry/stable.h"
#include "tests/support/random_sliders.h"

using namespace pushcert;

namespace {

constexpr int kInstances = 1000;
constexpr std::size_t kSamples = 250;

ProbeOptions lp_only() {
  ProbeOptions o;
  o.samples = kSamples;
  o.global_evaluations = 0;
  o.refine = false;
  return o;
}

}  // namespace

BOOST_AUTO_TEST_CASE(StableDirectionsAreNeverRefuted) {
  std::mt19937 rng(20261213);
  int probed = 0, regions = 0, verified_nonnegative = 0;
  double smallest = 1e300;
  for (int i = 0; i < kInstances; ++i) {
    const test::RandomInstance in = test::random_instance(rng);
    const StableRegion region = stable(in.slider, in.contact, in.mu);
    if (region.empty()) continue;
    ++regions;
    DiscreteAdversary adversary(sample_support(in.slider.support(), kSamples), slack_facets(region.composite));
    std::vector<Vec3> directions;
    for (const ExtremalDirection& e : region.extremal) directions.push_back(e.v);
    if (region.cone.dimension() >= 2)
      for (int k = 0; k < 3; ++k) directions.push_back(test::random_inner(rng, region.cone.rays()));
    for (const Vec3& v : directions) {
      const ProbeResult r = probe(adversary, in.slider.support(), v, lp_only());
      ++probed;
      smallest = std::min(smallest, r.discrete_bound);
      BOOST_TEST(!r.refuted, "instance " << i << " direction (" << to_string(v.x) << ", " << to_string(v.y) << ", "
                                         << to_string(v.z) << ") refuted");
      if (!r.refuted && r.discrete_bound < 1e-9) ++verified_nonnegative;
    }
  }
  std::cout << "campaign: " << kInstances << " instances, " << regions << " nonempty Stable regions, " << probed
            << " directions probed, none refuted; smallest discrete slack " << smallest << ", "
            << verified_nonnegative << " with slack within 1e-9 of 0 settled by the exact check\n";
  BOOST_TEST(regions > kInstances / 2);
}

BOOST_AUTO_TEST_CASE(TooLargeClaimsAreRefutedWithExactWitnesses) {
  std::mt19937 rng(77);
  int friction_claims = 0, friction_refuted = 0;
  int tip_claims = 0, tip_claims_refuted = 0, tip_rays = 0, tip_rays_refuted = 0;
  for (int i = 0; i < kInstances; ++i) {
    const test::RandomInstance in = test::random_instance(rng, 1);
    const StableRegion region = stable(in.slider, in.contact, in.mu);
    const SlackFacets facets = slack_facets(region.composite);
    DiscreteAdversary adversary(sample_support(in.slider.support(), kSamples), facets);
    // (a) A claim computed with twice the friction coefficient: its translations
    // outside the true friction cone demand a pure force outside F from every
    // distribution, so each must be refuted.
    const StableRegion wide = stable(in.slider, in.contact, in.mu * Rational(2));
    for (const ExtremalDirection& e : wide.extremal) {
      if (e.kind != MotionKind::kTranslation || region.cone.contains(e.v)) continue;
      if (region.composite.cone.contains(Vec3{e.v.x, e.v.y, Rational(0)})) continue;
      ++friction_claims;
      const ProbeResult r = probe(adversary, in.slider.support(), e.v, lp_only());
      BOOST_TEST(r.refuted, "instance " << i << ": wide-friction translation not refuted");
      if (r.refuted) {
        ++friction_refuted;
        BOOST_TEST((check_witness(in.slider.support(), facets, e.v, r.witness).status == WitnessStatus::kRefutes));
      }
    }
    // (b) A claim whose tip lines use r/3 instead of r: the new directions it adds.
    const StableRegion tip = with_tip_radius_shrunk(region, Rational(9));
    bool added = false, refuted = false;
    for (const ExtremalDirection& e : tip.extremal) {
      if (region.cone.contains(e.v)) continue;
      added = true;
      ++tip_rays;
      const ProbeResult r = probe(adversary, in.slider.support(), e.v, lp_only());
      if (r.refuted) {
        ++tip_rays_refuted;
        refuted = true;
        BOOST_TEST((check_witness(in.slider.support(), facets, e.v, r.witness).status == WitnessStatus::kRefutes));
        BOOST_TEST(r.slack < 0);
      }
    }
    tip_claims += added;
    tip_claims_refuted += refuted;
  }
  std::cout << "too-large claims: friction x2: " << friction_refuted << " of " << friction_claims
            << " new translations refuted; tip line with r/3: " << tip_claims_refuted << " of " << tip_claims
            << " enlarged regions refuted (" << tip_rays_refuted << " of " << tip_rays << " new extreme rays)\n";
  BOOST_TEST(friction_claims > 100);
  BOOST_TEST(friction_refuted == friction_claims);
  BOOST_TEST(tip_claims > 100);
  BOOST_TEST(tip_claims_refuted > tip_claims / 2);
}
