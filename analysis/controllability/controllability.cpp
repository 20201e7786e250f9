#include "analysis/controllability/controllability.h"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "geometry/polyhedral_cone.h"

namespace pushcert {

namespace {

const Vec3 kSpin{Rational(0), Rational(0), Rational(1)};  // the direction (0,0,1)

// The contact's Stable half-space normals in primitive form (the form certificates use).
std::vector<Vec3> primitive_constraints(const StableRegion& r) {
  std::vector<Vec3> a;
  for (const StableConstraint& c : r.constraints) a.push_back(primitive(c.normal));
  return a;
}

class SetAnalysis {
 public:
  SetAnalysis(const std::vector<ContactStable>& stable, const std::vector<std::size_t>& contacts)
      : stable_(stable), contacts_(contacts) {
    for (std::size_t i : contacts) {
      for (const Vec3& r : stable[i].region->cone.rays()) directions_.push_back({i, r});
    }
    for (const SetDirection& d : directions_) generators_.push_back(d.v);
  }

  const std::vector<SetDirection>& directions() const { return directions_; }
  const std::vector<Vec3>& generators() const { return generators_; }

  // Farkas evidence that n . v >= 0 on every contact's cone of the set.
  std::vector<ConeBound> bounds(const std::vector<Vec3>& normals) const {
    std::vector<ConeBound> out;
    for (std::size_t i : contacts_) {
      const std::vector<Vec3> a = primitive_constraints(*stable_[i].region);
      for (const Vec3& n : normals) {
        std::optional<std::vector<Rational>> m = conic_combination(a, n);
        // n . v >= 0 on the cone {a . v >= 0} holds iff n is in cone(a) (Farkas).
        if (!m) throw std::logic_error("certify_set: a dual bound has no Farkas multipliers");
        out.push_back({i, n, *m});
      }
    }
    return out;
  }

 private:
  const std::vector<ContactStable>& stable_;
  const std::vector<std::size_t>& contacts_;
  std::vector<SetDirection> directions_;
  std::vector<Vec3> generators_;
};

// The dual cone K* = {n : n . g >= 0 for all g} of K = cone(G), by a set of its
// vectors that spans it: the facet normals of K (+-(g_i x g_j) that pass) and, when G
// does not span R^3, the normals of its span and their perpendiculars in the span.
// Primitive and deduplicated, in a deterministic order.
std::vector<Vec3> dual_generators(const std::vector<Vec3>& g) {
  std::vector<Vec3> dual = pairwise_feasible_crosses(g);
  std::vector<Vec3> extra;
  const int r = rank(g);
  if (r == 2) {
    Vec3 p;
    for (std::size_t i = 0; i < g.size() && is_zero(p); ++i)
      for (std::size_t j = i + 1; j < g.size() && is_zero(p); ++j) p = cross(g[i], g[j]);
    extra.push_back(p);
    extra.push_back(-p);
    for (const Vec3& v : g) {
      extra.push_back(cross(p, v));
      extra.push_back(-cross(p, v));
    }
  } else if (r == 1) {
    const Vec3& u = g.front();
    Vec3 e = cross(u, kSpin);
    if (is_zero(e)) e = cross(u, Vec3{Rational(1), Rational(0), Rational(0)});
    const Vec3 f = cross(u, e);
    extra = {e, -e, f, -f, u};
  } else if (r == 0) {
    const Rational one(1), zero(0);
    extra = {{one, zero, zero}, {-one, zero, zero}, {zero, one, zero}, {zero, -one, zero}, kSpin, -kSpin};
  }
  for (const Vec3& n : extra) {
    if (is_zero(n)) continue;
    if (!std::all_of(g.begin(), g.end(), [&](const Vec3& v) { return sign(dot(n, v)) >= 0; })) continue;
    const Vec3 pn = primitive(n);
    if (std::find(dual.begin(), dual.end(), pn) == dual.end()) dual.push_back(pn);
  }
  return dual;
}

// The lineality space L of cone(G) is the orthogonal complement of span(K*).
struct Lineality {
  int dimension = 0;
  std::vector<Vec3> dual;  ///< spans K*
  bool contains(const Vec3& v) const {
    for (const Vec3& n : dual)
      if (sign(dot(n, v)) != 0) return false;
    return true;
  }
};

Lineality lineality(const std::vector<Vec3>& g) {
  Lineality l;
  l.dual = dual_generators(g);
  l.dimension = 3 - rank(l.dual);
  return l;
}

// Prop. 4 on a generator set: the positive span contains a plane other than w = 0.
bool spans_rotating_great_circle(const Lineality& l) {
  if (l.dimension == 3) return true;
  if (l.dimension < 2) return false;
  // L = n^perp for the one dual direction n; L is the plane w = 0 iff n is +-(0,0,1).
  return !(sign(l.dual.front().x) == 0 && sign(l.dual.front().y) == 0);
}

ControllabilityWitness controllability_witness(const SetAnalysis& set) {
  const std::vector<SetDirection>& d = set.directions();
  ControllabilityWitness w;
  auto rotation = std::find_if(d.begin(), d.end(), [](const SetDirection& x) { return sign(x.v.z) != 0; });
  if (rotation == d.end()) {
    w.kind = ControllabilityWitness::Kind::kTranslationsOnly;
    w.reason = d.empty() ? "empty" : "translations_only";
    w.bounds = set.bounds({kSpin, -kSpin});
    return w;
  }
  for (const SetDirection& other : d) {
    if (!is_zero(cross(rotation->v, other.v))) {
      w.kind = ControllabilityWitness::Kind::kPair;
      w.v1 = *rotation;
      w.v2 = other;
      return w;
    }
  }
  // Every direction is parallel to the rotation: the set lies on one line.
  w.kind = ControllabilityWitness::Kind::kOneLine;
  w.line = rotation->v;
  const bool antipodal = std::any_of(d.begin(), d.end(), [&](const SetDirection& x) {
    return sign(dot(x.v, rotation->v)) < 0;
  });
  w.reason = antipodal ? "one_antipodal_pair" : "one_direction";
  Vec3 n1 = cross(w.line, kSpin);
  if (is_zero(n1)) n1 = cross(w.line, Vec3{Rational(1), Rational(0), Rational(0)});
  n1 = primitive(n1);
  const Vec3 n2 = primitive(cross(w.line, n1));
  w.normals = {n1, n2};
  w.bounds = set.bounds({n1, -n1, n2, -n2});
  return w;
}

StlcWitness stlc_positive(const SetAnalysis& set) {
  // The lineality space of the positive span is a face: it is generated by the
  // directions lying in it, so the witness is sought among those.
  const Lineality whole = lineality(set.generators());
  std::vector<SetDirection> d;
  for (const SetDirection& x : set.directions())
    if (whole.contains(x.v)) d.push_back(x);
  const std::size_t n = d.size();
  // Corollary 2: at most four directions suffice; the smallest subsets first, in
  // lexicographic order, so the witness is deterministic.
  auto witness = [&](const std::vector<std::size_t>& s) -> std::optional<StlcWitness> {
    std::vector<Vec3> g;
    for (std::size_t i : s) g.push_back(d[i].v);
    const Lineality l = lineality(g);
    if (!spans_rotating_great_circle(l)) return std::nullopt;
    std::vector<std::size_t> lin;
    for (std::size_t k = 0; k < g.size(); ++k)
      if (l.contains(g[k])) lin.push_back(k);
    std::size_t p = lin.size(), q = lin.size();
    for (std::size_t k = 0; k < lin.size() && p == lin.size(); ++k)
      if (sign(g[lin[k]].z) != 0) p = k;
    for (std::size_t k = 0; k < lin.size() && q == lin.size(); ++k)
      if (!is_zero(cross(g[lin[p]], g[lin[k]]))) q = k;
    StlcWitness w;
    w.kind = StlcWitness::Kind::kOppositePairs;
    for (std::size_t i : s) w.directions.push_back(d[i]);
    for (std::size_t k : {lin[p], lin[q]}) {
      StlcWitness::Pair pair;
      pair.plus.assign(g.size(), Rational(0));
      pair.plus[k] = Rational(1);
      pair.minus = conic_combination(g, -g[k]).value();
      w.pairs.push_back(pair);
    }
    return w;
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k)
        if (auto w = witness({i, j, k})) return *w;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k)
        for (std::size_t l = k + 1; l < n; ++l)
          if (auto w = witness({i, j, k, l})) return *w;
  throw std::logic_error("certify_set: no STLC witness of at most four directions (Corollary 2)");
}

StlcWitness stlc_negative(const SetAnalysis& set) {
  const std::vector<Vec3> dual = dual_generators(set.generators());
  StlcWitness w;
  const std::vector<Vec3>& g = set.generators();
  for (const Vec3& n : {kSpin, -kSpin}) {
    if (std::all_of(g.begin(), g.end(), [&](const Vec3& v) { return sign(dot(n, v)) >= 0; })) {
      w.kind = StlcWitness::Kind::kOneSense;
      w.normals = {n};
      w.bounds = set.bounds(w.normals);
      return w;
    }
  }
  std::vector<Vec3> chosen;
  for (const Vec3& n : dual) {
    if (chosen.empty() || !is_zero(cross(chosen.front(), n))) chosen.push_back(n);
    if (chosen.size() == 2) break;
  }
  if (chosen.size() != 2) throw std::logic_error("certify_set: no two independent dual normals");
  w.kind = StlcWitness::Kind::kTwoNormals;
  w.normals = chosen;
  w.bounds = set.bounds(w.normals);
  return w;
}

// Theorem 7: the open arcs of interior pure forces positively span the plane iff the
// arcs' end rays are in no closed half-plane through the origin.
bool theorem7_holds(const std::vector<ContactStable>& stable, const std::vector<std::size_t>& contacts) {
  std::vector<Vec2> ends;
  for (std::size_t i : contacts) {
    if (stable[i].pure_force != PureForce::kInterior) continue;
    for (const Vec3& r : stable[i].region->cone.rays())
      if (sign(r.z) == 0) ends.push_back({r.x, r.y});
  }
  if (ends.empty()) return false;
  for (const Vec2& t : ends) {
    bool left = true, right = true;
    for (const Vec2& u : ends) {
      const int s = sign(cross(t, u));
      if (s < 0) left = false;
      if (s > 0) right = false;
    }
    if (left || right) return false;
  }
  return true;
}

}  // namespace

SetVerdicts certify_set(const Case& c, const std::vector<ContactStable>& stable,
                        std::vector<std::size_t> contacts) {
  std::sort(contacts.begin(), contacts.end());
  if (contacts.empty()) throw std::invalid_argument("certify_set: the contact set is empty");
  if (std::adjacent_find(contacts.begin(), contacts.end()) != contacts.end())
    throw std::invalid_argument("certify_set: a contact is listed twice");
  for (std::size_t i : contacts) {
    if (i >= c.contacts.size() || i >= stable.size())
      throw std::invalid_argument("certify_set: contact index out of range");
    if (c.contacts[i].type != ContactSpec::Type::kLine || !stable[i].region)
      throw std::invalid_argument("certify_set: contact '" + c.contacts[i].id +
                                  "' is not a line contact");
  }
  const SetAnalysis set(stable, contacts);
  SetVerdicts v;
  v.contacts = contacts;
  v.controllability = controllability_witness(set);
  v.controllable = v.controllability.kind == ControllabilityWitness::Kind::kPair;
  v.stlc = spans_rotating_great_circle(lineality(set.generators()));
  v.stlc_witness = v.stlc ? stlc_positive(set) : stlc_negative(set);
  for (std::size_t i : contacts)
    if (stable[i].pure_force == PureForce::kInterior) v.theorems.theorem5_contacts.push_back(i);
  v.theorems.theorem7 = theorem7_holds(stable, contacts);
  return v;
}

SetProperties set_properties(const std::vector<ContactStable>& stable, const std::vector<std::size_t>& contacts) {
  std::vector<Vec3> g;
  for (std::size_t i : contacts)
    for (const Vec3& r : stable.at(i).region.value().cone.rays()) g.push_back(r);
  SetProperties p;
  for (const Vec3& r : g) {
    if (sign(r.z) == 0) continue;
    for (const Vec3& other : g)
      if (!is_zero(cross(r, other))) p.controllable = true;
    break;  // every direction not parallel to one rotation pairs with it
  }
  p.stlc = spans_rotating_great_circle(lineality(g));
  return p;
}

std::vector<std::size_t> theorem6_edges(const Slider& slider, const Rational& mu) {
  std::vector<std::size_t> edges;
  const std::vector<Vec2>& h = slider.hull();
  for (std::size_t i = 0; i < h.size(); ++i) {
    const Vec2& p = h[i];
    const Vec2& q = h[(i + 1) % h.size()];
    const LineContact edge = make_line_contact(p, q, perp(q - p));
    if (composite_friction_cone(edge, mu).pure_force == PureForce::kInterior) edges.push_back(i);
  }
  return edges;
}

}  // namespace pushcert
