// pushcert-check: reading certificates (docs/certificates.md). The strict JSON readers
// every kind of certificate uses (a missing, unknown or mistyped field is malformed,
// naming its JSON path), and the form of the line-contact and point-contact
// certificates, read completely before anything is checked. Refutations are read where
// they are checked (refutation_check.h), certified regions in region_check.h.
#pragma once

#include <array>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "case.h"
#include "json.h"

namespace check {

// ---------------------------------------------------------------- JSON paths and fields

// "path.key" ("key" at the root), and "path[i]".
std::string at(const std::string& path, const std::string& key);
std::string at(const std::string& path, std::size_t i);

// The member `key` of the object `obj` at `path`; malformed if obj is no object or lacks it.
const Json& field(const Json& obj, const std::string& key, const std::string& path);

// Malformed if the object at `path` has a member not in `allowed`.
void only_keys(const Json& obj, const std::string& path, const std::set<std::string>& allowed);

// `j` if it has type `t`; malformed otherwise.
const Json& typed(const Json& j, Json::Type t, const std::string& path);

// The string member `key` of `obj`.
std::string string_at(const Json& obj, const std::string& key, const std::string& path);

// Certificate numbers are strings holding exact rationals.
Q rational(const Json& j, const std::string& path);

// [x, y] and [a, b, c] of such numbers.
Vec2 vec2(const Json& j, const std::string& path);
Vec3 vec3(const Json& j, const std::string& path);

// The boolean claim `key` of the "claims" object.
bool claim(const Json& claims, const char* key);

// The "contacts" array of contact ids: nonempty, strings.
std::vector<std::string> contact_ids(const Json& root);

// "stlc: directions[2]" for the path "stlc.directions[2]": where a check names a witness part.
std::string where(const std::string& section, const std::string& path);

// ---------------------------------------------------------------- line-contact certificates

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

// A line-contact certificate (no "kind", or "kind": "line").
struct LineCertificate {
  std::vector<std::string> contacts;
  // Over certified regions ("direction_set": "certified"): each contact's region, the
  // directions array at "regions.<id>", checked like a certified region's.
  bool certified = false;
  const Json* regions = nullptr;
  bool small_time_accessible = false, accessible = false, controllable = false, stlc = false;
  Witness controllability, stlc_witness;
};

// Everything but "format" and "case_fingerprint", which the command reads first.
LineCertificate read_line_certificate(const Json& root);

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

// Everything but "format", "kind" and "case_fingerprint", which the command reads first.
PointCertificate read_point_certificate(const Json& root);

}  // namespace check
