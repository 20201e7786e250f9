#include "analysis/design/fixture_design.h"

#include <algorithm>
#include <functional>

#include "analysis/controllability/controllability.h"
#include "analysis/stable_analysis.h"

namespace pushcert {

namespace {

// Friction margin (larger first), then COF margin (larger first, where both have one),
// then size; a stable sort, so ties keep the order given.
void sort_ranked(std::vector<RankedSet>* sets) {
  std::stable_sort(sets->begin(), sets->end(), [](const RankedSet& a, const RankedSet& b) {
    if (a.margin.delta != b.margin.delta) return a.margin.delta > b.margin.delta;
    if (a.has_cof && b.has_cof && a.cof.radius != b.cof.radius) return a.cof.radius > b.cof.radius;
    return a.set.size() < b.set.size();
  });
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

std::vector<RankedSet> rank_sets(const Case& c, const std::vector<ContactStable>& stable,
                                 const std::vector<std::vector<std::size_t>>& sets, DesignProperty p, int bits) {
  std::vector<RankedSet> out;
  for (const auto& s : sets)
    out.push_back({s, friction_margin(c, stable, s, p, bits), cof_margin(c, stable, s, p, bits)});
  sort_ranked(&out);
  return out;
}

std::vector<RankedSet> rank_sets(const Case& c, const DesignDirections& directions,
                                 const std::vector<std::vector<std::size_t>>& sets, DesignProperty p, int bits) {
  std::vector<RankedSet> out;
  for (const auto& s : sets) {
    RankedSet r{s, friction_margin_over(c, directions, s, p, bits), CofMargin{}, false};
    if (directions.cof_robust) {
      r.cof = cof_margin_over(c, directions, s, p, bits);
      r.has_cof = true;
    }
    out.push_back(r);
  }
  sort_ranked(&out);
  return out;
}

FixtureDesign design_fixtures(const Case& c, std::size_t cap, int bits, const DesignDirections& directions) {
  FixtureDesign d;
  d.minimal = minimal_sets(c, directions.nominal, cap);
  if (sign(c.mu) == 0) d.minimal = MinimalSets{};
  d.controllable = rank_sets(c, directions, d.minimal.controllable, DesignProperty::kControllable, bits);
  d.stlc = rank_sets(c, directions, d.minimal.stlc, DesignProperty::kStlc, bits);
  return d;
}

FixtureDesign design_fixtures(const Case& c, std::size_t cap, int bits) {
  FixtureDesign d;
  d.minimal = minimal_sets(c, cap);
  if (sign(c.mu) == 0) d.minimal = MinimalSets{};  // nothing is controllable by Stable's pushes without friction
  if (d.minimal.controllable.empty() && d.minimal.stlc.empty()) return d;
  const std::vector<ContactStable> stable = analyze_stable(c);  // once for every set's margins
  d.controllable = rank_sets(c, stable, d.minimal.controllable, DesignProperty::kControllable, bits);
  d.stlc = rank_sets(c, stable, d.minimal.stlc, DesignProperty::kStlc, bits);
  return d;
}

}  // namespace pushcert
