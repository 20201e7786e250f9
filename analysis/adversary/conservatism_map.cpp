#include "analysis/adversary/conservatism_map.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

#include "geometry/bounded.h"
#include "geometry/polygon.h"
#include "geometry/velocity.h"

namespace pushcert {

namespace {

// Slack above this is "clearly positive" in doubles: far beyond the rounding error of
// the LP (about 1e-15 per unit slack). Everything below is decided exactly.
constexpr double kClearlyPositive = 1e-9;

Rational dyadic(double v, int bits) { return Rational(std::ldexp(std::nearbyint(std::ldexp(v, bits)), -bits)); }

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// One phase's workers and their progress: each worker adds the directions it finished
// and says when it has ended (whatever happened); the calling thread waits for all of
// them, reporting to options.progress about five times a second, and once at the end.
class Phase {
 public:
  Phase(const char* name, std::size_t total, int workers) : name_(name), total_(total), running_(workers) {}
  void add(std::size_t n) { done_.fetch_add(n, std::memory_order_relaxed); }
  void ended() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      --running_;
    }
    ended_.notify_all();
  }
  void wait(std::vector<std::thread>& workers, const MapOptions& options) {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!ended_.wait_for(lock, std::chrono::milliseconds(200), [&] { return running_ == 0; }))
      if (options.progress) {
        lock.unlock();
        options.progress(name_, std::min(done_.load(std::memory_order_relaxed), total_), total_);
        lock.lock();
      }
    lock.unlock();
    for (std::thread& w : workers) w.join();
    workers.clear();
    if (options.progress) options.progress(name_, total_, total_);
  }

 private:
  const char* name_;
  std::size_t total_;
  std::atomic<std::size_t> done_{0};
  std::mutex mutex_;
  std::condition_variable ended_;
  int running_;
};

}  // namespace

MapWindow default_map_window(const Slider& slider, const StableRegion& region) {
  // The slider, the COF and Stable's extremal rotation centers that are not far
  // (within six slider radii), doubled around their middle.
  std::vector<Vec2> vs = slider.vertices();
  vs.push_back(Vec2{});
  Rational radius2(0);
  for (const Vec2& p : slider.vertices()) radius2 = std::max(radius2, squared_length(p));
  for (const ExtremalDirection& d : region.extremal)
    if (d.cor && squared_length(*d.cor) <= Rational(36) * radius2) vs.push_back(*d.cor);
  const BoundingBox bb = bounding_box(vs);
  MapWindow w;
  w.side = Rational(2) * std::max(bb.xhi - bb.xlo, bb.yhi - bb.ylo);
  w.xmin = (bb.xlo + bb.xhi) / Rational(2) - w.side / Rational(2);
  w.ymin = (bb.ylo + bb.yhi) / Rational(2) - w.side / Rational(2);
  return w;
}

ConservatismMap conservatism_map(const Slider& slider, const StableRegion& region, const MapOptions& options) {
  if (options.grid < 1) throw std::invalid_argument("conservatism_map: grid must be at least 1");
  if (sign(options.side) < 0) throw std::invalid_argument("conservatism_map: negative window side");
  ConservatismMap map;
  map.grid = options.grid;
  if (sign(options.side) > 0) {
    map.xmin = options.xmin;
    map.ymin = options.ymin;
    map.side = options.side;
  } else {
    const MapWindow w = default_map_window(slider, region);
    map.xmin = w.xmin;
    map.ymin = w.ymin;
    map.side = w.side;
  }
  const int n = map.grid;
  const SlackFacets facets = slack_facets(region.composite);
  const DiscreteAdversary prototype(sample_support(slider.support(), options.samples), facets);
  map.samples = prototype.sample().size();

  // The directions, exact.
  map.ccw.resize(static_cast<std::size_t>(n) * n);
  map.cw.resize(map.ccw.size());
  // Cell centers: the n column and n row coordinates once; rotation_about(c, +-1) is
  // (+-c_y, -+c_x, +-1), written out so that no cell multiplies rationals.
  std::vector<Rational> cxs, cys, neg_cxs, neg_cys;
  for (int j = 0; j < n; ++j) {
    cxs.push_back(map.xmin + map.side * Rational(2 * j + 1) / Rational(2 * n));
    cys.push_back(map.ymin + map.side * Rational(2 * j + 1) / Rational(2 * n));
    neg_cxs.push_back(-cxs.back());
    neg_cys.push_back(-cys.back());
  }
  const Rational one(1), minus_one(-1);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      map.ccw[static_cast<std::size_t>(i) * n + j].v = Vec3{cys[i], neg_cxs[j], one};
      map.cw[static_cast<std::size_t>(i) * n + j].v = Vec3{neg_cys[i], cxs[j], minus_one};
    }
  for (int k = 0; k < options.translations; ++k) {
    const double t = 2 * M_PI * k / options.translations;
    MapCell c;
    c.v = Vec3{dyadic(std::cos(t), 30), dyadic(std::sin(t), 30), Rational(0)};
    map.translations.push_back(c);
  }

  // Serpentine order (odd rows right to left), so that consecutive directions are
  // neighbouring cells and each warm start comes from the previous cell.
  std::vector<MapCell*> all;
  for (std::vector<MapCell>* half : {&map.ccw, &map.cw})
    for (int i = 0; i < n; ++i)
      for (int jj = 0; jj < n; ++jj)
        all.push_back(&(*half)[static_cast<std::size_t>(i) * n + (i % 2 == 0 ? jj : n - 1 - jj)]);
  for (MapCell& c : map.translations) all.push_back(&c);
  const int threads = std::max(1, options.threads);
  // Each worker has its own adversary whose exact sample and facets have storage of
  // their own (unshared): the exact classification below copies and compares sample
  // points for every cell, and shared reference counts would be contended between the
  // threads. The copies are made and destroyed on this thread.
  std::vector<DiscreteAdversary> copies;
  copies.reserve(static_cast<std::size_t>(threads));
  for (int t = 0; t < threads; ++t) {
    SupportSample own = prototype.sample();
    for (Vec2& p : own.points) p = Vec2{unshared(p.x), unshared(p.y)};
    SlackFacets own_facets = prototype.facets();
    for (Vec3& n : own_facets.normals) n = Vec3{unshared(n.x), unshared(n.y), unshared(n.z)};
    copies.emplace_back(std::move(own), std::move(own_facets));
  }
  // Each sample point is located in the support region once, not once per cell.
  const std::vector<char> in_region = sample_in_region(prototype.sample(), slider.support());
  // Stable's half-spaces as Bounded doubles: membership is decided by the certified
  // filter dot3_sign where it is certain, by the exact PolyhedralCone::contains otherwise.
  std::vector<std::array<Bounded, 3>> stable_normals;
  for (const Vec3& h : region.cone.halfspaces())
    stable_normals.push_back({Bounded::From(h.x), Bounded::From(h.y), Bounded::From(h.z)});
  auto in_stable = [&](const Vec3& v) {
    const Bounded bv[3] = {Bounded::From(v.x), Bounded::From(v.y), Bounded::From(v.z)};
    bool certain = true;
    for (const auto& h : stable_normals) {
      const int sg = dot3_sign(h.data(), bv);
      if (sg == -1) return false;
      if (sg == Bounded::kUncertain) certain = false;
    }
    return certain ? true : region.cone.contains(v);
  };

  // Fixed runs of consecutive directions, taken by whichever worker is free (balanced
  // load). A run is solved by the double LPs from a restarted adversary, then classified
  // exactly (in Stable exactly; refuted only with an exactly verified witness), so its
  // outcome depends only on the run, never on the number of threads or on which worker
  // took it, and a finished run can be saved and restored as a whole. Shared exact
  // objects (the sample, the region, the directions) are only read; GMP rationals are
  // reference counted atomically once threads run (CGAL's Handle_for), and MPFR keeps
  // its state per thread (built with TLS). The tallies are counted on this thread in
  // the cells' order at the end, so the result does not depend on the split.
  const std::size_t runs = (all.size() + kMapRun - 1) / kMapRun;
  map.runs = runs;
  std::atomic<std::size_t> next_run{0};
  std::vector<std::vector<std::pair<std::size_t, StableRefutation>>> found(static_cast<std::size_t>(threads));
  std::vector<std::string> errors(static_cast<std::size_t>(threads));
  std::vector<double> lp_seconds(static_cast<std::size_t>(threads), 0.0), exact_seconds(lp_seconds);
  std::vector<std::size_t> restored(static_cast<std::size_t>(threads), 0);
  std::vector<std::thread> workers;
  Phase phase("directions", all.size(), threads);
  for (int t = 0; t < threads; ++t) {
    workers.emplace_back([&, t] {
      const std::size_t me = static_cast<std::size_t>(t);
      DiscreteAdversary& adversary = copies[me];
      std::vector<DiscreteAdversary::Result> results;
      try {
        for (std::size_t r = next_run++; r < runs; r = next_run++) {
          const std::size_t lo = r * kMapRun, hi = std::min(all.size(), lo + kMapRun);
          const std::vector<MapCell*> cells(all.begin() + static_cast<std::ptrdiff_t>(lo),
                                            all.begin() + static_cast<std::ptrdiff_t>(hi));
          if (options.restore && options.restore(r, cells)) {
            ++restored[me];
            phase.add(hi - lo);
            continue;
          }
          const auto t_lp = Clock::now();
          adversary.restart();
          results.resize(cells.size());
          for (std::size_t k = 0; k < cells.size(); ++k) {
            const Vec3& v = cells[k]->v;
            results[k] = adversary.solve(to_double(v.x), to_double(v.y), to_double(v.z));
            cells[k]->slack = results[k].slack;
          }
          const auto t_exact = Clock::now();
          lp_seconds[me] += std::chrono::duration<double>(t_exact - t_lp).count();
          bool refutes_stable = false;
          for (std::size_t k = 0; k < cells.size(); ++k) {
            MapCell* c = cells[k];
            c->in_stable = in_stable(c->v);
            c->refuted = false;
            if (c->slack <= kClearlyPositive) {
              const ProbeResult pr = verify_discrete(adversary, slider.support(), c->v, results[k], &in_region);
              c->refuted = pr.refuted;
              if (pr.refuted && c->in_stable) {
                found[me].push_back({lo + k, StableRefutation{c->v, pr}});
                refutes_stable = true;
              }
            }
          }
          exact_seconds[me] += seconds_since(t_exact);
          if (options.save && !refutes_stable)
            options.save(r, std::vector<const MapCell*>(cells.begin(), cells.end()));
          phase.add(hi - lo);
        }
      } catch (const std::exception& e) {
        errors[me] = e.what();
        next_run = runs;  // the others stop after their current run
      }
      phase.ended();
    });
  }
  phase.wait(workers, options);
  for (const std::string& e : errors)
    if (!e.empty()) throw std::runtime_error("conservatism_map: " + e);
  for (int t = 0; t < threads; ++t) {
    map.seconds_lp += lp_seconds[static_cast<std::size_t>(t)];
    map.seconds_exact += exact_seconds[static_cast<std::size_t>(t)];
    map.runs_restored += restored[static_cast<std::size_t>(t)];
  }
  std::vector<std::pair<std::size_t, StableRefutation>> merged;
  for (auto& f : found)
    for (auto& item : f) merged.push_back(std::move(item));
  std::sort(merged.begin(), merged.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& item : merged) map.stable_refuted.push_back(std::move(item.second));
  const Vec2 t = region.contact.b - region.contact.a;
  const Rational strip_lo = slider.slider_min(t), strip_hi = slider.slider_max(t);
  for (std::size_t k = 0; k < all.size(); ++k) {
    const MapCell* c = all[k];
    ++map.directions;
    if (c->in_stable) ++map.stable;
    if (c->refuted) {
      ++map.refuted;
      continue;
    }
    ++map.guaranteed;
    if (c->in_stable) {
      ++map.guaranteed_in_stable;
    } else if (sign(c->v.z) != 0) {
      const Rational tc = dot(t, rotation_center(c->v));
      if ((sign(c->v.z) > 0 && tc < strip_lo) || (sign(c->v.z) < 0 && strip_hi < tc))
        ++map.guaranteed_missed_outside_strip;
    }
  }
  return map;
}

}  // namespace pushcert
