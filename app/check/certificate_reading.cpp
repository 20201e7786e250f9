#include "certificate_reading.h"

namespace check {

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

Q rational(const Json& j, const std::string& path) {
  typed(j, Json::Type::kString, path);
  return exact_number(j.text, path);
}

Vec3 vec3(const Json& j, const std::string& path) {
  typed(j, Json::Type::kArray, path);
  if (j.items.size() != 3) malformed(path + ": expected 3 numbers");
  return {rational(j.items[0], at(path, 0)), rational(j.items[1], at(path, 1)), rational(j.items[2], at(path, 2))};
}

Vec2 vec2(const Json& j, const std::string& path) {
  typed(j, Json::Type::kArray, path);
  if (j.items.size() != 2) malformed(path + ": expected 2 numbers [x, y]");
  return {rational(j.items[0], at(path, 0)), rational(j.items[1], at(path, 1))};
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

std::string where(const std::string& section, const std::string& path) {
  return section + ": " + (path.rfind(section + ".", 0) == 0 ? path.substr(section.size() + 1) : path);
}

namespace {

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

// The vector u of a "one_line" witness: "line": [u] (an array holding the vector), or
// the bare vector u, in line and point certificates alike.
Vec3 line_vector(const Json& w, const std::string& section) {
  const Json& line = typed(field(w, "line", section), Json::Type::kArray, at(section, "line"));
  if (line.items.size() == 1) return vec3(line.items[0], at(at(section, "line"), 0));
  return vec3(line, at(section, "line"));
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
    out.line = line_vector(w, section);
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
    out.line = line_vector(w, section);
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

}  // namespace

LineCertificate read_line_certificate(const Json& root) {
  only_keys(root, "", {"format", "kind", "case", "case_fingerprint", "direction_set", "contacts", "claims",
                       "controllability", "stlc", "regions"});
  LineCertificate c;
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

}  // namespace check
