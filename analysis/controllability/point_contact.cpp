#include "analysis/controllability/point_contact.h"

#include <algorithm>
#include <stdexcept>

namespace pushcert {

std::vector<WrenchPiece> contact_pieces(const Case& c, std::size_t contact) {
  const ContactSpec& spec = c.contacts.at(contact);
  const std::vector<Vec2>& v = c.slider.vertices();
  switch (spec.type) {
    case ContactSpec::Type::kPoint:
      return {point_piece(spec.point.at, spec.point.normal, c.mu)};
    case ContactSpec::Type::kPointEdge: {
      const std::size_t k = static_cast<std::size_t>(spec.edge);
      return {segment_piece(v[k], v[(k + 1) % v.size()], c.slider.edge_inward_normal(spec.edge), c.mu)};
    }
    case ContactSpec::Type::kBoundary:
      if (c.slider.circle())
        throw std::invalid_argument("contact_pieces: the boundary of a disk is not a finite union of pieces");
      return boundary_pieces(c.slider, c.mu);
    case ContactSpec::Type::kLine:
      break;
  }
  throw std::invalid_argument("contact_pieces: contact '" + spec.id + "' is a line contact");
}

namespace {

struct Piece {
  std::size_t contact;
  WrenchPiece piece;
};

ForcePush push_of(const Piece& p, const Vec3& w) {
  const std::pair<Vec2, Vec2> r = realize(p.piece, w);
  return {p.contact, r.first, r.second};
}

// Theorem 3 on a disk (slider frame, COF at the origin): witnesses from rational
// points of the circle. With the center off the COF, two diameters whose normal forces
// miss the COF; with the center at the COF and friction, two chords just short of
// diameters, inside both friction cones; the frictionless disk at its COF cannot rotate.
void certify_disk_boundary(const Case& c, std::size_t contact, PointSetVerdicts* v) {
  const Circle& d = *c.slider.circle();
  const Rational zero(0), one(1);
  if (sign(c.mu) == 0 && is_zero(Vec3{d.center.x, d.center.y, zero})) {
    v->controllable = false;
    v->control_kind = PointSetVerdicts::ControlKind::kPureOnly;
    v->stlc = false;
    v->stlc_kind = PointSetVerdicts::StlcKind::kPureOnly;
    return;
  }
  // Rational unit vectors (Pythagorean), tried in order.
  const Vec2 units[] = {{one, zero}, {zero, one}, {Rational(3, 5), Rational(4, 5)}, {Rational(4, 5), Rational(-3, 5)}};
  std::vector<PointSetVerdicts::OppositePair> pairs;
  if (!is_zero(Vec3{d.center.x, d.center.y, zero})) {
    for (const Vec2& u : units) {
      const Vec2 p = d.center + d.radius * u, q = d.center - d.radius * u;
      const PointSetVerdicts::OppositePair pair{{contact, p, -u}, {contact, q, u}};
      if (pairs.empty() ? sign(pair.plus.wrench().z) != 0
                        : !is_zero(cross(pairs.front().plus.wrench(), pair.plus.wrench())))
        pairs.push_back(pair);
      if (pairs.size() == 2) break;
    }
  } else {
    for (const Vec2& u : {units[0], units[1]}) {
      // q = the antipode of p turned by a small Pythagorean angle 2 atan(1/k).
      for (long k = 2;; k *= 2) {
        const Rational t(1, k), den = one + t * t;
        const Vec2 turn{(one - t * t) / den, Rational(2) * t / den};  // cos, sin
        const Vec2 w{-(u.x * turn.x - u.y * turn.y), -(u.x * turn.y + u.y * turn.x)};
        const Vec2 p = d.radius * u, q = d.radius * w, f = q - p;
        const Vec2 n = -p;  // the inward normal at p
        if (cross(n, f) * cross(n, f) <= c.mu * c.mu * dot(n, f) * dot(n, f) && sign(dot(n, f)) > 0) {
          pairs.push_back({{contact, p, f}, {contact, q, -f}});
          break;
        }
      }
    }
  }
  v->controllable = true;
  v->control_kind = PointSetVerdicts::ControlKind::kForcePair;
  v->f1 = pairs[0].plus;
  v->f2 = pairs[1].plus;
  v->stlc = true;
  v->stlc_kind = PointSetVerdicts::StlcKind::kOppositePairs;
  v->pairs = pairs;
}

}  // namespace

PointSetVerdicts certify_point_set(const Case& c, std::vector<std::size_t> contacts) {
  std::sort(contacts.begin(), contacts.end());
  if (contacts.empty()) throw std::invalid_argument("certify_point_set: the contact set is empty");
  if (std::adjacent_find(contacts.begin(), contacts.end()) != contacts.end())
    throw std::invalid_argument("certify_point_set: a contact is listed twice");
  if (c.slider.support().kind == SupportRegion::Kind::kPoints)
    throw std::invalid_argument(
        "certify_point_set: the support is a set of points; Prop. 5 assumes a bounded support distribution");
  for (std::size_t i : contacts)
    if (i >= c.contacts.size() || !c.contacts[i].is_point_type())
      throw std::invalid_argument("certify_point_set: not a point-type contact");
  if (c.slider.circle()) {
    // The boundary contains every point contact of the disk: its verdicts are the set's.
    for (std::size_t i : contacts)
      if (c.contacts[i].type == ContactSpec::Type::kBoundary) {
        PointSetVerdicts v;
        v.contacts = contacts;
        certify_disk_boundary(c, i, &v);
        return v;
      }
  }
  std::vector<Piece> pieces;
  for (std::size_t i : contacts) {
    for (WrenchPiece& p : contact_pieces(c, i)) pieces.push_back({i, std::move(p)});
  }
  // The generators of every piece, as pushes: they generate the union of the pieces.
  std::vector<ForcePush> gens;
  for (const Piece& p : pieces) {
    std::vector<Vec2> points = {p.piece.from};
    if (p.piece.to != p.piece.from) points.push_back(p.piece.to);
    for (const Vec2& at : points)
      for (const Vec2& f : p.piece.forces) gens.push_back({p.contact, at, f});
  }
  PointSetVerdicts v;
  v.contacts = contacts;

  // Prop. 5 (the same structure as Prop. 2, on force directions).
  auto rotating = std::find_if(gens.begin(), gens.end(), [](const ForcePush& g) { return sign(g.wrench().z) != 0; });
  if (rotating == gens.end()) {
    v.control_kind = PointSetVerdicts::ControlKind::kPureOnly;
  } else {
    auto other = std::find_if(gens.begin(), gens.end(),
                              [&](const ForcePush& g) { return !is_zero(cross(rotating->wrench(), g.wrench())); });
    if (other != gens.end()) {
      v.controllable = true;
      v.control_kind = PointSetVerdicts::ControlKind::kForcePair;
      v.f1 = *rotating;
      v.f2 = *other;
    } else {
      v.control_kind = PointSetVerdicts::ControlKind::kOneLine;
      v.line = primitive(rotating->wrench());
    }
  }

  // STLC: first the certain negatives.
  bool pos = false, neg = false;
  for (const ForcePush& g : gens) {
    const int s = sign(g.wrench().z);
    pos |= s > 0;
    neg |= s < 0;
  }
  if (!pos && !neg) {
    v.stlc = false;
    v.stlc_kind = PointSetVerdicts::StlcKind::kPureOnly;
    return v;
  }
  if (!pos || !neg) {
    v.stlc = false;
    v.stlc_kind = PointSetVerdicts::StlcKind::kOneSense;
    v.ccw_only = pos;
    return v;
  }
  if (v.control_kind == PointSetVerdicts::ControlKind::kOneLine) {
    // Opposite forces on one line map to one pair of opposite velocities at most.
    v.stlc = false;
    v.stlc_kind = PointSetVerdicts::StlcKind::kOneLine;
    return v;
  }
  // Opposite force pairs: wrenches w of one piece whose negative lies in another.
  std::vector<PointSetVerdicts::OppositePair> candidates;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    for (std::size_t j = 0; j < pieces.size(); ++j) {
      if (i == j) continue;
      std::vector<Vec3> normals = pieces[i].piece.cone.cone.halfspaces();
      for (const Vec3& n : pieces[j].piece.cone.cone.halfspaces()) normals.push_back(-n);
      if (rank(normals) < 3) continue;
      const PolyhedralCone both = PolyhedralCone::FromHalfspaces(normals);
      for (const Vec3& r : both.rays()) candidates.push_back({push_of(pieces[i], r), push_of(pieces[j], -r)});
    }
  }
  auto pure = [](const PointSetVerdicts::OppositePair& p) { return sign(p.plus.wrench().z) == 0; };
  const ForcePush* spin_pos = nullptr;
  const ForcePush* spin_neg = nullptr;
  for (const ForcePush& g : gens) {
    if (!spin_pos && sign(g.wrench().z) > 0) spin_pos = &g;
    if (!spin_neg && sign(g.wrench().z) < 0) spin_neg = &g;
  }
  // Prefer a rotating pair; two pure pairs need forces of both moment signs as well.
  for (int want_rotating = 1; want_rotating >= 0; --want_rotating) {
    for (std::size_t a = 0; a < candidates.size(); ++a) {
      if (want_rotating && pure(candidates[a])) continue;
      for (std::size_t b = 0; b < candidates.size(); ++b) {
        if (b == a || is_zero(cross(candidates[a].plus.wrench(), candidates[b].plus.wrench()))) continue;
        v.stlc = true;
        v.stlc_kind = PointSetVerdicts::StlcKind::kOppositePairs;
        v.pairs = {candidates[a], candidates[b]};
        if (pure(candidates[a]) && pure(candidates[b])) v.spin = {*spin_pos, *spin_neg};
        return v;
      }
    }
  }
  v.stlc = std::nullopt;
  v.stlc_kind = PointSetVerdicts::StlcKind::kUndetermined;
  return v;
}

}  // namespace pushcert
