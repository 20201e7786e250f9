#include "reports/certificate_json.h"

#include "reports/json_text.h"
#include "reports/sha256.h"

#include "reports/stable_json.h"

namespace pushcert {

using nlohmann::ordered_json;

namespace {

// The certificate is written as text (JsonText) and parsed when a document is wanted:
// one definition of its layout, and a batch writes thousands without building trees.

void exact(JsonText& out, const Rational& q) { out.string(to_string(q)); }

void exact(JsonText& out, const Vec3& v) { out.strings({to_string(v.x), to_string(v.y), to_string(v.z)}); }

void direction(JsonText& out, const Case& c, const SetDirection& d) {
  out.begin_object();
  out.key("contact");
  out.string(c.contacts[d.contact].id);
  out.key("v");
  exact(out, d.v);
  out.end_object();
}

void normals(JsonText& out, const std::vector<Vec3>& ns) {
  out.begin_array();
  for (const Vec3& n : ns) {
    out.element();
    exact(out, n);
  }
  out.end_array();
}

void bounds(JsonText& out, const Case& c, const std::vector<ContactStable>& stable,
            const std::vector<ConeBound>& bs) {
  out.begin_array();
  for (const ConeBound& b : bs) {
    out.element();
    out.begin_object();
    out.key("contact");
    out.string(c.contacts[b.contact].id);
    out.key("normal");
    exact(out, b.normal);
    out.key("multipliers");
    out.begin_object();
    const std::vector<StableConstraint>& cs = stable[b.contact].region->constraints;
    for (std::size_t j = 0; j < cs.size(); ++j)
      if (sign(b.multipliers[j]) != 0) {
        out.key(cs[j].label());
        exact(out, b.multipliers[j]);
      }
    out.end_object();
    out.end_object();
  }
  out.end_array();
}

void coefficients(JsonText& out, const std::vector<Rational>& x) {
  std::vector<std::string> items;
  items.reserve(x.size());
  for (const Rational& q : x) items.push_back(to_string(q));
  out.strings(items);
}

void controllability(JsonText& out, const Case& c, const std::vector<ContactStable>& stable,
                     const ControllabilityWitness& w) {
  using K = ControllabilityWitness::Kind;
  out.begin_object();
  out.key("kind");
  switch (w.kind) {
    case K::kPair:
      out.string("pair");
      out.key("v1");
      direction(out, c, w.v1);
      out.key("v2");
      direction(out, c, w.v2);
      break;
    case K::kTranslationsOnly:
      out.string("translations_only");
      out.key("reason");
      out.string(w.reason);
      out.key("bounds");
      bounds(out, c, stable, w.bounds);
      break;
    case K::kOneLine:
      out.string("one_line");
      out.key("reason");
      out.string(w.reason);
      out.key("line");
      exact(out, w.line);
      out.key("normals");
      normals(out, w.normals);
      out.key("bounds");
      bounds(out, c, stable, w.bounds);
      break;
  }
  out.end_object();
}

void stlc(JsonText& out, const Case& c, const std::vector<ContactStable>& stable, const StlcWitness& w) {
  using K = StlcWitness::Kind;
  out.begin_object();
  out.key("kind");
  if (w.kind == K::kOppositePairs) {
    out.string("opposite_pairs");
    out.key("directions");
    out.begin_array();
    for (const SetDirection& d : w.directions) {
      out.element();
      direction(out, c, d);
    }
    out.end_array();
    out.key("pairs");
    out.begin_array();
    for (const StlcWitness::Pair& p : w.pairs) {
      out.element();
      out.begin_object();
      out.key("plus");
      coefficients(out, p.plus);
      out.key("minus");
      coefficients(out, p.minus);
      out.end_object();
    }
    out.end_array();
  } else {
    out.string(w.kind == K::kTwoNormals ? "two_normals" : "one_sense");
    out.key("normals");
    normals(out, w.normals);
    out.key("bounds");
    bounds(out, c, stable, w.bounds);
  }
  out.end_object();
}

ordered_json ids_json(const Case& c, const std::vector<std::size_t>& contacts) {
  ordered_json ids = ordered_json::array();
  for (std::size_t i : contacts) ids.push_back(c.contacts[i].id);
  return ids;
}

}  // namespace

std::string certificate_text(const Case& c, const std::vector<ContactStable>& stable, const SetVerdicts& v) {
  JsonText out;
  out.begin_object();
  out.key("format");
  out.string("pushcert-certificate-v1");
  out.key("case");
  out.string(c.name);
  out.key("case_fingerprint");
  out.string(c.fingerprint);
  out.key("contacts");
  std::vector<std::string> ids;
  for (std::size_t i : v.contacts) ids.push_back(c.contacts[i].id);
  out.strings(ids);
  out.key("claims");
  out.begin_object();
  for (const char* claim : {"small_time_accessible", "accessible", "controllable"}) {
    out.key(claim);
    out.boolean(v.controllable);
  }
  out.key("stlc");
  out.boolean(v.stlc);
  out.end_object();
  out.key("controllability");
  controllability(out, c, stable, v.controllability);
  out.key("stlc");
  stlc(out, c, stable, v.stlc_witness);
  out.end_object();
  return out.take();
}

ordered_json certificate_json(const Case& c, const std::vector<ContactStable>& stable, const SetVerdicts& v) {
  return ordered_json::parse(certificate_text(c, stable, v));
}

ordered_json set_verdicts_json(const Case& c, const std::vector<ContactStable>& stable, const SetVerdicts& v) {
  return {{"contacts", ids_json(c, v.contacts)},
          {"small_time_accessible", v.controllable},
          {"controllable", v.controllable},
          {"stlc", v.stlc},
          {"theorems",
           {{"theorem5", {{"holds", !v.theorems.theorem5_contacts.empty()},
                          {"contacts", ids_json(c, v.theorems.theorem5_contacts)}}},
            {"theorem7", {{"holds", v.theorems.theorem7}}}}},
          {"certificate", certificate_json(c, stable, v)}};
}

namespace {

ordered_json push_json(const Case& c, const ForcePush& p) {
  return {{"contact", c.contacts[p.contact].id}, {"at", exact_json(p.at)}, {"force", exact_json(p.force)}};
}

ordered_json point_controllability_json(const Case& c, const PointSetVerdicts& v) {
  using K = PointSetVerdicts::ControlKind;
  switch (v.control_kind) {
    case K::kForcePair:
      return {{"kind", "force_pair"}, {"f1", push_json(c, v.f1)}, {"f2", push_json(c, v.f2)}};
    case K::kPureOnly:
      return {{"kind", "pure_only"}};
    case K::kOneLine:
      return {{"kind", "one_line"}, {"line", exact_json(v.line)}};
  }
  return {};
}

ordered_json point_stlc_json(const Case& c, const PointSetVerdicts& v) {
  using K = PointSetVerdicts::StlcKind;
  switch (v.stlc_kind) {
    case K::kOppositePairs: {
      ordered_json pairs = ordered_json::array();
      for (const auto& p : v.pairs) pairs.push_back({{"plus", push_json(c, p.plus)}, {"minus", push_json(c, p.minus)}});
      ordered_json out{{"kind", "opposite_force_pairs"}, {"pairs", pairs}};
      if (!v.spin.empty()) out["spin"] = ordered_json::array({push_json(c, v.spin[0]), push_json(c, v.spin[1])});
      return out;
    }
    case K::kPureOnly:
      return {{"kind", "pure_only"}};
    case K::kOneSense:
      return {{"kind", "one_sense"}, {"sense", v.ccw_only ? "ccw" : "cw"}};
    case K::kOneLine:
      return {{"kind", "one_line"}, {"line", exact_json(v.line)}};
    case K::kUndetermined:
      return {{"kind", "undetermined"}};
  }
  return {};
}

ordered_json optional_bool(const std::optional<bool>& b) { return b ? ordered_json(*b) : ordered_json(nullptr); }

}  // namespace

ordered_json point_certificate_json(const Case& c, const PointSetVerdicts& v) {
  return {{"format", "pushcert-certificate-v1"},
          {"kind", "point"},
          {"case", c.name},
          {"case_fingerprint", c.fingerprint},
          {"contacts", ids_json(c, v.contacts)},
          {"claims", {{"controllable", v.controllable}, {"stlc", optional_bool(v.stlc)}}},
          {"controllability", point_controllability_json(c, v)},
          {"stlc", point_stlc_json(c, v)}};
}

ordered_json point_set_verdicts_json(const Case& c, const PointSetVerdicts& v) {
  std::vector<std::size_t> theorem2;
  bool theorem3 = false;
  for (std::size_t i : v.contacts) {
    const ContactSpec& s = c.contacts[i];
    theorem3 |= s.type == ContactSpec::Type::kBoundary;
    bool at_vertex = false;
    for (const Vec2& p : c.slider.vertices()) at_vertex |= s.type == ContactSpec::Type::kPoint && p == s.point.at;
    // Theorem 2: any edge; a vertex with friction that is not the COF.
    if (s.type == ContactSpec::Type::kPointEdge || (at_vertex && sign(c.mu) > 0)) theorem2.push_back(i);
  }
  return {{"contacts", ids_json(c, v.contacts)},
          {"kind", "point"},
          {"small_time_accessible", v.controllable},
          {"controllable", v.controllable},
          {"stlc", optional_bool(v.stlc)},
          {"theorems",
           {{"theorem2", {{"holds", !theorem2.empty()}, {"contacts", ids_json(c, theorem2)}}},
            {"theorem3", {{"holds", theorem3}}}}},
          {"certificate", point_certificate_json(c, v)}};
}

ordered_json theorem6_json(const Case& c) {
  ordered_json edges = ordered_json::array();
  const std::size_t h = c.slider.hull_indices().size();
  for (std::size_t i : theorem6_edges(c.slider, c.mu))
    edges.push_back({{"from", exact_json(c.slider.hull_vertex(i))}, {"to", exact_json(c.slider.hull_vertex((i + 1) % h))}});
  return {{"qualifying_hull_edges", edges}, {"hull_edges", h}};
}

namespace {
constexpr std::size_t kMaxLabel = 160;  // a label longer than this is abbreviated
}  // namespace

std::string set_label(const Case& c, const std::vector<std::size_t>& contacts) {
  std::vector<std::string> ids;
  std::string label;
  for (std::size_t i : contacts) {
    std::string id;
    for (char ch : c.contacts[i].id) {
      const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
                      ch == '_' || ch == '-';
      id += ok ? ch : '_';
    }
    label += (label.empty() ? "" : "+") + id;
    ids.push_back(id);
  }
  if (label.size() <= kMaxLabel) return label;
  // Too long for a file name (255 bytes on most file systems, with ".cert.json"): the
  // first and last ids, how many lie between, and a digest of the full label.
  return ids.front() + "+" + std::to_string(ids.size() - 2) + "_more+" + ids.back() + "_" +
         sha256_hex(label).substr(0, 12);
}

}  // namespace pushcert
