#include "case.h"

#include <algorithm>
#include <set>

namespace check {

void malformed(const std::string& message) { throw Failure(kMalformed, "malformed: " + message); }
void refuted(const std::string& message) { throw Failure(kRefuted, "refuted: " + message); }

// ---------------------------------------------------------------- numbers

namespace {

bool all_digits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

mpz_class integer(const std::string& digits) { return digits.empty() ? mpz_class(0) : mpz_class(digits, 10); }

mpz_class pow10(unsigned long e) {
  mpz_class z;
  mpz_ui_pow_ui(z.get_mpz_t(), 10, e);
  return z;
}

// Digits text[b, e) as a machine integer: 1 to 19 of them (below 10^19 < 2^64).
bool small_digits(const std::string& text, std::size_t b, std::size_t e, std::uint64_t* v) {
  if (e <= b || e - b > 19) return false;
  std::uint64_t x = 0;
  for (std::size_t i = b; i < e; ++i) {
    const char c = text[i];
    if (c < '0' || c > '9') return false;
    x = 10 * x + static_cast<std::uint64_t>(c - '0');
  }
  *v = x;
  return true;
}

}  // namespace

bool parse_small_rational(const std::string& text, Q* out) {
  std::size_t i = 0;
  bool negative = false;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
  const std::size_t mark = text.find_first_of("/.", i);
  std::uint64_t num = 0, den = 1;
  if (mark == std::string::npos) {
    if (!small_digits(text, i, text.size(), &num)) return false;
  } else if (text[mark] == '/') {
    if (!small_digits(text, i, mark, &num) || !small_digits(text, mark + 1, text.size(), &den) || den == 0) return false;
  } else {
    const std::size_t k = text.size() - mark - 1;  // digits after the point
    std::uint64_t frac = 0;
    if (mark - i + k > 19 || !small_digits(text, i, mark, &num) || !small_digits(text, mark + 1, text.size(), &frac))
      return false;
    for (std::size_t d = 0; d < k; ++d) num *= 10, den *= 10;
    num += frac;  // below 10^19: at most 19 digits in all
  }
  mpq_set_ui(out->get_mpq_t(), num, den);
  mpq_canonicalize(out->get_mpq_t());
  if (negative) mpq_neg(out->get_mpq_t(), out->get_mpq_t());
  return true;
}

bool parse_rational(const std::string& text, Q* out) {
  std::size_t i = 0;
  bool negative = false;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
  const std::string body = text.substr(i);
  Q value;
  const std::size_t slash = body.find('/');
  if (slash != std::string::npos) {
    const std::string p = body.substr(0, slash), q = body.substr(slash + 1);
    if (!all_digits(p) || !all_digits(q)) return false;
    const mpz_class den = integer(q);
    if (den == 0) return false;
    value = Q(integer(p), den);
  } else {
    const std::size_t e = body.find_first_of("eE");
    const std::string mantissa = body.substr(0, e);
    const std::size_t dot = mantissa.find('.');
    const std::string int_part = mantissa.substr(0, dot);
    const std::string frac_part = dot == std::string::npos ? "" : mantissa.substr(dot + 1);
    if (int_part.empty() && frac_part.empty()) return false;
    if ((!int_part.empty() && !all_digits(int_part)) || (!frac_part.empty() && !all_digits(frac_part)))
      return false;
    long exponent = 0;
    if (e != std::string::npos) {
      std::string ex = body.substr(e + 1);
      bool ex_negative = false;
      if (!ex.empty() && (ex[0] == '+' || ex[0] == '-')) {
        ex_negative = ex[0] == '-';
        ex = ex.substr(1);
      }
      if (!all_digits(ex) || ex.size() > 5) return false;
      exponent = std::stol(ex);  // at most 5 digits: cannot throw
      if (exponent > 10000) return false;
      if (ex_negative) exponent = -exponent;
    }
    exponent -= static_cast<long>(frac_part.size());
    value = Q(integer(int_part + frac_part));
    if (exponent > 0) value *= Q(pow10(static_cast<unsigned long>(exponent)));
    if (exponent < 0) value /= Q(pow10(static_cast<unsigned long>(-exponent)));
  }
  value.canonicalize();
  *out = negative ? Q(-value) : value;
  return true;
}

Q exact_number(const std::string& text, const std::string& path) {
  Q q;
  if (parse_small_rational(text, &q)) return q;
  const std::string shown = text.size() <= 60 ? text : text.substr(0, 40) + "...";
  if (text.size() > kMaxNumberChars)
    malformed(path + ": the number '" + shown + "' has " + std::to_string(text.size()) + " characters, more than the " +
              std::to_string(kMaxNumberChars) + " of the checker's limit");
  if (!parse_rational(text, &q)) malformed(path + ": '" + shown + "' is not an exact rational");
  return q;
}

std::string str(const Q& q) {
  Q c = q;
  c.canonicalize();
  return c.get_str();
}

std::string str(const Vec3& v) { return "(" + str(v[0]) + ", " + str(v[1]) + ", " + str(v[2]) + ")"; }
std::string str(const Vec2& v) { return "(" + str(v.x) + ", " + str(v.y) + ")"; }

// ---------------------------------------------------------------- plane geometry

void set_small(Z2& z) {
  // |v| < 2^62: the bit length of |v| is at most 62 (mpz_sizeinbase gives 1 for zero).
  const auto fits = [](const mpz_class& v) { return mpz_sizeinbase(v.get_mpz_t(), 2) <= 62; };
  z.small = fits(z.x) && fits(z.y);
  z.sx = z.small ? static_cast<std::int64_t>(z.x.get_si()) : 0;
  z.sy = z.small ? static_cast<std::int64_t>(z.y.get_si()) : 0;
}

std::vector<Z2> scaled_to_integers(const std::vector<Vec2>& points) {
  mpz_class l = 1;
  for (const Vec2& p : points) {
    mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), p.x.get_den_mpz_t());
    mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), p.y.get_den_mpz_t());
  }
  std::vector<Z2> out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    // x * l = num * (l / den), exactly: den divides l.
    mpz_divexact(out[i].x.get_mpz_t(), l.get_mpz_t(), points[i].x.get_den_mpz_t());
    out[i].x *= points[i].x.get_num();
    mpz_divexact(out[i].y.get_mpz_t(), l.get_mpz_t(), points[i].y.get_den_mpz_t());
    out[i].y *= points[i].y.get_num();
    set_small(out[i]);
  }
  return out;
}

namespace {

__extension__ using Wide = __int128;  // GCC and Clang

Vec2 sub(const Vec2& a, const Vec2& b) { return {a.x - b.x, a.y - b.y}; }
Q dot(const Vec2& a, const Vec2& b) { return a.x * b.x + a.y * b.y; }
Q cross(const Vec2& a, const Vec2& b) { return a.x * b.y - a.y * b.x; }
bool same(const Vec2& a, const Vec2& b) { return a.x == b.x && a.y == b.y; }
Vec2 perp(const Vec2& v) { return {-v.y, v.x}; }    // +90 degrees
Vec2 perp_cw(const Vec2& v) { return {v.y, -v.x}; } // -90 degrees
int orient(const Vec2& a, const Vec2& b, const Vec2& c) { return sgn(cross(sub(b, a), sub(c, a))); }

// c on the closed segment [a, b], given that a, b, c are collinear.
bool within(const Vec2& a, const Vec2& b, const Vec2& c) { return sgn(dot(sub(c, a), sub(c, b))) <= 0; }

// The same predicates on points scaled to integers (one factor for all the points),
// with scratch integers so that no predicate allocates: the checker reads polygons
// of many vertices, and these run over all pairs of their edges.
// (p1 - p0) x (q1 - q0) (cross) or (p1 - p0) . (q1 - q0) (dot), its sign.
int product_sign(const Z2& p0, const Z2& p1, const Z2& q0, const Z2& q1, bool cross) {
  if (p0.small && p1.small && q0.small && q1.small) {
    const Wide a = p1.sx - p0.sx, b = p1.sy - p0.sy, c = q1.sx - q0.sx, d = q1.sy - q0.sy;
    const Wide v = cross ? a * d - b * c : a * c + b * d;
    return (v > 0) - (v < 0);
  }
  static mpz_class t[4];
  mpz_sub(t[0].get_mpz_t(), p1.x.get_mpz_t(), p0.x.get_mpz_t());
  mpz_sub(t[1].get_mpz_t(), p1.y.get_mpz_t(), p0.y.get_mpz_t());
  mpz_sub(t[2].get_mpz_t(), q1.x.get_mpz_t(), q0.x.get_mpz_t());
  mpz_sub(t[3].get_mpz_t(), q1.y.get_mpz_t(), q0.y.get_mpz_t());
  if (cross) {
    mpz_mul(t[0].get_mpz_t(), t[0].get_mpz_t(), t[3].get_mpz_t());
    mpz_submul(t[0].get_mpz_t(), t[1].get_mpz_t(), t[2].get_mpz_t());
  } else {
    mpz_mul(t[0].get_mpz_t(), t[0].get_mpz_t(), t[2].get_mpz_t());
    mpz_addmul(t[0].get_mpz_t(), t[1].get_mpz_t(), t[3].get_mpz_t());
  }
  return mpz_sgn(t[0].get_mpz_t());
}
int orient(const Z2& a, const Z2& b, const Z2& c) { return product_sign(a, b, a, c, true); }
bool within(const Z2& a, const Z2& b, const Z2& c) { return product_sign(a, c, b, c, false) <= 0; }
// (b - a) . (c - b) < 0: the path a, b, c turns back at b.
bool turns_back(const Z2& a, const Z2& b, const Z2& c) { return product_sign(a, b, b, c, false) < 0; }
bool same(const Z2& a, const Z2& b) {
  if (a.small && b.small) return a.sx == b.sx && a.sy == b.sy;
  return a.x == b.x && a.y == b.y;
}

bool segments_meet(const Z2& a, const Z2& b, const Z2& c, const Z2& d) {
  const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && within(a, b, c)) || (o2 == 0 && within(a, b, d)) || (o3 == 0 && within(c, d, a)) ||
         (o4 == 0 && within(c, d, b));
}

// Twice the signed area.
Q area2(const std::vector<Vec2>& v) {
  Q s = 0;
  for (std::size_t i = 0; i < v.size(); ++i) s += cross(v[i], v[(i + 1) % v.size()]);
  return s;
}

// The order of two points' x (axis 0) or y (axis 1) coordinates: -1, 0 or 1.
int compare(const Z2& a, const Z2& b, int axis) {
  if (a.small && b.small) {
    const std::int64_t p = axis == 0 ? a.sx : a.sy, q = axis == 0 ? b.sx : b.sy;
    return (p > q) - (p < q);
  }
  const int c = axis == 0 ? mpz_cmp(a.x.get_mpz_t(), b.x.get_mpz_t()) : mpz_cmp(a.y.get_mpz_t(), b.y.get_mpz_t());
  return (c > 0) - (c < 0);
}

// a before b in the order by x, then y.
bool lex_less(const Z2& a, const Z2& b) {
  const int cx = compare(a, b, 0);
  return cx != 0 ? cx < 0 : compare(a, b, 1) < 0;
}

// At least 3 distinct vertices, nonzero area, no two edges meeting except adjacent ones
// at their shared vertex (an edge may not fold back onto the previous one).
//
// O(n log n + k) for n vertices, k the number of pairs of edges whose bounding boxes
// overlap (about n for the outline of a part; only a polygon of many long edges stacked
// across each other, such as a comb, makes it large): the vertices are sorted to find
// repeats, and the edges are swept in the order of their boxes' left ends, each tested
// exactly against the edges whose boxes it overlaps.
void check_polygon(const std::vector<Vec2>& vertices, const std::string& path) {
  const std::size_t n = vertices.size();
  if (n < 3) malformed(path + ": a polygon needs at least 3 vertices");
  const std::vector<Z2> v = scaled_to_integers(vertices);
  // Repeats are neighbours once sorted (stably: a run of equal points keeps its indices in
  // order); the pair named is the one of smallest indices.
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return lex_less(v[a], v[b]); });
  std::size_t first = n, second = n;
  for (std::size_t k = 1; k < n; ++k)
    if (same(v[order[k - 1]], v[order[k]]) && order[k - 1] < first) {
      first = order[k - 1];
      second = order[k];
    }
  // A run of three or more equal points: its first two indices are order[k - 1], order[k]
  // at the run's start, and later neighbours in the run have larger first indices.
  if (first < n) malformed(path + ": vertices " + std::to_string(first) + " and " + std::to_string(second) + " coincide");
  if (sgn(area2(vertices)) == 0) malformed(path + ": the polygon has zero area");
  for (std::size_t i = 0; i < n; ++i) {
    const Z2 &a = v[i], &b = v[(i + 1) % n], &c = v[(i + 2) % n];
    if (orient(a, b, c) == 0 && turns_back(a, b, c))
      malformed(path + ": the polygon folds back at vertex " + std::to_string((i + 1) % n));
  }
  // Edge i runs from v[i] to v[i + 1]; its box is [lo_x, hi_x] x [lo_y, hi_y] (the
  // points holding those coordinates).
  struct Box {
    std::size_t edge;
    const Z2 *lo_x, *hi_x, *lo_y, *hi_y;
  };
  std::vector<Box> boxes(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Z2 &a = v[i], &b = v[(i + 1) % n];
    const bool ax = compare(a, b, 0) <= 0, ay = compare(a, b, 1) <= 0;
    boxes[i] = {i, ax ? &a : &b, ax ? &b : &a, ay ? &a : &b, ay ? &b : &a};
  }
  std::sort(boxes.begin(), boxes.end(), [](const Box& p, const Box& q) {
    const int c = compare(*p.lo_x, *q.lo_x, 0);
    return c != 0 ? c < 0 : p.edge < q.edge;
  });
  std::vector<const Box*> active;  // boxes that reach the current box's left end
  for (const Box& b : boxes) {
    active.erase(std::remove_if(active.begin(), active.end(),
                                [&](const Box* o) { return compare(*o->hi_x, *b.lo_x, 0) < 0; }),
                 active.end());
    for (const Box* o : active) {
      const std::size_t i = std::min(o->edge, b.edge), j = std::max(o->edge, b.edge);
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // adjacent: they share a vertex
      if (compare(*o->hi_y, *b.lo_y, 1) < 0 || compare(*b.hi_y, *o->lo_y, 1) < 0) continue;
      if (segments_meet(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n]))
        malformed(path + ": edges " + std::to_string(i) + " and " + std::to_string(j) + " intersect");
    }
    active.push_back(&b);
  }
}

// c strictly inside conv(s): strictly left of every edge of the hull of s, counterclockwise
// (Andrew's monotone chain on the integer points, collinear points dropped; no hull of
// positive area, no interior). O(n log n).
bool strictly_inside_hull(const std::vector<Vec2>& points, const Vec2& center) {
  std::vector<Vec2> all = points;
  all.push_back(center);
  std::vector<Z2> s = scaled_to_integers(all);  // one factor for the points and c
  const Z2 c = s.back();
  s.pop_back();
  std::sort(s.begin(), s.end(), lex_less);
  s.erase(std::unique(s.begin(), s.end(), [](const Z2& a, const Z2& b) { return same(a, b); }), s.end());
  if (s.size() < 3) return false;
  std::vector<const Z2*> hull;  // lower chain left to right, then upper chain right to left
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t base = hull.size();
    for (std::size_t k = 0; k < s.size(); ++k) {
      const Z2& p = pass == 0 ? s[k] : s[s.size() - 1 - k];
      while (hull.size() >= base + 2 && orient(*hull[hull.size() - 2], *hull.back(), p) <= 0) hull.pop_back();
      hull.push_back(&p);
    }
    hull.pop_back();  // the chain's last point starts the other chain
  }
  if (hull.size() < 3) return false;  // all points on one line
  for (std::size_t k = 0; k < hull.size(); ++k)
    if (orient(*hull[k], *hull[(k + 1) % hull.size()], c) <= 0) return false;
  return true;
}

// ---------------------------------------------------------------- case reading

std::string at(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }
std::string at(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

void expect(const Json& j, Json::Type t, const std::string& path) {
  if (j.type != t) malformed(path + ": expected " + describe(t) + ", got " + describe(j.type));
}

void only_keys(const Json& obj, const std::string& path, const std::set<std::string>& allowed) {
  for (const auto& m : obj.members)
    if (!allowed.count(m.first)) malformed(at(path, m.first) + ": unknown field");
}

const Json& required(const Json& obj, const std::string& key, const std::string& path) {
  const Json* j = obj.find(key);
  if (!j) malformed(at(path, key) + ": required field is missing");
  return *j;
}

// A case number: a JSON number or a string holding a rational.
Q number(const Json& j, const std::string& path) {
  if (j.type != Json::Type::kNumber && j.type != Json::Type::kString)
    malformed(path + ": expected a number, got " + describe(j.type));
  return exact_number(j.text, path);
}

Vec2 point(const Json& j, const std::string& path) {
  expect(j, Json::Type::kArray, path);
  if (j.items.size() != 2) malformed(path + ": expected a point [x, y]");
  return {number(j.items[0], at(path, 0)), number(j.items[1], at(path, 1))};
}

std::vector<Vec2> points(const Json& j, const std::string& path) {
  expect(j, Json::Type::kArray, path);
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < j.items.size(); ++i) out.push_back(point(j.items[i], at(path, i)));
  return out;
}

std::string text(const Json& j, const std::string& path) {
  expect(j, Json::Type::kString, path);
  return j.text;
}

// An edge index: an integer 0..n-1, as a JSON number or a string.
long edge_index(const Json& j, const std::string& path, std::size_t n_vertices) {
  const Q q = number(j, path);
  if (q.get_den() != 1 || sgn(q) < 0 || q >= Q(static_cast<long>(n_vertices)))
    malformed(path + ": not an edge index 0.." + std::to_string(n_vertices - 1));
  return q.get_num().get_si();
}

// A contact of a disk slider: a point exactly on the circle, with an optional normal that
// is a positive multiple of center - at, or the boundary. No edges, no line contacts.
CaseContact read_disk_contact(const Json& j, const std::string& path, const Case& slider, CaseContact c,
                              const std::string& type) {
  if (type == "line") malformed(at(path, "type") + ": a disk slider has no straight edges (no line contacts)");
  if (type != "point") malformed(at(path, "type") + ": expected \"point\" or \"boundary\" on a disk slider");
  if (j.find("edge")) malformed(at(path, "edge") + ": a disk slider has no edges");
  only_keys(j, path, {"id", "type", "at", "normal"});
  c.kind = CaseContact::Kind::kPoint;
  c.p = point(required(j, "at", path), at(path, "at"));
  const Vec2 d = sub(c.p, slider.center);
  if (dot(d, d) != slider.radius * slider.radius)
    malformed(at(path, "at") + ": the point " + str(c.p) + " is not on the circle (|at - center|^2 = " + str(dot(d, d)) +
              ", r^2 = " + str(slider.radius * slider.radius) + ")");
  if (const Json* n = j.find("normal")) {
    c.has_normal = true;
    c.q = point(*n, at(path, "normal"));
    const Vec2 inward = sub(slider.center, c.p);
    if (!(sgn(cross(inward, c.q)) == 0 && sgn(dot(inward, c.q)) > 0))
      malformed(at(path, "normal") + ": the normal " + str(c.q) + " is not a positive multiple of center - at = " +
                str(inward));
  }
  return c;
}

CaseContact read_contact(const Json& j, const std::string& path, const Case& slider) {
  const std::size_t n_vertices = slider.vertices.size();
  expect(j, Json::Type::kObject, path);
  CaseContact c;
  c.id = text(required(j, "id", path), at(path, "id"));
  if (c.id.empty()) malformed(at(path, "id") + ": the id must not be empty");
  const std::string type = text(required(j, "type", path), at(path, "type"));
  if (type == "boundary") {
    only_keys(j, path, {"id", "type"});
    c.kind = CaseContact::Kind::kBoundary;
    return c;
  }
  if (slider.disk) return read_disk_contact(j, path, slider, c, type);
  if (type == "point") {
    if (const Json* e = j.find("edge")) {
      if (j.find("at") || j.find("normal")) malformed(path + ": give either \"edge\" or \"at\" (and \"normal\")");
      only_keys(j, path, {"id", "type", "edge"});
      c.kind = CaseContact::Kind::kPointEdge;
      c.edge = edge_index(*e, at(path, "edge"), n_vertices);
      return c;
    }
    only_keys(j, path, {"id", "type", "at", "normal"});
    c.kind = CaseContact::Kind::kPoint;
    c.p = point(required(j, "at", path), at(path, "at"));
    if (const Json* n = j.find("normal")) {
      c.has_normal = true;
      c.q = point(*n, at(path, "normal"));
      if (sgn(c.q.x) == 0 && sgn(c.q.y) == 0) malformed(at(path, "normal") + ": the normal must be nonzero");
    }
    return c;
  }
  if (type != "line") malformed(at(path, "type") + ": expected \"line\", \"point\" or \"boundary\"");
  only_keys(j, path, {"id", "type", "edge", "from", "to"});
  if (const Json* e = j.find("edge")) {
    if (j.find("from") || j.find("to")) malformed(path + ": give either \"edge\" or \"from\"/\"to\"");
    c.kind = CaseContact::Kind::kEdge;
    c.edge = edge_index(*e, at(path, "edge"), n_vertices);
    return c;
  }
  c.kind = CaseContact::Kind::kSegment;
  c.p = point(required(j, "from", path), at(path, "from"));
  c.q = point(required(j, "to", path), at(path, "to"));
  if (same(c.p, c.q)) malformed(path + ": the contact has zero length");
  return c;
}

std::string hex(const std::string& bytes) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (unsigned char b : bytes) {
    out += digits[b >> 4];
    out += digits[b & 0xF];
  }
  return out;
}

void append_points(std::string& out, const std::vector<Vec2>& pts) {
  out += std::to_string(pts.size());
  for (const Vec2& p : pts) out += " " + str(p.x) + " " + str(p.y);
}

}  // namespace

const CaseContact* Case::find(const std::string& id) const {
  for (const CaseContact& c : contacts)
    if (c.id == id) return &c;
  return nullptr;
}

Case read_case(const Json& root) {
  expect(root, Json::Type::kObject, "(case)");
  only_keys(root, "", {"name", "comment", "slider", "mu", "contacts", "expected"});
  Case c;
  c.name = text(required(root, "name", ""), "name");
  if (c.name.empty()) malformed("name: the name must not be empty");
  if (const Json* comment = root.find("comment")) text(*comment, "comment");

  const Json& slider = required(root, "slider", "");
  expect(slider, Json::Type::kObject, "slider");
  only_keys(slider, "slider", {"vertices", "circle", "center_of_friction", "support"});
  if ((slider.find("vertices") != nullptr) == (slider.find("circle") != nullptr))
    malformed("slider: give exactly one of \"vertices\" or \"circle\"");
  c.disk = slider.find("circle") != nullptr;
  if (c.disk) {
    if (slider.find("support")) malformed("slider.support: a disk slider has no \"support\" (its support region is the disk)");
    const Json& circle = *slider.find("circle");
    expect(circle, Json::Type::kObject, "slider.circle");
    only_keys(circle, "slider.circle", {"center", "radius"});
    c.center = point(required(circle, "center", "slider.circle"), "slider.circle.center");
    c.radius = number(required(circle, "radius", "slider.circle"), "slider.circle.radius");
    if (sgn(c.radius) <= 0) malformed("slider.circle.radius: the radius must be positive");
  } else {
    c.vertices = points(required(slider, "vertices", "slider"), "slider.vertices");
    check_polygon(c.vertices, "slider.vertices");
  }
  if (const Json* cof = slider.find("center_of_friction")) c.cof_given = point(*cof, "slider.center_of_friction");
  if (const Json* sup = slider.find("support")) {
    expect(*sup, Json::Type::kObject, "slider.support");
    only_keys(*sup, "slider.support", {"polygon", "points", "holes"});
    const Json* poly = sup->find("polygon");
    const Json* pts = sup->find("points");
    if ((poly != nullptr) == (pts != nullptr))
      malformed("slider.support: give exactly one of \"polygon\" or \"points\"");
    c.support_kind = poly ? Case::Support::kPolygon : Case::Support::kPoints;
    const std::string path = poly ? "slider.support.polygon" : "slider.support.points";
    c.support_given = points(poly ? *poly : *pts, path);
    if (poly) check_polygon(c.support_given, path);
    if (c.support_given.empty()) malformed(path + ": at least one support point is required");
    if (const Json* holes = sup->find("holes")) {
      if (!poly) malformed("slider.support.holes: holes belong to a support polygon");
      if (!c.cof_given) malformed("slider.support.holes: a support region with holes needs slider.center_of_friction");
      expect(*holes, Json::Type::kArray, "slider.support.holes");
      for (std::size_t k = 0; k < holes->items.size(); ++k) {
        const std::string hpath = at("slider.support.holes", k);
        c.holes_given.push_back(points(holes->items[k], hpath));
        check_polygon(c.holes_given.back(), hpath);
      }
    }
  }

  c.mu = number(required(root, "mu", ""), "mu");
  if (sgn(c.mu) < 0) malformed("mu: the friction coefficient must be >= 0");

  const Json& contacts = required(root, "contacts", "");
  expect(contacts, Json::Type::kArray, "contacts");
  if (contacts.items.empty()) malformed("contacts: at least one contact is required");
  std::set<std::string> ids;
  for (std::size_t i = 0; i < contacts.items.size(); ++i) {
    c.contacts.push_back(read_contact(contacts.items[i], at("contacts", i), c));
    if (!ids.insert(c.contacts.back().id).second)
      malformed(at(at("contacts", i), "id") + ": duplicate contact id \"" + c.contacts.back().id + "\"");
  }

  if (c.disk) {
    // COF: given, strictly inside the disk, or the center. The support region is the disk
    // itself; r2 and the support list serve Stable only, which a disk does not have.
    c.cof = c.cof_given ? *c.cof_given : c.center;
    const Vec2 d = sub(c.cof, c.center);
    if (!(dot(d, d) < c.radius * c.radius))
      malformed("slider.center_of_friction: the center of friction " + str(c.cof) + " is not strictly inside the disk");
    c.r2 = 0;
    return c;
  }
  // COF: given, or the area centroid sum((p_i + p_{i+1}) cross(p_i, p_{i+1})) / (3 sum cross).
  if (c.cof_given) {
    c.cof = *c.cof_given;
  } else {
    Q sx = 0, sy = 0;
    const std::size_t n = c.vertices.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 &p = c.vertices[i], &q = c.vertices[(i + 1) % n];
      const Q k = cross(p, q);
      sx += (p.x + q.x) * k;
      sy += (p.y + q.y) * k;
    }
    const Q den = 3 * area2(c.vertices);
    c.cof = {sx / den, sy / den};
  }
  const std::vector<Vec2>& sup = c.support_kind == Case::Support::kDefault ? c.vertices : c.support_given;
  if (!strictly_inside_hull(sup, c.cof))
    malformed("slider: the center of friction is not strictly inside the convex hull of the support");
  c.r2 = 0;
  for (const Vec2& s : sup) {
    c.support.push_back(sub(s, c.cof));
    const Q d2 = dot(c.support.back(), c.support.back());
    if (d2 > c.r2) c.r2 = d2;
  }
  for (const std::vector<Vec2>& h : c.holes_given) {
    c.holes.emplace_back();
    for (const Vec2& p : h) c.holes.back().push_back(sub(p, c.cof));
  }
  c.vertices_z = scaled_to_integers(c.vertices);
  c.support_z = scaled_to_integers(sup);
  return c;
}

std::string canonical_text(const Case& c) {
  std::string out = "pushcert-case-v1\n";
  out += "name " + hex(c.name) + "\n";
  out += "mu " + str(c.mu) + "\n";
  if (c.disk) {
    out += "circle " + str(c.center.x) + " " + str(c.center.y) + " " + str(c.radius) + "\n";
  } else {
    out += "vertices ";
    append_points(out, c.vertices);
    out += "\n";
  }
  out += c.cof_given ? "cof " + str(c.cof_given->x) + " " + str(c.cof_given->y) + "\n" : "cof default\n";
  if (c.support_kind == Case::Support::kDefault) {
    out += "support default\n";
  } else {
    out += c.support_kind == Case::Support::kPolygon ? "support polygon " : "support points ";
    append_points(out, c.support_given);
    out += "\n";
  }
  for (const std::vector<Vec2>& h : c.holes_given) {
    out += "support hole ";
    append_points(out, h);
    out += "\n";
  }
  for (const CaseContact& k : c.contacts) {
    out += "contact " + hex(k.id);
    switch (k.kind) {
      case CaseContact::Kind::kEdge: out += " line edge " + std::to_string(k.edge); break;
      case CaseContact::Kind::kSegment:
        out += " line segment " + str(k.p.x) + " " + str(k.p.y) + " " + str(k.q.x) + " " + str(k.q.y);
        break;
      case CaseContact::Kind::kPoint:
        out += " point " + str(k.p.x) + " " + str(k.p.y);
        if (k.has_normal) out += " normal " + str(k.q.x) + " " + str(k.q.y);
        break;
      case CaseContact::Kind::kPointEdge: out += " point edge " + std::to_string(k.edge); break;
      case CaseContact::Kind::kBoundary: out += " boundary"; break;
    }
    out += "\n";
  }
  return out;
}

// ---------------------------------------------------------------- Stable's half-spaces

const std::array<const char*, 8> kLabels = {
    "friction_right.low", "friction_right.high", "friction_left.low",   "friction_left.high",
    "endpoint_a.tip_line", "endpoint_a.bisector", "endpoint_b.tip_line", "endpoint_b.bisector"};

Vec3 primitive(const Vec3& v) {
  // On integers throughout: l the lcm of the denominators, z_k = num_k (l / den_k), and
  // each z_k divided by their gcd (both divisions exact), with no rational reduction.
  mpz_class l = 1, g = 0;
  for (const Q& c : v) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), c.get_den_mpz_t());
  mpz_class z[3];
  for (int k = 0; k < 3; ++k) {
    mpz_divexact(z[k].get_mpz_t(), l.get_mpz_t(), v[k].get_den_mpz_t());
    z[k] *= v[k].get_num();
    mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), z[k].get_mpz_t());
  }
  Vec3 out;
  if (g == 0) return out;  // the zero vector
  for (int k = 0; k < 3; ++k) {
    mpz_divexact(z[k].get_mpz_t(), z[k].get_mpz_t(), g.get_mpz_t());
    out[k] = Q(z[k]);
  }
  return out;
}

namespace {

// The exact line of an edge contact's hull-side and within-edge tests, on the integer
// vertices: p, q the contact's ends in the case, swapped so that every vertex lies on
// the left of p -> q (inward normal perp(q - p)). Refutes a contact off the hull.
void orient_edge(const Case& c, const CaseContact& k, std::size_t* ip, std::size_t* iq) {
  const std::vector<Z2>& v = c.vertices_z;
  bool pos = false, neg = false;
  for (const Z2& x : v) {
    const int s = orient(v[*ip], v[*iq], x);
    pos = pos || s > 0;
    neg = neg || s < 0;
  }
  if (pos && neg) refuted("contact \"" + k.id + "\" is not on the convex hull of the slider (vertices on both sides)");
  if (neg) std::swap(*ip, *iq);
}

// The indices of the least and the greatest of d . s over the support points s, for the
// integer direction dz = a positive multiple of d (the order is that of the rationals).
std::pair<std::size_t, std::size_t> extreme_support(const Case& c, const Z2& dz) {
  std::size_t imin = 0, imax = 0;
  // Small direction and points: each product below 2^124, their sum below 2^125.
  bool small = dz.small;
  for (const Z2& s : c.support_z) small = small && s.small;
  if (small) {
    Wide lo = 0, hi = 0;
    for (std::size_t i = 0; i < c.support_z.size(); ++i) {
      const Z2& s = c.support_z[i];
      const Wide t = static_cast<Wide>(dz.sx) * s.sx + static_cast<Wide>(dz.sy) * s.sy;
      if (i == 0 || t < lo) {
        lo = t;
        imin = i;
      }
      if (i == 0 || t > hi) {
        hi = t;
        imax = i;
      }
    }
    return {imin, imax};
  }
  mpz_class t, lo, hi;
  for (std::size_t i = 0; i < c.support_z.size(); ++i) {
    const Z2& s = c.support_z[i];
    mpz_mul(t.get_mpz_t(), dz.x.get_mpz_t(), s.x.get_mpz_t());
    mpz_addmul(t.get_mpz_t(), dz.y.get_mpz_t(), s.y.get_mpz_t());
    if (i == 0 || mpz_cmp(t.get_mpz_t(), lo.get_mpz_t()) < 0) {
      lo = t;
      imin = i;
    }
    if (i == 0 || mpz_cmp(t.get_mpz_t(), hi.get_mpz_t()) > 0) {
      hi = t;
      imax = i;
    }
  }
  return {imin, imax};
}

}  // namespace

LineGeometry line_geometry(const Case& c, const CaseContact& k) {
  if (c.disk || !k.is_line()) refuted("contact \"" + k.id + "\" is not a line contact of a polygon slider");
  const std::size_t n = c.vertices.size();
  Vec2 p, q;
  // An edge contact's ends are vertices: its hull-side test and its friction bands run on
  // the integer vertices and support points (edge_p, edge_q their indices). So do those
  // of a contact given by its ends when both are distinct vertices (a notch's bridge).
  const bool on_edge = k.kind == CaseContact::Kind::kEdge;
  bool by_vertices = on_edge;
  std::size_t edge_p = 0, edge_q = 0;
  if (on_edge) {
    edge_p = static_cast<std::size_t>(k.edge);
    edge_q = (edge_p + 1) % n;
  } else {
    std::size_t ip = n, iq = n;
    for (std::size_t i = 0; i < n && (ip == n || iq == n); ++i) {
      if (ip == n && c.vertices[i].x == k.p.x && c.vertices[i].y == k.p.y) ip = i;
      if (iq == n && c.vertices[i].x == k.q.x && c.vertices[i].y == k.q.y) iq = i;
    }
    if (ip < n && iq < n && ip != iq) {
      by_vertices = true;
      edge_p = ip;
      edge_q = iq;
    }
  }
  if (by_vertices) {
    orient_edge(c, k, &edge_p, &edge_q);
    p = c.vertices[edge_p];
    q = c.vertices[edge_q];
  } else {
    p = k.p;
    q = k.q;
    // The hull side: all vertices on one closed side of the line; the inward normal
    // n = perp(q - p) points to that side (swap p and q if needed).
    bool pos = false, neg = false;
    for (const Vec2& v : c.vertices) {
      const int s = sgn(dot(sub(v, p), perp(sub(q, p))));
      pos = pos || s > 0;
      neg = neg || s < 0;
    }
    if (pos && neg) refuted("contact \"" + k.id + "\" is not on the convex hull of the slider (vertices on both sides)");
    if (neg) std::swap(p, q);
  }
  // The segment must lie within the hull edge: between the extreme vertices on its line.
  // When the ends are two of those vertices (at 0 and |u|^2 along u) it holds, so only
  // a segment with an end off the vertices needs the scan.
  const Vec2 u = sub(q, p);
  if (!by_vertices) {
    bool first = true;
    Q tmin, tmax;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2& v = c.vertices[i];
      if (sgn(dot(sub(v, p), perp(u))) != 0) continue;
      const Q t = dot(sub(v, p), u);
      if (first || t < tmin) tmin = t;
      if (first || t > tmax) tmax = t;
      first = false;
    }
    if (first || sgn(tmin) > 0 || tmax < dot(u, u))
      refuted("contact \"" + k.id + "\" does not lie within an edge of the convex hull of the slider");
  }

  LineGeometry g;
  g.a = sub(p, c.cof);
  g.b = sub(q, c.cof);
  g.n = perp(sub(g.b, g.a));
  const Vec2 t = perp_cw(g.n);
  const Vec2 dr = {g.n.x + c.mu * t.x, g.n.y + c.mu * t.y};
  const Vec2 dl = {g.n.x - c.mu * t.x, g.n.y - c.mu * t.y};
  // A contact given by its ends: the extremes found on integers too, for the direction
  // times the lcm of its denominators (a positive multiple, so the order is the same).
  auto friction = [&](const char* source, const Vec2& d, bool ccw_low) {
    mpz_class l = 1;
    mpz_lcm(l.get_mpz_t(), d.x.get_den_mpz_t(), d.y.get_den_mpz_t());
    Z2 dz{d.x.get_num() * (l / d.x.get_den()), d.y.get_num() * (l / d.y.get_den())};
    set_small(dz);
    const std::pair<std::size_t, std::size_t> ext = extreme_support(c, dz);
    return Band{source, d, dot(d, c.support[ext.first]), dot(d, c.support[ext.second]), ccw_low};
  };
  // Ends at vertices: the same extremes found on integers. With N = perp(Q - P) on the
  // integer vertices (a positive multiple of n) and mu = m / e, e N +- m perp_cw(N) is a
  // positive multiple of n +- mu t, and the support points differ from the slider frame's
  // by a positive factor and the COF, so the minimum and maximum are at the same points.
  auto friction_z = [&](const char* source, const Vec2& d, bool ccw_low, int side) {
    const Z2 &zp = c.vertices_z[edge_p], &zq = c.vertices_z[edge_q];
    const mpz_class nx = zp.y - zq.y, ny = zq.x - zp.x;  // perp(Q - P)
    const mpz_class &m = c.mu.get_num(), &e = c.mu.get_den();
    Z2 dz{e * nx + side * m * ny, e * ny - side * m * nx};  // perp_cw(N) = (N.y, -N.x)
    set_small(dz);
    const std::pair<std::size_t, std::size_t> ext = extreme_support(c, dz);
    return Band{source, d, dot(d, c.support[ext.first]), dot(d, c.support[ext.second]), ccw_low};
  };
  g.bands[0] = by_vertices ? friction_z("friction_right", dr, true, 1) : friction("friction_right", dr, true);
  g.bands[1] = by_vertices ? friction_z("friction_left", dl, false, -1) : friction("friction_left", dl, false);
  g.bands[2] = Band{"endpoint_a", g.a, -c.r2, dot(g.a, g.a) / 2, false};
  g.bands[3] = Band{"endpoint_b", g.b, -c.r2, dot(g.b, g.b) / 2, true};
  // Band (d, low, high): ccw side low gives low*w - psi_d(v) >= 0 and high*w - psi_d(v) >= 0,
  // ccw side high the negatives; psi_d(v) = d.y*vx - d.x*vy.
  for (int i = 0; i < 4; ++i) {
    const Band& b = g.bands[i];
    const Q s = b.ccw_low ? 1 : -1;
    g.halfspaces[2 * i] = primitive({Q(-s * b.d.y), Q(s * b.d.x), Q(s * b.low)});
    g.halfspaces[2 * i + 1] = primitive({Q(-s * b.d.y), Q(s * b.d.x), Q(s * b.high)});
  }
  return g;
}

// ---------------------------------------------------------------- point-type contacts

bool in_cone(const ForceCone& c, const Vec2& f) {
  if (sgn(f.x) == 0 && sgn(f.y) == 0) return false;
  const int s = sgn(cross(c.g1, c.g2));
  // A ray (mu = 0): a positive multiple of g1.
  if (s == 0) return sgn(cross(c.g1, f)) == 0 && sgn(dot(c.g1, f)) > 0;
  // f = a g1 + b g2 with a = cross(f, g2) / cross(g1, g2), b = cross(g1, f) / cross(g1, g2).
  const int a = sgn(cross(f, c.g2)), b = sgn(cross(c.g1, f));
  return (a == 0 || a == s) && (b == 0 || b == s);
}

namespace {

Vec2 scaled(const Vec2& v, const Q& k) { return {v.x * k, v.y * k}; }
Vec2 add(const Vec2& a, const Vec2& b) { return {a.x + b.x, a.y + b.y}; }

// FC(n) = cone(n + mu perp_cw(n), n - mu perp_cw(n)).
ForceCone friction_cone(const Vec2& n, const Q& mu) {
  const Vec2 t = scaled(perp_cw(n), mu);
  return {add(n, t), sub(n, t)};
}

// The inward normal of polygon edge i: perp(v_{i+1} - v_i), negated for a clockwise polygon.
Vec2 edge_normal(const std::vector<Vec2>& v, std::size_t i) {
  const Vec2 n = perp(sub(v[(i + 1) % v.size()], v[i]));
  return sgn(area2(v)) > 0 ? n : scaled(n, -1);
}

bool on_closed_segment(const Vec2& a, const Vec2& b, const Vec2& p) { return orient(a, b, p) == 0 && within(a, b, p); }

std::string show(const ForceCone& c) { return "cone(" + str(c.g1) + ", " + str(c.g2) + ")"; }

}  // namespace

namespace {

// The pieces of a disk's contacts, slider frame: the center is center - COF.
PointGeometry disk_geometry(const Case& c, const CaseContact& k) {
  const Vec2 center = sub(c.center, c.cof);
  const Q r2 = c.radius * c.radius;
  const std::string who = "contact \"" + k.id + "\": ";
  PointGeometry g;
  switch (k.kind) {
    case CaseContact::Kind::kPoint: {
      // Validated when the case was read; checked again here, failing closed.
      const Vec2 at = sub(k.p, c.cof), inward = sub(center, at);
      if (dot(inward, inward) != r2) refuted(who + "the point " + str(k.p) + " is not on the circle (the case is invalid)");
      if (k.has_normal && !(sgn(cross(inward, k.q)) == 0 && sgn(dot(inward, k.q)) > 0))
        refuted(who + "the normal " + str(k.q) + " is not a positive multiple of center - at = " + str(inward) +
                " (the case is invalid)");
      g.pieces.push_back({"the point " + str(at), at, at, {friction_cone(k.has_normal ? k.q : inward, c.mu)}, 1});
      const ForceCone& fc = g.pieces.back().cones[0];
      for (const Vec2& d : {fc.g1, fc.g2}) g.generators.push_back({d.x, d.y, cross(at, d)});
      return g;
    }
    case CaseContact::Kind::kBoundary: {
      Piece circle{"the circle |at - " + str(center) + "|^2 = " + str(r2), center, center, {}, 0};
      circle.circle = true;
      circle.r2 = r2;
      circle.mu = c.mu;
      g.pieces.push_back(circle);
      g.disk_boundary = true;
      g.pure_disk = sgn(c.mu) == 0 && sgn(center.x) == 0 && sgn(center.y) == 0;
      return g;
    }
    default: refuted(who + "a disk slider has only point contacts on its circle and boundary contacts");
  }
}

}  // namespace

PointGeometry point_geometry(const Case& c, const CaseContact& k) {
  if (c.disk) return disk_geometry(c, k);
  const std::size_t n = c.vertices.size();
  std::vector<Vec2> v;  // slider frame
  for (const Vec2& x : c.vertices) v.push_back(sub(x, c.cof));
  std::vector<Vec2> normals;
  for (std::size_t i = 0; i < n; ++i) normals.push_back(edge_normal(v, i));
  const std::string who = "contact \"" + k.id + "\": ";

  PointGeometry g;
  auto edge_piece = [&](std::size_t i) {
    return Piece{"edge " + std::to_string(i), v[i], v[(i + 1) % n], {friction_cone(normals[i], c.mu)}, 1};
  };
  switch (k.kind) {
    case CaseContact::Kind::kPoint: {
      const Vec2 at = sub(k.p, c.cof);
      std::optional<Vec2> normal;
      for (std::size_t i = 0; i < n && !normal; ++i) {
        if (!same(v[i], at)) continue;
        const ForceCone between{normals[(i + n - 1) % n], normals[i]};
        if (!k.has_normal) refuted(who + "a point contact at vertex " + std::to_string(i) + " needs \"normal\" (the case is invalid)");
        if (!in_cone(between, k.q))
          refuted(who + "the normal " + str(k.q) + " is not between the inward normals " + str(between.g1) + " and " +
                  str(between.g2) + " of the edges meeting at vertex " + std::to_string(i) + " (the case is invalid)");
        normal = k.q;
      }
      for (std::size_t i = 0; i < n && !normal; ++i) {
        if (!on_closed_segment(v[i], v[(i + 1) % n], at)) continue;
        if (k.has_normal && !(sgn(cross(normals[i], k.q)) == 0 && sgn(dot(normals[i], k.q)) > 0))
          refuted(who + "the normal " + str(k.q) + " is not a positive multiple of the inward normal " + str(normals[i]) +
                  " of edge " + std::to_string(i) + " (the case is invalid)");
        normal = k.has_normal ? k.q : normals[i];
      }
      if (!normal) refuted(who + "the point " + str(k.p) + " is not on the slider boundary (the case is invalid)");
      g.pieces.push_back({"the point " + str(at), at, at, {friction_cone(*normal, c.mu)}, 1});
      break;
    }
    case CaseContact::Kind::kPointEdge: g.pieces.push_back(edge_piece(static_cast<std::size_t>(k.edge))); break;
    case CaseContact::Kind::kBoundary:
      for (std::size_t i = 0; i < n; ++i) g.pieces.push_back(edge_piece(i));
      for (std::size_t i = 0; i < n; ++i) {
        const Vec2& before = normals[(i + n - 1) % n];
        g.pieces.push_back({"vertex " + std::to_string(i), v[i], v[i],
                            {friction_cone(before, c.mu), friction_cone(normals[i], c.mu), ForceCone{before, normals[i]}},
                            2});
      }
      break;
    default: refuted(who + "a line contact has no wrench pieces");
  }
  for (const Piece& p : g.pieces) {
    std::vector<Vec2> ends = {p.a};
    if (!same(p.a, p.b)) ends.push_back(p.b);
    for (const Vec2& q : ends)
      for (std::size_t i = 0; i < p.friction_cones; ++i)
        for (const Vec2& d : {p.cones[i].g1, p.cones[i].g2}) g.generators.push_back({d.x, d.y, cross(q, d)});
  }
  return g;
}

std::string cannot_apply(const PointGeometry& g, const Vec2& at, const Vec2& force) {
  if (sgn(force.x) == 0 && sgn(force.y) == 0) return "the force is zero";
  std::string outside;
  for (const Piece& p : g.pieces) {
    if (p.circle) {
      // A disk's boundary: at on the circle, force in FC(center - at).
      const Vec2 inward = sub(p.a, at);
      if (dot(inward, inward) != p.r2) continue;
      const ForceCone fc = friction_cone(inward, p.mu);
      if (in_cone(fc, force)) return "";
      outside += (outside.empty() ? "" : "; ") + p.name + " allows " + show(fc) + " at " + str(at);
      continue;
    }
    if (!on_closed_segment(p.a, p.b, at)) continue;
    std::string cones;
    for (const ForceCone& c : p.cones) {
      if (in_cone(c, force)) return "";
      cones += (cones.empty() ? "" : " or ") + show(c);
    }
    outside += (outside.empty() ? "" : "; ") + p.name + " allows " + cones;
  }
  if (!outside.empty()) return "the force " + str(force) + " at " + str(at) + " is outside the cones there: " + outside;
  std::string places;
  for (const Piece& p : g.pieces) {
    if (places.size() > 200) {
      places += ", ...";
      break;
    }
    places += (places.empty() ? "" : ", ") + p.name + (same(p.a, p.b) ? "" : " " + str(p.a) + "-" + str(p.b));
  }
  return str(at) + " is not where the pusher may touch (" + places + ")";
}

}  // namespace check
