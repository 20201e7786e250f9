// pushcert-check: the independent certificate checker (docs/certificates.md). It reads
// the case with GMP rationals, recomputes the canonical case text, its SHA-256 and the
// eight band half-spaces of Stable for each contact of the certificate's set, and checks
// every witness with exact arithmetic. It shares no code with the pushcert libraries.
// This file is the checker; main.cpp is the program around it (checker.h).
//
// Exit codes: 0 all claims established, 1 bad usage, 2 malformed, 3 refuted, 4 wrong case.
// `pushcert-check --batch LIST` checks many certificates in one process, one verdict line
// each, with exactly the verdicts of one run per certificate (run_batch below).
// Order: both files are parsed (2), then the fingerprint is compared (4), then the rest of
// the certificate's form is read (2), then the witnesses are checked (3).
//
// Four kinds of certificate: line-contact sets (no "kind", or "kind": "line"), checked
// against the band half-spaces of Stable; point-contact sets ("kind": "point",
// Section 3.2: Prop. 5, Theorems 2 and 3), checked against the wrench pieces of the
// point-type contacts; the adversary's refutations ("kind": "refutation", written
// by pushcert probe --json), checked against the support region and the composite
// friction cone; and certified regions ("kind": "certified_region", written by
// pushcert enlarge), checked in region_check.cpp.
//
// Debugging hooks: --sha256 FILE, --canonical CASE.json, --fingerprint CASE.json,
// --halfspaces CASE.json (bands and the eight primitive half-spaces of every line contact),
// --generators CASE.json (the wrench generators of every point-type contact; a disk's
// boundary has none: "no_generators ID (a disk's boundary[, pure only])").
//
// Disk sliders (docs/certificates.md, "Disk sliders"): point certificates only; a force
// on a disk's boundary lies on the circle and in FC(center - at); the only negative
// witness for a set with a disk's boundary is pure_only, for mu = 0 and the center at
// the COF.

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "checker.h"

#include "case.h"
#include "json.h"
#include "region_check.h"
#include "sha256.h"

namespace check {
namespace {

// ---------------------------------------------------------------- vectors

Q dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {Q(a[1] * b[2] - a[2] * b[1]), Q(a[2] * b[0] - a[0] * b[2]), Q(a[0] * b[1] - a[1] * b[0])};
}
Vec3 neg(const Vec3& a) { return {Q(-a[0]), Q(-a[1]), Q(-a[2])}; }
// The sign of a . b; integer vectors (the half-spaces and the directions of a
// certificate) without the rationals' gcds.
int dot_sign(const Vec3& a, const Vec3& b) {
  for (int k = 0; k < 3; ++k)
    if (mpz_cmp_ui(a[k].get_den_mpz_t(), 1) != 0 || mpz_cmp_ui(b[k].get_den_mpz_t(), 1) != 0) return sgn(dot(a, b));
  static mpz_class t;
  mpz_mul(t.get_mpz_t(), a[0].get_num_mpz_t(), b[0].get_num_mpz_t());
  mpz_addmul(t.get_mpz_t(), a[1].get_num_mpz_t(), b[1].get_num_mpz_t());
  mpz_addmul(t.get_mpz_t(), a[2].get_num_mpz_t(), b[2].get_num_mpz_t());
  return mpz_sgn(t.get_mpz_t());
}
bool is_zero(const Vec3& a) { return sgn(a[0]) == 0 && sgn(a[1]) == 0 && sgn(a[2]) == 0; }
bool equal(const Vec3& a, const Vec3& b) { return a[0] == b[0] && a[1] == b[1] && a[2] == b[2]; }

// ---------------------------------------------------------------- the certificate's form

struct Direction {
  std::string path, contact;
  Vec3 v;
};

struct Bound {
  std::string path, contact;
  Vec3 normal;
  std::array<Q, 8> multipliers;  // by kLabels index; unlisted labels are 0
  bool has_multipliers = true;   // false over certified regions (checked on their directions)
};

struct Witness {
  std::string section, kind;
  std::vector<Direction> directions;  // "pair": v1, v2; "opposite_pairs": directions
  std::vector<std::array<std::vector<Q>, 2>> pairs;  // plus, minus
  std::vector<Vec3> normals;
  Vec3 line;
  std::vector<Bound> bounds;
};

struct Certificate {
  std::vector<std::string> contacts;
  // Over certified regions ("direction_set": "certified"): each contact's region, the
  // directions array at "regions.<id>", checked like a certified region's.
  bool certified = false;
  const Json* regions = nullptr;
  bool small_time_accessible = false, accessible = false, controllable = false, stlc = false;
  Witness controllability, stlc_witness;
};

std::string at(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }
std::string at(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

const Json& field(const Json& obj, const std::string& key, const std::string& path) {
  if (obj.type != Json::Type::kObject) malformed(path + ": expected an object, got " + describe(obj.type));
  const Json* j = obj.find(key);
  if (!j) malformed(at(path, key) + ": required field is missing");
  return *j;
}

void only_keys(const Json& obj, const std::string& path, const std::set<std::string>& allowed) {
  for (const auto& m : obj.members)
    if (!allowed.count(m.first)) malformed(at(path, m.first) + ": unknown field");
}

const Json& typed(const Json& j, Json::Type t, const std::string& path) {
  if (j.type != t) malformed(path + ": expected " + describe(t) + ", got " + describe(j.type));
  return j;
}

std::string string_at(const Json& obj, const std::string& key, const std::string& path) {
  return typed(field(obj, key, path), Json::Type::kString, at(path, key)).text;
}

// Certificate numbers are strings holding exact rationals.
Q rational(const Json& j, const std::string& path) {
  typed(j, Json::Type::kString, path);
  return exact_number(j.text, path);
}

Vec3 vec3(const Json& j, const std::string& path) {
  typed(j, Json::Type::kArray, path);
  if (j.items.size() != 3) malformed(path + ": expected 3 numbers");
  return {rational(j.items[0], at(path, 0)), rational(j.items[1], at(path, 1)), rational(j.items[2], at(path, 2))};
}

Direction direction(const Json& j, const std::string& path) {
  typed(j, Json::Type::kObject, path);
  only_keys(j, path, {"contact", "v"});
  return {path, string_at(j, "contact", path), vec3(field(j, "v", path), at(path, "v"))};
}

// Over certified regions (`certified`) a bound has no multipliers: it is checked on each
// listed direction of the contact's region.
std::vector<Bound> bounds(const Json& w, const std::string& path, bool certified) {
  const std::string bpath = at(path, "bounds");
  const Json& arr = typed(field(w, "bounds", path), Json::Type::kArray, bpath);
  std::vector<Bound> out;
  for (std::size_t i = 0; i < arr.items.size(); ++i) {
    const std::string p = at(bpath, i);
    const Json& b = typed(arr.items[i], Json::Type::kObject, p);
    if (certified)
      only_keys(b, p, {"contact", "normal"});
    else
      only_keys(b, p, {"contact", "normal", "multipliers"});
    Bound bound{p, string_at(b, "contact", p), vec3(field(b, "normal", p), at(p, "normal")), {}};
    if (certified) {
      bound.has_multipliers = false;
      out.push_back(bound);
      continue;
    }
    const std::string mpath = at(p, "multipliers");
    for (const auto& m : typed(field(b, "multipliers", p), Json::Type::kObject, mpath).members) {
      std::size_t k = 0;
      while (k < kLabels.size() && m.first != kLabels[k]) ++k;
      if (k == kLabels.size()) malformed(at(mpath, m.first) + ": unknown half-space label");
      bound.multipliers[k] = rational(m.second, at(mpath, m.first));
    }
    out.push_back(bound);
  }
  return out;
}

std::vector<Vec3> normals(const Json& w, const std::string& path, std::size_t count) {
  const std::string npath = at(path, "normals");
  const Json& arr = typed(field(w, "normals", path), Json::Type::kArray, npath);
  if (arr.items.size() != count) malformed(npath + ": expected " + std::to_string(count) + " normals");
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < count; ++i) out.push_back(vec3(arr.items[i], at(npath, i)));
  return out;
}

void reason(const Json& w, const std::string& path, const std::set<std::string>& allowed) {
  if (!allowed.count(string_at(w, "reason", path))) malformed(at(path, "reason") + ": unknown reason");
}

Witness witness(const Json& root, const std::string& section, bool certified) {
  const Json& w = typed(field(root, section, ""), Json::Type::kObject, section);
  Witness out;
  out.section = section;
  out.kind = string_at(w, "kind", section);
  const std::string& k = out.kind;
  if (section == "controllability" && k == "pair") {
    only_keys(w, section, {"kind", "v1", "v2"});
    out.directions.push_back(direction(field(w, "v1", section), at(section, "v1")));
    out.directions.push_back(direction(field(w, "v2", section), at(section, "v2")));
  } else if (section == "controllability" && k == "translations_only") {
    only_keys(w, section, {"kind", "reason", "bounds"});
    reason(w, section, {"empty", "translations_only"});
    out.bounds = bounds(w, section, certified);
  } else if (k == "one_line") {
    only_keys(w, section, {"kind", "reason", "line", "normals", "bounds"});
    reason(w, section, {"empty", "one_direction", "one_antipodal_pair"});
    // "line": [u] (an array holding the vector); the bare vector u is accepted too.
    const Json& line = typed(field(w, "line", section), Json::Type::kArray, at(section, "line"));
    if (line.items.size() == 1) out.line = vec3(line.items[0], at(at(section, "line"), 0));
    else out.line = vec3(line, at(section, "line"));
    out.normals = normals(w, section, 2);
    out.bounds = bounds(w, section, certified);
  } else if (section == "stlc" && k == "opposite_pairs") {
    only_keys(w, section, {"kind", "directions", "pairs"});
    const std::string dpath = at(section, "directions");
    const Json& dirs = typed(field(w, "directions", section), Json::Type::kArray, dpath);
    if (dirs.items.empty() || dirs.items.size() > 5) malformed(dpath + ": expected 1 to 5 directions");
    for (std::size_t i = 0; i < dirs.items.size(); ++i) out.directions.push_back(direction(dirs.items[i], at(dpath, i)));
    const std::string ppath = at(section, "pairs");
    const Json& pairs = typed(field(w, "pairs", section), Json::Type::kArray, ppath);
    if (pairs.items.size() != 2) malformed(ppath + ": expected 2 pairs");
    for (std::size_t i = 0; i < 2; ++i) {
      const std::string p = at(ppath, i);
      typed(pairs.items[i], Json::Type::kObject, p);
      only_keys(pairs.items[i], p, {"plus", "minus"});
      std::array<std::vector<Q>, 2> pm;
      for (int s = 0; s < 2; ++s) {
        const char* key = s == 0 ? "plus" : "minus";
        const Json& coef = typed(field(pairs.items[i], key, p), Json::Type::kArray, at(p, key));
        if (coef.items.size() != dirs.items.size())
          malformed(at(p, key) + ": expected one coefficient per direction (" + std::to_string(dirs.items.size()) + ")");
        for (std::size_t j = 0; j < coef.items.size(); ++j) pm[s].push_back(rational(coef.items[j], at(at(p, key), j)));
      }
      out.pairs.push_back(pm);
    }
  } else if (section == "stlc" && (k == "two_normals" || k == "one_sense")) {
    only_keys(w, section, {"kind", "normals", "bounds"});
    out.normals = normals(w, section, k == "two_normals" ? 2 : 1);
    out.bounds = bounds(w, section, certified);
  } else {
    malformed(at(section, "kind") + ": unknown witness kind \"" + k + "\"");
  }
  return out;
}

bool claim(const Json& claims, const char* key) {
  return typed(field(claims, key, "claims"), Json::Type::kBool, at("claims", key)).boolean;
}

std::vector<std::string> contact_ids(const Json& root) {
  const Json& contacts = typed(field(root, "contacts", ""), Json::Type::kArray, "contacts");
  if (contacts.items.empty()) malformed("contacts: the contact set must not be empty");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < contacts.items.size(); ++i)
    out.push_back(typed(contacts.items[i], Json::Type::kString, at("contacts", i)).text);
  return out;
}

// Everything but "format" and "case_fingerprint", which main reads first.
Certificate read_certificate(const Json& root) {
  only_keys(root, "", {"format", "kind", "case", "case_fingerprint", "direction_set", "contacts", "claims",
                       "controllability", "stlc", "regions"});
  Certificate c;
  if (root.find("direction_set")) {
    if (string_at(root, "direction_set", "") != "certified")
      malformed("direction_set: expected \"certified\" (without it the directions are Stable's)");
    c.certified = true;
    c.regions = &typed(field(root, "regions", ""), Json::Type::kObject, "regions");
  } else if (root.find("regions")) {
    malformed("regions: only a certificate with \"direction_set\": \"certified\" has regions");
  }
  c.contacts = contact_ids(root);
  const Json& claims = typed(field(root, "claims", ""), Json::Type::kObject, "claims");
  only_keys(claims, "claims", {"small_time_accessible", "accessible", "controllable", "stlc"});
  c.small_time_accessible = claim(claims, "small_time_accessible");
  c.accessible = claim(claims, "accessible");
  c.controllable = claim(claims, "controllable");
  c.stlc = claim(claims, "stlc");
  c.controllability = witness(root, "controllability", c.certified);
  c.stlc_witness = witness(root, "stlc", c.certified);
  return c;
}

// ---------------------------------------------------------------- the checks

// "stlc: directions[2]" for the path "stlc.directions[2]".
std::string where(const std::string& section, const std::string& path) {
  return section + ": " + (path.rfind(section + ".", 0) == 0 ? path.substr(section.size() + 1) : path);
}

// The contact set of a certificate: known contacts of the case of the certificate's
// kind (line, or point-type), each once, in case order; `geometry` of each, by id.
template <class Geometry, class Make>
std::map<std::string, Geometry> contact_set(const Case& c, const std::vector<std::string>& ids, bool line_set,
                                            Make make) {
  std::map<std::string, Geometry> out;
  std::size_t last = 0;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const std::string& id = ids[i];
    const std::string here = "contacts[" + std::to_string(i) + "]: ";
    const CaseContact* k = c.find(id);
    if (!k) refuted(here + "the case has no contact \"" + id + "\"");
    if (line_set && !k->is_line())
      refuted(here + "\"" + id + "\" is a point contact; the set holds line contacts only");
    if (!line_set && k->is_line())
      refuted(here + "\"" + id + "\" is a line contact; a point certificate's set holds point-type contacts only");
    if (out.count(id)) refuted(here + "\"" + id + "\" is listed twice");
    const std::size_t pos = static_cast<std::size_t>(k - c.contacts.data());
    if (i > 0 && pos < last) refuted(here + "\"" + id + "\" is not in case order");
    last = pos;
    out.emplace(id, make(*k));
  }
  return out;
}

// The line geometry of a case's contacts, by position in the case, computed when first
// needed: the certificates of one part share it (--batch). A contact whose geometry
// is refuted is not kept, so it is refuted again each time.
using LineGeometryCache = std::map<std::size_t, LineGeometry>;

class Verifier {
 public:
  Verifier(const Case& c, const Certificate& cert, LineGeometryCache& cache) : case_(c), cert_(cert), cache_(cache) {}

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
        generators_[id] = check_region_directions(*r, "regions." + id, case_, *case_.find(id));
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
  const Certificate& cert_;
  LineGeometryCache& cache_;  // the case's, shared by the certificates of one part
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

// ---------------------------------------------------------------- point-contact certificates

// {"contact": id, "at": [x, y], "force": [fx, fy]}, slider frame.
struct Force {
  std::string path, contact;
  Vec2 at, f;
};

struct PointWitness {
  std::string section, kind;
  std::vector<Force> forces;  // force_pair: f1, f2; opposite_force_pairs: plus, minus, plus, minus
  std::vector<Force> spin;    // opposite_force_pairs, when given
  bool has_spin = false;
  Vec3 line;                  // one_line
  std::string sense;          // one_sense: "ccw" or "cw"
};

struct PointCertificate {
  std::vector<std::string> contacts;
  bool controllable = false;
  std::optional<bool> stlc;  // null: undetermined
  PointWitness controllability, stlc_witness;
};

Vec2 vec2(const Json& j, const std::string& path) {
  typed(j, Json::Type::kArray, path);
  if (j.items.size() != 2) malformed(path + ": expected 2 numbers [x, y]");
  return {rational(j.items[0], at(path, 0)), rational(j.items[1], at(path, 1))};
}

Force force(const Json& j, const std::string& path) {
  typed(j, Json::Type::kObject, path);
  only_keys(j, path, {"contact", "at", "force"});
  return {path, string_at(j, "contact", path), vec2(field(j, "at", path), at(path, "at")),
          vec2(field(j, "force", path), at(path, "force"))};
}

std::vector<Force> forces(const Json& arr, const std::string& path, std::size_t count) {
  typed(arr, Json::Type::kArray, path);
  if (arr.items.size() != count) malformed(path + ": expected " + std::to_string(count) + " forces");
  std::vector<Force> out;
  for (std::size_t i = 0; i < count; ++i) out.push_back(force(arr.items[i], at(path, i)));
  return out;
}

PointWitness point_witness(const Json& root, const std::string& section) {
  const Json& w = typed(field(root, section, ""), Json::Type::kObject, section);
  PointWitness out;
  out.section = section;
  out.kind = string_at(w, "kind", section);
  const std::string& k = out.kind;
  if (section == "controllability" && k == "force_pair") {
    only_keys(w, section, {"kind", "f1", "f2"});
    out.forces.push_back(force(field(w, "f1", section), at(section, "f1")));
    out.forces.push_back(force(field(w, "f2", section), at(section, "f2")));
  } else if (k == "pure_only" || (section == "stlc" && k == "undetermined")) {
    only_keys(w, section, {"kind"});
  } else if (k == "one_line") {
    only_keys(w, section, {"kind", "line"});
    // "line": [u] (an array holding the vector); the bare vector u is accepted too, as
    // for line certificates.
    const Json& line = typed(field(w, "line", section), Json::Type::kArray, at(section, "line"));
    if (line.items.size() == 1) out.line = vec3(line.items[0], at(at(section, "line"), 0));
    else out.line = vec3(line, at(section, "line"));
  } else if (section == "stlc" && k == "opposite_force_pairs") {
    only_keys(w, section, {"kind", "pairs", "spin"});
    const std::string ppath = at(section, "pairs");
    const Json& pairs = typed(field(w, "pairs", section), Json::Type::kArray, ppath);
    if (pairs.items.size() != 2) malformed(ppath + ": expected 2 pairs");
    for (std::size_t i = 0; i < 2; ++i) {
      const std::string p = at(ppath, i);
      typed(pairs.items[i], Json::Type::kObject, p);
      only_keys(pairs.items[i], p, {"plus", "minus"});
      out.forces.push_back(force(field(pairs.items[i], "plus", p), at(p, "plus")));
      out.forces.push_back(force(field(pairs.items[i], "minus", p), at(p, "minus")));
    }
    if (const Json* spin = w.find("spin")) {
      out.has_spin = true;
      out.spin = forces(*spin, at(section, "spin"), 2);
    }
  } else if (section == "stlc" && k == "one_sense") {
    only_keys(w, section, {"kind", "sense"});
    out.sense = string_at(w, "sense", section);
    if (out.sense != "ccw" && out.sense != "cw") malformed(at(section, "sense") + ": expected \"ccw\" or \"cw\"");
  } else {
    malformed(at(section, "kind") + ": unknown witness kind \"" + k + "\" for a point certificate");
  }
  return out;
}

// Everything but "format", "kind" and "case_fingerprint", which main reads first.
PointCertificate read_point_certificate(const Json& root) {
  only_keys(root, "", {"format", "kind", "case", "case_fingerprint", "contacts", "claims", "controllability", "stlc"});
  PointCertificate c;
  c.contacts = contact_ids(root);
  const Json& claims = typed(field(root, "claims", ""), Json::Type::kObject, "claims");
  only_keys(claims, "claims", {"controllable", "stlc"});
  c.controllable = claim(claims, "controllable");
  const Json& stlc = field(claims, "stlc", "claims");
  if (stlc.type == Json::Type::kBool) c.stlc = stlc.boolean;
  else if (stlc.type != Json::Type::kNull)
    malformed("claims.stlc: expected a boolean or null, got " + std::string(describe(stlc.type)));
  c.controllability = point_witness(root, "controllability");
  c.stlc_witness = point_witness(root, "stlc");
  return c;
}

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

// ---------------------------------------------------------------- files and the command

// The whole file, by plain reads: --batch reads two files per certificate, and a stream's
// buffers cost more than the reading. A file of more than max_bytes is malformed (found
// before reading for a regular file, while reading for others).
void slurp_into(const std::string& path, std::string* text, std::size_t max_bytes) {
  auto too_large = [&] {
    return Failure(kMalformed, "malformed: " + path + ": the file is larger than " + std::to_string(max_bytes >> 20) +
                                   " MiB, the checker's limit");
  };
  // Opened without waiting (a named pipe with no writer would block the open), then
  // read as usual (a regular file reads the same either way, so only other files have the
  // flag cleared).
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) throw Failure(kMalformed, "malformed: " + path + ": cannot open the file");
  struct stat st {};
  const bool regular = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
  if (!regular) {
    const int flags = ::fcntl(fd, F_GETFL);
    if (flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) < 0) {
      ::close(fd);
      throw Failure(kMalformed, "malformed: " + path + ": cannot read the file");
    }
  }
  // Read straight into the string, sized by fstat (and grown if the file is longer).
  std::size_t size = 0;
  if (regular && st.st_size > 0) size = static_cast<std::size_t>(st.st_size);
  if (size > max_bytes) {
    ::close(fd);
    throw too_large();
  }
  text->resize(size + 1);
  std::size_t have = 0;
  for (;;) {
    if (have == text->size()) text->resize(2 * text->size() + 4096);
    const ssize_t got = ::read(fd, &(*text)[have], text->size() - have);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) {
      ::close(fd);
      text->clear();
      throw Failure(kMalformed, "malformed: " + path + ": cannot read the file");
    }
    if (got == 0) break;
    have += static_cast<std::size_t>(got);
    if (have > max_bytes) {
      ::close(fd);
      text->clear();
      throw too_large();
    }
  }
  ::close(fd);
  text->resize(have);
}

std::string slurp(const std::string& path, std::size_t max_bytes) {
  std::string text;
  slurp_into(path, &text, max_bytes);
  return text;
}

// Runs f; a malformed-input failure gets the file name after "malformed: ".
template <class F>
auto in_file(const std::string& file, F f) -> decltype(f()) {
  try {
    return f();
  } catch (const JsonError& e) {
    throw Failure(kMalformed, "malformed: " + file + ": invalid JSON: " + e.what());
  } catch (const Failure& e) {
    const std::string m = e.what(), prefix = "malformed: ";
    if (e.code != kMalformed || m.compare(0, prefix.size(), prefix) != 0) throw;
    throw Failure(kMalformed, prefix + file + ": " + m.substr(prefix.size()));
  }
}

Case load_case(const std::string& path) {
  const std::string text = slurp(path, kMaxCaseFileBytes);
  return in_file(path, [&] { return read_case(parse_json(text)); });
}

// ---------------------------------------------------------------- adversary refutations
//
// docs/certificates.md, "Refutations": `pushcert probe --json` on a refuted direction is
// a certificate that some support distribution with the case's COF makes sticking
// impossible for direction v at a line contact: finitely many support points p_i of the
// support region with weights w_i >= 0, sum 1, sum w_i p_i = 0 (the COF), and a
// half-space n . w >= 0 of wrench space containing the contact's composite friction
// cone F with n . f(v) < 0, where f(v) = sum w_i (u_i, p_i x u_i) / |u_i| and u_i the
// velocity of p_i. The sign of a sum of square roots is decided by exact squaring.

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

// The last case that --batch read: the case file's bytes, the case read from them, its
// fingerprint and its contacts' line geometry (each once computed). A case is reused
// only for a file whose bytes are exactly these (compared in full, not by a hash),
// whatever its path, so every verdict is the one a fresh run gives; a case that fails to
// read is never kept. The certificates of one part, checked one after the other, share
// one reading of their case and one computation of each contact's half-spaces.
struct CaseMemo {
  std::string text;
  std::string buffer;  // the case file just read, its storage reused from one read to the next
  std::optional<Case> c;
  std::optional<std::string> fingerprint;
  LineGeometryCache lines;
};

// check() once both files are read: the certificate parsed into `root`, the case's bytes
// in m.buffer. The paths name the files in messages.
int check_read(const std::string& cert_path, const Json& root, const std::string& case_path, std::ostream& out,
               CaseMemo& m) {
  std::string& case_text = m.buffer;
  if (!m.c || m.text != case_text) {
    m.c.reset();
    m.fingerprint.reset();
    m.lines.clear();
    m.c = in_file(case_path, [&] { return read_case(parse_json(case_text)); });
    m.text.swap(case_text);
  }
  const Case& c = *m.c;
  const std::string fingerprint = in_file(cert_path, [&] {
    typed(root, Json::Type::kObject, "(certificate)");
    if (string_at(root, "format", "") != "pushcert-certificate-v1")
      malformed("format: expected \"pushcert-certificate-v1\"");
    return string_at(root, "case_fingerprint", "");
  });
  if (!m.fingerprint) m.fingerprint = sha256_hex(canonical_text(c));
  const std::string& expected = *m.fingerprint;
  if (fingerprint != expected)
    throw Failure(kWrongCase, "wrong case: " + cert_path + ": the certificate's case_fingerprint " + fingerprint +
                                  " is not " + expected + ", the fingerprint of " + case_path);
  const std::string name = in_file(cert_path, [&] { return string_at(root, "case", ""); });
  if (name != c.name)
    throw Failure(kWrongCase, "wrong case: " + cert_path + ": the certificate names case \"" + name + "\", " + case_path +
                                  " is \"" + c.name + "\"");
  const std::string kind = in_file(cert_path, [&] {
    const Json* k = root.find("kind");
    if (!k) return std::string("line");
    const std::string text = typed(*k, Json::Type::kString, "kind").text;
    if (text != "line" && text != "point" && text != "refutation" && text != "certified_region")
      malformed("kind: expected \"line\", \"point\", \"refutation\" or \"certified_region\"");
    return text;
  });
  auto set_text = [](const std::vector<std::string>& ids) {
    std::string set;
    for (const std::string& id : ids) set += (set.empty() ? "" : ",") + id;
    return "{" + set + "}";
  };
  if (kind == "refutation") return in_file(cert_path, [&] { return check_refutation(root, c, out); });
  if (kind == "certified_region") return in_file(cert_path, [&] { return check_certified_region(root, c, out); });
  if (kind == "point") {
    const PointCertificate cert = in_file(cert_path, [&] { return read_point_certificate(root); });
    PointVerifier(c, cert).run();
    if (cert.stlc)
      out << "pushcert-check: all 2 claims established for " << c.name << " " << set_text(cert.contacts)
                << " (point contacts)\n";
    else
      out << "pushcert-check: 1 claim established for " << c.name << " " << set_text(cert.contacts)
                << " (point contacts; stlc undetermined, nothing to check)\n";
    return kOk;
  }
  const Certificate cert = in_file(cert_path, [&] { return read_certificate(root); });
  Verifier(c, cert, m.lines).run();
  out << "pushcert-check: all 4 claims established for " << c.name << " " << set_text(cert.contacts) << "\n";
  return kOk;
}

// Checks one certificate against its case; prints the verdict line on `out` and returns
// kOk, or throws Failure (or another exception, see failure_line). `memo` (--batch only,
// else null) may hold the case of the previous check.
int check(const std::string& cert_path, const std::string& case_path, std::ostream& out, CaseMemo* memo = nullptr) {
  const std::string cert_text = slurp(cert_path, kMaxCertificateFileBytes);
  const Json root = in_file(cert_path, [&] { return parse_json(cert_text); });
  CaseMemo fresh;
  CaseMemo& m = memo ? *memo : fresh;
  slurp_into(case_path, &m.buffer, kMaxCaseFileBytes);
  return check_read(cert_path, root, case_path, out, m);
}

void print_halfspaces(const Case& c) {
  for (const CaseContact& k : c.contacts) {
    if (!k.is_line()) continue;
    const LineGeometry g = line_geometry(c, k);
    std::cout << "contact " << k.id << " a " << str(g.a.x) << " " << str(g.a.y) << " b " << str(g.b.x) << " "
              << str(g.b.y) << " n " << str(g.n.x) << " " << str(g.n.y) << "\n";
    for (const Band& b : g.bands)
      std::cout << "band " << k.id << " " << b.source << " " << str(b.d.x) << " " << str(b.d.y) << " " << str(b.low)
                << " " << str(b.high) << " " << (b.ccw_low ? "low" : "high") << "\n";
    for (std::size_t i = 0; i < 8; ++i)
      std::cout << "halfspace " << k.id << " " << kLabels[i] << " " << str(g.halfspaces[i][0]) << " "
                << str(g.halfspaces[i][1]) << " " << str(g.halfspaces[i][2]) << "\n";
  }
}

void print_generators(const Case& c) {
  for (const CaseContact& k : c.contacts) {
    if (k.is_line()) continue;
    const PointGeometry geometry = point_geometry(c, k);
    if (geometry.disk_boundary)
      std::cout << "no_generators " << k.id << " (a disk's boundary" << (geometry.pure_disk ? ", pure only" : "") << ")\n";
    for (const Vec3& g : geometry.generators)
      std::cout << "generator " << k.id << " " << str(g[0]) << " " << str(g[1]) << " " << str(g[2]) << "\n";
  }
}

// The line a failed check prints on stderr (without its newline) and its exit code, for
// the exception being handled: what main reports for a run on one certificate, and what
// --batch reports for each line.
int failure_line(std::string* line) {
  try {
    throw;
  } catch (const Failure& f) {
    *line = std::string("pushcert-check: ") + f.what();
    return f.code;
  } catch (const std::bad_alloc&) {
    *line = "pushcert-check: malformed: out of memory while reading or checking";
  } catch (const std::exception& e) {
    *line = std::string("pushcert-check: malformed: cannot be checked: ") + e.what();
  } catch (...) {
    *line = "pushcert-check: malformed: cannot be checked";
  }
  return kMalformed;
}

// One certificate checked as `pushcert-check CERT CASE` checks it: its exit code, and
// through *line the line that run prints (stdout on success, stderr otherwise) without
// its final newline. `memo`: see CaseMemo.
int verdict(const std::string& cert_path, const std::string& case_path, CaseMemo* memo, std::string* line) {
  std::ostringstream out;
  int code = kOk;
  try {
    code = check(cert_path, case_path, out, memo);
    *line = out.str();
  } catch (...) {
    code = failure_line(line);
  }
  while (!line->empty() && line->back() == '\n') line->pop_back();
  return code;
}

// --batch LIST: each line of LIST ("-": standard input) names a certificate and its case,
// "CERTIFICATE<TAB>CASE", or "CERTIFICATE CASE" with exactly one space when there is no
// tab. For each line, in order, one line on stdout: the exit code the one-at-a-time run
// would have, a space, and the line it would print; flushed at once, so a client can send
// one request and wait for its answer. A line naming no two paths gets code 1 (bad
// usage). Line breaks inside a message (a contact id may hold one) become spaces, so each
// verdict is one line. Only the last case read is kept from one line to the next, and
// only for a case file of the very same bytes (CaseMemo). Returns the largest
// code of all lines (0: every certificate established), or 1 if LIST cannot be read.
int run_batch(const std::string& list) {
  std::ifstream file;
  if (list != "-") {
    file.open(list, std::ios::binary);
    if (!file) {
      std::cerr << "pushcert-check: " << list << ": cannot open the list\n";
      return kUsage;
    }
  }
  std::istream& in = list == "-" ? std::cin : file;
  int worst = kOk;
  CaseMemo memo;
  std::string request;
  for (std::size_t number = 1; std::getline(in, request); ++number) {
    if (!request.empty() && request.back() == '\r') request.pop_back();
    const std::size_t tab = request.find('\t');
    const std::size_t space = request.find(' ');
    const bool one_space = space != std::string::npos && request.find(' ', space + 1) == std::string::npos;
    const std::size_t split = tab != std::string::npos ? tab : one_space ? space : std::string::npos;
    std::string line;
    int code = kUsage;
    if (split == std::string::npos || split == 0 || split + 1 == request.size() ||
        request.find('\t', split + 1) != std::string::npos) {
      line = "pushcert-check: bad usage: " + list + " line " + std::to_string(number) +
             ": expected CERTIFICATE and CASE separated by a tab (or by the line's only space)";
    } else {
      code = verdict(request.substr(0, split), request.substr(split + 1), &memo, &line);
    }
    std::replace(line.begin(), line.end(), '\n', ' ');
    std::replace(line.begin(), line.end(), '\r', ' ');
    std::cout << code << " " << line << "\n" << std::flush;
    worst = std::max(worst, code);
  }
  if (in.bad()) {
    std::cerr << "pushcert-check: " << list << ": cannot read the list\n";
    return std::max(worst, static_cast<int>(kUsage));
  }
  return worst;
}

const char* kUsageText =
    "usage: pushcert-check CERT.json CASE.json\n"
    "       pushcert-check --batch LIST   (LIST: lines \"CERT.json<TAB>CASE.json\"; - for stdin)\n"
    "       pushcert-check --canonical CASE.json | --fingerprint CASE.json | --halfspaces CASE.json\n"
    "       pushcert-check --generators CASE.json\n"
    "       pushcert-check --sha256 FILE\n"
    "exit: 0 established, 1 bad usage, 2 malformed, 3 refuted, 4 wrong case\n"
    "--batch prints \"CODE MESSAGE\" per line and exits with the largest CODE\n";

int run(int argc, char** argv) {
  const std::string first = argc > 1 ? argv[1] : "";
  if (argc == 2 && (first == "--help" || first == "-h")) {
    std::cout << kUsageText;
    return kOk;
  }
  if (argc == 3 && first == "--batch") return run_batch(argv[2]);
  if (argc == 3 && first == "--sha256") {
    std::cout << sha256_hex(slurp(argv[2], static_cast<std::size_t>(-1))) << "\n";
    return kOk;
  }
  if (argc == 3 && (first == "--canonical" || first == "--fingerprint" || first == "--halfspaces" ||
                    first == "--generators")) {
    const Case c = load_case(argv[2]);
    if (first == "--canonical") std::cout << canonical_text(c);
    if (first == "--fingerprint") std::cout << sha256_hex(canonical_text(c)) << "\n";
    if (first == "--halfspaces") print_halfspaces(c);
    if (first == "--generators") print_generators(c);
    return kOk;
  }
  if (argc != 3 || first.rfind("-", 0) == 0 || std::string(argv[2]).rfind("-", 0) == 0) {
    std::cerr << kUsageText;
    return kUsage;
  }
  return check(argv[1], argv[2], std::cout);
}

}  // namespace

int run_command_line(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (...) {
    std::string line;
    const int code = failure_line(&line);
    std::cerr << line << "\n";
    return code;
  }
}

int verdict_of_texts(const std::string& cert_name, const std::string& cert_text, const std::string& case_name,
                     const std::string& case_text, std::string* line) {
  std::ostringstream out;
  int code = kOk;
  try {
    const Json root = in_file(cert_name, [&] { return parse_json(cert_text); });
    CaseMemo m;
    m.buffer = case_text;
    code = check_read(cert_name, root, case_name, out, m);
    *line = out.str();
  } catch (...) {
    code = failure_line(line);
  }
  while (!line->empty() && line->back() == '\n') line->pop_back();
  return code;
}

}  // namespace check
