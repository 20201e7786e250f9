#include "analysis/design/certified_design.h"

#include "analysis/adversary/envelope.h"
#include "analysis/controllability/verdict_pipeline.h"
#include "analysis/design/robustness.h"
#include "analysis/stable_analysis.h"

namespace pushcert {

CertifiedDesign::CertifiedDesign(const Case& c, const EnlargeOptions& options)
    : c_(c), paper_(analyze_stable(c)), options_(options) {
  directions_.nominal = with_certified_cones(paper_, nominal_regions());
  // The friction margin: Stable's directions robust for [mu - delta, mu], and the
  // directions certified at mu - delta (each facet of F(mu - delta) holds for every mu'
  // above it, so a certificate at mu - delta holds on the whole interval).
  directions_.robust = [this](const std::vector<std::size_t>& set, const Rational& delta) {
    std::vector<std::vector<Vec3>> out;
    for (std::size_t k : set) {
      const std::vector<std::size_t> only{k};
      const std::vector<ContactStable> robust = robust_stable(c_, delta, &only);
      std::vector<Vec3> g = robust[k].region->cone.rays();
      if (const CertifiedRegion* r = region(k, delta))
        for (const Vec3& v : envelope_generators(*r)) g.push_back(v);
      out.push_back(std::move(g));
    }
    return out;
  };
  directions_.robust_subset = [this](const std::vector<std::size_t>& set, const Rational& delta) {
    std::vector<std::vector<Vec3>> out;
    for (std::size_t k : set) {
      const std::vector<std::size_t> only{k};
      out.push_back(robust_stable(c_, delta, &only)[k].region->cone.rays());
    }
    return out;
  };
  // The COF margin: Stable's directions for every COF in the square of half-width eps,
  // and the nominal region's certified directions whose certificates hold for every
  // COF within eps (cof_radius_holds).
  directions_.cof_robust = [this](const std::vector<std::size_t>& set, const Rational& eps) {
    std::vector<std::vector<Vec3>> out;
    for (std::size_t k : set) {
      const std::vector<std::size_t> only{k};
      std::vector<Vec3> g;
      if (sign(eps) == 0) {
        g = paper_[k].region->cone.rays();
      } else {
        const std::vector<ContactStable> robust = robust_stable_cof(c_, eps, &only);
        g = robust[k].region->cone.rays();
      }
      if (const CertifiedRegion* r = region(k, Rational(0)))
        for (const RegionDirection& d : r->extreme)
          if (d.envelope && cof_radius_holds(*d.envelope, eps)) g.push_back(d.v);
      out.push_back(std::move(g));
    }
    return out;
  };
}

std::vector<const CertifiedRegion*> CertifiedDesign::nominal_regions() {
  std::vector<const CertifiedRegion*> regions(c_.contacts.size(), nullptr);
  for (std::size_t k : line_contact_indices(c_)) regions[k] = region(k, Rational(0));
  return regions;
}

const CertifiedRegion* CertifiedDesign::region(std::size_t k, const Rational& delta) {
  const std::string key = std::to_string(k) + ":" + to_string(delta);
  auto it = cache_.find(key);
  if (it != cache_.end()) return it->second ? &*it->second : nullptr;
  const StableRegion low = stable(c_.slider, paper_[k].region->contact, c_.mu - delta);
  std::optional<CertifiedRegion> r;
  if (!low.composite.cone.empty()) r = certified_region(c_.slider, low, options_);
  auto& slot = cache_[key];
  slot = std::move(r);
  return slot ? &*slot : nullptr;
}

}  // namespace pushcert
