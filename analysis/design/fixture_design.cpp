#include "analysis/design/fixture_design.h"

#include <algorithm>
#include <functional>

#include "analysis/controllability/controllability.h"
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

// Whether the property holds with the given generators of each contact of the set.
bool holds_with(const std::vector<std::vector<Vec3>>& per_contact, DesignProperty p) {
  std::vector<Vec3> g;
  for (const std::vector<Vec3>& per : per_contact) g.insert(g.end(), per.begin(), per.end());
  const SetProperties s = direction_properties(std::move(g));
  return p == DesignProperty::kStlc ? s.stlc : s.controllable;
}

// Bisection on [lo, hi] for the largest value where a monotone property holds (it holds
// at lo): `bits` halvings, each one computation of the directions.
void bisect(Rational& lo, Rational& hi, int bits, const std::function<bool(const Rational&)>& holds) {
  for (int k = 0; k < bits; ++k) {
    const Rational mid = (lo + hi) / Rational(2);
    (holds(mid) ? lo : hi) = mid;
  }
}

}  // namespace

// The friction margin over given generators: the largest delta = mu k / 2^bits found by
// bisection for which the property holds with robust(set, delta). The answer is one
// where the property was seen to hold (0 when only the nominal directions were tried).
FrictionMargin friction_margin_over(const Case& c, const DesignDirections& dirs, const std::vector<std::size_t>& set,
                           DesignProperty p, int bits) {
  auto holds = [&](const Rational& delta) {
    if (dirs.robust_subset && holds_with(dirs.robust_subset(set, delta), p)) return true;  // a subcone suffices
    return holds_with(dirs.robust(set, delta), p);
  };
  FrictionMargin m{Rational(0), c.mu};
  if (holds(c.mu)) {
    m.delta = c.mu;
    return m;
  }
  bisect(m.delta, m.upper, bits, holds);
  return m;
}

// The COF margin over given generators: the largest eps = limit k / 2^bits found by
// bisection on [0, cof_square_limit] for which the property holds with
// cof_robust(set, eps); the generators shrink as eps grows, so the property is monotone.
CofMargin cof_margin_over(const Case& c, const DesignDirections& dirs, const std::vector<std::size_t>& set,
                          DesignProperty p, int bits) {
  auto holds = [&](const Rational& eps) { return holds_with(dirs.cof_robust(set, eps), p); };
  CofMargin m{Rational(0), cof_square_limit(c)};
  if (!holds(Rational(0))) return m;  // the nominal directions alone: margin 0
  bisect(m.radius, m.upper, bits, holds);  // the limit itself is never tried: its square reaches the hull
  return m;
}

FixtureDesign design_fixtures(const Case& c, std::size_t cap, int bits, const DesignDirections& directions) {
  FixtureDesign d;
  d.minimal = minimal_sets(c, directions.nominal, cap);
  if (sign(c.mu) == 0) d.minimal = MinimalSets{};
  auto rank_over = [&](const std::vector<std::vector<std::size_t>>& sets, DesignProperty p) {
    std::vector<RankedSet> out;
    for (const auto& s : sets) {
      RankedSet r{s, friction_margin_over(c, directions, s, p, bits), CofMargin{}, false};
      if (directions.cof_robust) {
        r.cof = cof_margin_over(c, directions, s, p, bits);
        r.has_cof = true;
      }
      out.push_back(r);
    }
    std::stable_sort(out.begin(), out.end(), [](const RankedSet& a, const RankedSet& b) {
      if (a.margin.delta != b.margin.delta) return a.margin.delta > b.margin.delta;
      if (a.has_cof && b.has_cof && a.cof.radius != b.cof.radius) return a.cof.radius > b.cof.radius;
      return a.set.size() < b.set.size();
    });
    return out;
  };
  d.controllable = rank_over(d.minimal.controllable, DesignProperty::kControllable);
  d.stlc = rank_over(d.minimal.stlc, DesignProperty::kStlc);
  return d;
}

FixtureDesign design_fixtures(const Case& c, std::size_t cap, int bits) {
  FixtureDesign d;
  d.minimal = minimal_sets(c, cap);
  if (sign(c.mu) == 0) d.minimal = MinimalSets{};  // nothing is controllable by Stable's pushes without friction
  d.controllable = rank(c, d.minimal.controllable, DesignProperty::kControllable, bits);
  d.stlc = rank(c, d.minimal.stlc, DesignProperty::kStlc, bits);
  return d;
}

}  // namespace pushcert
