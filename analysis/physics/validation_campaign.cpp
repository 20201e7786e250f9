#include "analysis/physics/validation_campaign.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <random>
#include <utility>
#include <stdexcept>
#include <thread>
#include <tuple>

#include "analysis/adversary/certified_region.h"
#include "analysis/adversary/probe.h"
#include "analysis/physics/feet.h"
#include "analysis/stable_analysis.h"
#include "geometry/velocity.h"

namespace pushcert {

const char* to_string(CampaignClass k) {
  switch (k) {
    case CampaignClass::kStableRay:
      return "stable_ray";
    case CampaignClass::kStableInterior:
      return "stable_interior";
    case CampaignClass::kRefuted:
      return "refuted";
    case CampaignClass::kCertified:
      return "certified";
    case CampaignClass::kStrip:
      return "strip";
    case CampaignClass::kMarginal:
      return "marginal";
    case CampaignClass::kBelowResolution:
      return "below_resolution";
  }
  return "unknown";
}

namespace {

// One push to simulate, fixed before any simulation runs.
struct Job {
  const Case* c = nullptr;
  std::size_t contact = 0;
  std::vector<PointMass> feet;
  Rational distance;
  CampaignRun run;
  std::string error;  // what simulate_push threw
};

// Whether both contact end points move into the slider (n . u > 0): the pusher
// presses on the whole segment rather than pulling away from part of it.
bool presses(const LineContact& line, const Vec3& v) {
  return sign(dot(line.normal, point_velocity(v, line.a))) > 0 && sign(dot(line.normal, point_velocity(v, line.b))) > 0;
}

}  // namespace

CampaignResult run_validation_campaign(const std::vector<CampaignCase>& cases, const CampaignOptions& o) {
  if (!(o.resolution >= 0)) throw std::invalid_argument("campaign options: resolution must be >= 0");
  if (o.random_feet_sets < 0 || o.feet_per_set < 1 || o.interior_directions < 0 || o.refuted_directions < 0 ||
      o.refutation_grid < 2 || o.certified_directions < 0 || o.strip_directions < 0 || o.threads < 1)
    throw std::invalid_argument("campaign options: counts out of range");
  std::mt19937_64 draws(o.seed);
  std::deque<Job> jobs;  // a deque: a worker's job stays put while more are appended
  CampaignResult result;
  ProbeOptions worst_search;
  worst_search.samples = o.adversary_samples;
  worst_search.global_evaluations = o.adversary_evaluations;
  worst_search.seed = static_cast<unsigned>(o.seed);
  worst_search.refine = o.adversary_refine;
  ProbeOptions lp_only = worst_search;
  lp_only.global_evaluations = 0;
  lp_only.refine = false;

  // The simulations run on worker threads while this thread prepares the next
  // contacts' jobs (the adversary's searches): each job is appended whole under the
  // lock, its inputs fixed before a worker takes it, and its result lands in its own
  // slot, so nothing depends on the thread count or on timing.
  const auto t0 = std::chrono::steady_clock::now();
  std::mutex lock;
  std::condition_variable more;
  bool prepared = false;
  std::size_t next = 0;
  auto work = [&] {
    PushSimulationOptions so = o.simulation;
    so.stop_when_slipped = true;  // only the verdict is kept
    so.max_frames = 2;
    for (;;) {
      Job* j = nullptr;
      {
        std::unique_lock<std::mutex> hold(lock);
        more.wait(hold, [&] { return next < jobs.size() || prepared; });
        if (next == jobs.size()) return;
        j = &jobs[next++];
      }
      try {
        const PushSimulation r = simulate_push(*j->c, j->contact, j->run.direction, j->feet, o.mu_support, j->distance, so);
        j->run.stuck = r.stuck;
        j->run.max_drift = r.max_drift;
        j->run.tolerance = r.tolerance;
        j->run.pushed = std::min(1.0, r.distance / to_double(j->distance));
      } catch (const std::exception& e) {
        j->error = e.what();
      }
    }
  };
  auto refuted_class = [&](double slack) {
    return slack > -o.resolution ? CampaignClass::kBelowResolution : CampaignClass::kRefuted;
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < o.threads; ++t) pool.emplace_back(work);
  try {
    for (const CampaignCase& named : cases) {
      const Case& c = *named.value;
      if (c.slider.circle()) continue;
      const Rational extent = default_push_distance(c.slider);
      const int feet_sets = named.random_feet_sets >= 0 ? named.random_feet_sets : o.random_feet_sets;
      const std::vector<ContactStable> stable = analyze_stable(c);
      for (std::size_t k = 0; k < c.contacts.size(); ++k) {
        if (c.contacts[k].type != ContactSpec::Type::kLine || !stable[k].region) continue;
        const StableRegion& region = *stable[k].region;
        ++result.contacts;
        auto add = [&](CampaignClass kind, const Vec3& v, const std::string& feet_name, std::vector<PointMass> feet,
                       double slack) {
          Job j;
          j.c = &c;
          j.contact = k;
          j.feet = std::move(feet);
          j.distance = extent;
          j.run.case_name = named.name;
          j.run.contact = c.contacts[k].id;
          j.run.kind = kind;
          j.run.direction = v;
          j.run.feet = feet_name;
          j.run.slack = slack;
          j.run.expected_stuck = kind != CampaignClass::kRefuted && kind != CampaignClass::kBelowResolution;
          {
            std::lock_guard<std::mutex> hold(lock);
            jobs.push_back(std::move(j));
          }
          more.notify_one();
        };
        // Stable's directions: its rays and random positive combinations of them.
        std::vector<std::pair<CampaignClass, Vec3>> inside;
        for (const ExtremalDirection& e : region.extremal) inside.push_back({CampaignClass::kStableRay, e.v});
        if (!region.extremal.empty())
          for (int i = 0; i < o.interior_directions; ++i) {
            Vec3 v;
            for (const ExtremalDirection& e : region.extremal) {
              const Rational w = Rational(1) + Rational(static_cast<long>(draws() >> 56)) / Rational(64);
              v = Vec3{v.x + w * e.v.x, v.y + w * e.v.y, v.z + w * e.v.z};
            }
            inside.push_back({CampaignClass::kStableInterior, primitive(v)});
          }
        // Beyond Stable: the certified region's generators (envelope certificates) and
        // the grid directions of Theorem 4's strip, seeded picks of each. A strip center
        // projects into the contact, so one end point moves away from the slider: the
        // pusher recedes there, and only the support's wrench keeps the end on it.
        if (o.certified_directions > 0 || o.strip_directions > 0) {
          // The region as pushcert enlarge computes it (the boundary method): its
          // certified extreme directions, and the tested centers of the strip class.
          EnlargeOptions enlarge;
          enlarge.map.threads = static_cast<int>(o.threads);
          const CertifiedRegion cr = certified_region(c.slider, region, enlarge);
          std::vector<Vec3> certified = envelope_generators(cr), strip;
          for (const RegionProbe& p : cr.probes)
            if (p.cls == RegionClass::kStrip) strip.push_back(rotation_about(p.center, Rational(p.sense)));
          for (auto [list, kind, want] : {std::make_tuple(&certified, CampaignClass::kCertified, o.certified_directions),
                                          std::make_tuple(&strip, CampaignClass::kStrip, o.strip_directions)}) {
            for (std::size_t i = list->size(); i > 1; --i) std::swap((*list)[i - 1], (*list)[draws() % i]);
            for (int i = 0; i < want && i < static_cast<int>(list->size()); ++i) inside.push_back({kind, (*list)[i]});
          }
        }
        for (auto [kind, v] : inside) {
          const ProbeResult worst = probe(c.slider, region.composite, v, worst_search);
          // A translation demands the wrench (v / |v|, 0) times the total weight
          // whatever the distribution: on F's boundary it is marginal for all of them.
          if (sign(v.z) == 0 && (kind == CampaignClass::kStableRay || kind == CampaignClass::kStableInterior)) {
            const Vec3 wrench{v.x, v.y, Rational(0)};
            if (region.composite.cone.contains(wrench) && !region.composite.cone.contains_in_interior(wrench))
              kind = CampaignClass::kMarginal;
          }
          // A refutation of a Stable direction would be a finding against Stable; the
          // simulation then runs it as predicted by the exact witness.
          add(worst.refuted ? refuted_class(worst.slack) : kind, v, "worst", worst.witness, worst.slack);
          for (int s = 0; s < feet_sets; ++s) {
            const std::uint64_t seed = draws();
            std::vector<PointMass> feet;
            try {
              feet = random_feet(c.slider, o.feet_per_set, seed);
            } catch (const std::invalid_argument& e) {
              throw std::invalid_argument("campaign: " + named.name + ": " + e.what());
            }
            add(kind, v, "random seed " + std::to_string(seed), std::move(feet), worst.slack);
          }
        }
        // Refuted directions: rotation centers on a grid about the COF, both senses,
        // pressing on the whole contact, refuted by the LP's exact witness; a seeded
        // shuffle picks which.
        std::vector<Vec3> candidates;
        const int g = o.refutation_grid;
        for (int sense : {1, -1})
          for (int ix = 0; ix < g; ++ix)
            for (int iy = 0; iy < g; ++iy) {
              const Vec2 center{extent * Rational(4 * ix - 2 * (g - 1), 2 * (g - 1)),
                                extent * Rational(4 * iy - 2 * (g - 1), 2 * (g - 1))};
              const Vec3 v = rotation_about(center, Rational(sense));
              if (presses(region.contact, v) && !region.cone.contains(v)) candidates.push_back(v);
            }
        for (std::size_t i = candidates.size(); i > 1; --i) std::swap(candidates[i - 1], candidates[draws() % i]);
        int found = 0;
        for (const Vec3& v : candidates) {
          if (found >= o.refuted_directions) break;
          const ProbeResult r = probe(c.slider, region.composite, v, lp_only);
          if (!r.refuted) continue;
          add(refuted_class(r.slack), v, "witness", r.witness, r.slack);
          ++found;
        }
      }
    }
  } catch (...) {
    {
      std::lock_guard<std::mutex> hold(lock);
      prepared = true;
      next = jobs.size();
    }
    more.notify_all();
    for (std::thread& t : pool) t.join();
    throw;
  }
  {
    std::lock_guard<std::mutex> hold(lock);
    prepared = true;
  }
  result.preparation_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  more.notify_all();
  for (std::thread& t : pool) t.join();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const Job& j : jobs)
    if (!j.error.empty())
      throw std::invalid_argument("campaign: " + j.run.case_name + ", contact " + j.run.contact + ": " + j.error);

  for (Job& j : jobs) {
    const CampaignRun& r = j.run;
    const double ratio = r.max_drift / r.tolerance;
    if (r.kind == CampaignClass::kStrip) {
      ++result.strip_total;
      result.strip_stuck += r.stuck ? 1 : 0;
    } else if (r.kind == CampaignClass::kMarginal) {
      ++result.marginal_total;
      result.marginal_stuck += r.stuck ? 1 : 0;
    } else if (r.kind == CampaignClass::kBelowResolution) {
      ++result.below_resolution_total;
      result.below_resolution_stuck += r.stuck ? 1 : 0;
    } else if (r.expected_stuck) {
      ++result.stuck_total;
      result.stuck_agree += r.stuck ? 1 : 0;
      if (r.stuck) result.largest_stuck_drift = std::max(result.largest_stuck_drift, ratio);
    } else {
      ++result.slip_total;
      result.slip_agree += r.stuck ? 0 : 1;
      if (!r.stuck) result.latest_slip = std::max(result.latest_slip, r.pushed);
    }
    result.runs.push_back(r);
  }
  return result;
}

}  // namespace pushcert
