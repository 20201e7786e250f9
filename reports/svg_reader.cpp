#include "reports/svg_reader.h"

#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>

#include "geometry/affine_map.h"
#include "reports/rational_literal.h"

namespace pushcert {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct ElementError {
  std::string reason;
};

// The numbers and flags of an attribute, in the SVG grammar: "10-5" is two numbers,
// "1.5.5" is 1.5 and .5, commas and blanks separate.
class Scanner {
 public:
  explicit Scanner(const char* text) : s_(text ? text : "") {}
  void skip() {
    while (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r' || s_[i_] == ',') ++i_;
  }
  bool done() {
    skip();
    return s_[i_] == '\0';
  }
  char peek() {
    skip();
    return s_[i_];
  }
  char take() { return s_[i_++]; }
  bool at_number() {
    const char c = peek();
    return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
  }
  Rational number() {
    skip();
    const std::size_t start = i_;
    if (s_[i_] == '+' || s_[i_] == '-') ++i_;
    bool digits = false, dot = false;
    while ((s_[i_] >= '0' && s_[i_] <= '9') || (s_[i_] == '.' && !dot)) {
      if (s_[i_] == '.') dot = true; else digits = true;
      ++i_;
    }
    if (digits && (s_[i_] == 'e' || s_[i_] == 'E')) {
      std::size_t j = i_ + 1;
      if (s_[j] == '+' || s_[j] == '-') ++j;
      if (s_[j] >= '0' && s_[j] <= '9') {
        i_ = j;
        while (s_[i_] >= '0' && s_[i_] <= '9') ++i_;
      }
    }
    const std::string token(s_ + start, i_ - start);
    std::string why;
    const std::optional<Rational> q = digits ? parse_rational_literal(token, &why) : std::nullopt;
    if (!q) throw ElementError{"'" + std::string(s_ + start, std::min<std::size_t>(std::strlen(s_ + start), 20)) +
                               "' is not a number"};
    return *q;
  }
  bool flag() {
    const char c = peek();
    if (c != '0' && c != '1') throw ElementError{"an arc flag must be 0 or 1"};
    ++i_;
    return c == '1';
  }
  // The unit suffix after a length ("mm", "%", ""), up to the end.
  std::string rest() {
    skip();
    return std::string(s_ + i_);
  }

 private:
  const char* s_;
  std::size_t i_ = 0;
};

Rational attr_number(const pugi::xml_node& n, const char* name, const Rational& fallback) {
  const pugi::xml_attribute a = n.attribute(name);
  if (!a) return fallback;
  Scanner s(a.value());
  const Rational q = s.number();
  std::string unit = s.rest();
  if (!unit.empty() && unit != "px") throw ElementError{std::string("attribute ") + name + ": the unit '" + unit + "' is not read here"};
  return q;
}

Rational required_number(const pugi::xml_node& n, const char* name) {
  if (!n.attribute(name)) throw ElementError{std::string("attribute ") + name + " is missing"};
  return attr_number(n, name, Rational(0));
}

AffineMap parse_transform(const char* text) {
  AffineMap m;
  std::string s = text ? text : "";
  std::size_t i = 0;
  while (true) {
    while (i < s.size() && (s[i] == ' ' || s[i] == ',' || s[i] == '\t' || s[i] == '\n' || s[i] == '\r')) ++i;
    if (i >= s.size()) break;
    const std::size_t open = s.find('(', i), close = s.find(')', i);
    if (open == std::string::npos || close == std::string::npos || close < open)
      throw ElementError{"transform '" + s.substr(0, 40) + "' is malformed"};
    std::string name = s.substr(i, open - i);
    while (!name.empty() && name.back() == ' ') name.pop_back();
    const std::string args = s.substr(open + 1, close - open - 1);
    Scanner sc(args.c_str());
    std::vector<Rational> v;
    while (!sc.done()) v.push_back(sc.number());
    AffineMap t;
    bool exact = true;
    if (name == "matrix" && v.size() == 6) {
      t = AffineMap{v[0], v[1], v[2], v[3], v[4], v[5]};
    } else if (name == "translate" && (v.size() == 1 || v.size() == 2)) {
      t = translation(v[0], v.size() == 2 ? v[1] : Rational(0));
    } else if (name == "scale" && (v.size() == 1 || v.size() == 2)) {
      t = scaling(v[0], v.size() == 2 ? v[1] : v[0]);
    } else if (name == "rotate" && (v.size() == 1 || v.size() == 3)) {
      t = rotation_degrees(v[0], &exact);
      if (v.size() == 3) t = compose(translation(v[1], v[2]), compose(t, translation(-v[1], -v[2])));
    } else if ((name == "skewX" || name == "skewY") && v.size() == 1) {
      // Reduced exactly into [0, 180) first: tan has that period, and a huge angle would
      // turn into an infinite double.
      const Rational k = rational_of_double(std::tan(to_double(reduced_modulo(v[0], Rational(180))) * kPi / 180),
                                            "the skew angle's tangent");
      if (name == "skewX") t.c = sign(v[0]) == 0 ? Rational(0) : k;
      else t.b = sign(v[0]) == 0 ? Rational(0) : k;
    } else {
      throw ElementError{"transform function '" + name + "' with " + std::to_string(v.size()) + " numbers is not SVG"};
    }
    m = compose(m, t);
    i = close + 1;
  }
  return m;
}

BoundaryPiece conic(const Vec2& c, const Vec2& u, const Vec2& v, double t0, double t1, const std::string& source) {
  BoundaryPiece p;
  p.kind = BoundaryPiece::Kind::kConicArc;
  p.source = source;
  p.center = c;
  p.u = u;
  p.v = v;
  p.t_from = t0;
  p.t_to = t1;
  return p;
}

// E(k pi / 2) exactly.
Vec2 quarter_point(const Vec2& c, const Vec2& u, const Vec2& v, int k) {
  switch (((k % 4) + 4) % 4) {
    case 0: return c + u;
    case 1: return c + v;
    case 2: return c - u;
    default: return c - v;
  }
}

BoundaryPiece quarter_arc(const Vec2& c, const Vec2& u, const Vec2& v, int k, const std::string& source) {
  BoundaryPiece p = conic(c, u, v, k * kPi / 2, (k + 1) * kPi / 2, source);
  p.from = quarter_point(c, u, v, k);
  p.to = quarter_point(c, u, v, k + 1);
  p.exact_ends = true;
  return p;
}

BoundaryPiece full_conic(const Vec2& c, const Vec2& u, const Vec2& v, const std::string& source) {
  BoundaryPiece p = conic(c, u, v, 0, 2 * kPi, source);
  p.from = p.to = c + u;
  p.exact_ends = true;
  return p;
}

// The SVG arc from p0 to p1 (endpoint form, F.6.5 of the SVG specification) as a conic
// piece. Its center is irrational in general: computed in doubles and taken exactly,
// so the arc is that of an ellipse through p0 and p1 up to rounding (exact_ends false).
std::optional<BoundaryPiece> svg_arc(const Vec2& p0, const Vec2& p1, Rational rx, Rational ry, const Rational& phi,
                                     bool large, bool sweep, const std::string& source) {
  if (p0 == p1) return std::nullopt;
  if (sign(rx) < 0) rx = -rx;
  if (sign(ry) < 0) ry = -ry;
  if (sign(rx) == 0 || sign(ry) == 0) return segment_piece(p0, p1, source);
  bool exact = true;
  const Vec2 dir = unit_direction_degrees(phi, &exact);
  const double cp = to_double(dir.x), sp = to_double(dir.y);
  const double x0 = to_double(p0.x), y0 = to_double(p0.y), x1 = to_double(p1.x), y1 = to_double(p1.y);
  const double dx = (x0 - x1) / 2, dy = (y0 - y1) / 2;
  const double xp = cp * dx + sp * dy, yp = -sp * dx + cp * dy;
  double a = to_double(rx), b = to_double(ry);
  const double lambda = xp * xp / (a * a) + yp * yp / (b * b);
  Rational scale(1);
  if (lambda > 1) {
    // Radii too small: scaled up to just reach, and a hair beyond so that the chord fits.
    const double s = std::sqrt(lambda) * (1 + 1e-12);
    scale = rational_of_double(s, "the arc's radius scale");
    a *= s;
    b *= s;
  }
  const double num = a * a * b * b - a * a * yp * yp - b * b * xp * xp;
  const double den = a * a * yp * yp + b * b * xp * xp;
  double k = std::sqrt(std::max(0.0, num / den));
  if (large == sweep) k = -k;
  const double cxp = k * a * yp / b, cyp = -k * b * xp / a;
  const double cx = cp * cxp - sp * cyp + (x0 + x1) / 2, cy = sp * cxp + cp * cyp + (y0 + y1) / 2;
  auto angle = [](double ux, double uy, double vx, double vy) { return std::atan2(ux * vy - uy * vx, ux * vx + uy * vy); };
  const double t1 = angle(1, 0, (xp - cxp) / a, (yp - cyp) / b);
  double dt = angle((xp - cxp) / a, (yp - cyp) / b, (-xp - cxp) / a, (-yp - cyp) / b);
  if (!sweep && dt > 0) dt -= 2 * kPi;
  if (sweep && dt < 0) dt += 2 * kPi;
  // Numbers of the file near the limits of doubles overflow above; refused by name.
  if (!std::isfinite(t1) || !std::isfinite(dt)) throw ElementError{"the arc's numbers are out of the range of doubles"};
  const Vec2 c{rational_of_double(cx, "the arc's center"), rational_of_double(cy, "the arc's center")};
  const Vec2 u = (scale * rx) * dir, v = (scale * ry) * perp(dir);
  BoundaryPiece p = dt > 0 ? conic(c, u, v, t1, t1 + dt, source) : conic(c, u, v, t1 + dt, t1, source);
  p.from = dt > 0 ? p0 : p1;
  p.to = dt > 0 ? p1 : p0;
  p.exact_ends = false;
  return dt > 0 ? p : reversed(p);
}

class SvgReader {
 public:
  SvgReader(const std::string& text, const DrawingReadOptions& options) : text_(text), options_(options) {
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') line_starts_.push_back(i + 1);
  }

  ReadDrawing read() {
    pugi::xml_document doc;
    const pugi::xml_parse_result parsed = doc.load_buffer(text_.data(), text_.size(), pugi::parse_default);
    if (!parsed) throw DrawingReadError(line_of(parsed.offset), std::string("malformed XML: ") + parsed.description());
    const pugi::xml_node root = doc.document_element();
    if (std::strcmp(local_name(root), "svg") != 0) throw DrawingReadError(line_of(root.offset_debug()), "the root element is not <svg>");
    AffineMap top = root_map(root);
    walk(root, top, false, false, options_.outline_layer.empty());
    return std::move(result_);
  }

 private:
  static const char* local_name(const pugi::xml_node& n) {
    const char* name = n.name();
    const char* colon = std::strrchr(name, ':');
    return colon ? colon + 1 : name;
  }

  std::size_t line_of(std::ptrdiff_t offset) const {
    if (offset < 0) return 0;
    return static_cast<std::size_t>(std::upper_bound(line_starts_.begin(), line_starts_.end(),
                                                     static_cast<std::size_t>(offset)) - line_starts_.begin());
  }

  std::string source_of(const pugi::xml_node& n) const {
    const char* id = n.attribute("id").value();
    return std::string("<") + n.name() + (*id ? std::string(" id=\"") + id + "\"" : "") + "> (line " +
           std::to_string(line_of(n.offset_debug())) + ")";
  }

  // The map from the root's user units to the output frame: the viewBox, the physical
  // unit of width/height, the flip of the y axis.
  AffineMap root_map(const pugi::xml_node& root) {
    const std::size_t line = line_of(root.offset_debug());
    try {
      std::optional<LengthUnit> unit;
      std::optional<Rational> width;  // in `unit`, or in outer user units without one
      if (const pugi::xml_attribute w = root.attribute("width")) {
        Scanner s(w.value());
        const Rational value = s.number();
        const std::string suffix = s.rest();
        if (suffix != "%") width = value;  // a percentage: of a viewer's window, no size
        if (!suffix.empty() && suffix != "%") {
          unit = length_unit_named(suffix);
          if (!unit) throw DrawingReadError(line, "unknown unit: width=\"" + std::string(w.value()) + "\"");
        }
      }
      AffineMap view;
      Rational per_user(1);  // drawing units per user unit
      if (const pugi::xml_attribute vb = root.attribute("viewBox")) {
        Scanner s(vb.value());
        std::vector<Rational> v;
        while (!s.done()) v.push_back(s.number());
        if (v.size() != 4 || sign(v[2]) <= 0 || sign(v[3]) <= 0)
          throw DrawingReadError(line, "viewBox=\"" + std::string(vb.value()) +
                                           "\" is not four numbers with positive width and height");
        view = translation(-v[0], -v[1]);
        if (width) per_user = *width / v[2];
      }
      if (unit && options_.units) {
        per_user = per_user * unit->millimetres / options_.units->millimetres;
        result_.units = options_.units->name;
      } else if (unit) {
        result_.units = unit->name;
      } else if (options_.units) {
        result_.units = options_.units->name;  // user units, as --units names them
      }
      return compose(scaling(per_user, -per_user), view);
    } catch (const ElementError& e) {
      throw DrawingReadError(line, "<svg>: " + e.reason);
    }
  }

  bool on_layer(const pugi::xml_node& g, const std::string& layer) const {
    return layer_matches(g.attribute("id").value(), layer) || layer_matches(g.attribute("inkscape:label").value(), layer);
  }

  // `outline`: inside a group on the outline layer (always, without an outline layer).
  void walk(const pugi::xml_node& parent, const AffineMap& map, bool contact, bool cof, bool outline) {
    for (const pugi::xml_node& n : parent.children()) {
      if (n.type() != pugi::node_element) continue;
      const std::string name = local_name(n);
      const std::string source = source_of(n);
      try {
        static const char* const kHidden[] = {"defs", "symbol", "clipPath", "mask", "pattern", "marker",
                                               "metadata", "title", "desc", "style", "script", "namedview"};
        if (std::find_if(std::begin(kHidden), std::end(kHidden), [&](const char* h) { return name == h; }) !=
            std::end(kHidden))
          continue;
        const AffineMap m = compose(map, parse_transform(n.attribute("transform").value()));
        if (name == "g" || name == "svg" || name == "a" || name == "switch") {
          walk(n, m, contact || on_layer(n, options_.contact_layer), cof || on_layer(n, options_.cof_layer),
               outline || (!options_.outline_layer.empty() && on_layer(n, options_.outline_layer)));
          continue;
        }
        if (!outline && !contact && !cof) {
          result_.skipped.push_back(source + ": in no group of the outline layer (" + options_.outline_layer + ")");
          continue;
        }
        element(n, name, m, contact, cof, source);
      } catch (const ElementError& e) {
        result_.problems.push_back(DrawingProblem{source, e.reason});
      } catch (const std::invalid_argument& e) {
        result_.problems.push_back(DrawingProblem{source, e.what()});
      }
    }
  }

  void add(BoundaryPiece p, const AffineMap& m, const std::string& id) {
    result_.contents.pieces.push_back(transformed(p, m));
    result_.contents.piece_names.push_back(id);
  }

  // Straight segments of a contact element, or an outline element's pieces.
  void add_pieces(const std::vector<BoundaryPiece>& pieces, const AffineMap& m, bool contact, const std::string& id,
                  const std::string& source) {
    if (pieces.empty()) throw ElementError{"nothing to draw"};
    std::size_t k = 0;
    for (const BoundaryPiece& p : pieces) {
      if (contact) {
        if (p.curved()) throw ElementError{"a contact must be straight"};
        const std::string cid = id.empty() ? source : id;
        result_.contents.contact_segments.push_back(DrawnContactSegment{
            m.apply(p.from), m.apply(p.to), p.source, pieces.size() == 1 ? cid : cid + "-" + std::to_string(k)});
      } else {
        add(p, m, id);
      }
      ++k;
    }
    ++result_.entities_read;
  }

  static std::vector<BoundaryPiece> polyline(const std::vector<Vec2>& pts, bool closed, const std::string& source) {
    std::vector<BoundaryPiece> out;
    const std::size_t n = pts.size();
    for (std::size_t i = 0; i + 1 < n + (closed ? 1 : 0); ++i) {
      const Vec2& a = pts[i];
      const Vec2& b = pts[(i + 1) % n];
      if (a != b) out.push_back(segment_piece(a, b, source));
    }
    return out;
  }

  void element(const pugi::xml_node& n, const std::string& name, const AffineMap& m, bool contact, bool cof,
               const std::string& source) {
    const std::string id = n.attribute("id").value();
    if (cof) {
      if (name != "circle") {
        result_.skipped.push_back(source + ": only <circle> centers are read on the center-of-friction layer");
        return;
      }
      result_.contents.cof_points.push_back(
          DrawnPoint{m.apply(Vec2{attr_number(n, "cx", Rational(0)), attr_number(n, "cy", Rational(0))}), source});
      ++result_.entities_read;
      return;
    }
    if (name == "text") {
      const Vec2 at{attr_number(n, "x", Rational(0)), attr_number(n, "y", Rational(0))};
      std::string t = n.text().get();
      for (const pugi::xml_node& c : n.children()) t += c.text().get();
      const std::size_t a = t.find_first_not_of(" \t\r\n");
      if (a == std::string::npos) {
        result_.skipped.push_back(source + ": an empty text");
        return;
      }
      t = t.substr(a, t.find_last_not_of(" \t\r\n") - a + 1);
      result_.contents.labels.push_back(DrawnLabel{m.apply(at), t});
      ++result_.entities_read;
      return;
    }
    if (name == "line") {
      const Vec2 a{attr_number(n, "x1", Rational(0)), attr_number(n, "y1", Rational(0))};
      const Vec2 b{attr_number(n, "x2", Rational(0)), attr_number(n, "y2", Rational(0))};
      if (a == b) throw ElementError{"a line of zero length"};
      add_pieces({segment_piece(a, b, source)}, m, contact, id, source);
    } else if (name == "polygon" || name == "polyline") {
      Scanner s(n.attribute("points").value());
      std::vector<Vec2> pts;
      while (!s.done()) {
        const Rational x = s.number();
        if (s.done()) throw ElementError{"points: an odd number of coordinates"};
        pts.push_back(Vec2{x, s.number()});
      }
      add_pieces(polyline(pts, name == "polygon", source), m, contact, id, source);
    } else if (name == "rect") {
      const Rational x = attr_number(n, "x", Rational(0)), y = attr_number(n, "y", Rational(0));
      const Rational w = required_number(n, "width"), h = required_number(n, "height");
      if (sign(w) <= 0 || sign(h) <= 0) throw ElementError{"a rectangle's width and height must be positive"};
      const bool has_rx = bool(n.attribute("rx")), has_ry = bool(n.attribute("ry"));
      Rational rx = attr_number(n, "rx", Rational(0)), ry = attr_number(n, "ry", Rational(0));
      if (has_rx && !has_ry) ry = rx;
      if (has_ry && !has_rx) rx = ry;
      rx = std::min(rx, w / Rational(2));
      ry = std::min(ry, h / Rational(2));
      if (sign(rx) <= 0 || sign(ry) <= 0) {
        std::vector<Vec2> corners(4);
        corners[0] = Vec2{x, y};
        corners[1] = Vec2{x + w, y};
        corners[2] = Vec2{x + w, y + h};
        corners[3] = Vec2{x, y + h};
        add_pieces(polyline(corners, true, source), m, contact, id, source);
        return;
      }
      if (contact) throw ElementError{"a contact must be straight (a rounded rectangle)"};
      const Vec2 u{rx, Rational(0)}, v{Rational(0), ry};
      const Vec2 tr{x + w - rx, y + ry}, br{x + w - rx, y + h - ry}, bl{x + rx, y + h - ry}, tl{x + rx, y + ry};
      std::vector<BoundaryPiece> p;
      auto seg = [&](const Vec2& a, const Vec2& b) {
        if (a != b) p.push_back(segment_piece(a, b, source));
      };
      seg(quarter_point(tl, u, v, 3), quarter_point(tr, u, v, 3));
      p.push_back(quarter_arc(tr, u, v, 3, source));
      seg(quarter_point(tr, u, v, 0), quarter_point(br, u, v, 0));
      p.push_back(quarter_arc(br, u, v, 0, source));
      seg(quarter_point(br, u, v, 1), quarter_point(bl, u, v, 1));
      p.push_back(quarter_arc(bl, u, v, 1, source));
      seg(quarter_point(bl, u, v, 2), quarter_point(tl, u, v, 2));
      p.push_back(quarter_arc(tl, u, v, 2, source));
      add_pieces(p, m, false, id, source);
    } else if (name == "circle" || name == "ellipse") {
      if (contact) throw ElementError{"a contact must be straight"};
      const Vec2 c{attr_number(n, "cx", Rational(0)), attr_number(n, "cy", Rational(0))};
      const Rational rx = name == "circle" ? required_number(n, "r") : required_number(n, "rx");
      const Rational ry = name == "circle" ? rx : required_number(n, "ry");
      if (sign(rx) <= 0 || sign(ry) <= 0) throw ElementError{"the radius must be positive"};
      add_pieces({full_conic(c, Vec2{rx, Rational(0)}, Vec2{Rational(0), ry}, source)}, m, false, id, source);
    } else if (name == "path") {
      add_pieces(path_pieces(n.attribute("d").value(), source), m, contact, id, source);
    } else {
      result_.skipped.push_back(source + ": a <" + name + "> is not part of an outline");
    }
  }

  static std::vector<BoundaryPiece> path_pieces(const char* d, const std::string& source) {
    Scanner s(d);
    std::vector<BoundaryPiece> out;
    Vec2 cur, start, last_ctrl;
    char last = 0;
    char cmd = 0;
    bool have_point = false;
    while (!s.done()) {
      if (!s.at_number()) {
        cmd = s.take();
        if (std::strchr("MmLlHhVvCcSsQqTtAaZz", cmd) == nullptr)
          throw ElementError{std::string("path: '") + cmd + "' is not a path command"};
      } else if (cmd == 0) {
        throw ElementError{"path: data must begin with a moveto"};
      }
      const bool rel = cmd >= 'a' && cmd <= 'z';
      const char c = static_cast<char>(rel ? cmd - 'a' + 'A' : cmd);
      if (c != 'M' && !have_point) throw ElementError{"path: data must begin with a moveto"};
      auto point = [&]() {
        const Rational x = s.number();
        const Rational y = s.number();
        return rel ? Vec2{cur.x + x, cur.y + y} : Vec2{x, y};
      };
      auto push = [&](BoundaryPiece p) { out.push_back(std::move(p)); };
      Vec2 ctrl_for_next = cur;
      if (c == 'Z') {
        if (cur != start) push(segment_piece(cur, start, source));
        cur = start;
        last = 'Z';
        cmd = 0;  // numbers after Z need a command
        continue;
      }
      if (c == 'M') {
        cur = start = point();
        have_point = true;
        cmd = rel ? 'l' : 'L';  // further pairs are lines
        last = 'M';
        continue;
      }
      if (c == 'L' || c == 'H' || c == 'V') {
        Vec2 p = cur;
        if (c == 'L') p = point();
        if (c == 'H') p.x = rel ? cur.x + s.number() : s.number();
        if (c == 'V') p.y = rel ? cur.y + s.number() : s.number();
        if (p != cur) push(segment_piece(cur, p, source));
        cur = p;
      } else if (c == 'C' || c == 'S' || c == 'Q' || c == 'T') {
        BoundaryPiece b;
        b.kind = BoundaryPiece::Kind::kBezier;
        b.source = source;
        std::vector<Vec2> ctrl;
        ctrl.reserve(4);
        ctrl.push_back(cur);
        const bool smooth_prev = (c == 'S' && (last == 'C' || last == 'S')) || (c == 'T' && (last == 'Q' || last == 'T'));
        const Vec2 reflected = smooth_prev ? cur + (cur - last_ctrl) : cur;
        if (c == 'C') {
          ctrl.push_back(point());
          ctrl.push_back(point());
        } else if (c == 'S') {
          ctrl.push_back(reflected);
          ctrl.push_back(point());
        } else if (c == 'Q') {
          ctrl.push_back(point());
        } else {
          ctrl.push_back(reflected);
        }
        ctrl.push_back(point());
        ctrl_for_next = ctrl[ctrl.size() - 2];
        b.control = ctrl;
        b.weights.assign(ctrl.size(), Rational(1));
        b.from = ctrl.front();
        b.to = ctrl.back();
        if (b.from != b.to) push(std::move(b));
        cur = ctrl.back();
      } else if (c == 'A') {
        const Rational rx = s.number(), ry = s.number(), phi = s.number();
        const bool large = s.flag(), sweep = s.flag();
        const Vec2 p = point();
        if (std::optional<BoundaryPiece> a = svg_arc(cur, p, rx, ry, phi, large, sweep, source)) push(std::move(*a));
        cur = p;
      }
      last_ctrl = ctrl_for_next;
      last = c;
    }
    return out;
  }

  const std::string& text_;
  const DrawingReadOptions& options_;
  std::vector<std::size_t> line_starts_{0};
  ReadDrawing result_;
};

}  // namespace

ReadDrawing read_svg(const std::string& text, const DrawingReadOptions& options) {
  SvgReader reader(text, options);
  return reader.read();
}

}  // namespace pushcert
