#include "reports/design_json.h"

#include "reports/stable_json.h"

namespace pushcert {

namespace {

nlohmann::ordered_json ranked_json(const Case& c, const std::vector<RankedSet>& r) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const RankedSet& x : r) {
    nlohmann::ordered_json ids = nlohmann::ordered_json::array();
    for (std::size_t i : x.set) ids.push_back(c.contacts[i].id);
    out.push_back({{"contacts", ids},
                   {"friction_margin", exact_json(x.margin.delta)},
                   {"friction_margin_fails_by", exact_json(x.margin.upper)},
                   {"cof_margin", x.has_cof ? exact_json(x.cof.radius) : nlohmann::ordered_json(nullptr)},
                   {"cof_margin_fails_by", x.has_cof ? exact_json(x.cof.upper) : nlohmann::ordered_json(nullptr)}});
  }
  return out;
}

}  // namespace

nlohmann::ordered_json design_json(const Case& c, const FixtureDesign& d, int bits) {
  nlohmann::ordered_json doc{{"case", c.name},
                             {"mu", exact_json(c.mu)},
                             {"controllable", ranked_json(c, d.controllable)},
                             {"controllable_size", d.minimal.controllable_size},
                             {"controllable_count", d.minimal.controllable_count},
                             {"stlc", ranked_json(c, d.stlc)},
                             {"stlc_size", d.minimal.stlc_size},
                             {"stlc_count", d.minimal.stlc_count},
                             {"cof_limit", exact_json(cof_square_limit(c))}};
  doc["bits"] = bits;
  return doc;
}

}  // namespace pushcert
