#include "reports/region_json.h"

#include <stdexcept>

#include "geometry/velocity.h"
#include "reports/certificate_json.h"
#include "reports/stable_json.h"

namespace pushcert {

namespace {

char letter(RegionClass c) {
  switch (c) {
    case RegionClass::kStable: return 'S';
    case RegionClass::kCertified: return 'C';
    case RegionClass::kStrip: return 'T';
    case RegionClass::kRefuted: return 'R';
    case RegionClass::kUndecided: return 'U';
  }
  return '?';
}

nlohmann::ordered_json class_rows(int grid, const std::vector<RegionClass>& cls) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (int i = grid - 1; i >= 0; --i) {  // top row first, as drawn
    std::string row;
    for (int j = 0; j < grid; ++j) row += letter(cls[static_cast<std::size_t>(i) * grid + j]);
    rows.push_back(row);
  }
  return rows;
}

nlohmann::ordered_json counts(const CertifiedRegion& r) {
  return {{"directions", r.directions}, {"stable", r.stable},       {"certified", r.certified},
          {"strip", r.strip},           {"refuted", r.refuted},     {"undecided", r.undecided},
          {"not_refuted", r.not_refuted}};
}

nlohmann::ordered_json polygon_json(const std::vector<Vec2>& p) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const Vec2& x : p) a.push_back(exact_json(x));
  return a;
}

}  // namespace

const char* direction_kind(const Vec3& v) {
  const int s = sign(v.z);
  return s > 0 ? "ccw" : s < 0 ? "cw" : "translation";
}

nlohmann::ordered_json direction_json(const Vec3& v) {
  nlohmann::ordered_json d;
  d["v"] = exact_json(v);
  d["kind"] = direction_kind(v);
  d["cor"] = sign(v.z) == 0 ? nlohmann::ordered_json(nullptr) : exact_json(rotation_center(v));
  return d;
}

nlohmann::ordered_json region_directions_json(const CertifiedRegion& r) {
  nlohmann::ordered_json dirs = nlohmann::ordered_json::array();
  for (const RegionDirection& d : r.extreme) {
    nlohmann::ordered_json e = direction_json(d.v);
    e["source"] = d.envelope ? "envelope" : "stable";
    if (d.envelope) {
      const EnvelopeCertificate& cert = *d.envelope;
      nlohmann::ordered_json facets = nlohmann::ordered_json::array();
      for (const EnvelopeFacet& f : cert.facets)
        facets.push_back({{"normal", exact_json(f.normal)},
                          {"alpha", exact_json(f.alpha)},
                          {"beta", exact_json(f.beta)},
                          {"tree", f.tree}});
      e["envelope"] = {{"root", {exact_json(cert.x0), exact_json(cert.y0), exact_json(cert.side)}},
                       {"facets", facets}};
    }
    dirs.push_back(e);
  }
  return dirs;
}

nlohmann::ordered_json region_certificate(const Case& c, const std::string& contact, const CertifiedRegion& r) {
  nlohmann::ordered_json doc;
  doc["format"] = "pushcert-certificate-v1";
  doc["kind"] = "certified_region";
  doc["case"] = c.name;
  doc["case_fingerprint"] = c.fingerprint;
  doc["contact"] = contact;
  doc["directions"] = region_directions_json(r);
  doc["counts"] = counts(r);
  doc["grid"] = r.map.grid;
  doc["samples"] = r.map.samples;
  return doc;
}

nlohmann::ordered_json certified_set_certificate(const Case& c, const std::vector<ContactStable>& certified,
                                                 const SetVerdicts& v,
                                                 const std::vector<const CertifiedRegion*>& regions) {
  const nlohmann::ordered_json base = certificate_json(c, certified, v);
  nlohmann::ordered_json doc;
  for (auto it = base.begin(); it != base.end(); ++it) {
    nlohmann::ordered_json value = it.value();
    if (it.key() == "controllability" || it.key() == "stlc") {
      if (value.is_object() && value.contains("bounds"))
        for (auto& b : value["bounds"]) b.erase("multipliers");
    }
    doc[it.key()] = value;
    if (it.key() == "case_fingerprint") doc["direction_set"] = "certified";
  }
  nlohmann::ordered_json regs = nlohmann::ordered_json::object();
  for (std::size_t i : v.contacts) {
    if (i >= regions.size() || !regions[i])
      throw std::invalid_argument("certified_set_certificate: contact \"" + c.contacts[i].id + "\" has no region");
    regs[c.contacts[i].id] = region_directions_json(*regions[i]);
  }
  doc["regions"] = regs;
  return doc;
}

nlohmann::ordered_json enlarge_json(const Case& c, const std::string& contact, const CertifiedRegion& r) {
  nlohmann::ordered_json doc;
  doc["case"] = c.name;
  doc["contact"] = contact;
  nlohmann::ordered_json dirs = nlohmann::ordered_json::array();
  for (const RegionDirection& d : r.extreme) {
    nlohmann::ordered_json e = direction_json(d.v);
    e["source"] = d.envelope ? "envelope" : "stable";
    dirs.push_back(e);
  }
  doc["directions"] = dirs;
  doc["method"] = r.method == RegionMethod::kBoundary ? "boundary" : "map";
  doc["counts"] = counts(r);
  doc["extreme_found"] = r.extreme_found;
  doc["area_kept"] = r.area_found > 0 ? r.area_kept / r.area_found : 1.0;
  if (r.method == RegionMethod::kReferenceMap) {
    doc["share_certified"] = r.share_certified();
    doc["share_found_by_stable"] = r.map.share_found_by_stable();
  }
  doc["polygons"] = {{"ccw", polygon_json(r.ccw_polygon)}, {"cw", polygon_json(r.cw_polygon)}};
  nlohmann::ordered_json why;
  for (EnvelopeFailure f : {EnvelopeFailure::kLpNotPositive, EnvelopeFailure::kCoverTooDeep,
                            EnvelopeFailure::kDipPersists})
    why[to_string(f)] = r.failures[static_cast<std::size_t>(f)];
  doc["undecided_because"] = why;
  doc["window"] = {exact_json(r.map.xmin), exact_json(r.map.ymin), exact_json(r.map.side)};
  if (r.method == RegionMethod::kBoundary) {
    doc["samples"] = r.map.samples;
    nlohmann::ordered_json probes = nlohmann::ordered_json::array();
    for (const RegionProbe& p : r.probes)
      probes.push_back({exact_json(p.center.x), exact_json(p.center.y), p.sense > 0 ? "ccw" : "cw",
                        std::string(1, letter(p.cls))});
    doc["probes"] = probes;
    doc["legend"] = "probes: [x, y, sense, class] in the order tested; S in Stable, C certified beyond Stable, T "
                    "certified for V_F but inside Theorem 4's strip, U not certified";
    return doc;
  }
  std::size_t tr_stable = 0, tr_refuted = 0;
  for (RegionClass t : r.translations) {
    tr_stable += t == RegionClass::kStable;
    tr_refuted += t == RegionClass::kRefuted;
  }
  doc["translations"] = {{"count", r.translations.size()}, {"in_stable", tr_stable}, {"refuted", tr_refuted}};
  doc["grid"] = r.map.grid;
  doc["samples"] = r.map.samples;
  doc["legend"] = "rows top (largest y) first; S in Stable, C certified beyond Stable, T certified for V_F but "
                  "inside Theorem 4's strip, R refuted, U undecided";
  doc["ccw_rows"] = class_rows(r.map.grid, r.ccw);
  doc["cw_rows"] = class_rows(r.map.grid, r.cw);
  return doc;
}

nlohmann::ordered_json reference_json(const CertifiedRegion& reference, const RegionCoverage& region,
                                      const RegionCoverage& region_found, const RegionCoverage& own,
                                      const RegionCoverage& own_found) {
  auto cover = [](const RegionCoverage& c) {
    return nlohmann::ordered_json{{"covered", c.covered}, {"share", c.share()}, {"refuted_inside", c.refuted_inside}};
  };
  return {{"grid", reference.map.grid},
          {"samples", reference.map.samples},
          {"counts", counts(reference)},
          {"share_certified", reference.share_certified()},
          {"extreme", reference.extreme.size()},
          {"extreme_found", reference.found.size()},
          {"not_refuted", region.not_refuted},
          {"region", cover(region)},
          {"region_found", cover(region_found)},
          {"map_region", cover(own)},
          {"map_region_found", cover(own_found)}};
}

}  // namespace pushcert
