#include "line_check.h"

#include <array>
#include <string>
#include <vector>

#include "contact_set.h"
#include "region_check.h"
#include "vectors.h"

namespace check {
namespace {

class Verifier {
 public:
  Verifier(const Case& c, const LineCertificate& cert, LineGeometryCache& cache, RegionMemo* regions)
      : case_(c), cert_(cert), cache_(cache), regions_(regions) {}

  void run() {
    // Pointers into the cache (a std::map: its elements stay where they are).
    geometry_ = contact_set<const LineGeometry*>(case_, cert_.contacts, true, [&](const CaseContact& k) {
      const std::size_t pos = static_cast<std::size_t>(&k - case_.contacts.data());
      const auto it = cache_.find(pos);
      if (it != cache_.end()) return &it->second;
      return &cache_.emplace(pos, line_geometry(case_, k)).first->second;
    });
    if (cert_.certified) {
      // Each contact's certified region, checked in full: its directions generate the
      // contact's direction set (Prop. 3).
      for (const auto& m : cert_.regions->members)
        if (!geometry_.count(m.first)) refuted("regions." + m.first + ": \"" + m.first + "\" is not in the set");
      for (const std::string& id : cert_.contacts) {
        const Json* r = cert_.regions->find(id);
        if (!r) refuted("regions: no certified region for contact \"" + id + "\"");
        generators_[id] = check_region_directions(*r, "regions." + id, case_, *case_.find(id), regions_);
      }
    }
    if (!(cert_.small_time_accessible == cert_.accessible && cert_.accessible == cert_.controllable))
      refuted("claims: small_time_accessible, accessible and controllable must agree (Props. 1 and 2)");
    if (cert_.stlc && !cert_.controllable) refuted("claims: stlc true with controllable false (STLC implies controllability)");
    controllability(cert_.controllability);
    stlc(cert_.stlc_witness);
  }

 private:
  const Case& case_;
  const LineCertificate& cert_;
  LineGeometryCache& cache_;  // the case's, shared by the certificates of one part
  RegionMemo* regions_;       // the case's established regions, likewise (may be null)
  std::map<std::string, const LineGeometry*> geometry_;  // the contacts of the set, in cache_
  std::map<std::string, std::vector<Vec3>> generators_;  // over certified regions: each contact's directions

  const LineGeometry& of(const std::string& section, const std::string& path, const std::string& id) const {
    const auto it = geometry_.find(id);
    if (it == geometry_.end()) refuted(where(section, path) + ": contact \"" + id + "\" is not in the certificate's set");
    return *it->second;
  }

  // v nonzero and in Stable(contact): a . v >= 0 for all eight band half-spaces. Over
  // certified regions: v a positive multiple of one of the region's directions.
  void direction(const std::string& section, const Direction& d) const {
    const LineGeometry& g = of(section, d.path, d.contact);
    if (is_zero(d.v)) refuted(where(section, d.path) + ": the direction is zero");
    if (cert_.certified) {
      for (const Vec3& r : generators_.at(d.contact))
        if (is_zero(cross(r, d.v)) && sgn(dot(r, d.v)) > 0) return;
      refuted(where(section, d.path) + ": " + str(d.v) + " is not a direction of the certified region of " +
              d.contact);
    }
    for (std::size_t k = 0; k < 8; ++k)
      if (dot_sign(g.halfspaces[k], d.v) < 0)
        refuted(where(section, d.path) + ": " + str(d.v) + " violates " + kLabels[k] + " " + str(g.halfspaces[k]) +
                " of Stable(" + d.contact + ")");
  }

  // Farkas: normal = sum multiplier_k * a_k, multipliers >= 0, a_k primitive.
  void bound(const std::string& section, const Bound& b) const {
    const LineGeometry& g = of(section, b.path, b.contact);
    if (!b.has_multipliers) {  // over a certified region: the normal on each of its directions
      for (const Vec3& r : generators_.at(b.contact))
        if (sgn(dot(b.normal, r)) < 0)
          refuted(where(section, b.path) + ": " + str(b.normal) + " . " + str(r) + " < 0 for a direction of the " +
                  "certified region of " + b.contact);
      return;
    }
    Vec3 sum = {Q(0), Q(0), Q(0)};
    for (std::size_t k = 0; k < 8; ++k) {
      const int m = sgn(b.multipliers[k]);
      if (m < 0) refuted(where(section, b.path) + ".multipliers." + kLabels[k] + " is negative");
      if (m == 0) continue;  // most are: a normal combines at most three half-spaces
      for (int i = 0; i < 3; ++i) sum[i] += b.multipliers[k] * g.halfspaces[k][i];
    }
    if (!equal(sum, b.normal))
      refuted(where(section, b.path) + ": the multipliers give " + str(sum) + ", not the normal " + str(b.normal));
  }

  // Every bound valid, and one with normal n for every contact of the set.
  void require_bounds(const Witness& w, const std::vector<Vec3>& required) const {
    for (const Bound& b : w.bounds) bound(w.section, b);
    for (const std::string& id : cert_.contacts)
      for (const Vec3& n : required) {
        bool found = false;
        for (const Bound& b : w.bounds) found = found || (b.contact == id && equal(b.normal, n));
        if (!found) refuted(w.section + ": no bound with normal " + str(n) + " for contact \"" + id + "\"");
      }
  }

  void controllability(const Witness& w) const {
    const std::string& s = w.section;
    const bool proves_true = w.kind == "pair";
    if (proves_true != cert_.controllable)
      refuted(s + ": a \"" + w.kind + "\" witness proves the opposite of the claim controllable = " +
              (cert_.controllable ? "true" : "false"));
    if (w.kind == "pair") {
      for (const Direction& d : w.directions) direction(s, d);
      const Vec3 &v1 = w.directions[0].v, &v2 = w.directions[1].v;
      if (sgn(v1[2]) == 0 && sgn(v2[2]) == 0) refuted(s + ": v1 and v2 are both translations (w = 0)");
      if (is_zero(cross(v1, v2))) refuted(s + ": v1 x v2 = 0 (the same or opposite directions)");
    } else if (w.kind == "translations_only") {
      require_bounds(w, {{Q(0), Q(0), Q(1)}, {Q(0), Q(0), Q(-1)}});
    } else {  // one_line
      const Vec3 &n1 = w.normals[0], &n2 = w.normals[1];
      if (is_zero(w.line)) refuted(s + ": line: the vector u is zero");
      if (sgn(dot(n1, w.line)) != 0 || sgn(dot(n2, w.line)) != 0) refuted(s + ": the normals are not orthogonal to u");
      if (is_zero(cross(n1, n2))) refuted(s + ": normals: n1 x n2 = 0");
      require_bounds(w, {n1, neg(n1), n2, neg(n2)});
    }
  }

  void stlc(const Witness& w) const {
    const std::string& s = w.section;
    const bool proves_true = w.kind == "opposite_pairs";
    if (proves_true != cert_.stlc)
      refuted(s + ": a \"" + w.kind + "\" witness proves the opposite of the claim stlc = " + (cert_.stlc ? "true" : "false"));
    if (w.kind == "opposite_pairs") {
      for (const Direction& d : w.directions) direction(s, d);
      std::array<Vec3, 2> p;
      for (std::size_t i = 0; i < 2; ++i) {
        const std::string where = s + ": pairs[" + std::to_string(i) + "]";
        std::array<Vec3, 2> sums = {Vec3{Q(0), Q(0), Q(0)}, Vec3{Q(0), Q(0), Q(0)}};
        for (int pm = 0; pm < 2; ++pm)
          for (std::size_t j = 0; j < w.directions.size(); ++j) {
            const Q& c = w.pairs[i][pm][j];
            const int sc = sgn(c);
            if (sc < 0) refuted(where + (pm ? ".minus[" : ".plus[") + std::to_string(j) + "] is negative");
            if (sc == 0) continue;
            for (int k = 0; k < 3; ++k) sums[pm][k] += c * w.directions[j].v[k];
          }
        p[i] = sums[0];
        if (is_zero(p[i])) refuted(where + ".plus sums to zero");
        if (!equal(sums[1], neg(p[i]))) refuted(where + ".minus does not sum to -p (" + str(sums[1]) + " vs p = " + str(p[i]) + ")");
      }
      if (is_zero(cross(p[0], p[1]))) refuted(s + ": the vectors of the two pairs are dependent (p x q = 0)");
      if (sgn(p[0][2]) == 0 && sgn(p[1][2]) == 0)
        refuted(s + ": neither pair rotates (w = 0): the plane is w = 0");
    } else if (w.kind == "two_normals") {
      if (is_zero(cross(w.normals[0], w.normals[1]))) refuted(s + ": normals: n x m = 0");
      require_bounds(w, w.normals);
    } else {  // one_sense
      const Vec3& n = w.normals[0];
      if (!(sgn(n[0]) == 0 && sgn(n[1]) == 0 && (n[2] == 1 || n[2] == -1)))
        refuted(s + ": normals[0] must be (0, 0, 1) or (0, 0, -1)");
      require_bounds(w, w.normals);
    }
  }
};

}  // namespace

void verify_line_certificate(const Case& c, const LineCertificate& cert, LineGeometryCache& cache,
                             RegionMemo* regions) {
  Verifier(c, cert, cache, regions).run();
}

}  // namespace check
