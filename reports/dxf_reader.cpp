#include "reports/dxf_reader.h"

#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <string_view>
#include <utility>

#include "geometry/affine_map.h"
#include "geometry/b_spline.h"
#include "reports/rational_literal.h"

namespace pushcert {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Group {
  int code = 0;
  std::string_view value;  // into the file's text; trailing '\r' removed
  std::size_t line = 0;
};

// The groups of one entity after its (0, type) group: a range of the file's groups.
struct GroupRange {
  const Group* first = nullptr;
  const Group* last = nullptr;
  const Group* begin() const { return first; }
  const Group* end() const { return last; }
};

struct Entity {
  std::string type;
  std::size_t line = 0;
  GroupRange groups;
};

std::string_view trim_view(std::string_view s) {
  const std::size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string_view::npos) return {};
  const std::size_t b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::string trim(std::string_view s) { return std::string(trim_view(s)); }

std::vector<Group> groups_of(const std::string& text) {
  std::vector<Group> groups;
  groups.reserve(text.size() / 12);
  const std::string_view all(text);
  std::size_t pos = 0, line = 0;
  auto next_line = [&](std::string_view* out) {
    if (pos >= all.size()) return false;
    std::size_t end = all.find('\n', pos);
    if (end == std::string_view::npos) end = all.size();
    *out = all.substr(pos, end - pos);
    if (!out->empty() && out->back() == '\r') out->remove_suffix(1);
    pos = end + 1;
    ++line;
    return true;
  };
  std::string_view code_text, value;
  while (next_line(&code_text)) {
    const std::string_view c = trim_view(code_text);
    if (c.empty() && pos >= all.size()) break;
    const std::size_t code_line = line;
    long code = 0;
    bool ok = !c.empty() && c.size() <= 5;
    std::size_t i = 0;
    const bool negative = ok && c[0] == '-';
    if (negative) i = 1;
    ok = ok && i < c.size();
    for (; ok && i < c.size(); ++i) {
      ok = c[i] >= '0' && c[i] <= '9';
      code = code * 10 + (c[i] - '0');
    }
    if (negative) code = -code;
    if (!ok || code < -5 || code > 1071)
      throw DrawingReadError(code_line, "'" + std::string(c.substr(0, 40)) + "' is not a DXF group code");
    if (!next_line(&value)) throw DrawingReadError(code_line, "group code " + std::string(c) + " has no value");
    // 999: a comment (dxflib and other writers put one before the first SECTION).
    if (code == 999) continue;
    groups.push_back(Group{static_cast<int>(code), value, code_line + 1});
    if (code == 0 && trim_view(value) == "EOF") break;
  }
  return groups;
}

struct EntityError {
  std::string reason;
};

Rational number_of(const Group& g) {
  const std::string t = trim(g.value);
  std::string why;
  std::optional<Rational> q;
  if (t.find('/') == std::string::npos) q = parse_rational_literal(t, &why);
  if (!q) throw EntityError{"group " + std::to_string(g.code) + " (line " + std::to_string(g.line) + "): '" +
                            t.substr(0, 40) + "' is not a number"};
  return *q;
}

const Group* find(const Entity& e, int code) {
  for (const Group& g : e.groups)
    if (g.code == code) return &g;
  return nullptr;
}

Rational number(const Entity& e, int code, const Rational& fallback) {
  const Group* g = find(e, code);
  return g ? number_of(*g) : fallback;
}

Rational required(const Entity& e, int code) {
  const Group* g = find(e, code);
  if (!g) throw EntityError{"group " + std::to_string(code) + " is missing"};
  return number_of(*g);
}

long integer(const Entity& e, int code, long fallback) {
  const Group* g = find(e, code);
  if (!g) return fallback;
  const std::string t = trim(g->value);
  char* end = nullptr;
  const long v = std::strtol(t.c_str(), &end, 10);
  if (t.empty() || *end != '\0') throw EntityError{"group " + std::to_string(code) + ": '" + t.substr(0, 40) + "' is not an integer"};
  return v;
}

std::string text_of(const Entity& e, int code) {
  const Group* g = find(e, code);
  return g ? std::string(g->value) : std::string();
}

// MTEXT's inline formatting removed: \P (paragraph) as a space, \X...; codes, braces.
std::string plain_mtext(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '{' || c == '}') continue;
    if (c == '\\' && i + 1 < s.size()) {
      const char k = s[i + 1];
      if (k == 'P' || k == '~') {
        out += ' ';
        ++i;
      } else if (std::string("LlOoKk").find(k) != std::string::npos) {
        ++i;
      } else if (std::string("ACFHQTWfahqtwcp").find(k) != std::string::npos) {
        const std::size_t semi = s.find(';', i);
        i = semi == std::string::npos ? s.size() : semi;
      } else {
        out += k;
        ++i;
      }
      continue;
    }
    out += c;
  }
  return trim(out);
}

struct Block {
  Vec2 base;
  std::vector<Entity> entities;
};

class DxfReader {
 public:
  DxfReader(const DrawingReadOptions& options) : options_(options) {}

  ReadDrawing read(const std::string& text) {
    if (text.compare(0, 18, "AutoCAD Binary DXF") == 0)
      throw DrawingReadError(0, "a binary DXF: save the drawing as ASCII DXF");
    const std::vector<Group> groups = groups_of(text);
    if (groups.empty() || groups.front().code != 0 || trim(groups.front().value) != "SECTION")
      throw DrawingReadError(groups.empty() ? 0 : groups.front().line - 1, "not a DXF file (it does not start with a SECTION)");
    std::optional<long> insunits;
    std::vector<Entity> entities;
    for (std::size_t i = 0; i < groups.size();) {
      if (groups[i].code != 0 || trim(groups[i].value) != "SECTION") {
        if (groups[i].code == 0 && trim(groups[i].value) == "EOF") break;
        throw DrawingReadError(groups[i].line - 1, "expected a SECTION");
      }
      if (i + 1 >= groups.size() || groups[i + 1].code != 2)
        throw DrawingReadError(groups[i].line, "a SECTION without a name");
      const std::string name = trim(groups[i + 1].value);
      std::size_t j = i + 2;
      while (j < groups.size() && !(groups[j].code == 0 && trim(groups[j].value) == "ENDSEC")) ++j;
      if (j == groups.size()) throw DrawingReadError(groups[i].line, "section " + name + " has no ENDSEC");
      if (name == "HEADER") {
        for (std::size_t k = i + 2; k + 1 < j; ++k)
          if (groups[k].code == 9 && trim(groups[k].value) == "$INSUNITS" && groups[k + 1].code == 70) {
            const std::string t = trim(groups[k + 1].value);
            char* end = nullptr;
            insunits = std::strtol(t.c_str(), &end, 10);
            if (t.empty() || *end != '\0') throw DrawingReadError(groups[k + 1].line, "$INSUNITS '" + t + "' is not an integer");
          }
      } else if (name == "BLOCKS") {
        read_blocks(split(groups, i + 2, j));
      } else if (name == "ENTITIES") {
        entities = split(groups, i + 2, j);
      }
      i = j + 1;
    }
    scale_units(insunits, groups);
    result_.contents.pieces.reserve(entities.size());
    result_.contents.piece_names.reserve(entities.size());
    std::size_t k = 0;
    while (k < entities.size()) add_entity(entities, &k, unit_map_, "", "", 0);
    return std::move(result_);
  }

 private:
  static std::vector<Entity> split(const std::vector<Group>& groups, std::size_t from, std::size_t to) {
    std::vector<Entity> list;
    for (std::size_t i = from; i < to; ++i) {
      if (groups[i].code != 0) continue;
      std::size_t j = i + 1;
      while (j < to && groups[j].code != 0) ++j;
      list.push_back(Entity{trim(groups[i].value), groups[i].line - 1, GroupRange{&groups[i + 1], &groups[0] + j}});
      i = j - 1;
    }
    return list;
  }

  void read_blocks(const std::vector<Entity>& list) {
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (list[i].type != "BLOCK") continue;
      Block block;
      const std::string name = ascii_lower(trim(text_of(list[i], 2)));
      try {
        block.base = Vec2{number(list[i], 10, Rational(0)), number(list[i], 20, Rational(0))};
      } catch (const EntityError& e) {
        throw DrawingReadError(list[i].line, "BLOCK " + name + ": " + e.reason);
      }
      std::size_t j = i + 1;
      for (; j < list.size() && list[j].type != "ENDBLK"; ++j) block.entities.push_back(list[j]);
      blocks_[name] = std::move(block);
      i = j;
    }
  }

  void scale_units(const std::optional<long>& insunits, const std::vector<Group>& groups) {
    std::optional<LengthUnit> drawing;
    if (insunits) {
      bool known = true;
      drawing = length_unit_of_insunits(*insunits, &known);
      if (!known) {
        std::size_t line = 0;
        for (std::size_t k = 0; k < groups.size(); ++k)
          if (groups[k].code == 9 && trim(groups[k].value) == "$INSUNITS" && k + 1 < groups.size()) line = groups[k + 1].line;
        throw DrawingReadError(line, "unknown unit: $INSUNITS = " + std::to_string(*insunits) +
                                         " (read are 0 unitless, 1 in, 2 ft, 4 mm, 5 cm, 6 m, 7 km, 10 yd, 13 um)");
      }
    }
    if (drawing && options_.units) {
      const Rational s = drawing->millimetres / options_.units->millimetres;
      unit_map_ = scaling(s, s);
      result_.units = options_.units->name;
    } else if (drawing) {
      result_.units = drawing->name;
    } else if (options_.units) {
      result_.units = options_.units->name;
    }
  }

  static std::string source_of(const Entity& e, const std::string& via) {
    const std::string handle = trim(text_of(e, 5));
    return e.type + (handle.empty() ? "" : " " + handle) + " (line " + std::to_string(e.line) + ")" + via;
  }

  // The entity's object coordinate system as a map into its parent's frame: identity,
  // or the mirror x -> -x for the extrusion (0, 0, -1). Other extrusions are 3-D.
  static std::optional<AffineMap> ocs(const Entity& e) {
    const Rational nx = number(e, 210, Rational(0)), ny = number(e, 220, Rational(0)), nz = number(e, 230, Rational(1));
    if (sign(nx) != 0 || sign(ny) != 0 || sign(nz) == 0) return std::nullopt;
    return sign(nz) > 0 ? AffineMap{} : scaling(Rational(-1), Rational(1));
  }

  void add_piece(BoundaryPiece piece, const AffineMap& map, const std::string& name) {
    result_.contents.pieces.push_back(transformed(piece, map));
    result_.contents.piece_names.push_back(name);
  }

  void add_contact(const Vec2& a, const Vec2& b, const AffineMap& map, const std::string& source, const std::string& id) {
    result_.contents.contact_segments.push_back(DrawnContactSegment{map.apply(a), map.apply(b), source, id});
  }

  // The polyline's vertices and bulges as pieces (or contact segments).
  void add_polyline(const std::vector<Vec2>& given, const std::vector<Rational>& bulges_given, bool closed,
                    const AffineMap& map, const std::string& source, const std::string& handle, bool contact,
                    const std::string& name) {
    std::vector<Vec2> v = given;
    std::vector<Rational> bulge = bulges_given;
    if (v.size() >= 2 && v.front() == v.back()) {
      v.pop_back();
      bulge.pop_back();
      closed = true;
    }
    if (v.size() < 2) throw EntityError{"a polyline needs at least two distinct vertices"};
    const std::size_t segments = closed ? v.size() : v.size() - 1;
    for (std::size_t k = 0; k < segments; ++k) {
      const Vec2& a = v[k];
      const Vec2& b = v[(k + 1) % v.size()];
      const std::string piece_source = source + " segment " + std::to_string(k);
      if (a == b) {
        result_.skipped.push_back(piece_source + ": a segment of zero length");
        continue;
      }
      if (contact) {
        if (sign(bulge[k]) != 0) throw EntityError{"a contact must be straight (segment " + std::to_string(k) + " has a bulge)"};
        add_contact(a, b, map, piece_source, segments == 1 ? handle : handle + "-" + std::to_string(k));
      } else if (sign(bulge[k]) == 0) {
        add_piece(segment_piece(a, b, piece_source), map, name);
      } else {
        add_piece(bulge_arc_piece(a, b, bulge[k], piece_source), map, name);
      }
    }
  }

  static BoundaryPiece arc_of(const Vec2& c, const Rational& r, const Rational& a0, const Rational& a1,
                              const std::string& source) {
    if (sign(r) <= 0) throw EntityError{"the radius must be positive"};
    BoundaryPiece p;
    p.kind = BoundaryPiece::Kind::kConicArc;
    p.source = source;
    p.center = c;
    p.u = Vec2{r, Rational(0)};
    p.v = Vec2{Rational(0), r};
    // Reduced exactly into [0, 360) first, so that any angle of the file is a finite double.
    p.t_from = to_double(reduced_modulo(a0, Rational(360))) * kPi / 180;
    p.t_to = to_double(reduced_modulo(a1, Rational(360))) * kPi / 180;
    while (p.t_to <= p.t_from) p.t_to += 2 * kPi;
    while (p.t_to - p.t_from > 2 * kPi) p.t_to -= 2 * kPi;
    bool e0 = true, e1 = true;
    p.from = c + r * unit_direction_degrees(a0, &e0);
    p.to = c + r * unit_direction_degrees(a1, &e1);
    p.exact_ends = e0 && e1;
    if (p.from == p.to) throw EntityError{"an arc of zero or full angle (use a CIRCLE)"};
    return p;
  }

  void add_entity(const std::vector<Entity>& list, std::size_t* at, const AffineMap& map, const std::string& via,
                  const std::string& inherited_layer, int depth) {
    const Entity& e = list[*at];
    ++*at;
    const std::string source = source_of(e, via);
    const std::string handle = trim(text_of(e, 5));
    const std::string id = handle.empty() ? "line" + std::to_string(e.line) : handle;
    std::string layer = trim(text_of(e, 8));
    if (layer == "0" && !inherited_layer.empty()) layer = inherited_layer;
    const bool contact = layer_matches(layer, options_.contact_layer);
    const bool cof = layer_matches(layer, options_.cof_layer);
    const bool point_contact = layer_matches(layer, options_.point_contact_layer);
    const bool point_normal = layer_matches(layer, options_.point_normal_layer);
    const std::string name = via.empty() ? "" : block_name_;
    // POLYLINE's VERTEX entities up to SEQEND belong to it.
    std::vector<const Entity*> vertices;
    if (e.type == "POLYLINE") {
      while (*at < list.size() && list[*at].type == "VERTEX") vertices.push_back(&list[(*at)++]);
      if (*at < list.size() && list[*at].type == "SEQEND") ++*at;
    }
    try {
      if (integer(e, 67, 0) == 1) {
        result_.skipped.push_back(source + ": in paper space");
        return;
      }
      static const char* const k3d[] = {"3DFACE", "3DSOLID", "BODY", "REGION", "MESH", "SURFACE", "PLANESURFACE",
                                        "EXTRUDEDSURFACE", "REVOLVEDSURFACE", "SWEPTSURFACE", "LOFTEDSURFACE", "POLYFACE"};
      for (const char* t : k3d)
        if (e.type == t) {
          result_.skipped.push_back(source + ": a 3-D entity");
          return;
        }
      const std::optional<AffineMap> o = ocs(e);
      if (!o && e.type != "LINE" && e.type != "POINT" && e.type != "SPLINE") {
        result_.skipped.push_back(source + ": a 3-D entity (its extrusion is not along z)");
        return;
      }
      const AffineMap m = o ? compose(map, *o) : map;
      // An insert's entities are judged on their own layers (or on its layer, for those
      // on layer 0).
      if (!options_.outline_layer.empty() && !contact && !cof && !point_contact && !point_normal && e.type != "INSERT" &&
          !layer_matches(layer, options_.outline_layer)) {
        result_.skipped.push_back(source + ": on layer " + layer + ", not an outline layer (" + options_.outline_layer +
                                  ")");
        return;
      }
      if (e.type == "LINE") {
        const Vec2 a{required(e, 10), required(e, 20)}, b{required(e, 11), required(e, 21)};
        if (number(e, 30, Rational(0)) != number(e, 31, Rational(0))) {
          result_.skipped.push_back(source + ": a 3-D line (its ends differ in z)");
          return;
        }
        if (a == b) {
          result_.skipped.push_back(source + ": a line of zero length");
          return;
        }
        if (contact)
          add_contact(a, b, map, source, id);
        else if (point_contact)
          result_.contents.point_contacts.push_back(DrawnPointContact{map.apply(a), map.apply(b), source, id});
        else if (point_normal)
          result_.contents.point_normals.push_back(DrawnContactSegment{map.apply(a), map.apply(b), source, id});
        else
          add_piece(segment_piece(a, b, source), map, name);
      } else if (e.type == "LWPOLYLINE") {
        std::vector<Vec2> v;
        std::vector<Rational> bulge;
        std::optional<Rational> x;
        for (const Group& g : e.groups) {
          if (g.code == 10) {
            x = number_of(g);
          } else if (g.code == 20) {
            if (!x) throw EntityError{"a vertex's y (line " + std::to_string(g.line) + ") without its x"};
            v.push_back(Vec2{*x, number_of(g)});
            bulge.push_back(Rational(0));
            x.reset();
          } else if (g.code == 42 && !v.empty()) {
            bulge.back() = number_of(g);
          }
        }
        add_polyline(v, bulge, (integer(e, 70, 0) & 1) != 0, m, source, id, contact, name);
      } else if (e.type == "POLYLINE") {
        const long flags = integer(e, 70, 0);
        if (flags & (8 | 16 | 64)) {
          result_.skipped.push_back(source + ": a 3-D polyline or mesh");
          return;
        }
        std::vector<Vec2> v;
        std::vector<Rational> bulge;
        for (const Entity* vx : vertices) {
          if (integer(*vx, 70, 0) & 16) continue;  // a spline frame's control point, not on the curve
          v.push_back(Vec2{required(*vx, 10), required(*vx, 20)});
          bulge.push_back(number(*vx, 42, Rational(0)));
        }
        add_polyline(v, bulge, (flags & 1) != 0, m, source, id, contact, name);
      } else if (e.type == "ARC" || e.type == "CIRCLE" || e.type == "ELLIPSE" || e.type == "SPLINE") {
        if (contact) throw EntityError{"a contact must be straight (a LINE or polyline segment on the contact layer)"};
        if (e.type == "ARC") {
          add_piece(arc_of(Vec2{required(e, 10), required(e, 20)}, required(e, 40), required(e, 50), required(e, 51), source),
                    m, name);
        } else if (e.type == "CIRCLE") {
          const Rational r = required(e, 40);
          if (sign(r) <= 0) throw EntityError{"the radius must be positive"};
          add_piece(circle_piece(Vec2{required(e, 10), required(e, 20)}, r, source), m, name);
        } else if (e.type == "ELLIPSE") {
          add_ellipse(e, map, source, name);
        } else {
          add_spline(e, map, source, name);
        }
      } else if (e.type == "INSERT") {
        add_insert(e, m, source, layer, depth);
      } else if (e.type == "POINT") {
        const Vec2 at = map.apply(Vec2{required(e, 10), required(e, 20)});
        if (point_contact) {
          result_.contents.point_contacts.push_back(DrawnPointContact{at, std::nullopt, source, id});
        } else if (cof) {
          result_.contents.cof_points.push_back(DrawnPoint{at, source});
        } else {
          result_.skipped.push_back(source + ": a POINT off the center-of-friction layer " + options_.cof_layer +
                                    " and the point-contact layer " + options_.point_contact_layer);
          return;
        }
      } else if (e.type == "TEXT" || e.type == "MTEXT") {
        std::string t = e.type == "MTEXT" ? plain_mtext(text_of(e, 3) + text_of(e, 1)) : trim(text_of(e, 1));
        if (t.empty()) {
          result_.skipped.push_back(source + ": an empty text");
          return;
        }
        result_.contents.labels.push_back(DrawnLabel{m.apply(Vec2{required(e, 10), required(e, 20)}), t});
      } else {
        result_.skipped.push_back(source + ": a " + e.type + " is not part of an outline");
        return;
      }
      ++result_.entities_read;
    } catch (const EntityError& err) {
      result_.problems.push_back(DrawingProblem{source, err.reason});
    } catch (const std::invalid_argument& err) {
      result_.problems.push_back(DrawingProblem{source, err.what()});
    }
  }

  void add_ellipse(const Entity& e, const AffineMap& map, const std::string& source, const std::string& name) {
    const Rational nz = number(e, 230, Rational(1));
    const Vec2 c{required(e, 10), required(e, 20)}, major{required(e, 11), required(e, 21)};
    const Rational ratio = required(e, 40);
    if (sign(ratio) <= 0 || ratio > Rational(1)) throw EntityError{"the axis ratio must lie in (0, 1]"};
    if (sign(squared_length(major)) == 0) throw EntityError{"the major axis has zero length"};
    BoundaryPiece p;
    p.kind = BoundaryPiece::Kind::kConicArc;
    p.source = source;
    p.center = c;
    p.u = major;
    // The minor axis is the extrusion cross the major one.
    p.v = ratio * (sign(nz) > 0 ? perp(major) : -perp(major));
    const Group* g0 = find(e, 41);
    const Group* g1 = find(e, 42);
    const Rational s0 = g0 ? number_of(*g0) : Rational(0);
    // The parameters in radians (in doubles: the ends are not exact anyway). The start is
    // brought into [0, 2 pi) and the sweep into (0, 2 pi], a sweep within 1e-9 of a whole
    // number of turns being a full ellipse; a parameter beyond doubles is refused.
    const double raw0 = to_double(s0), raw1 = g1 ? to_double(number_of(*g1)) : raw0 + 2 * kPi;
    if (!std::isfinite(raw0) || !std::isfinite(raw1) || !std::isfinite(raw1 - raw0))
      throw EntityError{"an ellipse's start or end parameter is out of the range of doubles"};
    auto turn = [](double t) {
      const double r = std::fmod(t, 2 * kPi);
      return r < 0 ? r + 2 * kPi : r;
    };
    const double sweep = turn(raw1 - raw0);
    const bool full = sweep < 1e-9 || 2 * kPi - sweep < 1e-9;
    p.t_from = turn(raw0);
    p.t_to = p.t_from + (full ? 2 * kPi : sweep);
    if (full) {
      p.t_to = p.t_from + 2 * kPi;
      p.from = p.to = sign(s0) == 0 ? c + major : c + Rational(std::cos(p.t_from)) * p.u + Rational(std::sin(p.t_from)) * p.v;
      p.exact_ends = sign(s0) == 0;
    } else {
      auto at = [&](double t) { return c + Rational(std::cos(t)) * p.u + Rational(std::sin(t)) * p.v; };
      p.from = sign(s0) == 0 ? c + major : at(p.t_from);
      p.to = at(p.t_to);
      p.exact_ends = false;
    }
    add_piece(p, map, name);
  }

  void add_spline(const Entity& e, const AffineMap& map, const std::string& source, const std::string& name) {
    const long degree = integer(e, 71, 3);
    std::vector<Rational> knots, weights;
    std::vector<Vec2> control;
    std::optional<Rational> x;
    std::size_t fit = 0;
    for (const Group& g : e.groups) {
      if (g.code == 40) knots.push_back(number_of(g));
      if (g.code == 41) weights.push_back(number_of(g));
      if (g.code == 10) x = number_of(g);
      if (g.code == 20) {
        if (!x) throw EntityError{"a control point's y without its x"};
        control.push_back(Vec2{*x, number_of(g)});
        x.reset();
      }
      if (g.code == 11) ++fit;
    }
    if (control.empty())
      throw EntityError{fit ? "a spline given by fit points only (no control points) is not read: convert it to control points"
                            : "a spline without control points"};
    const Rational nz = number(e, 230, Rational(1));
    if (sign(number(e, 210, Rational(0))) != 0 || sign(number(e, 220, Rational(0))) != 0 || sign(nz) == 0) {
      result_.skipped.push_back(source + ": a 3-D spline (not in the xy plane)");
      return;
    }
    // A SPLINE's control points are in world coordinates whatever its normal.
    for (BoundaryPiece& b : bezier_pieces(static_cast<int>(degree), knots, control, weights, source))
      add_piece(std::move(b), map, name);
  }

  void add_insert(const Entity& e, const AffineMap& map, const std::string& source, const std::string& layer, int depth) {
    const std::string block_name = trim(text_of(e, 2));
    const auto it = blocks_.find(ascii_lower(block_name));
    if (it == blocks_.end()) throw EntityError{"the block '" + block_name + "' is not defined"};
    if (depth >= 16) throw EntityError{"blocks nested deeper than 16 (a block that inserts itself?)"};
    if (integer(e, 70, 1) > 1 || integer(e, 71, 1) > 1) {
      result_.skipped.push_back(source + ": an arrayed INSERT (rows or columns) is not read");
      return;
    }
    const Vec2 at{required(e, 10), required(e, 20)};
    const Rational sx = number(e, 41, Rational(1)), sy = number(e, 42, Rational(1));
    if (sign(sx) == 0 || sign(sy) == 0) throw EntityError{"a scale factor of zero"};
    bool exact = true;
    const AffineMap rot = rotation_degrees(number(e, 50, Rational(0)), &exact);
    const Block& block = it->second;
    const AffineMap local = compose(translation(at.x, at.y), compose(rot, compose(scaling(sx, sy), translation(-block.base.x, -block.base.y))));
    const AffineMap m = compose(map, local);
    const std::string saved = block_name_;
    if (depth == 0) block_name_ = block_name;
    std::size_t k = 0;
    const std::string via = " in block " + block_name + " via " + source;
    while (k < block.entities.size()) add_entity(block.entities, &k, m, via, layer, depth + 1);
    block_name_ = saved;
  }

  const DrawingReadOptions& options_;
  ReadDrawing result_;
  std::map<std::string, Block> blocks_;
  AffineMap unit_map_;
  std::string block_name_;
};

}  // namespace

ReadDrawing read_dxf(const std::string& text, const DrawingReadOptions& options) {
  DxfReader reader(options);
  return reader.read(text);
}

}  // namespace pushcert
