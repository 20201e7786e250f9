#define BOOST_TEST_MODULE quasistatic
#include <boost/test/unit_test.hpp>

// Support distributions (quadrature of pressure, the inverse limit-surface map) and the
// line-contact quasistatic simulator, with Theorem 4 confirmed on Stable's directions
// and sampled distributions.

#include <chrono>
#include <cmath>
#include <iostream>
#include <random>

#include "analysis/adversary/probe.h"
#include "analysis/adversary/quasistatic.h"
#include "analysis/adversary/support_distribution.h"
#include "geometry/stable.h"
#include "geometry/velocity.h"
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
  // Non-convex cells are triangulated (tests/analysis/adversary/pressure_polygon_test.cpp); a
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
  // Pushing straight up: sticking, exactly; the four other modes certified inconsistent.
  const Simulation up = simulate_line_push(square, bottom, q(1, 2), {q(0), q(1), q(0)});
  BOOST_REQUIRE(up.occurs);
  BOOST_TEST((*up.occurs == ContactMode::kSticking));
  BOOST_TEST((up.modes[0].state == ModeState::kConsistent));
  for (std::size_t k = 1; k < up.modes.size(); ++k)
    BOOST_TEST((up.modes[k].state == ModeState::kInconsistent), to_string(up.modes[k].mode));
  // Pushing along (1, 1), outside the friction cone: the slider slips towards a (left)
  // and translates along the right friction edge (1/2, 1) (a pure force through the
  // COF that crosses the contact at x = -1/2). Sliding left is certified consistent,
  // every other mode certified inconsistent.
  const Simulation diag = simulate_line_push(square, bottom, q(1, 2), {q(1), q(1), q(0)});
  BOOST_TEST((diag.modes[0].state == ModeState::kInconsistent));
  BOOST_TEST((diag.modes[2].mode == ContactMode::kSlidingLeft));
  BOOST_TEST((diag.modes[2].state == ModeState::kConsistent));
  for (std::size_t k : {1, 3, 4})
    BOOST_TEST((diag.modes[k].state == ModeState::kInconsistent), to_string(diag.modes[k].mode));
  BOOST_REQUIRE(diag.occurs);
  BOOST_TEST((*diag.occurs == ContactMode::kSlidingLeft));
  // The twist is a point of the certifying interval: close to, not exactly, the root.
  const auto& tw = diag.modes[2].twist;
  BOOST_TEST(std::abs(tw[2]) < 1e-9);
  BOOST_TEST(std::abs(tw[0] / tw[1] - 0.5) < 1e-6);
  // A tight ccw turn about (-1/2, 0) (refuted by the adversary for some distribution):
  // for the uniform square, sticking is exactly inconsistent and some other mode is
  // certified consistent (the simulator finds rotating about b: the slider lags behind
  // the turning pusher and pivots on b while a lifts off).
  const Vec3 turn{q(0), q(1, 2), q(1)};
  const Simulation tight = simulate_line_push(square, bottom, q(1, 2), turn);
  BOOST_TEST((tight.modes[0].state == ModeState::kInconsistent));
  int consistent = 0;
  for (const ModeVerdict& m : tight.modes) {
    consistent += m.state == ModeState::kConsistent;
    std::cout << "tight turn: " << to_string(m.mode) << " " << to_string(m.state) << " (" << m.intervals
              << " intervals)\n";
  }
  BOOST_TEST(consistent >= 1);
  BOOST_TEST((tight.modes[4].state == ModeState::kConsistent));
  // Rotating about a passes rotation centers on the segment from (-1/2, 0) to a = (-1, -1),
  // and grid masses lie exactly on it (their velocities under v_p and d antiparallel): at
  // those t their force is set-valued. The disk bound of such a mass still certifies the
  // mode inconsistent.
  const Vec3 about_a{q(-1), q(1), q(1)};
  int on_path = 0;
  for (const PointMass& pm : square) {
    const Vec2 u0 = point_velocity(turn, pm.at), u1 = point_velocity(about_a, pm.at);
    on_path += sign(cross(u0, u1)) == 0 && sign(dot(u0, u1)) < 0;
  }
  BOOST_TEST(on_path > 0);
  BOOST_TEST((tight.modes[3].state == ModeState::kInconsistent));
  // Pushing along the right friction edge (1/2, 1) itself: f(v_p) is the pure force
  // along it through the COF, on the boundary of F (slack exactly 0) and exactly on the
  // sliding-left wedge's plane (h(0) = 0, alpha, beta > 0). Sticking is consistent;
  // sliding left is not, since for t > 0 the translations turn away from (1/2, 1): h
  // has a certain nonzero derivative near t = 0 and the mode is certified inconsistent.
  const Simulation edge = simulate_line_push(square, bottom, q(1, 2), {q(1, 2), q(1), q(0)});
  BOOST_TEST((edge.modes[0].state == ModeState::kConsistent));
  BOOST_TEST((edge.modes[2].state == ModeState::kInconsistent), edge.modes[2].detail);
  BOOST_REQUIRE(edge.occurs);
  BOOST_TEST((*edge.occurs == ContactMode::kSticking));
}

BOOST_AUTO_TEST_CASE(WrongWedgesAndDirectionsAreNotCertified) {
  // Negative controls on the square pushed along (1, 1), where sliding left (direction
  // (-2, 0, 0), wedge of the right friction edge (1/2, 1) at a and b) is consistent.
  const std::vector<PointMass> square = pressure_masses({{kSquare, q(1, 4)}}, 6);
  const Vec2 a{q(-1), q(-1)}, b{q(1), q(-1)}, er{q(1, 2), q(1)};
  const Vec3 vp{q(1), q(1), q(0)}, left{q(-2), q(0), q(0)};
  const ModeVerdict ok = certify_mode_family(ContactMode::kSlidingLeft, square, vp, left, wrench(a, er), wrench(b, er));
  BOOST_TEST((ok.state == ModeState::kConsistent));
  // The mirrored wedge (the forces pull): never entered.
  const ModeVerdict wrong_wedge =
      certify_mode_family(ContactMode::kSlidingLeft, square, vp, left, -wrench(a, er), -wrench(b, er));
  BOOST_TEST((wrong_wedge.state == ModeState::kInconsistent));
  // The sliding-right direction with the sliding-left wedge: the translations from
  // (1, 1) to (1, 0) never point along (1/2, 1).
  const ModeVerdict wrong_dir = certify_mode_family(ContactMode::kSlidingLeft, square, vp, -left, wrench(a, er),
                                                    wrench(b, er));
  BOOST_TEST((wrong_dir.state == ModeState::kInconsistent));
  // The family d = (0, 1, 0) sweeps the translations from (1, 1) to (0, 1) (f is the
  // pure force along them): the edge (51/100, 1), whose line through the COF crosses the
  // contact, is reached (consistent); the edge (-1/10, 1) lies beyond (0, 1) (inconsistent).
  const Vec3 up_dir{q(0), q(1), q(0)};
  const Vec2 e2{q(51, 100), q(1)}, e3{q(-1, 10), q(1)};
  BOOST_TEST((certify_mode_family(ContactMode::kSlidingLeft, square, vp, up_dir, wrench(a, e2), wrench(b, e2)).state ==
              ModeState::kConsistent));
  BOOST_TEST((certify_mode_family(ContactMode::kSlidingLeft, square, vp, up_dir, wrench(a, e3), wrench(b, e3)).state ==
              ModeState::kInconsistent));
  // A degenerate wedge (mu = 0: both edges the normal) is not decided.
  const Vec2 nrm{q(0), q(1)};
  BOOST_TEST((certify_mode_family(ContactMode::kRotatingAboutA, square, vp, Vec3{a.y, -a.x, q(1)}, wrench(a, nrm),
                                  wrench(a, nrm))
                  .state == ModeState::kUndecided));
}

BOOST_AUTO_TEST_CASE(IntervalEnclosureContainsTheWrenchOnTheInterval) {
  // Seeded: random distributions, pusher twists and directions (exact rationals), small
  // t-intervals; f at random points inside (in doubles, via pusher_wrench) lies in the
  // interval enclosure up to the double evaluation's own rounding (1e-12 of the total
  // weight), and the enclosure is narrow (it is not the trivial whole line).
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> num(-9, 9);
  std::uniform_real_distribution<double> u01(0, 1);
  const SupportSample sample = sample_support(SupportRegion{SupportRegion::Kind::kPolygon, kSquare}, 60);
  int checked = 0, widths_ok = 0, enclosures = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const std::vector<PointMass> masses = random_distribution(rng, sample);
    if (masses.empty()) continue;
    Rational total(0);
    for (const PointMass& pm : masses) total += pm.weight;
    const Vec3 vp{q(num(rng), 4), q(num(rng), 4), q(num(rng), 8)}, d{q(num(rng), 4), q(num(rng), 4), q(num(rng), 8)};
    if (is_zero(vp) || is_zero(d)) continue;
    bool at_cor = false;
    for (const PointMass& pm : masses) at_cor |= sign(squared_length(point_velocity(vp, pm.at))) == 0;
    if (at_cor) continue;
    const double width = std::pow(10.0, -1 - 5 * u01(rng));
    const double lo = u01(rng) * (1 - width), hi = lo + width;
    const std::array<Enclosure, 3> e = enclose_wrench(masses, vp, d, lo, hi);
    BOOST_TEST((std::isfinite(e[0].lo) && std::isfinite(e[2].hi)));
    ++enclosures;
    const double tol = 1e-12 * to_double(total);
    bool narrow = true;
    for (const Enclosure& x : e) narrow &= x.hi - x.lo < 1e3 * width * to_double(total) + 1e-9;
    widths_ok += narrow;
    for (int k = 0; k < 20; ++k) {
      const double t = lo + (hi - lo) * u01(rng);
      const Rational rt(t);
      const Vec3 v = (Rational(1) - rt) * vp + rt * d;
      const Wrench f = pusher_wrench(masses, v);
      for (int c = 0; c < 3; ++c)
        BOOST_TEST((e[c].lo - tol <= f[c] && f[c] <= e[c].hi + tol),
                   "trial " << trial << " t " << t << " component " << c << ": " << f[c] << " not in [" << e[c].lo
                            << ", " << e[c].hi << "]");
      ++checked;
    }
  }
  std::cout << "enclosures: " << enclosures << " intervals, " << checked << " points checked, " << widths_ok
            << " narrow\n";
  BOOST_TEST(checked > 1000);
  BOOST_TEST(widths_ok > enclosures * 9 / 10);
}

BOOST_AUTO_TEST_CASE(CertifiedVerdictsAgreeWithADenseDoubleScan) {
  // Seeded random sliders, contacts, distributions and pusher twists (anywhere, not only
  // in Stable). An independent double-precision scan of each mode's family (2000 values
  // of s, log-spread over [1e-6, 1e6], each sign change of h bisected): where it finds a
  // root of h with alpha and beta clearly positive, the certified verdict must not be
  // `inconsistent`; a certified consistent mode's twist must demand a wrench close to
  // the wedge's plane with positive coordinates. (Without the bisection the scan has
  // false positives: a root of h where f swings fast, near a mass passing close to the
  // rotation center, can have beta < 0 although both samples around it have beta > 0.)
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> num(-12, 12);
  int modes = 0, scan_hits = 0, certified_consistent = 0, certified_inconsistent = 0, undecided = 0;
  for (int i = 0; i < 150; ++i) {
    const test::RandomInstance in = test::random_instance(rng, 1);
    const SupportSample sample = sample_support(in.slider.support(), 60);
    const std::vector<PointMass> masses = random_distribution(rng, sample);
    if (masses.empty()) continue;
    const Vec3 vp{q(num(rng), 4), q(num(rng), 4), q(num(rng), 4)};
    if (is_zero(vp)) continue;
    bool at_cor = false;
    for (const PointMass& pm : masses) at_cor |= sign(squared_length(point_velocity(vp, pm.at))) == 0;
    if (at_cor) continue;
    const Simulation sim = simulate_line_push(masses, in.contact, in.mu, vp);
    const LineContact& c = in.contact;
    const FrictionEdges e = friction_edges(c.normal, in.mu);
    const Vec2 t = c.b - c.a;
    const Vec3 dirs[4] = {{t.x, t.y, q(0)}, {-t.x, -t.y, q(0)}, {c.a.y, -c.a.x, q(1)}, {-c.b.y, c.b.x, q(-1)}};
    const Vec3 g[4][2] = {{wrench(c.a, e.left), wrench(c.b, e.left)},
                          {wrench(c.a, e.right), wrench(c.b, e.right)},
                          {wrench(c.a, e.right), wrench(c.a, e.left)},
                          {wrench(c.b, e.right), wrench(c.b, e.left)}};
    for (int k = 0; k < 4; ++k) {
      const ModeVerdict& m = sim.modes[k + 1];
      ++modes;
      certified_consistent += m.state == ModeState::kConsistent;
      certified_inconsistent += m.state == ModeState::kInconsistent;
      undecided += m.state == ModeState::kUndecided;
      if (m.state == ModeState::kUndecided)
        std::cout << "cross-check: instance " << i << " " << to_string(m.mode) << " undecided: " << m.detail << "\n";
      const Vec3 n = cross(g[k][0], g[k][1]);
      const Vec3 A = cross(g[k][1], n), B = cross(n, g[k][0]);
      const auto dd = [](const Vec3& v) { return Wrench{to_double(v.x), to_double(v.y), to_double(v.z)}; };
      const auto dot = [](const Wrench& f, const Wrench& c) { return f[0] * c[0] + f[1] * c[1] + f[2] * c[2]; };
      const auto nd = dd(n), Ad = dd(A), Bd = dd(B);
      const double scale = std::sqrt(dot({nd[0], nd[1], nd[2]}, nd)) * (1 + std::sqrt(dot({Ad[0], Ad[1], Ad[2]}, Ad)));
      const auto values = [&](const Wrench& f) { return std::array<double, 3>{dot(f, nd), dot(f, Ad), dot(f, Bd)}; };
      // The scan, on v = vp + s d over a log-spread grid of s: each sign change of h is
      // bisected (in doubles) and the wedge coordinates checked at the root.
      const auto at = [&](double s) { return values(pusher_wrench(masses, vp + Rational(s) * dirs[k])); };
      bool hit = false;
      double s0 = 1e-6;
      std::array<double, 3> prev = at(s0);
      for (int j = 1; j <= 2000 && !hit; ++j) {
        const double s1 = std::pow(10.0, -6 + 12.0 * j / 2000);
        const std::array<double, 3> cur = at(s1);
        if ((prev[0] < 0) != (cur[0] < 0)) {
          double lo = s0, hi = s1;
          for (int it = 0; it < 60; ++it) {
            const double mid = 0.5 * (lo + hi);
            ((at(mid)[0] < 0) == (prev[0] < 0) ? lo : hi) = mid;
          }
          const std::array<double, 3> root = at(0.5 * (lo + hi));
          hit = root[1] > 1e-6 * scale && root[2] > 1e-6 * scale;
        }
        s0 = s1;
        prev = cur;
      }
      scan_hits += hit;
      if (hit)
        BOOST_TEST((m.state != ModeState::kInconsistent), "instance " << i << " " << to_string(m.mode)
                                                                      << ": the scan finds a consistent twist");
      if (m.state == ModeState::kConsistent) {
        const Wrench f = pusher_wrench(masses, Vec3{Rational(m.twist[0]), Rational(m.twist[1]), Rational(m.twist[2])});
        const std::array<double, 3> x = values(f);
        BOOST_TEST(std::abs(x[0]) < 1e-6 * scale, "instance " << i << " " << to_string(m.mode) << " h " << x[0]);
        BOOST_TEST(x[1] > 0);
        BOOST_TEST(x[2] > 0);
      }
    }
  }
  std::cout << "cross-check: " << modes << " modes: " << certified_consistent << " certified consistent, "
            << certified_inconsistent << " certified inconsistent, " << undecided << " undecided; the scan found "
            << scan_hits << " consistent\n";
  BOOST_TEST(scan_hits > 5);
  BOOST_TEST(certified_consistent > 10);
  BOOST_TEST(certified_inconsistent > 10);
}

BOOST_AUTO_TEST_CASE(Theorem4StickingIsTheOnlyConsistentModeOnStableDirections) {
  const auto start = std::chrono::steady_clock::now();
  std::mt19937 rng(44);
  int simulations = 0, skipped_strip = 0, inconsistent = 0, undecided = 0;
  long intervals = 0, evaluations = 0;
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
        BOOST_TEST((sim.modes[0].state == ModeState::kConsistent), "instance " << i << ": sticking not consistent");
        for (std::size_t k = 1; k < sim.modes.size(); ++k) {
          const ModeVerdict& m = sim.modes[k];
          intervals += m.intervals;
          evaluations += m.evaluations;
          inconsistent += m.state == ModeState::kInconsistent;
          undecided += m.state == ModeState::kUndecided;
          BOOST_TEST((m.state == ModeState::kInconsistent), "instance " << i << ": " << to_string(m.mode) << " "
                                                                        << to_string(m.state) << " " << m.detail);
        }
        BOOST_TEST((sim.occurs && *sim.occurs == ContactMode::kSticking));
      }
    }
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "Theorem 4: " << simulations << " simulations on Stable's interior directions: sticking exactly "
            << "consistent, " << inconsistent << " other modes certified inconsistent, " << undecided
            << " undecided; " << intervals << " t-intervals, " << evaluations << " interval evaluations; " << secs
            << " s (" << skipped_strip << " regions skipped: not outside the strip)\n";
  BOOST_TEST(simulations > 200);
}
