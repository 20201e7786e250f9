#include "reports/case_reader.h"

#include <gmp.h>

#include <charconv>
#include <cstring>
#include <optional>
#include <set>
#include <utility>

#include "geometry/polygon.h"
#include "geometry/polygons_meet.h"
#include "reports/json_document.h"
#include "reports/output_files.h"
#include "reports/rational_literal.h"
#include "reports/sha256.h"

namespace pushcert {

void expect_json_type(const JsonNode& n, JsonNode::Type t, const std::string& path) {
  if (n.type != t) throw CaseError(path, std::string("expected ") + describe(t) + ", got " + describe(n.type));
}

CaseError::CaseError(std::string path, std::string reason)
    : std::runtime_error(path.empty() ? reason : path + ": " + reason),
      path_(std::move(path)),
      reason_(std::move(reason)) {}

namespace {

using Type = JsonNode::Type;

std::string show(const Vec2& p) { return "(" + to_string(p.x) + ", " + to_string(p.y) + ")"; }

void only_keys(const JsonNode& obj, const std::string& path, const std::set<std::string>& allowed) {
  for (const auto& m : obj.members)
    if (!allowed.count(m.first))
      throw CaseError(path.empty() ? m.first : path + "." + m.first, "unknown field");
}

const JsonNode& required(const JsonNode& obj, const std::string& key, const std::string& path) {
  const JsonNode* n = obj.find(key);
  if (!n) throw CaseError(path.empty() ? key : path + "." + key, "required field is missing");
  return *n;
}

// The same for a document being consumed (read_slider frees what it has read).
JsonNode& required(JsonNode& obj, const std::string& key, const std::string& path) {
  return const_cast<JsonNode&>(required(std::as_const(obj), key, path));
}

std::string child(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}
std::string index(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

Rational read_number(const JsonNode& n, const std::string& path) {
  if (n.type != Type::kNumber && n.type != Type::kString)
    throw CaseError(path, std::string("expected a number (or a number in a string), got ") +
                              describe(n.type));
  std::string why;
  std::optional<Rational> q = parse_rational_literal(n.text, &why);
  if (!q) throw CaseError(path, why);
  return *q;
}

Vec2 read_point(const JsonNode& n, const std::string& path) {
  expect_json_type(n, Type::kArray, path);
  if (n.items.size() != 2)
    throw CaseError(path, "expected a point [x, y], got " + std::to_string(n.items.size()) +
                              " numbers");
  return {read_number(n.items[0], index(path, 0)), read_number(n.items[1], index(path, 1))};
}

bool is_scalar_number(const JsonNode& n) { return n.type == Type::kNumber || n.type == Type::kString; }

// A list of points. Well-formed points are read without building their field paths
// (a large slider has hundreds of thousands of them); a point that fails is read again
// by read_point, which names the field in its error.
std::vector<Vec2> read_points(const JsonNode& n, const std::string& path) {
  expect_json_type(n, Type::kArray, path);
  if (n.items.size() > kMaxCaseVertices)
    throw CaseError(path, "more than " + std::to_string(kMaxCaseVertices) + " points (got " +
                              std::to_string(n.items.size()) + "): beyond the case format's limit");
  std::vector<Vec2> pts;
  pts.reserve(n.items.size());
  for (std::size_t i = 0; i < n.items.size(); ++i) {
    const JsonNode& item = n.items[i];
    if (item.type == Type::kArray && item.items.size() == 2 && is_scalar_number(item.items[0]) &&
        is_scalar_number(item.items[1])) {
      std::optional<Rational> x = parse_rational_literal(item.items[0].text, nullptr);
      std::optional<Rational> y = x ? parse_rational_literal(item.items[1].text, nullptr) : std::nullopt;
      if (x && y) {
        pts.push_back({std::move(*x), std::move(*y)});
        continue;
      }
    }
    pts.push_back(read_point(item, index(path, i)));
  }
  return pts;
}

PolygonCheck check_polygon(const std::vector<Vec2>& v, const std::string& path) {
  PolygonCheck check = check_simple_polygon(v);
  if (check.defect == PolygonDefect::kTooFewVertices)
    throw CaseError(path, "a polygon needs at least 3 vertices (got " + std::to_string(v.size()) + ")");
  if (check.defect != PolygonDefect::kNone) throw CaseError(path, check.describe());
  return check;
}

std::string read_string(const JsonNode& n, const std::string& path) {
  expect_json_type(n, Type::kString, path);
  return n.text;
}

std::string hex(const std::string& bytes) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (unsigned char ch : bytes) {
    out += digits[ch >> 4];
    out += digits[ch & 15];
  }
  return out;
}

// Appends to_string(q) (GMP's "p" or "p/q") without a temporary string per number;
// numerators and denominators of one limb through std::to_chars.
void append(std::string* out, const Rational& q) {
  const mpz_srcptr num = mpq_numref(q.mpq()), den = mpq_denref(q.mpq());
  if (mpz_size(num) <= 1 && mpz_size(den) == 1) {
    char buf[48];
    char* p = buf;
    if (mpz_sgn(num) < 0) *p++ = '-';
    p = std::to_chars(p, buf + sizeof buf, static_cast<unsigned long long>(mpz_getlimbn(num, 0))).ptr;
    const mp_limb_t d = mpz_getlimbn(den, 0);
    if (d != 1) {
      *p++ = '/';
      p = std::to_chars(p, buf + sizeof buf, static_cast<unsigned long long>(d)).ptr;
    }
    out->append(buf, p);
    return;
  }
  const std::size_t old = out->size();
  out->resize(old + mpz_sizeinbase(num, 10) + mpz_sizeinbase(den, 10) + 3);
  char* p = &(*out)[old];
  mpz_get_str(p, 10, num);
  std::size_t len = std::strlen(p);
  if (mpz_cmp_ui(den, 1) != 0) {
    p[len++] = '/';
    mpz_get_str(p + len, 10, den);
    len += std::strlen(p + len);
  }
  out->resize(old + len);
}

std::string canon(const Vec2& p) { return to_string(p.x) + " " + to_string(p.y); }
// The canonical text of a point list: its size, then every coordinate. O(total digits).
std::string canon(const std::vector<Vec2>& pts) {
  std::string out = std::to_string(pts.size());
  for (const Vec2& p : pts) {
    out += ' ';
    append(&out, p.x);
    out += ' ';
    append(&out, p.y);
  }
  return out;
}

struct SliderInput {
  std::vector<Vec2> vertices;
  std::optional<Vec2> cof;
  std::optional<SupportRegion> support;
  std::optional<Circle> circle;  ///< a disk slider instead of vertices
  Vec2 cof_resolved;             ///< polygons: the COF given or the area centroid, validated
  PolygonCheck check;            ///< polygons: the vertices' check (orientation, hull)
};

// A disk slider: {"circle": {"center": [x, y], "radius": r}} with an optional COF.
SliderInput read_circle_slider(const JsonNode& s) {
  const std::string path = "slider";
  only_keys(s, path, {"circle", "center_of_friction"});
  const std::string cpath = child(path, "circle");
  const JsonNode& c = *s.find("circle");
  expect_json_type(c, Type::kObject, cpath);
  only_keys(c, cpath, {"center", "radius"});
  SliderInput in;
  in.circle = Circle{read_point(required(c, "center", cpath), child(cpath, "center")),
                     read_number(required(c, "radius", cpath), child(cpath, "radius"))};
  if (sign(in.circle->radius) <= 0) throw CaseError(child(cpath, "radius"), "the radius must be positive");
  if (const JsonNode* f = s.find("center_of_friction")) {
    in.cof = read_point(*f, child(path, "center_of_friction"));
    const Vec2 d = *in.cof - in.circle->center;
    if (!(squared_length(d) < in.circle->radius * in.circle->radius))
      throw CaseError("slider.center_of_friction",
                      "the center of friction " + show(*in.cof) + " must lie inside the disk");
  }
  return in;
}

// Frees the items of an array that has been read (a large slider's vertex list is
// most of the document's memory; freed, it is reused by what is built next).
void release(JsonNode* n) { std::vector<JsonNode>().swap(n->items); }

// "holes": [[...], ...] of a support polygon: each a simple polygon with every vertex
// strictly inside the support polygon and no edge meeting its edges; no two holes meet
// and none lies inside another. The COF must be given (the outline's centroid, the
// default, would ignore the holes).
std::vector<std::vector<Vec2>> read_holes(JsonNode* holes, const std::string& spath, const SupportRegion& region,
                                          bool cof_given) {
  const std::string hpath = child(spath, "holes");
  if (region.kind != SupportRegion::Kind::kPolygon) throw CaseError(hpath, "holes belong to a support polygon");
  if (!cof_given)
    throw CaseError(hpath, "a support region with holes needs slider.center_of_friction (the default, the "
                           "outline's centroid, would ignore the holes)");
  expect_json_type(*holes, Type::kArray, hpath);
  std::vector<std::vector<Vec2>> out;
  for (std::size_t k = 0; k < holes->items.size(); ++k) {
    const std::string path = index(hpath, k);
    std::vector<Vec2> h = read_points(holes->items[k], path);
    check_polygon(h, path);
    for (std::size_t i = 0; i < h.size(); ++i)
      if (locate_in_polygon(region.vertices, h[i]) != Location::kInside)
        throw CaseError(index(path, i), show(h[i]) + " is not strictly inside the support polygon");
    if (const auto hit = polygons_meet(h, region.vertices))
      throw CaseError(path, "edge " + std::to_string(hit->first) + " meets the support polygon's edge " +
                                std::to_string(hit->second));
    for (std::size_t j = 0; j < out.size(); ++j)
      if (polygons_meet(h, out[j]) || locate_in_polygon(out[j], h[0]) != Location::kOutside ||
          locate_in_polygon(h, out[j][0]) != Location::kOutside)
        throw CaseError(path, "meets or contains hole " + std::to_string(j));
    out.push_back(std::move(h));
  }
  release(holes);
  return out;
}

SliderInput read_slider(JsonNode& s) {
  const std::string path = "slider";
  expect_json_type(s, Type::kObject, path);
  if (s.find("circle")) {
    if (s.find("vertices")) throw CaseError(path, "give either \"vertices\" or \"circle\", not both");
    return read_circle_slider(s);
  }
  only_keys(s, path, {"vertices", "center_of_friction", "support", "circle"});
  SliderInput in;
  const std::string vpath = child(path, "vertices");
  JsonNode& vertices = required(s, "vertices", path);
  in.vertices = read_points(vertices, vpath);
  release(&vertices);
  in.check = check_polygon(in.vertices, vpath);
  if (const JsonNode* c = s.find("center_of_friction"))
    in.cof = read_point(*c, child(path, "center_of_friction"));
  if (JsonNode* sup = s.find("support")) {
    const std::string spath = child(path, "support");
    expect_json_type(*sup, Type::kObject, spath);
    only_keys(*sup, spath, {"polygon", "points", "holes"});
    JsonNode* poly = sup->find("polygon");
    JsonNode* pts = sup->find("points");
    if ((poly != nullptr) == (pts != nullptr))
      throw CaseError(spath, "give exactly one of \"polygon\" or \"points\"");
    SupportRegion region;
    const std::string ppath = child(spath, poly ? "polygon" : "points");
    region.kind = poly ? SupportRegion::Kind::kPolygon : SupportRegion::Kind::kPoints;
    region.vertices = read_points(poly ? *poly : *pts, ppath);
    release(poly ? poly : pts);
    if (poly) check_polygon(region.vertices, ppath);
    if (region.vertices.empty()) throw CaseError(ppath, "at least one support point is required");
    for (std::size_t i = 0; i < region.vertices.size(); ++i)
      if (locate_in_polygon(in.vertices, region.vertices[i]) == Location::kOutside)
        throw CaseError(index(ppath, i), show(region.vertices[i]) + " lies outside the slider polygon");
    if (JsonNode* holes = sup->find("holes")) region.holes = read_holes(holes, spath, region, in.cof.has_value());
    in.support = region;
  }
  const Vec2 cof = in.cof ? *in.cof : area_centroid(in.vertices);
  in.cof_resolved = cof;
  const Location where = in.support ? locate_in_convex_hull(in.support->vertices, cof)
                                    : locate_in_hull(in.vertices, in.check.hull, cof);
  if (where != Location::kInside)
    throw CaseError(in.cof ? "slider.center_of_friction" : "slider.support",
                    "the center of friction " + show(cof) +
                        (where == Location::kOutside
                             ? " lies outside the support region (its convex hull)"
                             : " lies on the boundary of the support region's convex hull; it must "
                               "be inside (on the boundary all support friction would act on one line)"));
  return in;
}

// An integer polygon edge index 0..n-1.
int read_edge_index(const JsonNode& node, const std::string& epath, const Slider& slider) {
  const Rational e = read_number(node, epath);
  const int n = static_cast<int>(slider.vertices().size());
  if (e.denominator() != 1) throw CaseError(epath, "an edge index must be an integer");
  if (sign(e) < 0 || e >= Rational(n))
    throw CaseError(epath, "edge " + to_string(e) + " is out of range (the slider has " + std::to_string(n) +
                               " edges, 0 to " + std::to_string(n - 1) + ")");
  return static_cast<int>(to_double(e));
}

ContactSpec read_line_contact(const JsonNode& c, const std::string& path, const Slider& slider,
                              std::string* canonical) {
  ContactSpec spec;
  spec.type = ContactSpec::Type::kLine;
  only_keys(c, path, {"id", "type", "edge", "from", "to"});
  const JsonNode* edge = c.find("edge");
  const bool has_ends = c.find("from") || c.find("to");
  if (edge && has_ends) throw CaseError(path, "give either \"edge\" or \"from\"/\"to\", not both");
  if (edge) {
    const std::string epath = child(path, "edge");
    const int n = static_cast<int>(slider.vertices().size());
    const int i = read_edge_index(*edge, epath, slider);
    const Vec2& p = slider.vertices()[i];
    const Vec2& q = slider.vertices()[(i + 1) % n];
    const std::optional<HullEdge> hull = slider.hull_edge_containing(p, q);
    if (!hull)
      throw CaseError(epath, "edge " + std::to_string(i) + " is not on the convex hull of the slider");
    spec.line = make_line_contact(p, q, hull->normal);
    *canonical = "line edge " + std::to_string(i);
    return spec;
  }
  if (!has_ends) throw CaseError(path, "a line contact needs \"edge\" or \"from\" and \"to\"");
  const Vec2 from_case = read_point(required(c, "from", path), child(path, "from"));
  const Vec2 to_case = read_point(required(c, "to", path), child(path, "to"));
  *canonical = "line segment " + canon(from_case) + " " + canon(to_case);
  const Vec2 from = slider.to_slider_frame(from_case);
  const Vec2 to = slider.to_slider_frame(to_case);
  if (from == to) throw CaseError(path, "the contact has zero length (\"from\" equals \"to\")");
  const std::optional<HullEdge> hull = slider.hull_edge_containing(from, to);
  if (!hull)
    throw CaseError(path, "the segment from \"from\" to \"to\" does not lie on an edge of the convex hull of the slider");
  spec.line = make_line_contact(from, to, hull->normal);
  return spec;
}

ContactSpec read_point_contact(const JsonNode& c, const std::string& path, const Slider& slider,
                               std::string* canonical) {
  ContactSpec spec;
  spec.type = ContactSpec::Type::kPoint;
  if (const JsonNode* edge = c.find("edge")) {
    // A point pusher anywhere on one polygon edge, with that edge's inward normal.
    only_keys(c, path, {"id", "type", "edge"});
    spec.type = ContactSpec::Type::kPointEdge;
    spec.edge = read_edge_index(*edge, child(path, "edge"), slider);
    *canonical = "point edge " + std::to_string(spec.edge);
    return spec;
  }
  only_keys(c, path, {"id", "type", "at", "normal"});
  const Vec2 at_case = read_point(required(c, "at", path), child(path, "at"));
  *canonical = "point " + canon(at_case);
  const Vec2 at = slider.to_slider_frame(at_case);
  std::optional<Vec2> given;
  if (const JsonNode* n = c.find("normal")) {
    given = read_point(*n, child(path, "normal"));
    *canonical += " normal " + canon(*given);
    if (sign(given->x) == 0 && sign(given->y) == 0)
      throw CaseError(child(path, "normal"), "the normal must be nonzero");
  }
  const std::vector<Vec2>& v = slider.vertices();
  const int n = static_cast<int>(v.size());
  for (int k = 0; k < n; ++k) {
    if (v[k] != at) continue;
    // At a vertex: the normal may be any direction between the inward normals of the
    // two adjacent edges (Section 3.2.2).
    if (!given) throw CaseError(path, "a point contact at a vertex needs \"normal\"");
    const Vec2 n1 = slider.edge_inward_normal((k + n - 1) % n);
    const Vec2 n2 = slider.edge_inward_normal(k);
    const Rational d = cross(n1, n2);
    bool inside;
    if (sign(d) == 0) {
      inside = sign(cross(n1, *given)) == 0 && sign(dot(n1, *given)) > 0;
    } else {
      const Rational alpha = cross(*given, n2) / d, beta = cross(n1, *given) / d;
      inside = sign(alpha) >= 0 && sign(beta) >= 0;
    }
    if (!inside)
      throw CaseError(child(path, "normal"),
                      "the normal must lie between the inward normals of the edges meeting at vertex " +
                          std::to_string(k));
    spec.point = {at, *given};
    return spec;
  }
  for (int k = 0; k < n; ++k) {
    if (!on_segment(v[k], v[(k + 1) % n], at)) continue;
    const Vec2 inward = slider.edge_inward_normal(k);
    if (given && !(sign(cross(inward, *given)) == 0 && sign(dot(inward, *given)) > 0))
      throw CaseError(child(path, "normal"),
                      "the normal must point into the slider, perpendicular to edge " + std::to_string(k));
    spec.point = {at, inward};
    return spec;
  }
  throw CaseError(child(path, "at"), show(at + slider.cof_case()) + " is not on the slider boundary");
}

// A point contact on a disk slider: on the circle, normal towards the center.
ContactSpec read_circle_point_contact(const JsonNode& c, const std::string& path, const Slider& slider,
                                      std::string* canonical) {
  ContactSpec spec;
  spec.type = ContactSpec::Type::kPoint;
  if (c.find("edge")) throw CaseError(child(path, "edge"), "a circle slider has no edges");
  only_keys(c, path, {"id", "type", "at", "normal"});
  const Vec2 at_case = read_point(required(c, "at", path), child(path, "at"));
  *canonical = "point " + canon(at_case);
  const Circle& disk = *slider.circle();
  const Vec2 at = slider.to_slider_frame(at_case);
  if (squared_length(at - disk.center) != disk.radius * disk.radius)
    throw CaseError(child(path, "at"), show(at_case) + " is not on the circle");
  const Vec2 inward = disk.center - at;
  if (const JsonNode* n = c.find("normal")) {
    const Vec2 given = read_point(*n, child(path, "normal"));
    *canonical += " normal " + canon(given);
    if (!(sign(cross(inward, given)) == 0 && sign(dot(inward, given)) > 0))
      throw CaseError(child(path, "normal"), "the normal must point from the contact to the circle's center");
  }
  spec.point = {at, inward};
  return spec;
}

}  // namespace

Rational read_exact_number(const JsonNode& n, const std::string& path) { return read_number(n, path); }

Vec2 read_exact_point(const JsonNode& n, const std::string& path) { return read_point(n, path); }

Case read_case(const std::string& json_text) {
  JsonNode root;
  try {
    root = parse_json_document(json_text);
  } catch (const JsonSyntaxError& e) {
    throw CaseError("", std::string("malformed JSON: ") + e.what());
  }
  expect_json_type(root, Type::kObject, "(document)");
  only_keys(root, "", {"name", "comment", "slider", "mu", "contacts", "expected"});
  const std::string name = read_string(required(root, "name", ""), "name");
  if (name.empty()) throw CaseError("name", "the name must not be empty");
  std::string comment;
  if (const JsonNode* c = root.find("comment")) comment = read_string(*c, "comment");
  SliderInput in = read_slider(required(root, "slider", ""));
  // The canonical text of the vertices before the slider takes them over.
  const std::string vertices_text = in.circle ? "" : canon(in.vertices);
  std::optional<Slider> built;
  try {
    if (in.circle)
      built.emplace(*in.circle, in.cof);
    else  // checked by read_slider
      built.emplace(Slider::Validated{}, in.check, std::move(in.vertices), in.cof_resolved, in.support);
  } catch (const std::invalid_argument& e) {
    throw CaseError("slider", e.what());
  }
  Slider slider = std::move(*built);
  const Rational mu = read_number(required(root, "mu", ""), "mu");
  if (sign(mu) < 0) throw CaseError("mu", "the friction coefficient must be >= 0 (got " + to_string(mu) + ")");
  // The canonical text of the input (docs/certificates.md), for the fingerprint.
  std::string canonical = "pushcert-case-v1\nname " + hex(name) + "\nmu " + to_string(mu) + "\n";
  canonical += in.circle ? "circle " + canon(in.circle->center) + " " + to_string(in.circle->radius) + "\n"
                         : "vertices " + vertices_text + "\n";
  canonical += in.cof ? "cof " + canon(*in.cof) + "\n" : "cof default\n";
  if (!in.support)
    canonical += "support default\n";
  else
    canonical += std::string("support ") +
                 (in.support->kind == SupportRegion::Kind::kPolygon ? "polygon " : "points ") +
                 canon(in.support->vertices) + "\n";
  // Holes add lines only where there are some: fingerprints of cases without are as before.
  if (in.support)
    for (const std::vector<Vec2>& h : in.support->holes) canonical += "support hole " + canon(h) + "\n";

  const JsonNode& contacts = required(root, "contacts", "");
  expect_json_type(contacts, Type::kArray, "contacts");
  if (contacts.items.empty()) throw CaseError("contacts", "at least one contact is required");
  if (contacts.items.size() > kMaxCaseContacts)
    throw CaseError("contacts", "more than " + std::to_string(kMaxCaseContacts) + " contacts (got " +
                                    std::to_string(contacts.items.size()) + "): beyond the case format's limit");
  std::vector<ContactSpec> specs;
  std::set<std::string> ids;
  for (std::size_t i = 0; i < contacts.items.size(); ++i) {
    const std::string path = index("contacts", i);
    const JsonNode& c = contacts.items[i];
    expect_json_type(c, Type::kObject, path);
    const std::string id = read_string(required(c, "id", path), child(path, "id"));
    if (id.empty()) throw CaseError(child(path, "id"), "the id must not be empty");
    if (!ids.insert(id).second) throw CaseError(child(path, "id"), "duplicate contact id \"" + id + "\"");
    const std::string type = read_string(required(c, "type", path), child(path, "type"));
    ContactSpec spec;
    std::string contact_text;
    if (slider.circle() && type == "line")
      throw CaseError(child(path, "type"), "a circle slider has no straight edge for a line contact");
    if (slider.circle() && type == "point")
      spec = read_circle_point_contact(c, path, slider, &contact_text);
    else if (type == "line")
      spec = read_line_contact(c, path, slider, &contact_text);
    else if (type == "point")
      spec = read_point_contact(c, path, slider, &contact_text);
    else if (type == "boundary") {
      only_keys(c, path, {"id", "type"});
      spec.type = ContactSpec::Type::kBoundary;
      contact_text = "boundary";
    } else
      throw CaseError(child(path, "type"), "expected \"line\", \"point\" or \"boundary\", got \"" + type + "\"");
    spec.id = id;
    specs.push_back(std::move(spec));
    canonical += "contact " + hex(id) + " " + contact_text + "\n";
  }
  Case result{name, comment, std::move(slider), mu, std::move(specs), canonical, sha256_hex(canonical)};
  return result;
}

Case read_case_file(const std::string& file_path) {
  std::string text;
  switch (read_file_whole(file_path, &text, kMaxCaseFileBytes)) {
    case ReadFailure::kCannotOpen:
      throw CaseError("", "cannot open the file");
    case ReadFailure::kCannotRead:
      throw CaseError("", "cannot read the file");
    case ReadFailure::kTooLarge:
      throw CaseError("", "the file is larger than " + std::to_string(kMaxCaseFileBytes >> 20) +
                              " MiB, the case format's limit");
    case ReadFailure::kNone:
      break;
  }
  return read_case(text);
}

}  // namespace pushcert
