#include "analysis/robustness.h"

#include <stdexcept>

namespace pushcert {

std::vector<ContactStable> robust_stable(const Case& c, const Rational& delta) {
  if (sign(delta) < 0 || delta > c.mu)
    throw std::invalid_argument("robust_stable: the friction uncertainty must lie in [0, mu]");
  std::vector<ContactStable> out = analyze_stable(c);
  if (sign(delta) == 0) return out;
  for (std::size_t i = 0; i < c.contacts.size(); ++i) {
    if (!out[i].region) continue;
    StableRegion& r = *out[i].region;
    const StableRegion low = stable(c.slider, c.contacts[i].line, c.mu - delta);
    for (const StableConstraint& k : low.constraints)
      if (k.source == StableBand::Source::kFrictionRight || k.source == StableBand::Source::kFrictionLeft)
        r.constraints.push_back(k);
    std::vector<Vec3> normals;
    for (const StableConstraint& k : r.constraints) normals.push_back(k.normal);
    r.cone = PolyhedralCone::FromHalfspaces(normals);
    r.irredundant = irredundant_halfspaces(normals);
    r.extremal.clear();
    for (const Vec3& ray : r.cone.rays()) {
      ExtremalDirection d{ray, motion_kind(ray), std::nullopt};
      if (d.kind != MotionKind::kTranslation) d.cor = rotation_center(ray);
      r.extremal.push_back(d);
    }
  }
  return out;
}

FrictionMargin friction_margin(const Case& c, const std::vector<std::size_t>& contacts, DesignProperty property,
                               int bits) {
  if (sign(c.mu) <= 0) throw std::invalid_argument("friction_margin: mu must be positive");
  auto holds = [&](const Rational& delta) {
    const SetProperties p = set_properties(robust_stable(c, delta), contacts);
    return property == DesignProperty::kControllable ? p.controllable : p.stlc;
  };
  if (!holds(Rational(0))) throw std::invalid_argument("friction_margin: the property does not hold at mu");
  // The robust set shrinks as delta grows, so the property is monotone in delta.
  FrictionMargin m{Rational(0), c.mu};
  if (holds(c.mu)) {
    m.delta = c.mu;
    return m;
  }
  for (int k = 0; k < bits; ++k) {
    const Rational mid = (m.delta + m.upper) / Rational(2);
    (holds(mid) ? m.delta : m.upper) = mid;
  }
  return m;
}

}  // namespace pushcert
