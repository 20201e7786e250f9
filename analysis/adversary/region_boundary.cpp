#include "analysis/adversary/region_boundary.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>

#include "analysis/adversary/compact_region.h"
#include "geometry/cor_window.h"
#include "geometry/polygon.h"
#include "geometry/polyhedral_cone.h"
#include "geometry/velocity.h"

namespace pushcert {

namespace {

using Clock = std::chrono::steady_clock;

bool vec3_less(const Vec3& a, const Vec3& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

Rational twice_area(const std::vector<Vec2>& p) {
  Rational a(0);
  for (std::size_t i = 0; i < p.size(); ++i) a += cross(p[i], p[(i + 1) % p.size()]);
  return a;
}

}  // namespace

std::vector<Vec2> cone_section(const PolyhedralCone& cone, int s, const MapWindow& w) {
  return rotation_centers_in_window(cone, CorWindow{w.xmin, w.ymin, w.side}, s > 0);
}

namespace {

// x rounded to the window's dyadic grid of side / 2^bits along one axis.
Rational snap(double x, const Rational& lo, const Rational& side, int bits) {
  const double t = (x - to_double(lo)) / to_double(side);
  const double k = std::nearbyint(std::ldexp(std::clamp(t, 0.0, 1.0), bits));
  return lo + side * Rational(k) / Rational(std::ldexp(1.0, bits));
}

// A row of the seed scan (points), or a ray from `start` (in the region) to `end` (on
// the window's edge) through the points start + (end - start) k / 2^bisections: bisected
// from the end, or, for a gallop, tried outward from the start at k = 1, 2, 4, ... up to
// the first failure and then bisected (a ray that leaves the region at once costs one
// test).
struct Task {
  int sense = 1;
  std::vector<Vec2> points;
  Vec2 start, end;
  bool ray = false;
  bool gallop = false;
};

struct TaskResult {
  std::vector<RegionProbe> probes;
  std::vector<std::pair<Vec3, EnvelopeCertificate>> certified;
  std::array<std::size_t, 5> failures{};
};

// Runs the tasks on certifiers.size() workers at most, each task from a restarted
// certifier.
void run_tasks(const Slider& slider, const StableRegion& region, const EnlargeOptions& options,
               std::vector<std::unique_ptr<EnvelopeCertifier>>& certifiers, const std::vector<Task>& tasks,
               std::vector<TaskResult>& results, CertifiedRegion& out, std::atomic<std::size_t>& done) {
  results.assign(tasks.size(), {});
  if (tasks.empty()) return;
  const std::size_t total = done.load() + tasks.size();
  const int threads = static_cast<int>(std::min(tasks.size(), certifiers.size()));
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::condition_variable all_ended;
  int ended = 0;  // workers that have finished, under mutex
  std::vector<std::string> errors(static_cast<std::size_t>(threads));
  std::vector<double> seconds(static_cast<std::size_t>(threads), 0.0);
  const int bisections = std::max(0, options.boundary.bisections);
  std::vector<std::thread> workers;
  for (int t = 0; t < threads; ++t) {
    workers.emplace_back([&, t] {
      const std::size_t me = static_cast<std::size_t>(t);
      const auto start = Clock::now();
      try {
        EnvelopeCertifier& certifier = *certifiers[me];
        for (std::size_t i = next++; i < tasks.size(); i = next++) {
          certifier.restart();
          const Task& task = tasks[i];
          TaskResult& res = results[i];
          const Rational rs(task.sense);
          // Whether the center is in Stable's cone or certified outside the strip.
          auto test = [&](const Vec2& c) {
            const Vec3 v = rotation_about(c, rs);
            RegionProbe p{c, task.sense, RegionClass::kUndecided};
            if (region.cone.contains(v)) {
              p.cls = RegionClass::kStable;
            } else {
              EnvelopeFailure why = EnvelopeFailure::kNone;
              std::optional<EnvelopeCertificate> cert = certifier.certify(v, &why);
              if (!cert) {
                ++res.failures[static_cast<std::size_t>(why)];
              } else if (outside_theorem4_strip(slider, region, v)) {
                p.cls = RegionClass::kCertified;
                res.certified.emplace_back(primitive(v), std::move(*cert));
              } else {
                p.cls = RegionClass::kStrip;
              }
            }
            res.probes.push_back(p);
            return p.cls == RegionClass::kStable || p.cls == RegionClass::kCertified;
          };
          const long top = 1L << bisections;
          const Vec2 d = task.end - task.start;
          auto at = [&](long k) { return k == top ? task.end : task.start + (Rational(k) / Rational(top)) * d; };
          if (!task.ray) {
            for (const Vec2& c : task.points) test(c);
          } else {
            long lo = 0, hi = top;
            if (task.gallop) {
              long k = 1;
              while (k < top && test(at(k))) {
                lo = k;
                k *= 2;
              }
              if (k >= top && test(task.end)) lo = hi = top;
              else hi = std::min(k, top);
            } else if (test(task.end)) {
              lo = hi = top;
            }
            while (hi - lo > 1) {
              const long mid = (lo + hi) / 2;
              if (test(at(mid))) lo = mid;
              else hi = mid;
            }
          }
          ++done;
        }
      } catch (const std::exception& e) {
        errors[me] = e.what();
        next = tasks.size();
      }
      seconds[me] = std::chrono::duration<double>(Clock::now() - start).count();
      {
        const std::lock_guard<std::mutex> lock(mutex);
        ++ended;
      }
      all_ended.notify_all();
    });
  }
  if (options.map.progress) {
    std::unique_lock<std::mutex> lock(mutex);
    while (!all_ended.wait_for(lock, std::chrono::milliseconds(200), [&] { return ended == threads; })) {
      lock.unlock();
      options.map.progress("certificates", done.load(), total);
      lock.lock();
    }
  }
  for (std::thread& w : workers) w.join();
  for (const std::string& e : errors)
    if (!e.empty()) throw std::runtime_error("certified_region: " + e);
  for (int t = 0; t < threads; ++t) out.seconds_certify += seconds[static_cast<std::size_t>(t)];
}

}  // namespace

void set_extreme_directions(CertifiedRegion& r, const StableRegion& region,
                            std::vector<std::pair<Vec3, EnvelopeCertificate>> certified, const MapWindow& window,
                            std::size_t max_directions) {
  std::vector<Vec3> stable_rays = region.cone.rays();
  for (Vec3& v : stable_rays) v = primitive(v);
  for (auto& c : certified) c.first = primitive(c.first);
  std::stable_sort(certified.begin(), certified.end(),
                   [](const auto& a, const auto& b) { return vec3_less(a.first, b.first); });
  certified.erase(std::unique(certified.begin(), certified.end(),
                              [](const auto& a, const auto& b) { return a.first == b.first; }),
                  certified.end());
  auto cert_of = [&](const Vec3& v) -> const EnvelopeCertificate* {
    const auto it = std::lower_bound(certified.begin(), certified.end(), v,
                                     [](const auto& a, const Vec3& b) { return vec3_less(a.first, b); });
    return it != certified.end() && it->first == v ? &it->second : nullptr;
  };
  r.extreme.clear();
  std::vector<Vec3> generators = stable_rays;
  for (const auto& c : certified) generators.push_back(c.first);
  if (generators.empty()) return;
  // The extreme rays of everything found; the certified ones are the compact choice's
  // candidates.
  const PolyhedralCone all = PolyhedralCone::FromGenerators(generators);
  std::vector<Vec3> candidates;
  for (const Vec3& ray : all.rays())
    if (std::find(stable_rays.begin(), stable_rays.end(), ray) == stable_rays.end()) {
      if (!cert_of(ray)) throw std::logic_error("certified_region: an extreme ray is neither Stable's nor certified");
      candidates.push_back(ray);
    }
  r.extreme_found = all.rays().size();
  r.found.clear();
  for (const Vec3& ray : all.rays()) {
    RegionDirection d;
    d.v = ray;
    if (const EnvelopeCertificate* c = cert_of(ray);
        c && std::find(stable_rays.begin(), stable_rays.end(), ray) == stable_rays.end())
      d.envelope = *c;
    r.found.push_back(std::move(d));
  }
  // Stable's rays that a certified direction makes interior do not count: the choice
  // is given more room until the cone's extreme rays reach max_directions (or every
  // candidate is chosen).
  std::size_t budget = max_directions;
  CompactChoice choice;
  PolyhedralCone cone;
  for (;;) {
    choice = choose_extreme_directions(stable_rays, candidates, window, budget);
    std::vector<Vec3> kept = stable_rays;
    for (std::size_t i : choice.chosen) kept.push_back(candidates[i]);
    cone = PolyhedralCone::FromGenerators(kept);
    if (max_directions == 0 || cone.rays().size() >= max_directions || choice.chosen.size() == candidates.size())
      break;
    budget += max_directions - cone.rays().size();
  }
  if (max_directions != 0 && cone.rays().size() > max_directions && budget > max_directions) {
    // The last step overshot: the previous budget's choice.
    budget -= 1;
    for (; budget >= max_directions; --budget) {
      choice = choose_extreme_directions(stable_rays, candidates, window, budget);
      std::vector<Vec3> kept = stable_rays;
      for (std::size_t i : choice.chosen) kept.push_back(candidates[i]);
      cone = PolyhedralCone::FromGenerators(kept);
      if (cone.rays().size() <= max_directions) break;
    }
  }
  r.area_found = choice.area_all;
  r.area_kept = choice.area_chosen;
  for (const Vec3& ray : cone.rays()) {
    RegionDirection d;
    d.v = ray;
    if (std::find(stable_rays.begin(), stable_rays.end(), ray) == stable_rays.end()) {
      const EnvelopeCertificate* c = cert_of(ray);
      if (!c) throw std::logic_error("certified_region: a chosen ray is neither Stable's nor certified");
      d.envelope = *c;
    }
    r.extreme.push_back(std::move(d));
  }
  std::stable_sort(r.extreme.begin(), r.extreme.end(), [](const RegionDirection& a, const RegionDirection& b) {
    if (a.envelope.has_value() != b.envelope.has_value()) return !a.envelope.has_value();
    return vec3_less(a.v, b.v);
  });
}

void count_direction(CertifiedRegion& r, RegionClass c) {
  ++r.directions;
  switch (c) {
    case RegionClass::kStable: ++r.stable; ++r.certified; break;
    case RegionClass::kCertified: ++r.certified; break;
    case RegionClass::kStrip: ++r.strip; break;
    case RegionClass::kRefuted: ++r.refuted; break;
    case RegionClass::kUndecided: ++r.undecided; break;
  }
  r.not_refuted = r.certified + r.strip + r.undecided;
}

void strengthen_for_cof(CertifiedRegion& r, EnvelopeCertifier& certifier) {
  certifier.set_alpha_share(0.5);
  for (RegionDirection& d : r.extreme) {
    if (!d.envelope) continue;
    certifier.restart();
    if (std::optional<EnvelopeCertificate> c = certifier.certify(d.envelope->v)) d.envelope = std::move(*c);
  }
  certifier.set_alpha_share(0);
}

CertifiedRegion boundary_region(const Slider& slider, const StableRegion& region, const EnlargeOptions& options) {
  if (region.composite.cone.empty())
    throw std::invalid_argument("certified_region: the composite friction cone is {0}");
  if (sign(options.map.side) < 0) throw std::invalid_argument("certified_region: negative window side");
  if (options.boundary.rays < 0 || options.boundary.seed_grid < 0 || options.boundary.bisections < 0 ||
      options.boundary.bisections > 30)
    throw std::invalid_argument("certified_region: rays, seed grid and bisections must be >= 0 (bisections <= 30)");
  CertifiedRegion out;
  out.method = RegionMethod::kBoundary;
  const MapWindow w = sign(options.map.side) > 0 ? MapWindow{options.map.xmin, options.map.ymin, options.map.side}
                                                  : default_map_window(slider, region);
  out.map.xmin = w.xmin;
  out.map.ymin = w.ymin;
  out.map.side = w.side;
  out.map.grid = 0;
  out.map.samples = options.envelope.lp_samples;

  const int g = options.boundary.seed_grid, rays = options.boundary.rays;
  std::atomic<std::size_t> done{0};

  // The seed scan: cell centers of a coarse grid, a row per task.
  std::vector<Task> seeds;
  for (const int s : {1, -1})
    for (int i = 0; i < g; ++i) {
      Task t;
      t.sense = s;
      const Rational y = w.ymin + w.side * Rational(2 * i + 1) / Rational(2 * g);
      for (int j = 0; j < g; ++j) t.points.push_back({w.xmin + w.side * Rational(2 * j + 1) / Rational(2 * g), y});
      seeds.push_back(std::move(t));
    }
  // One certifier's set-up, cloned for the other threads.
  const auto setup = Clock::now();
  std::vector<std::unique_ptr<EnvelopeCertifier>> certifiers;
  certifiers.push_back(std::make_unique<EnvelopeCertifier>(slider, region, options.envelope));
  while (certifiers.size() < static_cast<std::size_t>(std::max(1, options.map.threads)))
    certifiers.push_back(certifiers.front()->clone());
  out.seconds_certify += std::chrono::duration<double>(Clock::now() - setup).count();
  std::vector<TaskResult> seed_results;
  run_tasks(slider, region, options, certifiers, seeds, seed_results, out, done);

  // The rays' start per sense: the middle of Stable's section; or, when Stable's cone
  // has centers of that sense only beyond the window, the window's point nearest them
  // if it is certified; or the certified seed nearest the certified seeds' mean.
  std::vector<std::vector<Vec2>> sections;
  std::vector<Task> ray_tasks;
  const double x0 = to_double(w.xmin), y0 = to_double(w.ymin), x1 = x0 + to_double(w.side),
               y1 = y0 + to_double(w.side);
  // The ray from `start` along (dx, dy) to the window's edge, its end snapped to the
  // edge's dyadic grid (exactly on the edge); nothing when the start is on that edge.
  auto ray = [&](int s, const Vec2& start, double dx, double dy, bool gallop) -> std::optional<Task> {
    const double sx = to_double(start.x), sy = to_double(start.y);
    const double hx = dx > 0 ? (x1 - sx) / dx : dx < 0 ? (x0 - sx) / dx : INFINITY;
    const double hy = dy > 0 ? (y1 - sy) / dy : dy < 0 ? (y0 - sy) / dy : INFINITY;
    const double t = std::min(hx, hy);
    if (!(t > 0) || !std::isfinite(t)) return std::nullopt;
    Vec2 end{snap(sx + t * dx, w.xmin, w.side, 12), snap(sy + t * dy, w.ymin, w.side, 12)};
    if (hx <= hy) end.x = dx > 0 ? w.xmin + w.side : w.xmin;
    else end.y = dy > 0 ? w.ymin + w.side : w.ymin;
    if (end == start) return std::nullopt;
    Task task;
    task.sense = s;
    task.ray = true;
    task.gallop = gallop;
    task.start = start;
    task.end = end;
    return task;
  };
  auto mean_snapped = [&](const std::vector<Vec2>& pts) {
    double mx = 0, my = 0;
    for (const Vec2& p : pts) {
      mx += to_double(p.x);
      my += to_double(p.y);
    }
    const double n = static_cast<double>(pts.size());
    return Vec2{snap(mx / n, w.xmin, w.side, 12), snap(my / n, w.ymin, w.side, 12)};
  };
  for (const int s : {1, -1}) {
    const std::vector<Vec2> section = cone_section(region.cone, s, w);
    sections.push_back(section);
    std::optional<Vec2> start;
    if (section.size() >= 3 && sign(twice_area(section)) != 0) {
      const Vec2 snapped = mean_snapped(section);
      if (region.cone.contains_in_interior(rotation_about(snapped, Rational(s)))) {
        start = snapped;
      } else {
        Vec2 m{Rational(0), Rational(0)};
        for (const Vec2& p : section) m = m + p;
        start = (Rational(1) / Rational(static_cast<long>(section.size()))) * m;
      }
    } else {
      const MapWindow wide{w.xmin - Rational(2) * w.side, w.ymin - Rational(2) * w.side, Rational(5) * w.side};
      const std::vector<Vec2> beyond = cone_section(region.cone, s, wide);
      if (beyond.size() >= 3) {
        // The point of that section nearest the window's middle, clamped into the window:
        // where Stable's region comes closest, the certified set reaches into it.
        const double mx = 0.5 * (x0 + x1), my = 0.5 * (y0 + y1);
        double bx = 0, by = 0, best = INFINITY;
        for (std::size_t i = 0; i < beyond.size(); ++i) {
          const double ax = to_double(beyond[i].x), ay = to_double(beyond[i].y);
          const double ex = to_double(beyond[(i + 1) % beyond.size()].x) - ax,
                       ey = to_double(beyond[(i + 1) % beyond.size()].y) - ay;
          const double len2 = ex * ex + ey * ey;
          const double t = len2 > 0 ? std::clamp(((mx - ax) * ex + (my - ay) * ey) / len2, 0.0, 1.0) : 0.0;
          const double px = ax + t * ex, py = ay + t * ey, d = (px - mx) * (px - mx) + (py - my) * (py - my);
          if (d < best) {
            best = d;
            bx = px;
            by = py;
          }
        }
        const Vec2 p{snap(bx, w.xmin, w.side, 12), snap(by, w.ymin, w.side, 12)};
        Task t;
        t.sense = s;
        t.points = {p};
        std::vector<TaskResult> res;
        std::vector<std::unique_ptr<EnvelopeCertifier>> one;
        one.push_back(std::move(certifiers.front()));
        run_tasks(slider, region, options, one, {t}, res, out, done);
        certifiers.front() = std::move(one.front());
        if (res[0].probes[0].cls == RegionClass::kStable || res[0].probes[0].cls == RegionClass::kCertified)
          start = p;
        seed_results.push_back(std::move(res[0]));
      }
      if (!start && g > 0) {
        // The window's edge, 4 g points: a region reaching in from beyond the window
        // (the continuation through infinity of the other sense's region) touches it.
        Task t;
        t.sense = s;
        for (int k = 0; k < 4 * g; ++k) {
          const Rational f = Rational(2 * (k % g) + 1) / Rational(2 * g);
          const int edge = k / g;
          t.points.push_back(edge == 0   ? Vec2{w.xmin + f * w.side, w.ymin}
                             : edge == 1 ? Vec2{w.xmin + w.side, w.ymin + f * w.side}
                             : edge == 2 ? Vec2{w.xmin + f * w.side, w.ymin + w.side}
                                         : Vec2{w.xmin, w.ymin + f * w.side});
        }
        std::vector<TaskResult> res;
        run_tasks(slider, region, options, certifiers, {t}, res, out, done);
        seed_results.push_back(std::move(res[0]));
      }
      if (!start) {
        std::vector<Vec2> found;
        for (const TaskResult& res : seed_results)
          for (const RegionProbe& p : res.probes)
            if (p.sense == s && (p.cls == RegionClass::kCertified || p.cls == RegionClass::kStable))
              found.push_back(p.center);
        if (!found.empty()) {
          const Vec2 m = mean_snapped(found);
          start = found.front();
          for (const Vec2& p : found)
            if (squared_length(p - m) < squared_length(*start - m)) start = p;
        }
      }
    }
    if (!start) continue;
    // Rays at evenly spaced angles and to the window's corners.
    for (int k = 0; k < rays; ++k) {
      const double a = 2 * M_PI * (k + 0.5) / rays;
      if (std::optional<Task> t = ray(s, *start, std::cos(a), std::sin(a), false)) ray_tasks.push_back(std::move(*t));
    }
    for (const auto& [cx, cy] : {std::pair{x0, y0}, std::pair{x1, y0}, std::pair{x1, y1}, std::pair{x0, y1}})
      if (std::optional<Task> t = ray(s, *start, cx - to_double(start->x), cy - to_double(start->y), false))
        ray_tasks.push_back(std::move(*t));
  }
  std::vector<TaskResult> ray_results;
  run_tasks(slider, region, options, certifiers, ray_tasks, ray_results, out, done);

  // Refinement: from every vertex of a sense's hull of found centers (a tested center),
  // gallops outward along the two edges' outward normals and their bisector, and from
  // every edge's middle along its normal; rounds
  // until the hull's area grows by less than 1/1000 (at most options.boundary.rounds).
  auto found_centers = [&](int s) {
    std::vector<Vec2> pts;
    for (auto* results : {&seed_results, &ray_results})
      for (const TaskResult& res : *results)
        for (const RegionProbe& p : res.probes)
          if (p.sense == s && (p.cls == RegionClass::kCertified || p.cls == RegionClass::kStable))
            pts.push_back(p.center);
    return pts;
  };
  std::vector<Vec2> started;  // ray starts of the refinement so far, with their sense in sign
  std::vector<int> started_sense;
  double area_before = -1;
  for (int round = 0; round < options.boundary.rounds; ++round) {
    std::vector<Task> tasks;
    double area_now = 0;
    for (const int s : {1, -1}) {
      const std::vector<Vec2> h = convex_hull(found_centers(s));
      if (h.size() >= 3) area_now += std::abs(to_double(twice_area(h))) / 2;
      const std::size_t n = h.size();
      for (std::size_t i = 0; i < n; ++i) {
        bool seen = false;
        for (std::size_t j = 0; j < started.size() && !seen; ++j) seen = started_sense[j] == s && started[j] == h[i];
        if (seen) continue;
        started.push_back(h[i]);
        started_sense.push_back(s);
        std::vector<std::pair<double, double>> dirs;
        if (n < 3) {
          for (int k = 0; k < 8; ++k) dirs.push_back({std::cos(M_PI * k / 4), std::sin(M_PI * k / 4)});
        } else {
          const Vec2& prev = h[(i + n - 1) % n];
          const Vec2& next = h[(i + 1) % n];
          // Outward normals of the counterclockwise edges prev->h[i] and h[i]->next.
          double ax = to_double(h[i].y - prev.y), ay = -to_double(h[i].x - prev.x);
          double bx = to_double(next.y - h[i].y), by = -to_double(next.x - h[i].x);
          const double la = std::hypot(ax, ay), lb = std::hypot(bx, by);
          ax /= la;
          ay /= la;
          bx /= lb;
          by /= lb;
          dirs = {{ax, ay}, {ax + bx, ay + by}, {bx, by}};
        }
        for (const auto& [dx, dy] : dirs)
          if (std::optional<Task> t = ray(s, h[i], dx, dy, true)) tasks.push_back(std::move(*t));
        // From the middle of the edge h[i]->next along its outward normal: where the
        // region narrows to a tip beyond a short edge, the vertices' rays leave it at
        // once and this one runs along it. The middle itself need not be certified: a
        // gallop only keeps the centers it certifies.
        if (n >= 3) {
          const Vec2& next = h[(i + 1) % n];
          const Vec2 mid = Rational(1, 2) * (h[i] + next);
          if (std::optional<Task> t =
                  ray(s, mid, to_double(next.y - h[i].y), -to_double(next.x - h[i].x), true))
            tasks.push_back(std::move(*t));
        }
      }
    }
    if (area_before >= 0 && area_now <= area_before * 1.001) break;
    area_before = area_now;
    if (tasks.empty()) break;
    std::vector<TaskResult> results;
    run_tasks(slider, region, options, certifiers, tasks, results, out, done);
    for (TaskResult& r : results) ray_results.push_back(std::move(r));
  }
  if (options.map.progress) options.map.progress("certificates", done.load(), done.load());

  for (const auto& c : certifiers) out.boxes += c->boxes_bounded();

  // Every probe, every certified direction, the failures.
  std::vector<std::pair<Vec3, EnvelopeCertificate>> certified;
  for (auto* results : {&seed_results, &ray_results})
    for (TaskResult& res : *results) {
      for (const RegionProbe& p : res.probes) out.probes.push_back(p);
      for (auto& c : res.certified) certified.push_back(std::move(c));
      for (std::size_t i = 0; i < res.failures.size(); ++i) out.failures[i] += res.failures[i];
    }
  for (const RegionProbe& p : out.probes) count_direction(out, p.cls);

  // Per sense, the hull of the certified centers and Stable's section; only the hull's
  // certified vertices can be extreme directions.
  std::vector<std::pair<Vec3, EnvelopeCertificate>> candidates;
  for (const int s : {1, -1}) {
    std::vector<Vec2> pts = sections[s > 0 ? 0 : 1];
    std::vector<Vec2> certified_pts;
    for (const auto& c : certified)
      if (sign(c.first.z) == s) certified_pts.push_back(rotation_center(c.first));
    for (const Vec2& p : certified_pts) pts.push_back(p);
    (s > 0 ? out.ccw_polygon : out.cw_polygon) = convex_hull(pts);
    const std::vector<Vec2> h = convex_hull(certified_pts);
    for (const auto& c : certified)
      if (sign(c.first.z) == s && std::find(h.begin(), h.end(), rotation_center(c.first)) != h.end())
        candidates.push_back(c);
  }
  set_extreme_directions(out, region, std::move(candidates), w, options.max_directions);
  strengthen_for_cof(out, *certifiers.front());
  return out;
}

}  // namespace pushcert
