#define BOOST_TEST_MODULE certified_region_campaign
#include <boost/test/unit_test.hpp>

// Soundness first: every certified direction that the certified regions rely on is
// attacked by the whole adversary (the discrete LP over a dense sample, NLopt's global
// search and Ipopt's refinement, analysis/adversary/probe.h). For the reference method
// (the map) on the bundled cases: the extreme directions of each region and every 25th
// certified grid direction. For the boundary method (the default) on the bundled cases
// and on seeded random sliders: every extreme direction found (before the compact
// choice) and every 20th certified center it tested. None may be refuted. A refutation
// here would be a distribution that breaks a proved direction: a bug in the certifier
// (or in the adversary's exact check).

#include <cstddef>
#include <filesystem>
#include <iostream>
#include <string>

#include "analysis/adversary/certified_region.h"
#include "analysis/adversary/probe.h"
#include "analysis/stable_analysis.h"
#include "geometry/random_polygon.h"
#include "geometry/seeded_random.h"
#include "geometry/velocity.h"
#include "reports/case_reader.h"

using namespace pushcert;

namespace {

ProbeOptions attack() {
  ProbeOptions po;
  po.samples = 20000;
  po.global_evaluations = 3000;
  return po;
}

// Attacks the boundary region's found extreme directions and every 20th certified
// probe; returns how many were attacked, with an error for each refuted one.
std::size_t attack_boundary_region(const Slider& slider, const StableRegion& region, const std::string& what) {
  const CertifiedRegion r = certified_region(slider, region, EnlargeOptions{});
  std::vector<Vec3> targets;
  for (const RegionDirection& d : r.found)
    if (d.envelope) targets.push_back(d.v);
  std::size_t seen = 0;
  for (const RegionProbe& p : r.probes)
    if (p.cls == RegionClass::kCertified && seen++ % 20 == 0) targets.push_back(rotation_about(p.center, Rational(p.sense)));
  for (const Vec3& v : targets) {
    const ProbeResult p = probe(slider, region.composite, v, attack());
    if (p.refuted)
      BOOST_ERROR(what + ": certified direction (" + to_string(v.x) + ", " + to_string(v.y) + ", " + to_string(v.z) +
                  ") refuted, slack " + std::to_string(p.slack));
  }
  return targets.size();
}

}  // namespace

BOOST_AUTO_TEST_CASE(NoCertifiedDirectionOfTheBundledCasesIsRefuted) {
  std::size_t contacts = 0, attacked = 0, refuted = 0;
  for (const char* name : {"square", "offset_cof", "triangle", "l_shape", "legs", "short_contact"}) {
    const Case c = read_case_file(std::string(PUSHCERT_CASES_DIR) + "/" + name + ".json");
    const std::vector<ContactStable> stable = analyze_stable(c);
    for (std::size_t k = 0; k < c.contacts.size(); ++k) {
      if (!stable[k].region || stable[k].region->composite.cone.empty()) continue;
      const StableRegion& region = *stable[k].region;
      EnlargeOptions o;
      o.method = RegionMethod::kReferenceMap;
      o.map.grid = 40;
      o.map.samples = 2000;
      o.map.translations = 36;
      const CertifiedRegion r = certified_region(c.slider, region, o);
      ++contacts;
      std::vector<Vec3> targets;
      for (const RegionDirection& d : r.extreme)
        if (d.envelope) targets.push_back(d.v);
      std::size_t seen = 0;
      for (const auto& [cells, cls] : {std::pair{&r.map.ccw, &r.ccw}, std::pair{&r.map.cw, &r.cw}})
        for (std::size_t i = 0; i < cells->size(); ++i)
          if ((*cls)[i] == RegionClass::kCertified && seen++ % 25 == 0) targets.push_back((*cells)[i].v);
      for (const Vec3& v : targets) {
        const ProbeResult p = probe(c.slider, region.composite, v, attack());
        ++attacked;
        if (p.refuted) {
          ++refuted;
          BOOST_ERROR(std::string(name) + " contact " + c.contacts[k].id + ": certified direction (" +
                      to_string(v.x) + ", " + to_string(v.y) + ", " + to_string(v.z) + ") refuted, slack " +
                      std::to_string(p.slack));
        }
      }
    }
  }
  std::cout << contacts << " contacts, " << attacked << " certified directions attacked, " << refuted
            << " refuted\n";
  BOOST_TEST(contacts >= 8u);
  BOOST_TEST(attacked >= 100u);
}

BOOST_AUTO_TEST_CASE(NoDirectionOfTheBoundaryMethodIsRefuted) {
  std::size_t contacts = 0, attacked = 0;
  for (const char* name : {"square", "offset_cof", "triangle", "l_shape", "legs", "short_contact"}) {
    const Case c = read_case_file(std::string(PUSHCERT_CASES_DIR) + "/" + name + ".json");
    const std::vector<ContactStable> stable = analyze_stable(c);
    for (std::size_t k = 0; k < c.contacts.size(); ++k) {
      if (!stable[k].region || stable[k].region->composite.cone.empty()) continue;
      ++contacts;
      attacked += attack_boundary_region(c.slider, *stable[k].region, std::string(name) + " contact " + c.contacts[k].id);
    }
  }
  // Seeded random sliders: strictly convex integer polygons, the COF at the centroid,
  // one hull edge each.
  SeededRandom rng(1996);
  for (int k = 0; k < 6; ++k) {
    const std::vector<Vec2> v = random_convex_polygon(rng, static_cast<int>(rng.between(3, 7)), 60);
    const Slider slider(v, std::nullopt, std::nullopt);
    const std::size_t e = static_cast<std::size_t>(rng.below(v.size()));
    const Vec2 a = slider.to_slider_frame(v[e]), b = slider.to_slider_frame(v[(e + 1) % v.size()]);
    const StableRegion region =
        stable(slider, make_line_contact(a, b, {-(b.y - a.y), b.x - a.x}),
               Rational(static_cast<long>(rng.between(1, 6))) / Rational(4));
    if (region.composite.cone.empty()) continue;
    ++contacts;
    attacked += attack_boundary_region(slider, region, "random slider " + std::to_string(k));
  }
  std::cout << contacts << " contacts, " << attacked << " directions of the boundary method attacked\n";
  BOOST_TEST(contacts >= 12u);
  BOOST_TEST(attacked >= 120u);
}
