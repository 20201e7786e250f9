#include "reports/dxf_export.h"

#include <gmp.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>

#include <dl_dxf.h>
#include <dl_writer_ascii.h>

#include "geometry/cor_window.h"
#include "geometry/polygon.h"
#include "reports/case_writer.h"
#include "reports/length_unit.h"

namespace pushcert {

namespace {

constexpr int kSignificantDigits = 17;

// dxflib's ASCII writer with its output kept in memory, so that the command line can
// write the file atomically (reports/output_files.h) and tests can read it without a
// file. DL_WriterA opens its file in its constructor: given no name it opens none.
// dxflib hands numbers over as doubles (dxfReal); exact coordinates go through
// dxfString with their decimal text instead.
class MemoryDxfWriter final : public DL_WriterA {
 public:
  explicit MemoryDxfWriter(DL_Codes::version version) : DL_WriterA("", version) {}
  void dxfReal(int gc, double value) const override {
    char buf[400];
    const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed);
    put(gc, std::string(buf, r.ptr));
  }
  void dxfInt(int gc, int value) const override { put(gc, std::to_string(value)); }
  void dxfHex(int gc, int value) const override {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%X", static_cast<unsigned>(value));
    put(gc, buf);
  }
  void dxfString(int gc, const char* value) const override { put(gc, value); }
  void dxfString(int gc, const std::string& value) const override { put(gc, value); }
  const std::string& text() const { return text_; }

 private:
  // A group: its code right-aligned in three columns, as AutoCAD writes it.
  void put(int gc, const std::string& value) const {
    char code[16];
    std::snprintf(code, sizeof code, "%3d\n", gc);
    text_ += code;
    text_ += value;
    text_ += '\n';
  }
  mutable std::string text_;
};

struct LayerSpec {
  std::string name;
  int color;      // AutoCAD colour index
  int lineweight; // hundredths of a millimetre; -3: the default
};

const char* alone_suffix(ContactAlone a) {
  switch (a) {
    case ContactAlone::kStlc: return "STLC";
    case ContactAlone::kControllable: return "CONTROLLABLE";
    case ContactAlone::kStable: return "STABLE";
    case ContactAlone::kNoDirection: return "NO_DIRECTION";
    case ContactAlone::kNotCertified: break;
  }
  return "NOT_CERTIFIED";
}

const char* alone_words(ContactAlone a) {
  switch (a) {
    case ContactAlone::kStlc: return "STLC alone";
    case ContactAlone::kControllable: return "controllable alone";
    case ContactAlone::kStable: return "stable directions, not controllable alone";
    case ContactAlone::kNoDirection: return "no stable direction";
    case ContactAlone::kNotCertified: break;
  }
  return "not certified alone";
}

constexpr ContactAlone kClasses[] = {ContactAlone::kStlc, ContactAlone::kControllable, ContactAlone::kStable,
                                     ContactAlone::kNoDirection, ContactAlone::kNotCertified};

// The layer table, in this order; the colours follow the part report's overview where
// it has one (green STLC, blue controllable, orange stable, red none, grey unknown).
std::vector<LayerSpec> layer_table() {
  std::vector<LayerSpec> t = {{kDxfOutlineLayer, 7, -3}, {kDxfHolesLayer, 8, -3}, {kDxfCofLayer, 1, -3}};
  const int contact_colors[] = {3, 5, 30, 1, 9};
  for (std::size_t k = 0; k < 5; ++k) t.push_back({dxf_contact_layer(kClasses[k]), contact_colors[k], 50});
  const std::vector<LayerSpec> rest = {
      {"PUSHCERT_COF_OFF_PART", 1, -3}, {"PUSHCERT_POINT_CONTACTS", 6, 50}, {"PUSHCERT_POINT_NORMALS", 6, -3},
      {"PUSHCERT_SUPPORT", 94, -3},      {"PUSHCERT_MINIMAL_STLC_SET", 6, 100},
      {"PUSHCERT_BEST_SET", 4, 100},      {"PUSHCERT_STABLE_CCW", 150, -3},  {"PUSHCERT_STABLE_CW", 30, -3},
      {"PUSHCERT_CERTIFIED_CCW", 132, 35}, {"PUSHCERT_CERTIFIED_CW", 12, 35}, {"PUSHCERT_WINDOW", 8, -3},
      {"PUSHCERT_PANEL", 252, -3},        {"PUSHCERT_LABELS", 7, -3}};
  t.insert(t.end(), rest.begin(), rest.end());
  return t;
}

Rational rmax(const Rational& a, const Rational& b) { return a < b ? b : a; }

// The entities, written group by group through dxflib's writer (its entity(), handles
// and attributes), the coordinates as decimal text.
class EntityWriter {
 public:
  EntityWriter(const DL_WriterA& dw, DxfExport* out) : dw_(dw), out_(out) {}

  // Case coordinates (counted, and counted as rounded where they are not decimal).
  std::string exact(const Rational& q) {
    ++out_->coordinates;
    return dxf_number(q, &out_->rounded);
  }
  // Computed coordinates: rounded where they must be, not counted.
  static std::string computed(const Rational& q) {
    std::size_t ignored = 0;
    return dxf_number(q, &ignored);
  }

  void line(const std::string& layer, const Vec2& a, const Vec2& b, bool case_numbers) {
    begin("LINE", layer, "AcDbLine");
    xy(10, a, case_numbers);
    xy(11, b, case_numbers);
  }
  void polyline(const std::string& layer, const std::vector<Vec2>& pts, bool case_numbers) {
    begin("LWPOLYLINE", layer, "AcDbPolyline");
    dw_.dxfInt(90, static_cast<int>(pts.size()));
    dw_.dxfInt(70, 1);  // closed
    for (const Vec2& p : pts) {
      dw_.dxfString(10, case_numbers ? exact(p.x) : computed(p.x));
      dw_.dxfString(20, case_numbers ? exact(p.y) : computed(p.y));
    }
  }
  void point(const std::string& layer, const Vec2& p, bool case_numbers) {
    begin("POINT", layer, "AcDbPoint");
    xy(10, p, case_numbers);
  }
  void circle(const std::string& layer, const Vec2& center, const Rational& radius) {
    begin("CIRCLE", layer, "AcDbCircle");
    xy(10, center, true);
    dw_.dxfString(40, exact(radius));
  }
  void text(const std::string& layer, const Vec2& at, const Rational& height, const std::string& words) {
    begin("TEXT", layer, "AcDbText");
    xy(10, at, false);
    dw_.dxfString(40, computed(height));
    // One line of text: a control character would end the group's value.
    std::string one = words;
    for (char& ch : one)
      if (static_cast<unsigned char>(ch) < 32) ch = ' ';
    dw_.dxfString(1, one);
    dw_.dxfString(7, "standard");
    dw_.dxfString(100, "AcDbText");
  }

 private:
  void begin(const char* type, const std::string& layer, const char* subclass) {
    dw_.entity(type);
    dw_.dxfString(100, "AcDbEntity");
    dw_.entityAttributes(DL_Attributes(layer, 256, -1, "BYLAYER", 1.0));
    dw_.dxfString(100, subclass);
  }
  void xy(int code, const Vec2& p, bool case_numbers) {
    dw_.dxfString(code, case_numbers ? exact(p.x) : computed(p.x));
    dw_.dxfString(code + 10, case_numbers ? exact(p.y) : computed(p.y));
    dw_.dxfString(code + 20, "0");
  }
  const DL_WriterA& dw_;
  DxfExport* out_;
};

std::vector<Vec2> shifted(const std::vector<Vec2>& pts, const Vec2& by) {
  std::vector<Vec2> out;
  out.reserve(pts.size());
  for (const Vec2& p : pts) out.push_back(p + by);
  return out;
}

std::string ids_of(const Case& c, const std::vector<std::size_t>& set) {
  std::string s;
  for (std::size_t k : set) s += (s.empty() ? "" : ", ") + c.contacts[k].id;
  return "{" + s + "}";
}

// The vertex average of a polygon: where its label goes (inside, the polygon is convex).
Vec2 average(const std::vector<Vec2>& poly) {
  Vec2 s;
  for (const Vec2& p : poly) s = s + p;
  return Rational(1, static_cast<long>(poly.size())) * s;
}

// A number for a reader of a label: six significant digits.
std::string approx(const Rational& q) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", to_double(q));
  return buf;
}

int insunits_code(const std::string& units) {
  static const std::pair<const char*, int> kCodes[] = {{"in", 1}, {"ft", 2}, {"mm", 4}, {"cm", 5}, {"m", 6},
                                                       {"km", 7}, {"yd", 10}, {"um", 13}};
  for (const auto& [name, code] : kCodes)
    if (units == name) return code;
  return 0;  // unitless
}

}  // namespace

std::string dxf_contact_layer(ContactAlone a) { return std::string(kDxfContactLayerPrefix) + alone_suffix(a); }

std::string dxf_number(const Rational& q, std::size_t* rounded) {
  const std::string exact = case_number_literal(q);
  if (exact.find('/') == std::string::npos) return exact;
  ++*rounded;
  // The nearest multiple of 10^-k, k putting 17 significant digits before the rounding.
  // The magnitude from the double only chooses how many digits; the rounding is exact.
  const double magnitude = std::fabs(to_double(q));
  const int e = magnitude > 0 ? static_cast<int>(std::floor(std::log10(magnitude))) : 0;
  const long k = std::max(0, kSignificantDigits - 1 - e);
  mpz_t scale, num;
  mpz_init(scale);
  mpz_init(num);
  mpz_ui_pow_ui(scale, 10, static_cast<unsigned long>(k));
  // floor(q * 10^k + 1/2) = floor((2 num 10^k + den) / (2 den))
  mpz_mul(num, mpq_numref(q.mpq()), scale);
  mpz_mul_2exp(num, num, 1);
  mpz_add(num, num, mpq_denref(q.mpq()));
  mpz_t den2;
  mpz_init(den2);
  mpz_mul_2exp(den2, mpq_denref(q.mpq()), 1);
  mpz_fdiv_q(num, num, den2);
  const Rational r{CGAL::Gmpz(num), CGAL::Gmpz(scale)};
  mpz_clear(scale);
  mpz_clear(num);
  mpz_clear(den2);
  return case_number_literal(r);
}

DxfExport dxf_export(const Case& c, const DxfExportContent& content) {
  DxfExport out;
  DL_Dxf dxf;
  MemoryDxfWriter dw(DL_Codes::AC1015);
  const Vec2& cof = c.slider.cof_case();
  const bool disk = c.slider.circle().has_value();

  // The part's box in the case frame, and the size of the labels.
  Rational bx0, bx1, by0, by1;
  std::optional<SliderBox> box;
  if (disk) {
    const Circle& k = *c.slider.circle();
    bx0 = k.center.x - k.radius, bx1 = k.center.x + k.radius, by0 = k.center.y - k.radius, by1 = k.center.y + k.radius;
  } else {
    box = slider_box(c.slider);
    bx0 = box->xmin, bx1 = box->xmax, by0 = box->ymin, by1 = box->ymax;
  }
  bx0 += cof.x, bx1 += cof.x, by0 += cof.y, by1 += cof.y;
  const Rational extent = rmax(bx1 - bx0, by1 - by0);
  const Rational height = extent / Rational(40);

  // The panels: contact k's window, translated so that its lower left corner is at
  // (x_k, by0), x_0 half the part's extent right of it, each next one half an extent on.
  struct Panel {
    std::size_t contact;
    CorWindow window;
    Vec2 shift;  // slider frame -> drawing
  };
  std::vector<Panel> panels;
  Rational x = bx1 + extent / Rational(2);
  for (std::size_t k = 0; k < c.contacts.size() && box; ++k) {
    if (k >= content.stable.size() || !content.stable[k].region) continue;
    Panel p{k, stable_cor_window(*box, *content.stable[k].region), {}};
    p.shift = Vec2{x - p.window.xmin, by0 - p.window.ymin};
    x += p.window.side + extent / Rational(2);
    panels.push_back(p);
  }
  const Rational xmax_all = panels.empty() ? bx1 : x - extent / Rational(2);
  Rational ymax_all = by1;
  for (const Panel& p : panels) ymax_all = rmax(ymax_all, by0 + p.window.side);

  dxf.writeHeader(dw);
  const std::string units = content.units;
  dw.dxfString(9, "$INSUNITS");
  dw.dxfInt(70, insunits_code(units));
  dw.dxfString(9, "$EXTMIN");
  dw.dxfString(10, EntityWriter::computed(bx0 - height));
  dw.dxfString(20, EntityWriter::computed(by0 - Rational(4) * height));
  dw.dxfString(30, "0");
  dw.dxfString(9, "$EXTMAX");
  dw.dxfString(10, EntityWriter::computed(xmax_all + height));
  dw.dxfString(20, EntityWriter::computed(ymax_all + Rational(3) * height));
  dw.dxfString(30, "0");
  dw.sectionEnd();

  // Tables, blocks and objects as dxflib's documentation writes them for AC1015.
  dw.sectionTables();
  dxf.writeVPort(dw);
  dw.tableLinetypes(3);
  dxf.writeLinetype(dw, DL_LinetypeData("BYBLOCK", "BYBLOCK", 0, 0, 0.0));
  dxf.writeLinetype(dw, DL_LinetypeData("BYLAYER", "BYLAYER", 0, 0, 0.0));
  dxf.writeLinetype(dw, DL_LinetypeData("CONTINUOUS", "Continuous", 0, 0, 0.0));
  dw.tableEnd();
  const std::vector<LayerSpec> layers = layer_table();
  dw.tableLayers(static_cast<int>(layers.size()) + 1);
  dxf.writeLayer(dw, DL_LayerData("0", 0), DL_Attributes("", DL_Codes::black, -3, "CONTINUOUS", 1.0));
  for (const LayerSpec& l : layers)
    dxf.writeLayer(dw, DL_LayerData(l.name, 0), DL_Attributes("", l.color, l.lineweight, "CONTINUOUS", 1.0));
  dw.tableEnd();
  dw.tableStyle(1);
  dxf.writeStyle(dw, DL_StyleData("standard", 0, 0.0, 1.0, 0.0, 0, 2.5, "txt", ""));
  dw.tableEnd();
  dxf.writeView(dw);
  dxf.writeUcs(dw);
  dw.tableAppid(1);
  dxf.writeAppid(dw, "ACAD");
  dw.tableEnd();
  dxf.writeDimStyle(dw, 1, 1, 1, 1, 1);
  dxf.writeBlockRecord(dw);
  dw.tableEnd();
  dw.sectionEnd();
  dw.sectionBlocks();
  for (const char* name : {"*Model_Space", "*Paper_Space", "*Paper_Space0"}) {
    dxf.writeBlock(dw, DL_BlockData(name, 0, 0.0, 0.0, 0.0));
    dxf.writeEndBlock(dw, name);
  }
  dw.sectionEnd();

  dw.sectionEntities();
  EntityWriter e(dw, &out);
  const std::string labels = "PUSHCERT_LABELS";
  // The part: outline, holes, support, COF, all in the case's own numbers.
  if (disk) {
    const Circle& k = *c.slider.circle();
    e.circle(kDxfOutlineLayer, k.center + cof, k.radius);
  } else {
    e.polyline(kDxfOutlineLayer, shifted(c.slider.vertices(), cof), true);
  }
  const SupportRegion& support = c.slider.support();
  for (const std::vector<Vec2>& hole : support.holes) e.polyline(kDxfHolesLayer, shifted(hole, cof), true);
  if (!disk && support.kind == SupportRegion::Kind::kPoints) {
    for (const Vec2& p : support.vertices) e.point("PUSHCERT_SUPPORT", p + cof, true);
  } else if (!disk && support.vertices != c.slider.vertices()) {
    e.polyline("PUSHCERT_SUPPORT", shifted(support.vertices, cof), true);
  }
  // Whether the COF lies in the material (strictly inside the outline, in no hole):
  // import takes a COF point only there (elsewhere it would be in no part), and names
  // the part by a text inside it.
  bool in_material = disk || locate_in_polygon(c.slider.vertices(), Vec2{}) == Location::kInside;
  for (const std::vector<Vec2>& hole : support.holes)
    if (locate_in_polygon(hole, Vec2{}) != Location::kOutside) in_material = false;
  e.point(in_material ? kDxfCofLayer : "PUSHCERT_COF_OFF_PART", cof, true);
  if (in_material && !disk) e.text(kDxfOutlineLayer, cof, height, c.name);
  e.text(labels, Vec2{bx0, by1 + height}, height, c.name + " (mu " + to_string(c.mu) + ")");

  // The chosen sets, their contacts drawn again on their own (thicker) layers under the
  // contacts, and a caption each.
  Rational caption_y = by0 - Rational(2) * height;
  auto mark_set = [&](const std::vector<std::size_t>& set, const char* layer, const std::string& caption) {
    if (set.empty()) return;
    for (std::size_t k : set)
      if (k < c.contacts.size() && c.contacts[k].type == ContactSpec::Type::kLine)
        e.line(layer, c.contacts[k].line.a + cof, c.contacts[k].line.b + cof, false);
    e.text(layer, Vec2{bx0, caption_y}, height, caption + ": " + ids_of(c, set));
    caption_y -= Rational(3, 2) * height;
  };
  mark_set(content.minimal_stlc_set, "PUSHCERT_MINIMAL_STLC_SET",
           content.minimal_stlc_caption.empty() ? "minimal STLC set" : content.minimal_stlc_caption);
  mark_set(content.best_set, "PUSHCERT_BEST_SET", content.best_set_caption.empty() ? "best set" : content.best_set_caption);

  // The contacts, each followed by its id on its layer: import names a contact by the
  // first unused text that touches it, so writing them in this order keeps every id.
  const Rational half(1, 2);
  for (std::size_t k = 0; k < c.contacts.size(); ++k) {
    const ContactSpec& spec = c.contacts[k];
    if (spec.type == ContactSpec::Type::kLine) {
      const ContactAlone a = k < content.alone.size() ? content.alone[k] : ContactAlone::kNotCertified;
      const std::string layer = dxf_contact_layer(a);
      e.line(layer, spec.line.a + cof, spec.line.b + cof, true);
      e.text(layer, half * (spec.line.a + spec.line.b) + cof, height, spec.id);
    } else if (spec.type == ContactSpec::Type::kPoint) {
      e.point("PUSHCERT_POINT_CONTACTS", spec.point.at + cof, true);
      e.text("PUSHCERT_POINT_CONTACTS", spec.point.at + cof, height, spec.id);
      // At a vertex the case gives the pusher's normal: drawn from the point along it
      // (the normal as the case holds it, so that import gives back the same vector).
      const std::vector<Vec2>& v = c.slider.vertices();
      if (!disk && std::find(v.begin(), v.end(), spec.point.at) != v.end())
        e.line("PUSHCERT_POINT_NORMALS", spec.point.at + cof, spec.point.at + spec.point.normal + cof, true);
    } else if (spec.type == ContactSpec::Type::kPointEdge && !disk) {
      const std::vector<Vec2>& v = c.slider.vertices();
      const Vec2& p = v[static_cast<std::size_t>(spec.edge)];
      const Vec2& q = v[(static_cast<std::size_t>(spec.edge) + 1) % v.size()];
      e.line("PUSHCERT_POINT_CONTACTS", p + cof, q + cof, true);
      e.text("PUSHCERT_POINT_CONTACTS", half * (p + q) + cof, height, spec.id);
    } else {
      e.text("PUSHCERT_POINT_CONTACTS", Vec2{bx0, by0 - Rational(3) * height}, height,
             spec.id + ": a point pusher anywhere on the boundary");
    }
  }
  // The panels: per contact its window, the part, the contact, and its regions of
  // rotation centers clipped to the window (Stable's, then the certified ones).
  for (const Panel& p : panels) {
    const ContactSpec& spec = c.contacts[p.contact];
    const CorWindow& w = p.window;
    e.polyline("PUSHCERT_WINDOW",
               shifted({{w.xmin, w.ymin}, {w.xmax(), w.ymin}, {w.xmax(), w.ymax()}, {w.xmin, w.ymax()}}, p.shift),
               false);
    e.polyline("PUSHCERT_PANEL", shifted(c.slider.vertices(), p.shift), false);
    for (const std::vector<Vec2>& hole : support.holes) e.polyline("PUSHCERT_PANEL", shifted(hole, p.shift), false);
    e.point("PUSHCERT_PANEL", p.shift, false);
    e.line("PUSHCERT_PANEL", spec.line.a + p.shift, spec.line.b + p.shift, false);
    const ContactAlone a = p.contact < content.alone.size() ? content.alone[p.contact] : ContactAlone::kNotCertified;
    e.text(labels, Vec2{w.xmin, w.ymax() + height} + p.shift, height,
           spec.id + ": " + alone_words(a) + "; rotation centers in x " + approx(w.xmin) + " .. " + approx(w.xmax()) +
               ", y " + approx(w.ymin) + " .. " + approx(w.ymax()) + " (slider frame)");
    // The certified regions' labels a line and a half below Stable's, which they contain.
    auto regions = [&](const StableRegion& region, const char* layer_ccw, const char* layer_cw, const char* what,
                       const Rational& label_dy) {
      for (bool ccw : {true, false}) {
        const std::vector<Vec2> poly = rotation_centers_in_window(region.cone, w, ccw);
        if (poly.empty()) continue;
        e.polyline(ccw ? layer_ccw : layer_cw, shifted(poly, p.shift), false);
        ++out.regions;
        e.text(labels, average(poly) + p.shift + Vec2{Rational(0), label_dy}, height,
               std::string(what) + (ccw ? " ccw" : " cw"));
      }
    };
    regions(*content.stable[p.contact].region, "PUSHCERT_STABLE_CCW", "PUSHCERT_STABLE_CW", "stable", Rational(0));
    if (p.contact < content.certified.size() && content.certified[p.contact].region)
      regions(*content.certified[p.contact].region, "PUSHCERT_CERTIFIED_CCW", "PUSHCERT_CERTIFIED_CW", "certified",
              Rational(-3, 2) * height);
  }
  dw.sectionEnd();
  dxf.writeObjects(dw);
  dxf.writeObjectsEnd(dw);
  dw.dxfEOF();
  out.text = dw.text();
  return out;
}

}  // namespace pushcert
