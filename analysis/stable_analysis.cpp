#include "analysis/stable_analysis.h"

namespace pushcert {

std::vector<ContactStable> analyze_stable(const Case& c) {
  std::vector<ContactStable> out;
  out.reserve(c.contacts.size());
  for (const ContactSpec& spec : c.contacts) {
    ContactStable result;
    if (spec.type == ContactSpec::Type::kLine) {
      result.region = stable(c.slider, spec.line, c.mu);
      result.composite = result.region->composite;
    } else {
      result.composite = composite_friction_cone(spec.point, c.mu);
    }
    out.push_back(std::move(result));
  }
  return out;
}

}  // namespace pushcert
