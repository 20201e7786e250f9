#include "analysis/design/fixture_design.h"

#include <algorithm>

#include "analysis/stable_analysis.h"

namespace pushcert {

namespace {

std::vector<RankedSet> rank(const Case& c, const std::vector<std::vector<std::size_t>>& sets, DesignProperty p, int bits) {
  std::vector<RankedSet> out;
  if (sets.empty()) return out;
  const std::vector<ContactStable> stable = analyze_stable(c);  // once for every set's margins
  for (const auto& s : sets)
    out.push_back({s, friction_margin(c, stable, s, p, bits), cof_margin(c, stable, s, p, bits)});
  std::stable_sort(out.begin(), out.end(), [](const RankedSet& a, const RankedSet& b) {
    if (a.margin.delta != b.margin.delta) return a.margin.delta > b.margin.delta;
    if (a.cof.radius != b.cof.radius) return a.cof.radius > b.cof.radius;
    return a.set.size() < b.set.size();
  });
  return out;
}

}  // namespace

FixtureDesign design_fixtures(const Case& c, std::size_t cap, int bits) {
  FixtureDesign d;
  d.minimal = minimal_sets(c, cap);
  if (sign(c.mu) == 0) d.minimal = MinimalSets{};  // nothing is controllable by Stable's pushes without friction
  d.controllable = rank(c, d.minimal.controllable, DesignProperty::kControllable, bits);
  d.stlc = rank(c, d.minimal.stlc, DesignProperty::kStlc, bits);
  return d;
}

}  // namespace pushcert
