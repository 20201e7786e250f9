#define BOOST_TEST_MODULE discrete_adversary
#include <boost/test/unit_test.hpp>

// The discrete adversary: column generation over a working set and the box bounds that
// let a pass skip points both reach the full LP's optimum, and the box bound itself
// (the vectorised kernel) is a lower bound of the reduced costs that is not vacuous.

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "analysis/adversary/discrete_adversary.h"
#include "analysis/adversary/kernels.h"
#include "geometry/contact.h"
#include "geometry/stable.h"
#include "tests/support/adversary_shapes.h"

using namespace pushcert;
using pushcert::test::OffsetRectangle;
using pushcert::test::q;

namespace {

// The optimum over all facets of the plain LP over the whole sample (no working set,
// no box bounds) for the twist (vx, vy, w); c is scratch space of the sample's size.
double full_lp_slack(const OriginLp& full, const SupportSample& sample, const SlackFacets& facets, double vx,
                     double vy, double w, std::vector<double>& c) {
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
  return best;
}

// The offset-COF rectangle pushed on its bottom edge at mu = 1, about `samples` support
// samples (above 3000: column generation with box bounds), the discrete adversary over
// them and the plain LP over the whole sample to compare it with.
struct RectangleAdversary {
  explicit RectangleAdversary(std::size_t samples)
      : facets(slack_facets(stable(rect.slider, rect.contact, q(1)).composite)),
        sample(sample_support(rect.slider.support(), samples)),
        adversary(sample, facets),
        full(sample.x, sample.y) {
    BOOST_TEST_REQUIRE(sample.size() > 3000);  // the working set and box bounds are on
  }
  OffsetRectangle rect;
  SlackFacets facets;
  SupportSample sample;
  DiscreteAdversary adversary;
  OriginLp full;
};

}  // namespace

BOOST_AUTO_TEST_CASE(ColumnGenerationMatchesTheFullLp) {
  // Above 3000 samples the discrete adversary prices by column generation over a
  // working set; it must reach the same optimum as the full LP per facet.
  RectangleAdversary r(6000);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-8, 8);
  std::vector<double> c(r.sample.size());
  for (int trial = 0; trial < 150; ++trial) {
    // Neighbouring directions most of the time (as in a map), a jump now and then.
    const double cx = trial % 10 == 0 ? u(rng) : 0.3 * trial - 20, cy = u(rng) / 4, w = trial % 3 ? 1 : -1;
    const double vx = w * cy, vy = -w * cx;
    const double best = full_lp_slack(r.full, r.sample, r.facets, vx, vy, w, c);
    const DiscreteAdversary::Result d = r.adversary.solve(vx, vy, w);
    BOOST_TEST(std::abs(d.slack - best) < 1e-10, "trial " << trial << ": " << d.slack << " vs " << best);
    // The reported vertex reproduces the value.
    double value = 0;
    for (int i = 0; i < 3; ++i) {
      const Wrench g = unit_mass_wrench(r.sample.x[d.lp.basis[i]], r.sample.y[d.lp.basis[i]], vx, vy, w);
      const Wrench& n = r.facets.unit[d.facet];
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
  RectangleAdversary r(5000);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> inside_x(-0.999, 2.999), inside_y(-0.999, 0.999), angle(0, 2 * M_PI);
  std::vector<double> c(r.sample.size());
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
    const double best = full_lp_slack(r.full, r.sample, r.facets, vx, vy, w, c);
    const DiscreteAdversary::Result d = r.adversary.solve(vx, vy, w);
    BOOST_TEST(std::abs(d.slack - best) < 1e-9, "trial " << trial << ": " << d.slack << " vs " << best);
    passes += d.full_passes;
    points += static_cast<double>(d.pass_points);
  }
  // Negative control of the speed-up itself: the passes evaluated clearly fewer points
  // than full passes would have.
  BOOST_TEST(points < 0.8 * passes * static_cast<double>(r.sample.size()));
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
