#define BOOST_TEST_MODULE origin_lp
#include <boost/test/unit_test.hpp>

// The adversary's discrete LP: the dedicated simplex against brute force over the LP's
// vertices and against Ipopt, and its entry point over caller-owned arrays (the one the
// column generation uses) against the class.

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <vector>

#include "analysis/adversary/origin_lp.h"
#include "analysis/adversary/origin_lp_ipopt.h"

using namespace pushcert;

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

BOOST_AUTO_TEST_CASE(TheSolverOverCallerArraysMatchesTheClass) {
  // Random points around the origin and random unit-mass wrench costs: solve_origin_lp
  // over the caller's arrays takes the same pivots to the same vertex as
  // OriginLp::solve_wrenches, and origin_lp_basis of that vertex reproduces its value,
  // weights and duals without pricing.
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-1, 1);
  int solved = 0;
  for (int trial = 0; trial < 80; ++trial) {
    const std::size_t n = 12 + static_cast<std::size_t>(trial % 20);
    std::vector<double> x(n), y(n), gx(n), gy(n), gm(n), scratch(n);
    for (std::size_t j = 0; j < n; ++j) {
      x[j] = u(rng);
      y[j] = u(rng);
      gx[j] = u(rng);
      gy[j] = u(rng);
      gm[j] = u(rng);
    }
    std::unique_ptr<OriginLp> lp;
    try {
      lp = std::make_unique<OriginLp>(x, y);
    } catch (const std::invalid_argument&) {
      continue;  // the origin is outside these points' hull
    }
    const Wrench facet{u(rng), u(rng), u(rng)};
    const double inf = std::numeric_limits<double>::infinity();
    bool cut_class = false, cut_arrays = false;
    const OriginLpResult a = lp->solve_wrenches(gx.data(), gy.data(), gm.data(), facet, lp->initial_basis(), inf,
                                                &cut_class);
    const UnitWrenchCosts costs{gx.data(), gy.data(), gm.data(), facet};
    const OriginLpResult b =
        solve_origin_lp(x.data(), y.data(), n, costs, lp->initial_basis(), inf, scratch.data(), &cut_arrays);
    BOOST_TEST(a.optimal);
    BOOST_TEST(!cut_class);
    BOOST_TEST(!cut_arrays);
    BOOST_TEST(a.value == b.value);
    BOOST_TEST((a.basis == b.basis));
    BOOST_TEST(a.pivots == b.pivots);
    const OriginLpResult c = origin_lp_basis(x.data(), y.data(), costs, a.basis);
    BOOST_TEST(!c.optimal);
    BOOST_TEST(std::abs(c.value - a.value) < 1e-12);
    for (int i = 0; i < 3; ++i) {
      BOOST_TEST(std::abs(c.weights[i] - a.weights[i]) < 1e-12);
      BOOST_TEST(std::abs(c.dual[i] - a.dual[i]) < 1e-12);
    }
    ++solved;
  }
  BOOST_TEST(solved > 40);
  // A singular basis (a repeated point) has no value.
  std::vector<double> x{1, -1, 0, 0}, y{0, 0, 1, -1}, g{1, 1, 1, 1};
  const OriginLpResult s = origin_lp_basis(x.data(), y.data(), {g.data(), g.data(), g.data(), {1, 0, 0}}, {0, 0, 2});
  BOOST_TEST(std::isinf(s.value));
  BOOST_TEST(s.weights[0] == -1);
}
