// Benchmark of the support-distribution adversary, run by hand:
//   build/adversary_bench [grid] [samples] [threads]
// Prints: the time of a grid x grid rotation-center map (both senses) with the given
// support samples per direction (the double LPs, then the exact classification), the
// floor (evaluating every wrench once, same threads), and the dedicated LP against the
// same LP solved by Ipopt (per-LP times, ratio, largest difference of the optima).

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <thread>
#include <vector>

#include "analysis/adversary/conservatism_map.h"
#include "analysis/adversary/kernels.h"
#include "analysis/adversary/origin_lp_ipopt.h"
#include "analysis/adversary/probe.h"
#include "geometry/stable.h"

using namespace pushcert;
using Clock = std::chrono::steady_clock;

namespace {

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

}  // namespace

int main(int argc, char** argv) {
  const int grid = argc > 1 ? std::atoi(argv[1]) : 200;
  const std::size_t samples = argc > 2 ? static_cast<std::size_t>(std::atol(argv[2])) : 10000;
  const int threads = argc > 3 ? std::atoi(argv[3]) : 2;
  // The offset-COF rectangle of cases/offset_cof.json: [0,4]x[0,2], COF (1,1), mu = 1,
  // bottom edge (its tip line cuts Stable's region).
  const Slider slider({{Rational(0), Rational(0)}, {Rational(4), Rational(0)}, {Rational(4), Rational(2)},
                       {Rational(0), Rational(2)}},
                      Vec2{Rational(1), Rational(1)}, std::nullopt);
  const LineContact contact =
      make_line_contact(slider.to_slider_frame({Rational(0), Rational(0)}),
                        slider.to_slider_frame({Rational(4), Rational(0)}), {Rational(0), Rational(1)});
  const StableRegion region = stable(slider, contact, Rational(1));

  // 1. The map.
  MapOptions o;
  o.grid = grid;
  o.samples = samples;
  o.translations = 0;
  o.threads = threads;
  const auto t0 = Clock::now();
  const ConservatismMap map = conservatism_map(slider, region, o);
  const double total = since(t0);
  const double directions = 2.0 * grid * grid;
  std::printf("map: %d x %d centers x 2 senses = %.0f directions, %zu support samples, %d threads\n", grid, grid,
              directions, map.samples, threads);
  std::printf("  vector kernels: %s clone\n", kernels::variant());
  // The map reports thread time (summed over its workers); per thread, as wall time:
  const double lp_wall = map.seconds_lp / threads, exact_wall = map.seconds_exact / threads;
  std::printf("  double LPs (all facets of F): %.3f s  (%.2f us of thread time per direction)\n", lp_wall,
              1e6 * map.seconds_lp / directions);
  std::printf("  exact classification:         %.3f s  (in Stable %zu, refuted %zu, Stable refuted %zu)\n",
              exact_wall, map.stable, map.refuted, map.stable_refuted.size());
  std::printf("  total:                        %.3f s\n", total);

  // The same optimum as the plain LP over the whole sample (no working set, no box
  // bounds), on every 23rd direction of the map.
  {
    const SlackFacets fa = slack_facets(region.composite);
    const SupportSample full = sample_support(slider.support(), samples);
    OriginLp plain(full.x, full.y);
    std::vector<double> cost(full.size());
    double worst = 0;
    int checked = 0;
    for (const std::vector<MapCell>* half : {&map.ccw, &map.cw})
      for (std::size_t k = 0; k < half->size(); k += 23) {
        const MapCell& cell = (*half)[k];
        const double vx = to_double(cell.v.x), vy = to_double(cell.v.y), w = to_double(cell.v.z);
        double best = std::numeric_limits<double>::infinity();
        for (const Wrench& n : fa.unit) {
          for (std::size_t s = 0; s < full.size(); ++s) {
            const Wrench g = unit_mass_wrench(full.x[s], full.y[s], vx, vy, w);
            cost[s] = n[0] * g[0] + n[1] * g[1] + n[2] * g[2];
          }
          best = std::min(best, plain.solve(cost.data(), plain.initial_basis()).value);
        }
        worst = std::max(worst, std::abs(best - cell.slack));
        ++checked;
      }
    std::printf("  agreement with the plain LP over the whole sample on %d directions: largest difference %.3g\n",
                checked, worst);
  }

  // 2. The floor: every wrench of the map evaluated once (same threads, same layout).
  const SupportSample sample = sample_support(slider.support(), samples);
  std::vector<double> checksum(static_cast<std::size_t>(threads), 0.0);
  const auto t1 = Clock::now();
  {
    std::vector<std::thread> workers;
    for (int t = 0; t < threads; ++t)
      workers.emplace_back([&, t] {
        std::vector<double> gx(sample.size()), gy(sample.size()), gm(sample.size());
        double acc = 0;
        for (int k = t; k < 2 * grid * grid; k += threads) {
          const int cell = k % (grid * grid), i = cell / grid, j = cell % grid;
          const double w = k < grid * grid ? 1 : -1;
          const double cx = to_double(map.xmin) + to_double(map.side) * (j + 0.5) / grid;
          const double cy = to_double(map.ymin) + to_double(map.side) * (i + 0.5) / grid;
          const double vx = w * cy, vy = -w * cx;
          kernels::unit_wrenches(sample.x.data(), sample.y.data(), sample.size(), vx, vy, w, gx.data(), gy.data(),
                                 gm.data());
          acc += gx[k % sample.size()] + gm[(k * 7) % sample.size()];
        }
        checksum[static_cast<std::size_t>(t)] = acc;
      });
    for (std::thread& w : workers) w.join();
  }
  const double floor = since(t1);
  std::printf("floor (evaluate all %.3g wrenches once): %.3f s; the map's LPs take %.1fx the floor (checksum %.3f)\n",
              directions * static_cast<double>(sample.size()), floor, lp_wall / floor,
              checksum[0]);

  // Pivots per direction, warm-started along the rows (one thread, the ccw half).
  {
    DiscreteAdversary adversary(sample, slack_facets(region.composite));
    long pivots = 0, passes = 0;
    double points = 0;
    const auto tp = Clock::now();
    for (int i = 0; i < grid; ++i)
      for (int jj = 0; jj < grid; ++jj) {
        const int j = i % 2 == 0 ? jj : grid - 1 - jj;  // serpentine, as the map

        const double cx = to_double(map.xmin) + to_double(map.side) * (j + 0.5) / grid;
        const double cy = to_double(map.ymin) + to_double(map.side) * (i + 0.5) / grid;
        const DiscreteAdversary::Result r = adversary.solve(cy, -cx, 1);
        pivots += r.pivots;
        passes += r.full_passes;
        points += static_cast<double>(r.pass_points);
      }
    std::printf("one thread, ccw half: %.3f s, %.2f pivots and %.2f passes over the whole sample per direction "
                "(%zu facets);\n  the passes evaluated %.3f x the sample per direction (block bounds skip the rest)\n",
                since(tp), static_cast<double>(pivots) / (grid * grid), static_cast<double>(passes) / (grid * grid),
                region.composite.cone.halfspaces().size(), points / (static_cast<double>(grid) * grid * sample.size()));
  }

  // 3. The dedicated LP against Ipopt on the same LPs.
  const SlackFacets facets = slack_facets(region.composite);
  OriginLp lp(sample.x, sample.y);
  const int lps = 12;
  double dedicated = 0, ipopt = 0, worst = 0;
  std::vector<double> c(sample.size());
  for (int k = 0; k < lps; ++k) {
    const double a = 2 * M_PI * (k + 0.5) / lps;
    const double cx = 6 * std::cos(a), cy = 6 * std::sin(a), w = k % 2 ? 1 : -1;
    const double vx = w * cy, vy = -w * cx;
    const Wrench& n = facets.unit[static_cast<std::size_t>(k) % facets.unit.size()];
    for (std::size_t s = 0; s < sample.size(); ++s) {
      const Wrench g = unit_mass_wrench(sample.x[s], sample.y[s], vx, vy, w);
      c[s] = n[0] * g[0] + n[1] * g[1] + n[2] * g[2];
    }
    const auto ta = Clock::now();
    const OriginLpResult r = lp.solve(c.data(), lp.initial_basis());  // cold start
    dedicated += since(ta);
    const auto tb = Clock::now();
    const double v = solve_origin_lp_with_ipopt(sample.x, sample.y, c);
    ipopt += since(tb);
    worst = std::max(worst, std::abs(v - r.value));
  }
  std::printf("LP, %zu variables, %d LPs, cold start: dedicated %.3f ms per LP, Ipopt %.1f ms per LP: %.0fx faster; "
              "largest difference of the optima %.3g\n",
              sample.size(), lps, 1e3 * dedicated / lps, 1e3 * ipopt / lps, ipopt / dedicated, worst);
  return 0;
}
