#include "point_check.h"

#include <array>
#include <map>
#include <string>

#include "contact_set.h"
#include "vectors.h"

namespace check {
namespace {

std::string bool_text(bool b) { return b ? "true" : "false"; }

class PointVerifier {
 public:
  PointVerifier(const Case& c, const PointCertificate& cert) : case_(c), cert_(cert) {}

  void run() {
    if (case_.support_kind == Case::Support::kPoints)
      refuted("the case's support region is a set of points: a point certificate rests on Prop. 5, which assumes a "
              "bounded support distribution (a pressure density, not point loads)");
    geometry_ = contact_set<PointGeometry>(case_, cert_.contacts, false,
                                          [&](const CaseContact& k) { return point_geometry(case_, k); });
    if (cert_.stlc == true && !cert_.controllable)
      refuted("claims: stlc true with controllable false (STLC implies controllability)");
    controllability(cert_.controllability);
    stlc(cert_.stlc_witness);
  }

 private:
  const Case& case_;
  const PointCertificate& cert_;
  std::map<std::string, PointGeometry> geometry_;  // the contacts of the set

  // The wrench (fx, fy, at x force) of a force the pusher of its contact can apply.
  Vec3 wrench(const std::string& section, const Force& f) const {
    const auto it = geometry_.find(f.contact);
    if (it == geometry_.end())
      refuted(where(section, f.path) + ": contact \"" + f.contact + "\" is not in the certificate's set");
    const std::string why = cannot_apply(it->second, f.at, f.f);
    if (!why.empty()) refuted(where(section, f.path) + ": " + why + " (contact \"" + f.contact + "\")");
    return {f.f.x, f.f.y, Q(f.at.x * f.f.y - f.at.y * f.f.x)};
  }

  // Every generator of every contact of the set passes `ok`. A disk's boundary has no
  // finite set of generators: a claim that rests on generators cannot be verified for it.
  template <class Ok>
  void every_generator(const std::string& section, const std::string& kind, const std::string& claim, Ok ok) const {
    for (const std::string& id : cert_.contacts) {
      const PointGeometry& geometry = geometry_.at(id);
      if (geometry.disk_boundary)
        refuted(section + ": \"" + id + "\" is a disk's boundary, which has no finite set of generators: a \"" + kind +
                "\" witness cannot be verified for it (only pure_only, for mu = 0 and the center at the COF)");
      for (const Vec3& g : geometry.generators)
        if (!ok(g)) refuted(section + ": the generator " + str(g) + " of \"" + id + "\" " + claim);
    }
  }

  // Every force of every contact of the set passes through the COF. A disk's boundary:
  // exactly when mu = 0 (normal forces, through the center) and the center is the COF.
  void pure_only(const std::string& section) const {
    for (const std::string& id : cert_.contacts) {
      const PointGeometry& geometry = geometry_.at(id);
      if (geometry.disk_boundary) {
        if (geometry.pure_disk) continue;
        const Vec2 center = {Q(case_.center.x - case_.cof.x), Q(case_.center.y - case_.cof.y)};
        refuted(section + ": the disk's boundary \"" + id + "\" has forces with nonzero moment (not pure_only): " +
                (sgn(case_.mu) != 0 ? "mu = " + str(case_.mu) + " is not 0"
                                    : "the center " + str(center) + " (slider frame) is not the COF"));
      }
      for (const Vec3& g : geometry.generators)
        if (sgn(g[2]) != 0)
          refuted(section + ": the generator " + str(g) + " of \"" + id + "\" has a nonzero moment (not pure_only)");
    }
  }

  void controllability(const PointWitness& w) const {
    const std::string& s = w.section;
    const bool proves_true = w.kind == "force_pair";
    if (proves_true != cert_.controllable)
      refuted(s + ": a \"" + w.kind + "\" witness proves the opposite of the claim controllable = " +
              bool_text(cert_.controllable));
    if (w.kind == "force_pair") {
      const Vec3 w1 = wrench(s, w.forces[0]), w2 = wrench(s, w.forces[1]);
      if (is_zero(cross(w1, w2)))
        refuted(s + ": W1 x W2 = 0 for W1 = " + str(w1) + ", W2 = " + str(w2) + " (dependent wrenches)");
      if (sgn(w1[2]) == 0 && sgn(w2[2]) == 0) refuted(s + ": both wrenches have moment 0 (pure forces)");
    } else if (w.kind == "pure_only") {
      pure_only(s);
    } else {  // one_line
      if (is_zero(w.line)) refuted(s + ": line: the vector u is zero");
      const Vec3 u = w.line;
      every_generator(s, w.kind, "is not parallel to u = " + str(u), [&](const Vec3& g) { return is_zero(cross(u, g)); });
    }
  }

  void stlc(const PointWitness& w) const {
    const std::string& s = w.section;
    if (!cert_.stlc) {
      if (w.kind != "undetermined")
        refuted(s + ": the claim stlc = null (undetermined) takes an \"undetermined\" witness, not \"" + w.kind + "\"");
      return;  // nothing to establish
    }
    if (w.kind == "undetermined")
      refuted(s + ": an \"undetermined\" witness establishes nothing, not the claim stlc = " + bool_text(*cert_.stlc));
    const bool proves_true = w.kind == "opposite_force_pairs";
    if (proves_true != *cert_.stlc)
      refuted(s + ": a \"" + w.kind + "\" witness proves the opposite of the claim stlc = " + bool_text(*cert_.stlc));
    if (w.kind == "opposite_force_pairs") {
      std::array<Vec3, 2> plus;
      for (std::size_t i = 0; i < 2; ++i) {
        const std::string pair = s + ": pairs[" + std::to_string(i) + "]";
        plus[i] = wrench(s, w.forces[2 * i]);
        const Vec3 minus = wrench(s, w.forces[2 * i + 1]);
        // minus = -k plus with k > 0: parallel, and opposite senses.
        if (!is_zero(cross(plus[i], minus)) || sgn(dot(plus[i], minus)) >= 0)
          refuted(pair + ": W_minus = " + str(minus) + " is not a negative multiple of W_plus = " + str(plus[i]));
      }
      if (is_zero(cross(plus[0], plus[1])))
        refuted(s + ": the W_plus of the two pairs are dependent (" + str(plus[0]) + ", " + str(plus[1]) + ")");
      const bool both_pure = sgn(plus[0][2]) == 0 && sgn(plus[1][2]) == 0;
      if (both_pure && !w.has_spin)
        refuted(s + ": both pairs have moment 0 (pure forces, the plane w = 0): spin forces are required");
      if (!both_pure && w.has_spin) refuted(s + ": spin is given although a pair rotates (omit spin then)");
      if (w.has_spin) {
        const Vec3 a = wrench(s, w.spin[0]), b = wrench(s, w.spin[1]);
        const int sa = sgn(a[2]), sb = sgn(b[2]);
        if (!((sa > 0 && sb < 0) || (sa < 0 && sb > 0)))
          refuted(s + ": spin needs one force with positive and one with negative moment, the moments are " +
                  str(a[2]) + " and " + str(b[2]));
      }
    } else if (w.kind == "pure_only") {
      pure_only(s);
    } else if (w.kind == "one_line") {  // every force on one line of wrenches: velocities on one line
      if (is_zero(w.line)) refuted(s + ": line: the vector u is zero");
      const Vec3 u = w.line;
      every_generator(s, w.kind, "is not parallel to u = " + str(u), [&](const Vec3& g) { return is_zero(cross(u, g)); });
    } else {  // one_sense
      const bool ccw = w.sense == "ccw";
      every_generator(s, w.kind, ccw ? "has a negative moment (not one_sense ccw)" : "has a positive moment (not one_sense cw)",
                      [&](const Vec3& g) { return ccw ? sgn(g[2]) >= 0 : sgn(g[2]) <= 0; });
    }
  }
};

}  // namespace

void verify_point_certificate(const Case& c, const PointCertificate& cert) { PointVerifier(c, cert).run(); }

}  // namespace check
