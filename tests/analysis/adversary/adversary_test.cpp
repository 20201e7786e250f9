#define BOOST_TEST_MODULE adversary
#include <boost/test/unit_test.hpp>

// The support-distribution adversary: known answers derived by hand, the dedicated LP
// against brute force and against Ipopt, the exact sign of root sums, and negative
// controls for the exact witness check.

#include <algorithm>
#include <cmath>
#include <random>

#include "analysis/adversary/origin_lp_ipopt.h"
#include "analysis/adversary/probe.h"
#include "analysis/adversary/kernels.h"
#include "analysis/adversary/root_sign.h"
#include "analysis/adversary/support_distribution.h"
#include "geometry/stable.h"
#include "geometry/velocity.h"

using namespace pushcert;

namespace {

Rational q(long n, long d = 1) { return Rational(n) / Rational(d); }

// The 2x2 square, COF at its centre, whole bottom edge, mu = 1/2.
struct Square {
  Slider slider{{{q(-1), q(-1)}, {q(1), q(-1)}, {q(1), q(1)}, {q(-1), q(1)}}, std::nullopt, std::nullopt};
  LineContact contact = make_line_contact({q(-1), q(-1)}, {q(1), q(-1)}, {q(0), q(1)});
  StableRegion region = stable(slider, contact, q(1, 2));
  SlackFacets facets = slack_facets(region.composite);
};

ProbeOptions quick() {
  ProbeOptions o;
  o.samples = 1500;
  o.global_evaluations = 3000;
  return o;
}

}  // namespace

BOOST_AUTO_TEST_CASE(RootSumSignsAreExact) {
  // 1/sqrt(2) - 1/sqrt(3) > 0; 1/sqrt(3) - 1/sqrt(2) < 0.
  BOOST_TEST(*sign_of_root_sum({q(1), q(-1)}, {q(2), q(3)}) == 1);
  BOOST_TEST(*sign_of_root_sum({q(-1), q(1)}, {q(2), q(3)}) == -1);
  // Exactly zero with nonzero terms: 1/sqrt(2) - 2/sqrt(8) and 3/sqrt(5) - 1/sqrt(5/9).
  BOOST_TEST(*sign_of_root_sum({q(1), q(-2)}, {q(2), q(8)}) == 0);
  BOOST_TEST(*sign_of_root_sum({q(3), q(-1)}, {q(5), q(5, 9)}) == 0);
  // A tiny nonzero value: 1/sqrt(10^12) - 1/sqrt(10^12 + 1) > 0 needs more than doubles.
  const Rational big = Rational(1000000) * Rational(1000000);
  BOOST_TEST(*sign_of_root_sum({q(1), q(-1)}, {big, big + 1}) == 1);
  BOOST_TEST(*sign_of_root_sum({q(1), q(1), q(-1), q(-1)}, {q(2), q(3), q(5), big}) == 1);
  BOOST_CHECK_THROW(sign_of_root_sum({q(1)}, {q(0)}), std::invalid_argument);
}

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

BOOST_AUTO_TEST_CASE(DedicatedLpMatchesBruteForceAndIpopt) {
  // min c.m s.t. sum m (1, x, y) = (1, 0, 0), m >= 0: by brute force over all
  // triangles and collinear pairs containing the origin (the LP's vertices).
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 8 + trial % 10;
    std::vector<double> x, y, c;
    for (int i = 0; i < n; ++i) {
      x.push_back(u(rng));
      y.push_back(u(rng));
      c.push_back(u(rng));
    }
    std::unique_ptr<OriginLp> lp;
    try {
      lp = std::make_unique<OriginLp>(x, y);
    } catch (const std::invalid_argument&) {
      continue;  // the origin is outside these points' hull
    }
    double brute = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        for (int k = j + 1; k < n; ++k) {
          const double d = (x[j] - x[i]) * (y[k] - y[i]) - (y[j] - y[i]) * (x[k] - x[i]);
          if (d == 0) continue;
          const double a = (x[j] * y[k] - y[j] * x[k]) / d, b = (x[k] * y[i] - y[k] * x[i]) / d,
                       e = (x[i] * y[j] - y[i] * x[j]) / d;
          if (a < 0 || b < 0 || e < 0) continue;
          brute = std::min(brute, a * c[i] + b * c[j] + e * c[k]);
        }
    const OriginLpResult r = lp->solve(c.data(), lp->initial_basis());
    BOOST_TEST(r.optimal);
    BOOST_TEST(std::abs(r.value - brute) < 1e-12);
    if (trial % 6 == 0) BOOST_TEST(std::abs(solve_origin_lp_with_ipopt(x, y, c) - brute) < 1e-9);
  }
}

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

BOOST_AUTO_TEST_CASE(ColumnGenerationMatchesTheFullLp) {
  // Above 3000 samples the discrete adversary prices by column generation over a
  // working set; it must reach the same optimum as the full LP per facet.
  const Slider slider({{q(0), q(0)}, {q(4), q(0)}, {q(4), q(2)}, {q(0), q(2)}}, Vec2{q(1), q(1)}, std::nullopt);
  const LineContact contact =
      make_line_contact(slider.to_slider_frame({q(0), q(0)}), slider.to_slider_frame({q(4), q(0)}), {q(0), q(1)});
  const StableRegion region = stable(slider, contact, q(1));
  const SlackFacets facets = slack_facets(region.composite);
  const SupportSample sample = sample_support(slider.support(), 6000);
  BOOST_REQUIRE(sample.size() > 3000);
  DiscreteAdversary adversary(sample, facets);
  const OriginLp full(sample.x, sample.y);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-8, 8);
  std::vector<double> c(sample.size());
  for (int trial = 0; trial < 150; ++trial) {
    // Neighbouring directions most of the time (as in a map), a jump now and then.
    const double cx = trial % 10 == 0 ? u(rng) : 0.3 * trial - 20, cy = u(rng) / 4, w = trial % 3 ? 1 : -1;
    const double vx = w * cy, vy = -w * cx;
    double best = std::numeric_limits<double>::infinity();
    for (const Wrench& n : facets.unit) {
      for (std::size_t j = 0; j < sample.size(); ++j) {
        const Wrench g = unit_mass_wrench(sample.x[j], sample.y[j], vx, vy, w);
        c[j] = n[0] * g[0] + n[1] * g[1] + n[2] * g[2];
      }
      const OriginLpResult r = full.solve(c.data(), full.initial_basis());
      BOOST_TEST(r.optimal);
      best = std::min(best, r.value);
    }
    const DiscreteAdversary::Result d = adversary.solve(vx, vy, w);
    BOOST_TEST(std::abs(d.slack - best) < 1e-10, "trial " << trial << ": " << d.slack << " vs " << best);
    // The reported vertex reproduces the value.
    double value = 0;
    for (int i = 0; i < 3; ++i) {
      const Wrench g = unit_mass_wrench(sample.x[d.lp.basis[i]], sample.y[d.lp.basis[i]], vx, vy, w);
      const Wrench& n = facets.unit[d.facet];
      value += d.lp.weights[i] * (n[0] * g[0] + n[1] * g[1] + n[2] * g[2]);
    }
    BOOST_TEST(std::abs(value - d.slack) < 1e-10);
  }
}

BOOST_AUTO_TEST_CASE(BoxBoundsDecideAsAFullPass) {
  // The passes over the whole sample skip boxes of points by a lower bound of their
  // reduced costs (Taylor bound with the cost's curvature). The optimum must be that of
  // the full LP for rotation centers inside the support (the curvature bound blows up
  // near the center: those boxes are evaluated), far away (w small), translations
  // (w = 0, affine costs) and both senses; and the bounds must actually skip work.
  const Slider slider({{q(0), q(0)}, {q(4), q(0)}, {q(4), q(2)}, {q(0), q(2)}}, Vec2{q(1), q(1)}, std::nullopt);
  const LineContact contact =
      make_line_contact(slider.to_slider_frame({q(0), q(0)}), slider.to_slider_frame({q(4), q(0)}), {q(0), q(1)});
  const StableRegion region = stable(slider, contact, q(1));
  const SlackFacets facets = slack_facets(region.composite);
  const SupportSample sample = sample_support(slider.support(), 5000);
  BOOST_REQUIRE(sample.size() > 3000);
  DiscreteAdversary adversary(sample, facets);
  const OriginLp full(sample.x, sample.y);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> inside_x(-0.999, 2.999), inside_y(-0.999, 0.999), angle(0, 2 * M_PI);
  std::vector<double> c(sample.size());
  double passes = 0, points = 0;
  for (int trial = 0; trial < 160; ++trial) {
    double vx, vy, w;
    const int kind = trial % 4;
    if (kind == 0 || kind == 1) {  // rotation center inside the support
      const double cx = inside_x(rng), cy = inside_y(rng);
      w = kind == 0 ? 1 : -1;
      vx = w * cy;
      vy = -w * cx;
    } else if (kind == 2) {  // translation
      const double a = angle(rng);
      vx = std::cos(a);
      vy = std::sin(a);
      w = 0;
    } else {  // far rotation center
      const double a = angle(rng);
      vx = std::cos(a);
      vy = std::sin(a);
      w = trial % 8 == 3 ? 1e-3 : -1e-3;
    }
    double best = std::numeric_limits<double>::infinity();
    for (const Wrench& n : facets.unit) {
      for (std::size_t j = 0; j < sample.size(); ++j) {
        const Wrench g = unit_mass_wrench(sample.x[j], sample.y[j], vx, vy, w);
        c[j] = n[0] * g[0] + n[1] * g[1] + n[2] * g[2];
      }
      best = std::min(best, full.solve(c.data(), full.initial_basis()).value);
    }
    const DiscreteAdversary::Result d = adversary.solve(vx, vy, w);
    BOOST_TEST(std::abs(d.slack - best) < 1e-9, "trial " << trial << ": " << d.slack << " vs " << best);
    passes += d.full_passes;
    points += static_cast<double>(d.pass_points);
  }
  // Negative control of the speed-up itself: the passes evaluated clearly fewer points
  // than full passes would have.
  BOOST_TEST(points < 0.8 * passes * static_cast<double>(sample.size()));
}

BOOST_AUTO_TEST_CASE(BoxBoundIsALowerBoundOfTheReducedCosts) {
  // kernels::box_bounds_four directly: on random boxes, twists (rotation centers near
  // and far, both senses, translations), unit facet normals and duals, the bound of a
  // box is never above the reduced cost at any of 15 x 15 points of the box (corners
  // and edges included). And it is not vacuous: for boxes far from the rotation center
  // it is finite and close to the minimum.
  std::mt19937 rng(2027);
  std::uniform_real_distribution<double> u(-1, 1), half(0.01, 0.3), far(3, 30);
  constexpr std::size_t nb = 64;
  std::vector<double> px(nb), py(nb), hx(nb), hy(nb), hr(nb), out(4 * nb);
  int finite = 0, tight = 0, checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    for (std::size_t b = 0; b < nb; ++b) {
      px[b] = 2 * u(rng);
      py[b] = u(rng);
      hx[b] = half(rng);
      hy[b] = half(rng);
      hr[b] = std::hypot(hx[b], hy[b]) * (1 + 1e-12);
    }
    double vx, vy, w;
    const int kind = trial % 3;
    if (kind == 2) {
      const double a = 3 * u(rng);
      vx = std::cos(a);
      vy = std::sin(a);
      w = 0;
    } else {
      // Rotation center inside the boxes' area (kind 0) or far away (kind 1).
      const double r = kind == 0 ? 1.5 : far(rng), a = 3 * u(rng);
      const double cx = r * std::cos(a), cy = r * std::sin(a);
      w = u(rng) < 0 ? -1 : 1;
      vx = w * cy;
      vy = -w * cx;
    }
    double nrm[4][3], dual[4][3];
    for (int f = 0; f < 4; ++f) {
      double n[3] = {u(rng), u(rng), u(rng)};
      const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (int t = 0; t < 3; ++t) {
        nrm[f][t] = n[t] / len;
        dual[f][t] = u(rng);
      }
    }
    kernels::box_bounds_four(px.data(), py.data(), hx.data(), hy.data(), hr.data(), nb, vx, vy, w, nrm, dual,
                             out.data());
    std::vector<double> gx, gy;
    for (std::size_t b = 0; b < nb; ++b) {
      gx.clear();
      gy.clear();
      for (int i = 0; i < 15; ++i)
        for (int j = 0; j < 15; ++j) {
          gx.push_back(px[b] + hx[b] * (2.0 * i / 14 - 1));
          gy.push_back(py[b] + hy[b] * (2.0 * j / 14 - 1));
        }
      for (int f = 0; f < 4; ++f) {
        std::vector<double> r(gx.size());
        kernels::reduced_costs(gx.data(), gy.data(), gx.size(), vx, vy, w, nrm[f], dual[f], r.data());
        const double mn = *std::min_element(r.begin(), r.end());
        const double bound = out[static_cast<std::size_t>(f) * nb + b];
        ++checked;
        BOOST_TEST(bound <= mn, "trial " << trial << " box " << b << " facet " << f << ": " << bound << " > " << mn);
        if (kind != 0 && std::isfinite(bound)) {
          ++finite;
          if (bound > mn - 0.5) ++tight;
        }
      }
    }
  }
  BOOST_TEST(checked == 300 * 64 * 4);
  BOOST_TEST(finite == 200 * 64 * 4);  // far centers and translations: never vacuous
  BOOST_TEST(tight > finite * 9 / 10);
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
