#include "analysis/design/robustness.h"

#include <optional>
#include <stdexcept>

#include "geometry/polygon.h"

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
    std::vector<StableConstraint> constraints = r.constraints;
    for (const StableConstraint& k : low.constraints)
      if (k.source == StableBand::Source::kFrictionRight || k.source == StableBand::Source::kFrictionLeft)
        constraints.push_back(k);
    set_constraints(&r, std::move(constraints));
  }
  return out;
}

Rational cof_square_limit(const Case& c) {
  const std::vector<Vec2> hull = convex_hull(c.slider.support().vertices);
  if (hull.size() < 3) return Rational(0);
  // Inward normal n of hull edge [a, b]: the square of half-width t around the COF (the
  // origin) stays inside while t (|n.x| + |n.y|) < -n . a.
  std::optional<Rational> limit;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Vec2& a = hull[i];
    const Vec2 n = perp(hull[(i + 1) % hull.size()] - a);
    const Rational w = (sign(n.x) < 0 ? -n.x : n.x) + (sign(n.y) < 0 ? -n.y : n.y);
    const Rational t = -dot(n, a) / w;
    if (!limit || t < *limit) limit = t;
  }
  return *limit;
}

std::vector<ContactStable> robust_stable_cof(const Case& c, const Rational& eps) {
  if (sign(eps) < 0) throw std::invalid_argument("robust_stable_cof: eps must be >= 0");
  if (sign(eps) > 0 && !(eps < cof_square_limit(c)))
    throw std::invalid_argument("robust_stable_cof: the COF square leaves the support region");
  std::vector<ContactStable> out = analyze_stable(c);
  if (sign(eps) == 0) return out;
  const std::vector<Vec2> corners = {{eps, eps}, {-eps, eps}, {-eps, -eps}, {eps, -eps}};
  const std::vector<Vec2>& support = c.slider.support().vertices;
  Vec2 far = support.front();  // a farthest support point from the nominal COF
  for (const Vec2& x : support)
    if (squared_length(x) > squared_length(far)) far = x;
  for (ContactStable& cs : out) {
    if (!cs.region) continue;
    StableRegion& r = *cs.region;
    std::vector<StableConstraint> kept;
    for (const StableConstraint& k : r.constraints)
      if (k.source == StableBand::Source::kFrictionRight || k.source == StableBand::Source::kFrictionLeft)
        kept.push_back(k);  // friction bands do not depend on the COF
    for (const StableBand& band : r.bands) {
      if (band.source != StableBand::Source::kFrictionRight && band.source != StableBand::Source::kFrictionLeft) {
        const Vec2& p = band.normal;  // the end point, nominal slider frame
        const Rational s = band.ccw_on_high_side ? Rational(1) : Rational(-1);
        for (bool bisector : {true, false}) {
          // c(e) = -|p|^2/2 + |e|^2/2 (bisector) or max_S(|x|^2 - 2 x.e) + 2|e|^2 - p.e (tip).
          auto value = [&](const Vec2& e) {
            if (bisector) return -squared_length(p) / Rational(2) + squared_length(e) / Rational(2);
            Rational m = squared_length(support.front()) - Rational(2) * dot(support.front(), e);
            for (const Vec2& x : support) {
              const Rational t = squared_length(x) - Rational(2) * dot(x, e);
              if (t > m) m = t;
            }
            return m + Rational(2) * squared_length(e) - dot(p, e);
          };
          auto minorant = [&](const Vec2& e) {  // affine in e, <= value(e)
            if (bisector) return -squared_length(p) / Rational(2);
            return squared_length(far) - Rational(2) * dot(far, e) - dot(p, e);
          };
          Rational high = value(corners[0]);  // convex: the maximum is at a corner
          for (const Vec2& e : corners)
            if (value(e) > high) high = value(e);
          for (const Vec2& e : corners) {
            const Vec2 d = p - e;
            for (const Rational& w_coefficient : {minorant(e), high})
              kept.push_back({s * Vec3{d.y, -d.x, w_coefficient}, band.source, bisector});
          }
        }
      }
    }
    set_constraints(&r, std::move(kept));
  }
  return out;
}

CofMargin cof_margin(const Case& c, const std::vector<std::size_t>& contacts, DesignProperty property, int bits) {
  auto holds = [&](const Rational& eps) {
    const SetProperties p = set_properties(robust_stable_cof(c, eps), contacts);
    return property == DesignProperty::kControllable ? p.controllable : p.stlc;
  };
  if (!holds(Rational(0))) throw std::invalid_argument("cof_margin: the property does not hold at the nominal COF");
  const Rational limit = cof_square_limit(c);
  // The robust set shrinks as the square grows, so the property is monotone in eps.
  CofMargin m{Rational(0), limit};
  for (int k = 0; k < bits; ++k) {
    const Rational mid = (m.radius + m.upper) / Rational(2);
    (holds(mid) ? m.radius : m.upper) = mid;
  }
  return m;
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
