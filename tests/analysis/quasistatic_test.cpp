#define BOOST_TEST_MODULE quasistatic
#include <boost/test/unit_test.hpp>

// Support distributions (quadrature of pressure, the inverse limit-surface map) and the
// line-contact quasistatic simulator, with Theorem 4 confirmed on Stable's directions
// and sampled distributions.

#include <cmath>
#include <iostream>
#include <random>

#include "analysis/adversary.h"
#include "analysis/quasistatic.h"
#include "analysis/support_distribution.h"
#include "geometry/stable.h"
#include "tests/support/random_sliders.h"

using namespace pushcert;

namespace {

Rational q(long n, long d = 1) { return Rational(n) / Rational(d); }

const std::vector<Vec2> kSquare = {{q(-1), q(-1)}, {q(1), q(-1)}, {q(1), q(1)}, {q(-1), q(1)}};

// Random distributions with their COF exactly at the origin: mixtures of exact
// triangles of sample points that contain the origin.
std::vector<PointMass> random_distribution(std::mt19937& rng, const SupportSample& sample) {
  std::uniform_int_distribution<std::size_t> pick(0, sample.size() - 1);
  std::uniform_int_distribution<int> coef(1, 9);
  std::vector<PointMass> out;
  int parts = 0;
  for (int tries = 0; tries < 2000 && parts < 3; ++tries) {
    const auto m = origin_weights({sample.points[pick(rng)], sample.points[pick(rng)], sample.points[pick(rng)]});
    if (!m) continue;
    const Rational c(coef(rng));
    for (const PointMass& pm : *m) out.push_back({pm.at, c * pm.weight});
    ++parts;
  }
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(PressureQuadratureKeepsWeightAndCenterExactly) {
  // Uniform pressure 3 on the square [0,2]x[0,1]: weight 6, COF (1, 1/2), exactly.
  const std::vector<Vec2> rect = {{q(0), q(0)}, {q(2), q(0)}, {q(2), q(1)}, {q(0), q(1)}};
  for (int k : {1, 3, 7}) {
    const std::vector<PointMass> m = pressure_masses({{rect, q(3)}}, k);
    Rational total(0);
    for (const PointMass& pm : m) total += pm.weight;
    BOOST_TEST((total == q(6)));
    BOOST_TEST((center_of_friction(m) == Vec2{q(1), q(1, 2)}));
  }
  // Per cell: pressure 1 on the left half, 3 on the right: COF x = (1*1/2 + 3*3/2)/4 = 5/4.
  const std::vector<PressureCell> cells = {{{{q(0), q(0)}, {q(1), q(0)}, {q(1), q(1)}, {q(0), q(1)}}, q(1)},
                                           {{{q(1), q(0)}, {q(2), q(0)}, {q(2), q(1)}, {q(1), q(1)}}, q(3)}};
  BOOST_TEST((center_of_friction(pressure_masses(cells, 4)) == Vec2{q(5, 4), q(1, 2)}));
  // Non-convex cells are triangulated (tests/analysis/pressure_polygon_test.cpp); a
  // self-intersecting one (a bow tie) is rejected.
  BOOST_CHECK_THROW(pressure_masses({{{{q(0), q(0)}, {q(2), q(2)}, {q(2), q(0)}, {q(0), q(2)}}, q(1)}}, 2),
                    std::invalid_argument);  // not simple
}

BOOST_AUTO_TEST_CASE(PressureQuadratureConverges) {
  // f(v) of the uniform square for a rotation about (1/2, 1/4), inside the square:
  // successive refinements differ less and less (O(h^2 log 1/h)).
  const Vec3 v{q(1, 4), q(-1, 2), q(1)};
  double prev_diff = 1e300;
  Wrench prev = pusher_wrench(pressure_masses({{kSquare, q(1, 4)}}, 4), v);
  for (int k : {8, 16, 32}) {
    const Wrench f = pusher_wrench(pressure_masses({{kSquare, q(1, 4)}}, k), v);
    const double diff = std::abs(f[0] - prev[0]) + std::abs(f[1] - prev[1]) + std::abs(f[2] - prev[2]);
    BOOST_TEST(diff < prev_diff / 2.5);
    prev_diff = diff;
    prev = f;
  }
  BOOST_TEST(prev_diff < 2e-3);
}

BOOST_AUTO_TEST_CASE(InverseLimitSurfaceRecoversTheTwist) {
  // v(f(v)) = v for the uniform square and for three point masses.
  const std::vector<PointMass> square = pressure_masses({{kSquare, q(1, 4)}}, 6);
  const std::vector<PointMass> three = {{{q(-1), q(-1)}, q(1, 4)}, {{q(1), q(-1)}, q(1, 4)}, {{q(0), q(1)}, q(1, 2)}};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const auto* masses : {&square, &three}) {
    for (int trial = 0; trial < 20; ++trial) {
      const double a = u(rng), b = u(rng), c = u(rng);
      const double l = std::sqrt(a * a + b * b + c * c);
      const Wrench f = pusher_wrench(*masses, Vec3{Rational(a), Rational(b), Rational(c)});
      const MotionForWrench m = motion_for_wrench(*masses, f);
      BOOST_TEST(m.angle_error < 1e-6);
      const double err = std::abs(m.v[0] - a / l) + std::abs(m.v[1] - b / l) + std::abs(m.v[2] - c / l);
      BOOST_TEST(err < 1e-5, "trial " << trial << " err " << err);
    }
  }
  // A pure force through the COF of the symmetric square: a translation along it.
  const MotionForWrench t = motion_for_wrench(square, {0.0, 1.0, 0.0});
  BOOST_TEST(!t.rotation);
  BOOST_TEST(std::abs(t.v[1] - 1) < 1e-8);
}

BOOST_AUTO_TEST_CASE(SimulatorKnownAnswersOnTheSquare) {
  const std::vector<PointMass> square = pressure_masses({{kSquare, q(1, 4)}}, 6);
  const LineContact bottom = make_line_contact({q(-1), q(-1)}, {q(1), q(-1)}, {q(0), q(1)});
  // Pushing straight up: sticking only.
  const Simulation up = simulate_line_push(square, bottom, q(1, 2), {q(0), q(1), q(0)});
  BOOST_REQUIRE(up.occurs);
  BOOST_TEST((*up.occurs == ContactMode::kSticking));
  // Pushing along (1, 1), outside the friction cone: the slider slips towards a (left)
  // and translates along the right friction edge (1/2, 1) (a pure force through the
  // COF that crosses the contact at x = -1/2).
  const Simulation diag = simulate_line_push(square, bottom, q(1, 2), {q(1), q(1), q(0)});
  BOOST_TEST(!diag.modes[0].consistent);
  BOOST_REQUIRE(diag.occurs);
  BOOST_TEST((*diag.occurs == ContactMode::kSlidingLeft));
  const auto& tw = diag.modes[2].twist;
  BOOST_TEST(std::abs(tw[2]) < 1e-6);
  BOOST_TEST(std::abs(tw[0] / tw[1] - 0.5) < 1e-6);
  // A tight ccw turn about (-1/2, 0) (refuted by the adversary for some distribution):
  // for the uniform square, sticking is not consistent.
  const Simulation tight = simulate_line_push(square, bottom, q(1, 2), {q(0), q(1, 2), q(1)});
  BOOST_TEST(!tight.modes[0].consistent);
  int consistent = 0;
  for (const ModeVerdict& m : tight.modes) consistent += m.consistent;
  BOOST_TEST(consistent >= 1);
}

BOOST_AUTO_TEST_CASE(Theorem4StickingIsTheOnlyConsistentModeOnStableDirections) {
  std::mt19937 rng(44);
  int simulations = 0, skipped_strip = 0;
  for (int i = 0; i < 160; ++i) {
    const test::RandomInstance in = test::random_instance(rng, 1);
    const StableRegion region = stable(in.slider, in.contact, in.mu);
    if (region.empty() || region.cone.dimension() < 3) continue;
    if (!region.outside_theorem4_strip) {
      ++skipped_strip;
      continue;
    }
    const SupportSample sample = sample_support(in.slider.support(), 80);
    std::vector<std::vector<PointMass>> distributions = {random_distribution(rng, sample),
                                                         random_distribution(rng, sample)};
    for (const auto& masses : distributions) {
      if (masses.empty()) continue;
      for (int d = 0; d < 2; ++d) {
        const Vec3 v = test::random_inner(rng, region.cone.rays());
        bool at_cor = false;
        for (const PointMass& pm : masses) at_cor |= sign(squared_length(point_velocity(v, pm.at))) == 0;
        if (at_cor) continue;
        const Simulation sim = simulate_line_push(masses, in.contact, in.mu, v);
        ++simulations;
        BOOST_TEST(sim.modes[0].consistent, "instance " << i << ": sticking inconsistent");
        for (std::size_t k = 1; k < sim.modes.size(); ++k)
          BOOST_TEST(!sim.modes[k].consistent, "instance " << i << ": " << to_string(sim.modes[k].mode)
                                                           << " also consistent");
      }
    }
  }
  std::cout << "Theorem 4: " << simulations << " simulations on Stable's interior directions, sticking the only "
            << "consistent mode in each (" << skipped_strip << " regions skipped: not outside the strip)\n";
  BOOST_TEST(simulations > 200);
}
