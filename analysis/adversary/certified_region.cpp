#include "analysis/adversary/certified_region.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>

#include "analysis/adversary/region_boundary.h"
#include "geometry/polyhedral_cone.h"
#include "geometry/velocity.h"

namespace pushcert {

namespace {

using Clock = std::chrono::steady_clock;

// Candidates are certified in runs of this many, each from a restarted certifier, so
// that the outcome does not depend on the number of threads.
constexpr std::size_t kRun = 256;

bool lex_less(const Vec2& a, const Vec2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

// The convex hull of points, counterclockwise, without collinear points (monotone chain).
std::vector<Vec2> hull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), lex_less);
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && sign(cross(h[k - 1] - h[k - 2], p[i] - h[k - 2])) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && sign(cross(h[k - 1] - h[k - 2], p[i - 1] - h[k - 2])) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// The hull of a sense's certified centers (with Stable's too unless envelope_only): in
// a row only its leftmost and rightmost certified cells can be hull vertices.
std::vector<Vec2> certified_hull(int grid, const std::vector<MapCell>& cells, const std::vector<RegionClass>& cls,
                                 bool envelope_only) {
  std::vector<Vec2> pts;
  for (int row = 0; row < grid; ++row) {
    int lo = -1, hi = -1;
    for (int col = 0; col < grid; ++col) {
      const RegionClass c = cls[static_cast<std::size_t>(row * grid + col)];
      if (c == RegionClass::kCertified || (!envelope_only && c == RegionClass::kStable)) {
        if (lo < 0) lo = col;
        hi = col;
      }
    }
    if (lo < 0) continue;
    pts.push_back(rotation_center(cells[static_cast<std::size_t>(row * grid + lo)].v));
    pts.push_back(rotation_center(cells[static_cast<std::size_t>(row * grid + hi)].v));
  }
  return hull(std::move(pts));
}

}  // namespace

CertifiedRegion certified_region(const Slider& slider, const StableRegion& region, const EnlargeOptions& options) {
  if (options.method == RegionMethod::kBoundary) return boundary_region(slider, region, options);
  if (region.composite.cone.empty())
    throw std::invalid_argument("certified_region: the composite friction cone is {0}");
  CertifiedRegion out;
  out.method = RegionMethod::kReferenceMap;
  out.map = conservatism_map(slider, region, options.map);
  const ConservatismMap& map = out.map;
  const int grid = map.grid;

  // The classes the map settles, and the rotations left to the certifier.
  struct Candidate {
    const MapCell* cell;
    RegionClass* cls;
    bool outside_strip;
  };
  std::vector<Candidate> candidates;
  auto first_pass = [&](const std::vector<MapCell>& cells, std::vector<RegionClass>& cls) {
    cls.assign(cells.size(), RegionClass::kUndecided);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const MapCell& c = cells[i];
      if (c.refuted) {
        cls[i] = RegionClass::kRefuted;
      } else if (c.in_stable) {
        cls[i] = RegionClass::kStable;
      } else if (sign(c.v.z) != 0) {
        candidates.push_back({&c, &cls[i], outside_theorem4_strip(slider, region, c.v)});
      }
    }
  };
  first_pass(map.ccw, out.ccw);
  first_pass(map.cw, out.cw);
  first_pass(map.translations, out.translations);

  // The certifiers, one per thread, over fixed runs of candidates.
  // No more workers than runs: a certifier's set-up (the support's boxes, the LP's
  // sample) is not free, and a region with nothing to certify needs none.
  std::vector<std::optional<EnvelopeCertificate>> certs(candidates.size());
  std::vector<EnvelopeFailure> why(candidates.size(), EnvelopeFailure::kNone);
  const std::size_t runs = (candidates.size() + kRun - 1) / kRun;
  const int threads = static_cast<int>(std::min<std::size_t>(runs, static_cast<std::size_t>(std::max(1, options.map.threads))));
  std::atomic<std::size_t> next_run{0}, done{0};
  std::vector<std::string> errors(static_cast<std::size_t>(threads));
  std::vector<double> seconds(static_cast<std::size_t>(threads), 0.0);
  std::vector<std::size_t> boxes(static_cast<std::size_t>(threads), 0);
  std::vector<std::thread> workers;
  for (int t = 0; t < threads; ++t) {
    workers.emplace_back([&, t] {
      const std::size_t me = static_cast<std::size_t>(t);
      const auto start = Clock::now();
      try {
        EnvelopeCertifier certifier(slider, region, options.envelope);
        for (std::size_t r = next_run++; r < runs; r = next_run++) {
          certifier.restart();
          const std::size_t lo = r * kRun, hi = std::min(candidates.size(), lo + kRun);
          for (std::size_t i = lo; i < hi; ++i) {
            certs[i] = certifier.certify(candidates[i].cell->v, &why[i]);
            ++done;
          }
        }
        boxes[me] = certifier.boxes_bounded();
      } catch (const std::exception& e) {
        errors[me] = e.what();
        next_run = runs;
      }
      seconds[me] = std::chrono::duration<double>(Clock::now() - start).count();
    });
  }
  if (options.map.progress) {
    while (done.load() < candidates.size()) {
      bool failed = false;
      for (const std::string& e : errors) failed = failed || !e.empty();
      if (failed) break;
      options.map.progress("certificates", done.load(), candidates.size());
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
  }
  for (std::thread& w : workers) w.join();
  for (const std::string& e : errors)
    if (!e.empty()) throw std::runtime_error("certified_region: " + e);
  if (options.map.progress) options.map.progress("certificates", candidates.size(), candidates.size());
  for (int t = 0; t < threads; ++t) {
    out.seconds_certify += seconds[static_cast<std::size_t>(t)];
    out.boxes += boxes[static_cast<std::size_t>(t)];
  }
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (certs[i]) {
      *candidates[i].cls = candidates[i].outside_strip ? RegionClass::kCertified : RegionClass::kStrip;
    } else {
      ++out.failures[static_cast<std::size_t>(why[i])];
    }
  }

  // Tallies.
  for (const auto* cls : {&out.ccw, &out.cw, &out.translations})
    for (RegionClass c : *cls) count_direction(out, c);

  // Per sense, the hull of the certified centers, Stable's included.
  out.ccw_polygon = certified_hull(grid, map.ccw, out.ccw, false);
  out.cw_polygon = certified_hull(grid, map.cw, out.cw, false);

  // The region's generators: Stable's rays and the hull vertices of the certified
  // (non-Stable) centers of each sense, as directions of their sense, each with its
  // certificate; then the compact choice.
  std::vector<std::pair<Vec3, EnvelopeCertificate>> certified_dirs;
  for (const int s : {1, -1}) {
    const std::vector<Vec2> h = certified_hull(grid, s > 0 ? map.ccw : map.cw, s > 0 ? out.ccw : out.cw, true);
    for (std::size_t i = 0; i < candidates.size(); ++i)
      if (certs[i] && candidates[i].outside_strip && sign(candidates[i].cell->v.z) == s &&
          std::find(h.begin(), h.end(), rotation_center(candidates[i].cell->v)) != h.end())
        certified_dirs.emplace_back(candidates[i].cell->v, *certs[i]);
  }
  set_extreme_directions(out, region, std::move(certified_dirs), MapWindow{map.xmin, map.ymin, map.side},
                         options.max_directions);
  bool envelopes = false;
  for (const RegionDirection& d : out.extreme) envelopes = envelopes || d.envelope.has_value();
  if (envelopes) {
    EnvelopeCertifier certifier(slider, region, options.envelope);
    strengthen_for_cof(out, certifier);
  }
  return out;
}

std::vector<std::optional<CertifiedRegion>> certified_regions(const Slider& slider,
                                                              const std::vector<ContactStable>& stable,
                                                              const std::vector<std::size_t>& contacts,
                                                              const EnlargeOptions& options,
                                                              const RegionProgress& progress) {
  std::vector<std::optional<CertifiedRegion>> out(stable.size());
  for (std::size_t k : contacts) {
    if (k >= stable.size() || out[k] || !stable[k].region || stable[k].region->composite.cone.empty()) continue;
    EnlargeOptions o = options;
    if (progress)
      o.map.progress = [&progress, k](const char* phase, std::size_t done, std::size_t total) {
        progress(k, phase, done, total);
      };
    out[k] = certified_region(slider, *stable[k].region, o);
  }
  return out;
}

std::vector<const CertifiedRegion*> region_pointers(const std::vector<std::optional<CertifiedRegion>>& regions) {
  std::vector<const CertifiedRegion*> out(regions.size(), nullptr);
  for (std::size_t k = 0; k < regions.size(); ++k)
    if (regions[k]) out[k] = &*regions[k];
  return out;
}

std::vector<Vec3> envelope_generators(const CertifiedRegion& r) {
  std::vector<Vec3> g;
  for (const RegionDirection& d : r.extreme)
    if (d.envelope) g.push_back(d.v);
  return g;
}

RegionCoverage coverage(const CertifiedRegion& reference, const PolyhedralCone& cone) {
  if (reference.method != RegionMethod::kReferenceMap)
    throw std::invalid_argument("coverage: the reference is not a map's region");
  RegionCoverage out;
  const std::pair<const std::vector<MapCell>*, const std::vector<RegionClass>*> parts[] = {
      {&reference.map.ccw, &reference.ccw}, {&reference.map.cw, &reference.cw},
      {&reference.map.translations, &reference.translations}};
  for (const auto& [cells, cls] : parts)
    for (std::size_t i = 0; i < cells->size(); ++i) {
      const bool refuted = (*cls)[i] == RegionClass::kRefuted;
      const bool inside = !cone.empty() && cone.contains((*cells)[i].v);
      if (!refuted) {
        ++out.not_refuted;
        out.covered += inside;
      } else {
        out.refuted_inside += inside;
      }
    }
  return out;
}

PolyhedralCone certified_cone(const CertifiedRegion& r) {
  std::vector<Vec3> g;
  for (const RegionDirection& d : r.extreme) g.push_back(d.v);
  return PolyhedralCone::FromGenerators(g);
}

PolyhedralCone found_cone(const CertifiedRegion& r) {
  std::vector<Vec3> g;
  for (const RegionDirection& d : r.found) g.push_back(d.v);
  return PolyhedralCone::FromGenerators(g);
}

std::vector<ContactStable> with_certified_cones(const std::vector<ContactStable>& stable,
                                                const std::vector<const CertifiedRegion*>& regions) {
  std::vector<ContactStable> out = stable;
  for (std::size_t i = 0; i < out.size() && i < regions.size(); ++i) {
    if (!regions[i] || !out[i].region) continue;
    const PolyhedralCone cone = certified_cone(*regions[i]);
    // Nothing certified beyond Stable (an empty region among them): Stable's region as it is.
    if (cone.rays() == out[i].region->cone.rays()) continue;
    std::vector<StableConstraint> constraints;
    for (const Vec3& h : cone.halfspaces())
      constraints.push_back({h, StableBand::Source::kFrictionRight, false});
    set_constraints(&*out[i].region, std::move(constraints));
    if (out[i].region->cone.rays() != cone.rays())
      throw std::logic_error("with_certified_cones: the certified cone changed through its half-spaces");
  }
  return out;
}

}  // namespace pushcert
