#define BOOST_TEST_MODULE conservatism_map
#include <boost/test/unit_test.hpp>

// The conservatism map (analysis/adversary/conservatism_map.h), on the offset-COF rectangle of
// cases/offset_cof.json (the benchmark's shape): its tallies add up, hand-derived
// translations, the same classes for one thread and two, slacks that do not depend on
// the warm starts, no refuted Stable direction on the bundled shapes, and a negative
// control: a region deliberately too large (Stable for twice the friction coefficient,
// checked against the true composite friction cone) has refuted "Stable" directions,
// each with a witness the exact check accepts.

#include <algorithm>
#include <atomic>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <cmath>
#include <iostream>
#include <string>
#include <thread>
#include <tuple>

#include "analysis/adversary/conservatism_map.h"
#include "analysis/adversary/probe.h"
#include "analysis/adversary/support_distribution.h"
#include "geometry/stable.h"
#include "geometry/velocity.h"
#include "tests/support/adversary_shapes.h"

using namespace pushcert;
using pushcert::test::OffsetRectangle;
using pushcert::test::q;

namespace {

// 1500 samples: the LP over the whole sample; 4000: column generation over a working
// set with box bounds (DiscreteAdversary, above 3000 samples).
MapOptions small(int threads, std::size_t samples = 1500) {
  MapOptions o;
  o.grid = 14;
  o.samples = samples;
  o.translations = 4;
  o.threads = threads;
  return o;
}

}  // namespace

BOOST_AUTO_TEST_CASE(TalliesAddUpAndTranslationsAreAsDerivedByHand) {
  const OffsetRectangle r;
  const StableRegion region = stable(r.slider, r.contact, q(1));
  const ConservatismMap map = conservatism_map(r.slider, region, small(2));
  BOOST_TEST(map.directions == 2u * 14 * 14 + 4);
  BOOST_TEST(map.ccw.size() == 196u);
  BOOST_TEST(map.cw.size() == 196u);
  BOOST_TEST(map.refuted + map.guaranteed == map.directions);
  BOOST_TEST(map.guaranteed_in_stable <= map.stable);
  BOOST_TEST(map.stable_refuted.empty());
  BOOST_TEST(map.guaranteed_in_stable == map.stable);  // nothing of Stable refuted
  BOOST_TEST(map.stable > 0u);
  BOOST_TEST(map.refuted > 0u);
  BOOST_TEST(map.share_found_by_stable() > 0);
  BOOST_TEST(map.share_found_by_stable() <= 1);
  // The fan of four translations: (1, 0), (0, 1), (-1, 0), (0, -1). Up (0, 1) lies
  // between Stable's translations (1, 1) and (-1, 1) (cases/offset_cof.json); sideways
  // is outside the friction cone (mu = 1), so every distribution's force is outside F;
  // down pulls.
  BOOST_REQUIRE(map.translations.size() == 4u);
  BOOST_TEST((map.translations[1].v == Vec3{q(0), q(1), q(0)}));
  BOOST_TEST(map.translations[1].in_stable);
  BOOST_TEST(!map.translations[1].refuted);
  BOOST_TEST(map.translations[0].refuted);
  BOOST_TEST(map.translations[2].refuted);
  BOOST_TEST(map.translations[3].refuted);
  BOOST_TEST(!map.translations[0].in_stable);
  // Every cell in Stable is exactly a member of Stable's cone, and no other cell is.
  for (const std::vector<MapCell>* half : {&map.ccw, &map.cw})
    for (const MapCell& c : *half) BOOST_TEST(c.in_stable == region.cone.contains(c.v));
}

BOOST_AUTO_TEST_CASE(OneThreadAndThreeGiveTheSameMap) {
  const OffsetRectangle r;
  const StableRegion region = stable(r.slider, r.contact, q(1));
  // 40 x 40 centers: 3204 directions, several runs of the LPs.
  MapOptions o1 = small(1, 4000), o3 = small(3, 4000);
  o1.grid = o3.grid = 40;
  const ConservatismMap one = conservatism_map(r.slider, region, o1);
  const ConservatismMap three = conservatism_map(r.slider, region, o3);
  BOOST_TEST(one.refuted == three.refuted);
  BOOST_TEST(one.stable == three.stable);
  for (std::size_t k = 0; k < one.ccw.size(); ++k) {
    BOOST_TEST(one.ccw[k].refuted == three.ccw[k].refuted);
    BOOST_TEST(one.cw[k].refuted == three.cw[k].refuted);
    // The LPs run in fixed runs of directions, each from a restarted adversary: the
    // same numbers, to the bit, whatever the number of threads.
    BOOST_TEST(one.ccw[k].slack == three.ccw[k].slack);
    BOOST_TEST(one.cw[k].slack == three.cw[k].slack);
  }
  BOOST_TEST(one.stable_refuted.empty());
}

BOOST_AUTO_TEST_CASE(SlacksEqualAColdSolveOfEachCell) {
  // The map solves its cells in a serpentine order, each warm-started from the last; a
  // fresh adversary per cell (cold start) gives the same LP values, and the refuted
  // cells are exactly those whose cold-start LP vertex verifies. Both LP paths.
  const OffsetRectangle r;
  const StableRegion region = stable(r.slider, r.contact, q(1));
  const SlackFacets facets = slack_facets(region.composite);
  int compared = 0;
  for (const std::size_t samples : {std::size_t{1500}, std::size_t{4000}}) {
    const ConservatismMap map = conservatism_map(r.slider, region, small(2, samples));
    const SupportSample sample = sample_support(r.slider.support(), samples);
    for (const std::vector<MapCell>* half : {&map.ccw, &map.cw})
      for (std::size_t k = 0; k < half->size(); k += 7) {
        const MapCell& c = (*half)[k];
        DiscreteAdversary fresh(sample, facets);
        const DiscreteAdversary::Result d = fresh.solve(to_double(c.v.x), to_double(c.v.y), to_double(c.v.z));
        BOOST_TEST(std::abs(d.slack - c.slack) < 1e-9, "cell " << k << ": " << d.slack << " vs " << c.slack);
        if (d.slack < -1e-6) {
          const ProbeResult p = verify_discrete(fresh, r.slider.support(), c.v, d);
          BOOST_TEST(p.refuted == c.refuted);
        }
        if (d.slack > 1e-6) BOOST_TEST(!c.refuted);
        ++compared;
      }
  }
  BOOST_TEST(compared >= 100);
}

BOOST_AUTO_TEST_CASE(ARegionTooLargeHasRefutedDirectionsWithExactWitnesses) {
  // Negative control: Stable's cone for mu = 2 checked against the composite friction
  // cone of mu = 1. Its extra directions (pushes that need more friction than there is)
  // are refuted, each with a witness that the exact check accepts; the true Stable
  // directions among them are never refuted.
  const OffsetRectangle r;
  const StableRegion truth = stable(r.slider, r.contact, q(1));
  StableRegion enlarged = stable(r.slider, r.contact, q(2));
  enlarged.composite = truth.composite;
  MapOptions o = small(2);
  o.translations = 36;
  const ConservatismMap map = conservatism_map(r.slider, enlarged, o);
  BOOST_TEST(map.stable_refuted.size() > 0u);
  const SlackFacets facets = slack_facets(truth.composite);
  for (const StableRefutation& f : map.stable_refuted) {
    BOOST_TEST(enlarged.cone.contains(f.v));
    BOOST_TEST(!truth.cone.contains(f.v));
    BOOST_TEST(f.result.refuted);
    BOOST_TEST(f.result.slack < 0);
    const WitnessCheck chk = check_witness(r.slider.support(), facets, f.v, f.result.witness);
    BOOST_TEST((chk.status == WitnessStatus::kRefutes), to_string(chk.status) << ": " << chk.detail);
  }
  // The map of the true region refutes none of its directions.
  const ConservatismMap honest = conservatism_map(r.slider, truth, o);
  BOOST_TEST(honest.stable_refuted.empty());
  BOOST_TEST(map.stable > honest.stable);
  std::cout << "region for mu = 2 against F of mu = 1: " << map.stable_refuted.size() << " of its " << map.stable
            << " directions refuted with exact witnesses (true Stable: " << honest.stable << " directions, "
            << honest.stable_refuted.size() << " refuted)\n";
}

BOOST_AUTO_TEST_CASE(ProgressIsReportedOnTheCallingThreadAndEndsAtTheTotal) {
  const OffsetRectangle r;
  const StableRegion region = stable(r.slider, r.contact, q(1));
  MapOptions o = small(2, 4000);
  o.grid = 40;
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<std::tuple<std::string, std::size_t, std::size_t>> calls;
  bool other_thread = false;
  o.progress = [&](const char* phase, std::size_t done, std::size_t total) {
    other_thread |= std::this_thread::get_id() != caller;
    calls.emplace_back(phase, done, total);
  };
  const ConservatismMap map = conservatism_map(r.slider, region, o);
  BOOST_TEST(!other_thread);
  BOOST_REQUIRE(calls.size() >= 1u);
  // One phase; its counts never decrease and its last report is total / total.
  std::size_t last = 0;
  for (const auto& [p, done, total] : calls) {
    BOOST_TEST(p == "directions");
    BOOST_TEST(total == map.directions);
    BOOST_TEST(done <= total);
    BOOST_TEST(done >= last);
    last = done;
  }
  BOOST_TEST(std::get<1>(calls.back()) == map.directions);
  BOOST_TEST(map.seconds_lp > 0);
  BOOST_TEST(map.seconds_exact > 0);
}

namespace {

// What a checkpoint keeps of a run: each cell's slack and classes.
struct SavedCell {
  double slack;
  bool in_stable, refuted;
};

bool same_cells(const ConservatismMap& a, const ConservatismMap& b) {
  bool same = a.ccw.size() == b.ccw.size() && a.translations.size() == b.translations.size();
  for (std::size_t k = 0; same && k < a.ccw.size(); ++k)
    same = a.ccw[k].slack == b.ccw[k].slack && a.ccw[k].refuted == b.ccw[k].refuted &&
           a.ccw[k].in_stable == b.ccw[k].in_stable && a.cw[k].slack == b.cw[k].slack &&
           a.cw[k].refuted == b.cw[k].refuted && a.cw[k].in_stable == b.cw[k].in_stable;
  for (std::size_t k = 0; same && k < a.translations.size(); ++k)
    same = a.translations[k].slack == b.translations[k].slack && a.translations[k].refuted == b.translations[k].refuted;
  return same && a.directions == b.directions && a.stable == b.stable && a.refuted == b.refuted &&
         a.guaranteed == b.guaranteed && a.guaranteed_in_stable == b.guaranteed_in_stable &&
         a.guaranteed_missed_outside_strip == b.guaranteed_missed_outside_strip;
}

}  // namespace

// Runs saved by one map and restored by the next give the same map as one computed
// whole, whichever runs were saved; a run restored is not computed (its cells are the
// restored ones, even if they are wrong, which shows that restore is what is used).
BOOST_AUTO_TEST_CASE(SavedRunsRestoreToTheSameMap) {
  const OffsetRectangle r;
  const StableRegion region = stable(r.slider, r.contact, q(1));
  MapOptions o = small(2, 1500);
  o.grid = 40;  // 3204 directions: 7 runs of 512
  const ConservatismMap whole = conservatism_map(r.slider, region, o);
  BOOST_TEST(whole.runs == 7u);
  BOOST_TEST(whole.runs_restored == 0u);

  std::mutex mutex;
  std::map<std::size_t, std::vector<SavedCell>> saved;
  MapOptions saving = o;
  saving.save = [&](std::size_t run, const std::vector<const MapCell*>& cells) {
    std::vector<SavedCell> keep;
    for (const MapCell* c : cells) keep.push_back({c->slack, c->in_stable, c->refuted});
    const std::lock_guard<std::mutex> lock(mutex);
    saved[run] = keep;
  };
  BOOST_TEST(same_cells(conservatism_map(r.slider, region, saving), whole));
  BOOST_TEST(saved.size() == 7u);  // no run refutes a Stable direction here
  BOOST_TEST(saved.at(6).size() == 3204u - 6 * kMapRun);

  // Restore runs 1, 4 and 6 only; the others are computed again.
  for (const int threads : {1, 2, 3}) {
    MapOptions resuming = o;
    resuming.threads = threads;
    std::set<std::size_t> asked;
    resuming.restore = [&](std::size_t run, const std::vector<MapCell*>& cells) {
      const std::lock_guard<std::mutex> lock(mutex);
      asked.insert(run);
      if (run != 1 && run != 4 && run != 6) return false;
      const std::vector<SavedCell>& keep = saved.at(run);
      BOOST_TEST(keep.size() == cells.size());
      for (std::size_t k = 0; k < cells.size(); ++k) {
        cells[k]->slack = keep[k].slack;
        cells[k]->in_stable = keep[k].in_stable;
        cells[k]->refuted = keep[k].refuted;
      }
      return true;
    };
    const ConservatismMap resumed = conservatism_map(r.slider, region, resuming);
    BOOST_TEST(same_cells(resumed, whole), threads << " threads");
    BOOST_TEST(resumed.runs_restored == 3u);
    BOOST_TEST(asked.size() == 7u);
  }

  // Negative control: a restored run with every cell marked refuted shows in the map.
  MapOptions lying = o;
  lying.restore = [&](std::size_t run, const std::vector<MapCell*>& cells) {
    if (run != 0) return false;
    for (MapCell* c : cells) c->refuted = true;
    return true;
  };
  const ConservatismMap lied = conservatism_map(r.slider, region, lying);
  BOOST_TEST(!same_cells(lied, whole));
  BOOST_TEST(lied.refuted >= kMapRun);
}

// A save that throws (a full disk, say) stops the map with its message.
BOOST_AUTO_TEST_CASE(AFailingSaveStopsTheMap) {
  const OffsetRectangle r;
  const StableRegion region = stable(r.slider, r.contact, q(1));
  MapOptions o = small(2, 1500);
  o.grid = 40;
  std::atomic<int> calls{0};
  o.save = [&](std::size_t, const std::vector<const MapCell*>&) {
    ++calls;
    throw std::runtime_error("no space left on the checkpoint's device");
  };
  try {
    conservatism_map(r.slider, region, o);
    BOOST_FAIL("no exception");
  } catch (const std::runtime_error& e) {
    BOOST_TEST(std::string(e.what()).find("no space left on the checkpoint's device") != std::string::npos, e.what());
  }
  BOOST_TEST(calls.load() >= 1);
  BOOST_TEST(calls.load() <= 2);  // each worker stops at its first failure, and takes no other run
}

BOOST_AUTO_TEST_CASE(BadOptionsThrow) {
  const OffsetRectangle r;
  const StableRegion region = stable(r.slider, r.contact, q(1));
  MapOptions o = small(1);
  o.grid = 0;
  BOOST_CHECK_THROW(conservatism_map(r.slider, region, o), std::invalid_argument);
  o = small(1);
  o.side = q(-1);
  BOOST_CHECK_THROW(conservatism_map(r.slider, region, o), std::invalid_argument);
}
