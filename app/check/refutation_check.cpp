//
// docs/certificates.md, "Refutations": `pushcert probe --json` on a refuted direction is
// a certificate that some support distribution with the case's COF makes sticking
// impossible for direction v at a line contact: finitely many support points p_i of the
// support region with weights w_i >= 0, sum 1, sum w_i p_i = 0 (the COF), and a
// half-space n . w >= 0 of wrench space containing the contact's composite friction
// cone F with n . f(v) < 0, where f(v) = sum w_i (u_i, p_i x u_i) / |u_i| and u_i the
// velocity of p_i. The sign of a sum of square roots is decided by exact squaring.

#include "refutation_check.h"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "certificate_reading.h"
#include "vectors.h"

namespace check {
namespace {

// Whether p lies in the closed polygon (simple, either orientation).
bool in_closed_polygon(const std::vector<Vec2>& poly, const Vec2& p) {
  bool inside = false;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % poly.size()];
    const Q cr = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
    if (sgn(cr) == 0 && sgn((p.x - a.x) * (p.x - b.x) + (p.y - a.y) * (p.y - b.y)) <= 0) return true;  // on the edge
    if ((sgn(a.y - p.y) > 0) != (sgn(b.y - p.y) > 0)) {
      // x of the edge at height p.y, compared with p.x
      const Q x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x) inside = !inside;
    }
  }
  return inside;
}

// Whether p lies in the polygon and on none of its edges.
bool strictly_inside_polygon(const std::vector<Vec2>& poly, const Vec2& p) {
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % poly.size()];
    const Q cr = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
    if (sgn(cr) == 0 && sgn((p.x - a.x) * (p.x - b.x) + (p.y - a.y) * (p.y - b.y)) <= 0) return false;
  }
  return in_closed_polygon(poly, p);
}

// sign(sqrt(b) + sqrt(c) - sqrt(a)) for a, b, c >= 0.
int two_roots_minus_one(const Q& b, const Q& c, const Q& a) {
  // (sqrt b + sqrt c)^2 - a = 2 sqrt(bc) - e with e = a - b - c.
  const Q e = a - b - c;
  if (sgn(e) < 0) return 1;
  return sgn(Q(4 * b * c - e * e));
}

// The sign of sum s_i sqrt(a_i) (s_i = +-1, a_i >= 0), at most three terms.
int root_sum_sign(const std::vector<std::pair<int, Q>>& terms) {
  std::vector<Q> pos, neg;
  for (const auto& [s, a] : terms)
    if (sgn(a) > 0) (s > 0 ? pos : neg).push_back(a);
  if (pos.empty() && neg.empty()) return 0;
  if (neg.empty()) return 1;
  if (pos.empty()) return -1;
  if (pos.size() == 1 && neg.size() == 1) return sgn(Q(pos[0] - neg[0]));
  if (pos.size() == 2 && neg.size() == 1) return two_roots_minus_one(pos[0], pos[1], neg[0]);
  if (pos.size() == 1 && neg.size() == 2) return -two_roots_minus_one(neg[0], neg[1], pos[0]);
  malformed("witness: more than three support points are not decided by this checker");
}

}  // namespace

int check_refutation(const Json& root, const Case& c, std::ostream& out) {
  only_keys(root, "", {"format", "kind", "case", "case_fingerprint", "verdict", "slack", "witness", "discrete_bound",
                       "contact", "direction", "in_stable", "violated_facet", "witness_source", "samples"});
  if (string_at(root, "verdict", "") != "refuted")
    malformed("verdict: only a \"refuted\" probe result is a certificate (not_refuted is a search outcome)");
  const std::string id = string_at(root, "contact", "");
  const CaseContact* contact = c.find(id);
  if (!contact) malformed("contact: \"" + id + "\" is not a contact of the case");
  if (!contact->is_line()) malformed("contact: \"" + id + "\" is not a line contact");
  const Vec3 v = vec3(field(root, "direction", ""), "direction");
  if (is_zero(v)) malformed("direction: the zero twist is not a direction");
  const Vec3 n = vec3(field(root, "violated_facet", ""), "violated_facet");
  if (is_zero(n)) malformed("violated_facet: the zero vector is no half-space");
  const Json& in_stable = typed(field(root, "in_stable", ""), Json::Type::kBool, "in_stable");
  const Json& w = typed(field(root, "witness", ""), Json::Type::kObject, "witness");
  only_keys(w, "witness", {"points", "weights"});
  const Json& pts = typed(field(w, "points", "witness"), Json::Type::kArray, "witness.points");
  const Json& ws = typed(field(w, "weights", "witness"), Json::Type::kArray, "witness.weights");
  if (pts.items.empty() || pts.items.size() != ws.items.size())
    malformed("witness: points and weights must be nonempty and of equal length");
  std::vector<Vec2> p;
  std::vector<Q> weight;
  for (std::size_t i = 0; i < pts.items.size(); ++i) {
    p.push_back(vec2(pts.items[i], at("witness.points", i)));
    weight.push_back(rational(ws.items[i], at("witness.weights", i)));
  }
  const LineGeometry g = line_geometry(c, *contact);  // refutes a contact off the hull

  // Stable's own claim, recomputed: in_stable must be what the eight half-spaces say.
  bool inside = true;
  for (const Vec3& h : g.halfspaces) inside = inside && sgn(dot(h, v)) >= 0;
  if (in_stable.boolean != inside)
    refuted(std::string("in_stable: the direction is ") + (inside ? "inside" : "outside") + " Stable's region");

  // The distribution: weights >= 0 summing to 1, COF exactly at the origin, points in
  // the support region.
  Q total = 0, mx = 0, my = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (sgn(weight[i]) < 0) refuted(at("witness.weights", i) + ": negative weight");
    total += weight[i];
    mx += weight[i] * p[i].x;
    my += weight[i] * p[i].y;
    const bool in_support = c.support_kind == Case::Support::kPoints
                                ? std::any_of(c.support.begin(), c.support.end(),
                                              [&](const Vec2& s) { return s.x == p[i].x && s.y == p[i].y; })
                                : in_closed_polygon(c.support, p[i]);
    if (!in_support) refuted(at("witness.points", i) + ": " + str(p[i]) + " is not in the support region");
    for (const std::vector<Vec2>& h : c.holes)
      if (strictly_inside_polygon(h, p[i]))
        refuted(at("witness.points", i) + ": " + str(p[i]) + " lies in a hole of the support region");
  }
  if (total != 1) refuted("witness.weights: they sum to " + str(total) + ", not 1");
  if (sgn(mx) != 0 || sgn(my) != 0)
    refuted("witness: its center of friction is (" + str(mx) + ", " + str(my) + "), not the origin");

  // n . w >= 0 on F: F is generated by the friction-cone edges at the end points.
  const Vec2 t{c.mu * g.n.y, -(c.mu * g.n.x)};  // mu J^T n
  for (const Vec2& d : {Vec2{g.n.x + t.x, g.n.y + t.y}, Vec2{g.n.x - t.x, g.n.y - t.y}})
    for (const Vec2& e : {g.a, g.b}) {
      const Vec3 wrench{d.x, d.y, Q(e.x * d.y - e.y * d.x)};
      if (sgn(dot(n, wrench)) < 0)
        refuted("violated_facet: " + str(n) + " . " + str(wrench) + " < 0: the half-space does not contain F");
    }

  // n . f(v) = sum w_i (n . (u_i, p_i x u_i)) / |u_i| < 0, decided exactly.
  std::vector<std::pair<int, Q>> terms;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (sgn(weight[i]) == 0) continue;
    const Q ux = v[0] - v[2] * p[i].y, uy = v[1] + v[2] * p[i].x;
    const Q r = ux * ux + uy * uy;
    if (sgn(r) == 0)
      refuted(at("witness.points", i) + ": the point is the rotation center, where friction can take any direction");
    const Q num = weight[i] * (n[0] * ux + n[1] * uy + n[2] * (p[i].x * uy - p[i].y * ux));
    terms.push_back({sgn(num) >= 0 ? 1 : -1, Q(num * num / r)});
  }
  if (root_sum_sign(terms) >= 0) refuted("violated_facet: n . f(v) >= 0: the witness does not violate the half-space");
  out << "pushcert-check: refutation established for " << c.name << " contact " << id << " direction "
            << str(v) << (inside ? " (inside Stable's region)" : " (outside Stable's region)") << "\n";
  return kOk;
}

}  // namespace check
