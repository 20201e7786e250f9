#pragma once
// The directions of a design over certified regions (docs/adversary.md, "Certified
// directions"): each line contact's certified region at the case's mu, the regions
// certified for mu - delta for the friction margin, and the nominal region's directions
// whose certificates hold for every COF within eps for the COF margin. What `pushcert
// design --directions certified` and `pushcert batch --directions certified` decide and
// rank their sets over.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analysis/adversary/certified_region.h"
#include "analysis/case.h"
#include "analysis/design/fixture_design.h"

namespace pushcert {

class CertifiedDesign {
 public:
  /// Computes the certified region of every line contact of `c` (as pushcert enlarge,
  /// with `options`). `c` must outlive the object. Throws as certified_region does.
  CertifiedDesign(const Case& c, const EnlargeOptions& options);
  CertifiedDesign(const CertifiedDesign&) = delete;
  CertifiedDesign& operator=(const CertifiedDesign&) = delete;

  /// nominal (with_certified_cones), robust and cof_robust, as DesignDirections says.
  const DesignDirections& directions() const { return directions_; }
  /// Stable's results of the case (analyze_stable).
  const std::vector<ContactStable>& paper() const { return paper_; }
  /// The nominal certified regions, indexed as Case::contacts (null for a point
  /// contact or a contact whose composite friction cone is {0}).
  std::vector<const CertifiedRegion*> nominal_regions();
  /// How many regions were computed (the nominal ones and those for mu - delta).
  std::size_t regions_computed() const { return cache_.size(); }

 private:
  // The certified region of contact k for mu - delta; null when its F is {0}.
  const CertifiedRegion* region(std::size_t k, const Rational& delta);
  const Case& c_;
  std::vector<ContactStable> paper_;
  EnlargeOptions options_;
  std::map<std::string, std::optional<CertifiedRegion>> cache_;
  DesignDirections directions_;
};

}  // namespace pushcert
