#include "analysis/controllability/controllability.h"

#include <algorithm>
#include <array>
#include <utility>
#include <optional>
#include <stdexcept>

#include "geometry/approx_vec.h"
#include "geometry/polyhedral_cone.h"
#include "geometry/positive_span.h"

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
    if (!parallel(rotation->v, other.v)) {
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

// A positive dependence sum c_i * g_i = 0 of generators, every c_i > 0.
using Dependence = std::vector<ConicTerm>;

Dependence dependence(std::size_t t, const std::vector<ConicTerm>& reversal_of_t) {
  Dependence d{{t, Rational(1)}};
  d.insert(d.end(), reversal_of_t.begin(), reversal_of_t.end());
  return d;
}

// Prop. 4's witness, built from reversals (-g as a conic combination of generators):
// a positive dependence of three or four generators spans a space that its members
// positively span; it is the witness when it has a rotating member. Otherwise the
// first rotating generator a is reversed only by an opposite generator x, and a second
// dependence through a generator c not parallel to a supplies the second pair. At
// most five directions: {a, x} with a triangle {c, b, b'} of translations, as for
// pure rotations both ways and three translations positively spanning the plane w = 0,
// where no four of the five directions suffice (Corollary 2 of the paper says four).
StlcWitness stlc_positive(const SetAnalysis& set, const PositiveSpan& span) {
  const std::vector<Vec3>& g = span.generators();
  const std::size_t n = g.size();
  auto rotating = [&](std::size_t i) { return sign(g[i].z) != 0; };
  std::size_t a = n;
  for (std::size_t i = 0; i < n && a == n; ++i)
    if (rotating(i) && span.lineality_contains(g[i])) a = i;
  if (a == n) throw std::logic_error("certify_set: no rotating direction in the lineality space");
  const Dependence first = dependence(a, span.reversal(a));
  std::vector<Dependence> deps;
  if (first.size() >= 3) {
    deps = {first};
  } else {
    const std::size_t x = first[1].index;  // g_a = -k g_x with k = first[1].coefficient
    std::size_t c = n;
    for (std::size_t i = 0; i < n && c == n; ++i)
      if (span.lineality_contains(g[i]) && !parallel(g[a], g[i])) c = i;
    if (c == n) throw std::logic_error("certify_set: the lineality space holds one line of directions");
    Dependence second;
    if (span.lineality_dimension() == 2) {
      second = dependence(c, span.reversal(c));
    } else {
      Rational lambda;
      second = dependence(c, span.reversal_modulo(c, a, &lambda));
      // -g_c = terms + lambda g_a, and lambda g_a = (-lambda k) g_x.
      if (sign(lambda) > 0) second.push_back({a, lambda});
      if (sign(lambda) < 0) second.push_back({x, -lambda * first[1].coefficient});
    }
    const bool second_rotates =
        std::any_of(second.begin(), second.end(), [&](const ConicTerm& t) { return rotating(t.index); });
    if (second.size() >= 3 && second_rotates) deps = {second};
    else deps = {first, second};
  }

  // The directions, in order of first appearance, and the two pairs.
  std::vector<std::size_t> order;
  auto position = [&](std::size_t i) {
    const auto it = std::find(order.begin(), order.end(), i);
    if (it != order.end()) return static_cast<std::size_t>(it - order.begin());
    order.push_back(i);
    return order.size() - 1;
  };
  for (const Dependence& d : deps)
    for (const ConicTerm& t : d) position(t.index);
  std::size_t p1 = 0, p2 = 0;  // members (index into the dependence) reversed by the pairs
  const Dependence& d1 = deps.front();
  const Dependence& d2 = deps.back();
  if (deps.size() == 1) {
    while (!rotating(d1[p1].index)) ++p1;
    while (p2 < d2.size() && parallel(g[d1[p1].index], g[d2[p2].index])) ++p2;
    if (p2 == d2.size()) throw std::logic_error("certify_set: a dependence of rank one");
  }
  StlcWitness w;
  w.kind = StlcWitness::Kind::kOppositePairs;
  for (std::size_t i : order) w.directions.push_back(set.directions()[i]);
  for (const auto& [d, member] : {std::make_pair(&d1, p1), std::make_pair(&d2, p2)}) {
    StlcWitness::Pair pair;
    pair.plus.assign(order.size(), Rational(0));
    pair.minus.assign(order.size(), Rational(0));
    const ConicTerm& m = (*d)[member];
    pair.plus[position(m.index)] = Rational(1);
    for (const ConicTerm& t : *d)
      if (t.index != m.index) pair.minus[position(t.index)] += t.coefficient / m.coefficient;
    w.pairs.push_back(pair);
  }
  // The pairs are exact identities by construction; a failure here is a bug.
  std::array<Vec3, 2> p;
  for (std::size_t k = 0; k < 2; ++k) {
    Vec3 plus, minus;
    for (std::size_t i = 0; i < order.size(); ++i) {
      plus = plus + w.pairs[k].plus[i] * g[order[i]];
      minus = minus + w.pairs[k].minus[i] * g[order[i]];
    }
    if (is_zero(plus) || plus + minus != Vec3{}) throw std::logic_error("certify_set: an STLC pair does not cancel");
    p[k] = plus;
  }
  if (parallel(p[0], p[1]) || (sign(p[0].z) == 0 && sign(p[1].z) == 0))
    throw std::logic_error("certify_set: the STLC pairs do not span a rotating plane");
  return w;
}

StlcWitness stlc_negative(const SetAnalysis& set, const PositiveSpan& span) {
  const std::vector<Vec3>& dual = span.dual();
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
    if (chosen.empty() || !parallel(chosen.front(), n)) chosen.push_back(n);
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
  // cross(t, u) = det((t, 0), (u, 0), e_z): the filtered determinant, exact where it abstains.
  std::vector<ApproxVec> approx;
  for (const Vec2& t : ends) approx.push_back(approx_vec(Vec3{t.x, t.y, Rational(0)}));
  const ApproxVec e_z = approx_vec(Vec3{Rational(0), Rational(0), Rational(1)});
  for (std::size_t i = 0; i < ends.size(); ++i) {
    const Vec2& t = ends[i];
    bool left = true, right = true;
    for (std::size_t j = 0; j < ends.size() && (left || right); ++j) {
      const Vec2& u = ends[j];
      const int f = filtered_det_sign(approx[i], approx[j], e_z);
      const int s = f == kFilterUndecided ? sign(cross(t, u)) : f;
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
  const PositiveSpan span(set.generators());
  v.stlc = span.contains_rotating_plane();
  v.stlc_witness = v.stlc ? stlc_positive(set, span) : stlc_negative(set, span);
  for (std::size_t i : contacts)
    if (stable[i].pure_force == PureForce::kInterior) v.theorems.theorem5_contacts.push_back(i);
  v.theorems.theorem7 = theorem7_holds(stable, contacts);
  return v;
}

SetProperties set_properties(const std::vector<ContactStable>& stable, const std::vector<std::size_t>& contacts) {
  std::vector<Vec3> g;
  for (std::size_t i : contacts)
    for (const Vec3& r : stable.at(i).region.value().cone.rays()) g.push_back(r);
  return direction_properties(std::move(g));
}

SetProperties direction_properties(std::vector<Vec3> g) {
  SetProperties p;
  for (const Vec3& r : g) {
    if (sign(r.z) == 0) continue;
    for (const Vec3& other : g)
      if (!parallel(r, other)) p.controllable = true;
    break;  // every direction not parallel to one rotation pairs with it
  }
  p.stlc = PositiveSpan(std::move(g)).contains_rotating_plane();
  return p;
}

std::vector<std::size_t> theorem6_edges(const Slider& slider, const Rational& mu) {
  std::vector<std::size_t> edges;
  const std::size_t h = slider.hull_indices().size();
  for (std::size_t i = 0; i < h; ++i) {
    const Vec2& p = slider.hull_vertex(i);
    const Vec2& q = slider.hull_vertex((i + 1) % h);
    const LineContact edge = make_line_contact(p, q, perp(q - p));
    if (line_contact_pure_force(edge, mu) == PureForce::kInterior) edges.push_back(i);
  }
  return edges;
}

}  // namespace pushcert
