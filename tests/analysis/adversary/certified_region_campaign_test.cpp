#define BOOST_TEST_MODULE certified_region_campaign
#include <boost/test/unit_test.hpp>

// Soundness first: every certified direction that the certified regions of the bundled
// cases rely on is attacked by the whole adversary (the discrete LP over a dense sample,
// NLopt's global search and Ipopt's refinement, analysis/adversary/probe.h): the extreme
// directions of each region and every 25th certified grid direction. None may be
// refuted. A refutation here would be a distribution that breaks a proved direction:
// a bug in the certifier (or in the adversary's exact check).

#include <cstddef>
#include <filesystem>
#include <iostream>
#include <string>

#include "analysis/adversary/certified_region.h"
#include "analysis/adversary/probe.h"
#include "analysis/stable_analysis.h"
#include "reports/case_reader.h"

using namespace pushcert;

BOOST_AUTO_TEST_CASE(NoCertifiedDirectionOfTheBundledCasesIsRefuted) {
  std::size_t contacts = 0, attacked = 0, refuted = 0;
  for (const char* name : {"square", "offset_cof", "triangle", "l_shape", "legs", "short_contact"}) {
    const Case c = read_case_file(std::string(PUSHCERT_CASES_DIR) + "/" + name + ".json");
    const std::vector<ContactStable> stable = analyze_stable(c);
    for (std::size_t k = 0; k < c.contacts.size(); ++k) {
      if (!stable[k].region || stable[k].region->composite.cone.empty()) continue;
      const StableRegion& region = *stable[k].region;
      EnlargeOptions o;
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
      ProbeOptions po;
      po.samples = 20000;
      po.global_evaluations = 3000;
      for (const Vec3& v : targets) {
        const ProbeResult p = probe(c.slider, region.composite, v, po);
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
