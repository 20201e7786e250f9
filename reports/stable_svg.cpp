#include "reports/stable_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "geometry/cor_window.h"
#include "reports/markup.h"

namespace pushcert {

namespace {

// Layout, in SVG pixels. Every panel has the same size so a grid of panels lines up.
constexpr double kPlot = 520;          // side of the square plot area
constexpr double kTitleHeight = 34;    // panel title above the plot
constexpr double kLegendGap = 18;      // between plot and legend
constexpr double kLegendWidth = 300;   // legend column right of the plot
constexpr double kPanelPad = 20;       // around each panel
constexpr double kPanelWidth = kPlot + kLegendGap + kLegendWidth + kPanelPad;
constexpr double kPanelHeight = kTitleHeight + kPlot + kPanelPad;
constexpr double kHeaderHeight = 44;   // document title
constexpr double kNoteLineHeight = 16; // one line of the point-contact note
constexpr int kColumns = 2;            // panels per row

// Colours and dash patterns, one per kind of element, shared by plot and legend so
// the legend is the key of the plot.
constexpr const char* kSliderFill = "#e4e4e4";
constexpr const char* kSliderStroke = "#333333";
constexpr const char* kSupportStroke = "#2a7f2a";
constexpr const char* kContactColor = "#b00020";
constexpr const char* kCcwFill = "#3b7dd8";
constexpr const char* kCcwMark = "#173f8a";
constexpr const char* kCwFill = "#e8590c";
constexpr const char* kCwMark = "#9c3a06";
constexpr const char* kFrictionColor = "#c77700";
constexpr const char* kFrictionDash = "9 5";
constexpr const char* kBisectorColor = "#6a3d9a";
constexpr const char* kBisectorDash = "2 4";
constexpr const char* kTipColor = "#138a68";
constexpr const char* kTipDash = "12 4 3 4";
constexpr const char* kGridColor = "#ececec";
constexpr const char* kAxisColor = "#c8c8c8";

std::string px(double v) { return svg_px(v); }

/// Geometric values shown to the reader (slider-frame coordinates): four significant
/// digits, enough to recognise a rotation center; the exact values are in the JSON.
std::string val(double v) { return display_number(v); }

std::string val(const Rational& q) { return val(to_double(q)); }

std::string point_text(const Vec2& p) { return "(" + val(p.x) + ", " + val(p.y) + ")"; }

std::string vec3_text(const Vec3& v) {
  return "(" + val(v.x) + ", " + val(v.y) + ", " + val(v.z) + ")";
}

Rational rmin(const Rational& a, const Rational& b) { return b < a ? b : a; }
Rational rmax(const Rational& a, const Rational& b) { return a < b ? b : a; }

/// The plotted part of the COR plane: the exact window (geometry/cor_window.h), plus
/// the affine map to pixels (doubles, drawing only). The y axis is flipped so that y
/// points up on the page.
struct Window : CorWindow {
  double origin_x = 0, origin_y = 0;  // pixel position of the plot's top-left corner

  double to_px_x(double x) const {
    return origin_x + (x - to_double(xmin)) / to_double(side) * kPlot;
  }
  double to_px_y(double y) const {
    return origin_y + (to_double(ymax()) - y) / to_double(side) * kPlot;
  }
  double to_px_x(const Rational& x) const { return to_px_x(to_double(x)); }
  double to_px_y(const Rational& y) const { return to_px_y(to_double(y)); }
  std::string at(const Vec2& p) const { return px(to_px_x(p.x)) + "," + px(to_px_y(p.y)); }
};

/// What every panel needs of the slider, computed once per figure: its exact box and
/// largest squared radius, the doubles of every drawn point, and whether the support is
/// drawn separately. O(n) for n vertices and support points.
struct SliderDrawing {
  SliderBox box;
  std::vector<std::pair<double, double>> vertices, support;
  bool support_differs = false;
};

/// The part of the line { c : d . c = k } inside the window (Liang-Barsky, exact), or
/// nothing when the line misses the window or only touches a corner.
std::optional<std::pair<Vec2, Vec2>> clip_line(const Vec2& d, const Rational& k, const Window& w) {
  if (sign(d.x) == 0 && sign(d.y) == 0) return std::nullopt;
  const Vec2 p0 = (k / squared_length(d)) * d;
  const Vec2 dir = perp(d);
  std::optional<Rational> lo, hi;
  auto slab = [&](const Rational& p, const Rational& u, const Rational& mn,
                  const Rational& mx) -> bool {
    if (sign(u) == 0) return !(p < mn) && !(mx < p);
    Rational t1 = (mn - p) / u, t2 = (mx - p) / u;
    if (t2 < t1) std::swap(t1, t2);
    lo = lo ? rmax(*lo, t1) : t1;
    hi = hi ? rmin(*hi, t2) : t2;
    return true;
  };
  if (!slab(p0.x, dir.x, w.xmin, w.xmax()) || !slab(p0.y, dir.y, w.ymin, w.ymax()))
    return std::nullopt;
  if (!(*lo < *hi)) return std::nullopt;
  return std::make_pair(p0 + *lo * dir, p0 + *hi * dir);
}

/// Where the ray from the COF (inside the window) in direction u leaves the window.
Vec2 exit_point(const Window& w, const Vec2& u) {
  std::optional<Rational> t;
  if (sign(u.x) != 0) t = (sign(u.x) > 0 ? w.xmax() : w.xmin) / u.x;
  if (sign(u.y) != 0) {
    const Rational ty = (sign(u.y) > 0 ? w.ymax() : w.ymin) / u.y;
    t = t ? rmin(*t, ty) : ty;
  }
  return *t * u;
}

/// Unit vector in pixel space (y down) of the slider-frame direction u.
std::pair<double, double> pixel_direction(const Vec2& u) {
  const double x = to_double(u.x), y = -to_double(u.y);
  const double len = std::hypot(x, y);
  return {x / len, y / len};
}

void text(std::string& out, double x, double y, const std::string& content, double size,
          const char* anchor = "start", const std::string& extra = "") {
  out += "<text x=\"" + px(x) + "\" y=\"" + px(y) + "\" font-size=\"" + px(size) +
         "\" text-anchor=\"" + anchor + "\"" + (extra.empty() ? "" : " " + extra) + ">" +
         markup_escape(content) + "</text>\n";
}

/// A straight arrow in pixel space from (x1,y1) to its tip (x2,y2). A hollow head marks
/// centers at infinity (translations), a filled one finite centers off the window.
void arrow(std::string& out, double x1, double y1, double x2, double y2, const char* color,
           double width, bool hollow = false) {
  const double len = std::hypot(x2 - x1, y2 - y1);
  if (len <= 0) return;
  const double ux = (x2 - x1) / len, uy = (y2 - y1) / len;
  const double head = 9, half = 4.5;
  const double bx = x2 - head * ux, by = y2 - head * uy;
  out += "<line x1=\"" + px(x1) + "\" y1=\"" + px(y1) + "\" x2=\"" + px(bx) + "\" y2=\"" +
         px(by) + "\" stroke=\"" + color + "\" stroke-width=\"" + px(width) + "\"/>\n";
  out += "<polygon points=\"" + px(x2) + "," + px(y2) + " " + px(bx - half * uy) + "," +
         px(by + half * ux) + " " + px(bx + half * uy) + "," + px(by - half * ux) +
         "\" fill=\"" + (hollow ? "#ffffff" : color) + "\" stroke=\"" + color +
         "\" stroke-width=\"1.5\"/>\n";
}

/// A label's approximate extent in pixels (the font is the viewer's sans-serif, so
/// widths are estimated from the number of characters).
struct Box {
  double x0, y0, x1, y1;
};

Box text_box(double x, double y, const std::string& s, double size, const char* anchor) {
  std::size_t chars = 0;
  for (char ch : s) chars += (static_cast<unsigned char>(ch) & 0xC0) != 0x80;  // code points
  const double width = 0.58 * size * static_cast<double>(chars);
  const std::string_view a(anchor);
  const double left = a == "end" ? x - width : a == "middle" ? x - width / 2 : x;
  return {left, y - 0.8 * size, left + width, y + 0.25 * size};
}

/// The plot's labels placed so far, so later labels can avoid overlapping them.
struct LabelSpace {
  std::vector<Box> taken;
  /// Whether b overlaps no taken box, except the one at index `own` (the labelled mark).
  bool free(const Box& b, std::size_t own = static_cast<std::size_t>(-1)) const {
    for (std::size_t i = 0; i < taken.size(); ++i) {
      const Box& t = taken[i];
      if (i != own && b.x0 < t.x1 && t.x0 < b.x1 && b.y0 < t.y1 && t.y0 < b.y1) return false;
    }
    return true;
  }
};

/// Attributes of a label drawn over the plot: its colour with a white halo, so it stays
/// readable over lines and shading.
std::string plot_label_style(const char* color) {
  return std::string("fill=\"") + color +
         "\" stroke=\"#ffffff\" stroke-width=\"3\" stroke-linejoin=\"round\" paint-order=\"stroke\"";
}

/// Text anchored beside a pixel point, pushed towards the plot's interior so labels of
/// points near the border stay readable. When that spot is taken it tries rows above
/// and below (keeping to the plot), else keeps the first spot; recorded in `space`.
void label_near(std::string& out, const Window& w, double x, double y, const std::string& s,
                const char* color, LabelSpace& space,
                std::size_t own = static_cast<std::size_t>(-1)) {
  const bool right_half = x > w.origin_x + kPlot / 2;
  const bool near_top = y < w.origin_y + 24;
  const char* anchor = right_half ? "end" : "start";
  const double lx = x + (right_half ? -9 : 9), ly0 = y + (near_top ? 16 : -8);
  double ly = ly0;
  for (double shift : {0.0, 14.0, -14.0, 28.0, -28.0, 42.0, -42.0}) {
    const Box b = text_box(lx, ly0 + shift, s, 12, anchor);
    if (b.y0 < w.origin_y || b.y1 > w.origin_y + kPlot) continue;
    if (space.free(b, own)) {
      ly = ly0 + shift;
      break;
    }
  }
  text(out, lx, ly, s, 12, anchor, plot_label_style(color));
  space.taken.push_back(text_box(lx, ly, s, 12, anchor));
}

/// A "nice" grid spacing (1, 2 or 5 times a power of ten) giving 6 to 12 cells.
double grid_step(double side) {
  const double raw = side / 12;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

/// Light grid with coordinates on the left and bottom edges, and the slider-frame axes
/// through the COF, so rotation centers can be read off the drawing.
void draw_grid(std::string& out, const Window& w) {
  const double step = grid_step(to_double(w.side));
  const double x0 = to_double(w.xmin), x1 = to_double(w.xmax());
  const double y0 = to_double(w.ymin), y1 = to_double(w.ymax());
  out += "<g class=\"grid\" stroke-width=\"1\">\n";
  for (long i = static_cast<long>(std::ceil(x0 / step)); i * step <= x1; ++i) {
    const double x = w.to_px_x(i * step);
    out += "<line x1=\"" + px(x) + "\" y1=\"" + px(w.origin_y) + "\" x2=\"" + px(x) +
           "\" y2=\"" + px(w.origin_y + kPlot) + "\" stroke=\"" +
           (i == 0 ? kAxisColor : kGridColor) + "\"/>\n";
    text(out, x + 2, w.origin_y + kPlot - 4, val(i * step), 9, "start", "fill=\"#888888\"");
  }
  for (long i = static_cast<long>(std::ceil(y0 / step)); i * step <= y1; ++i) {
    const double y = w.to_px_y(i * step);
    out += "<line x1=\"" + px(w.origin_x) + "\" y1=\"" + px(y) + "\" x2=\"" +
           px(w.origin_x + kPlot) + "\" y2=\"" + px(y) + "\" stroke=\"" +
           (i == 0 ? kAxisColor : kGridColor) + "\"/>\n";
    if (y < w.origin_y + kPlot - 16)  // leave the corner to the x axis numbers
      text(out, w.origin_x + 3, y - 3, val(i * step), 9, "start", "fill=\"#888888\"");
  }
  out += "</g>\n";
}

std::string polygon_points(const Window& w, const std::vector<Vec2>& poly) {
  std::string s;
  for (std::size_t i = 0; i < poly.size(); ++i) s += (i ? " " : "") + w.at(poly[i]);
  return s;
}

/// The same from the points' doubles (to_double of each coordinate, so the text is
/// the same as from the exact points), into `out`. O(n).
void append_polygon_points(std::string& out, const Window& w, const std::vector<std::pair<double, double>>& poly) {
  for (std::size_t i = 0; i < poly.size(); ++i) {
    if (i) out += ' ';
    out += px(w.to_px_x(poly[i].first));
    out += ',';
    out += px(w.to_px_y(poly[i].second));
  }
}

/// Whether the support region is drawn separately: only when it is not the slider
/// polygon itself (points, or another polygon).
bool support_differs(const Slider& slider) {
  const SupportRegion& s = slider.support();
  if (s.kind == SupportRegion::Kind::kPoints) return true;
  return s.vertices.size() != slider.vertices().size() ||
         !std::equal(s.vertices.begin(), s.vertices.end(), slider.vertices().begin());
}

std::vector<std::pair<double, double>> to_doubles(const std::vector<Vec2>& pts) {
  std::vector<std::pair<double, double>> out;
  out.reserve(pts.size());
  for (const Vec2& p : pts) out.emplace_back(to_double(p.x), to_double(p.y));
  return out;
}

SliderDrawing slider_drawing(const Slider& slider) {
  SliderDrawing sd;
  sd.box = slider_box(slider);
  sd.vertices = to_doubles(slider.vertices());
  sd.support_differs = support_differs(slider);
  if (sd.support_differs) sd.support = to_doubles(slider.support().vertices);
  return sd;
}

void draw_slider(std::string& out, const Window& w, const Slider& slider, const SliderDrawing& sd) {
  out += "<polygon class=\"slider\" points=\"";
  append_polygon_points(out, w, sd.vertices);
  out += std::string("\" fill=\"") + kSliderFill + "\" stroke=\"" + kSliderStroke +
         "\" stroke-width=\"1.5\" stroke-linejoin=\"round\"/>\n";
  if (!sd.support_differs) return;
  const SupportRegion& s = slider.support();
  if (s.kind == SupportRegion::Kind::kPolygon) {
    out += "<polygon class=\"support\" points=\"";
    append_polygon_points(out, w, sd.support);
    out += std::string("\" fill=\"none\" stroke=\"") + kSupportStroke +
           "\" stroke-width=\"1.5\" stroke-dasharray=\"4 3\"/>\n";
  } else {
    for (const auto& p : sd.support)
      out += "<rect class=\"support\" x=\"" + px(w.to_px_x(p.first) - 4) + "\" y=\"" +
             px(w.to_px_y(p.second) - 4) + "\" width=\"8\" height=\"8\" fill=\"" +
             kSupportStroke + "\"/>\n";
  }
}

/// One of Stable's lines { c : normal . c = k }, with how it is drawn and named.
struct BandLine {
  Vec2 normal;
  Rational k;
  const char* color;
  const char* dash;
  std::string name;  ///< e.g. "fr low" or "a bisector"
};

/// Whether two lines are the same set of points (exact): with mu = 0 the two friction
/// bands coincide, and they are drawn once with both names.
bool same_line(const BandLine& l, const BandLine& m) {
  return sign(cross(l.normal, m.normal)) == 0 && l.k * m.normal == m.k * l.normal;
}

/// Stable's lines in band order: fr/fl are the bands of the right and left friction-cone
/// edges (low and high sides), a/b the end points' perpendicular bisectors and tip lines.
std::vector<BandLine> band_lines(const StableRegion& region) {
  using S = StableBand::Source;
  std::vector<BandLine> lines;
  for (const StableBand& b : region.bands) {
    const bool endpoint = b.source == S::kEndpointA || b.source == S::kEndpointB;
    const std::string band = b.source == S::kFrictionRight  ? "fr"
                             : b.source == S::kFrictionLeft ? "fl"
                             : b.source == S::kEndpointA    ? "a"
                                                            : "b";
    for (bool high : {false, true}) {
      if (sign(b.normal.x) == 0 && sign(b.normal.y) == 0) continue;  // end point at the COF
      const char* color = !endpoint ? kFrictionColor : high ? kBisectorColor : kTipColor;
      const char* dash = !endpoint ? kFrictionDash : high ? kBisectorDash : kTipDash;
      const char* kind = !endpoint ? (high ? "high" : "low") : (high ? "bisector" : "tip");
      lines.push_back({b.normal, high ? b.high : b.low, color, dash, band + " " + kind});
    }
  }
  return lines;
}

/// A band line's label still to be placed: its text and the line's pixel end points,
/// `from` being the end lower on the page.
struct PendingLabel {
  std::string text;
  const char* color;
  double from_x, from_y, to_x, to_y;
};

/// Stable's lines, clipped exactly to the window; coincident lines are drawn once per
/// style and share one label. Returns the labels, placed later (over everything else,
/// avoiding the other labels).
std::vector<PendingLabel> draw_bands(std::string& out, const Window& w, const StableRegion& region) {
  const std::vector<BandLine> lines = band_lines(region);
  std::vector<PendingLabel> labels;
  out += "<g class=\"bands\" fill=\"none\" stroke-width=\"1.4\">\n";
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const BandLine& l = lines[i];
    bool drawn_before = false, labelled_before = false;
    std::string label = l.name;
    for (std::size_t j = 0; j < lines.size(); ++j) {
      if (j == i || !same_line(l, lines[j])) continue;
      if (j < i) {
        labelled_before = true;
        drawn_before |= std::string_view(lines[j].dash) == l.dash;
      } else {
        label += ", " + lines[j].name;
      }
    }
    if (drawn_before) continue;
    const auto seg = clip_line(l.normal, l.k, w);
    if (!seg) continue;
    out += "<line class=\"band-line\" x1=\"" + px(w.to_px_x(seg->first.x)) + "\" y1=\"" +
           px(w.to_px_y(seg->first.y)) + "\" x2=\"" + px(w.to_px_x(seg->second.x)) +
           "\" y2=\"" + px(w.to_px_y(seg->second.y)) + "\" stroke=\"" + l.color +
           "\" stroke-dasharray=\"" + l.dash + "\"/>\n";
    if (labelled_before) continue;
    const bool first_lower = seg->first.y < seg->second.y;
    const Vec2& lower = first_lower ? seg->first : seg->second;
    const Vec2& upper = first_lower ? seg->second : seg->first;
    labels.push_back({label, l.color, w.to_px_x(lower.x), w.to_px_y(lower.y), w.to_px_x(upper.x),
                      w.to_px_y(upper.y)});
  }
  out += "</g>\n";
  return labels;
}

/// Places each band label beside its line, trying positions every 30 px from the line's
/// lower end, then from its upper end, and taking the first that overlaps no earlier
/// label (the first try if none is free). Text is kept towards the plot's interior.
void draw_band_labels(std::string& out, const Window& w, const std::vector<PendingLabel>& labels,
                      LabelSpace& space) {
  for (const PendingLabel& l : labels) {
    const double len = std::hypot(l.to_x - l.from_x, l.to_y - l.from_y);
    const double ux = (l.to_x - l.from_x) / len, uy = (l.to_y - l.from_y) / len;
    struct Try {
      double x, y;
      const char* anchor;
      Box box;
    };
    std::vector<Try> tries;
    auto add_try = [&](double x, double y) {
      const bool right_half = x > w.origin_x + kPlot / 2;
      const char* anchor = right_half ? "end" : "start";
      const double tx = x + (right_half ? -4 : 4), ty = y - 3;
      tries.push_back({tx, ty, anchor, text_box(tx, ty, l.text, 9.5, anchor)});
    };
    for (double d = 30; d <= len - 30; d += 30) add_try(l.from_x + d * ux, l.from_y + d * uy);
    for (double d = 30; d <= len - 30; d += 30) add_try(l.to_x - d * ux, l.to_y - d * uy);
    if (tries.empty()) add_try((l.from_x + l.to_x) / 2, (l.from_y + l.to_y) / 2);  // short line
    const Try* chosen = &tries.front();
    for (const Try& t : tries)
      if (space.free(t.box)) {
        chosen = &t;
        break;
      }
    text(out, chosen->x, chosen->y, l.text, 9.5, chosen->anchor, plot_label_style(l.color));
    space.taken.push_back(chosen->box);
  }
}

void draw_contact(std::string& out, const Window& w, const LineContact& contact,
                  LabelSpace& space) {
  out += "<line class=\"contact\" x1=\"" + px(w.to_px_x(contact.a.x)) + "\" y1=\"" +
         px(w.to_px_y(contact.a.y)) + "\" x2=\"" + px(w.to_px_x(contact.b.x)) + "\" y2=\"" +
         px(w.to_px_y(contact.b.y)) + "\" stroke=\"" + kContactColor +
         "\" stroke-width=\"5\" stroke-linecap=\"round\"/>\n";
  const Rational half(1, 2);
  const Vec2 mid = half * (contact.a + contact.b);
  const double mx = w.to_px_x(mid.x), my = w.to_px_y(mid.y);
  const auto [ux, uy] = pixel_direction(contact.normal);
  arrow(out, mx, my, mx + 30 * ux, my + 30 * uy, kContactColor, 2);
  // The end-point names sit just outside the slider, opposite the normal.
  for (const auto& [name, p] : {std::make_pair("a", contact.a), std::make_pair("b", contact.b)}) {
    const double x = w.to_px_x(p.x) - 14 * ux, y = w.to_px_y(p.y) + 4 - 14 * uy;
    text(out, x, y, name, 11, "middle", plot_label_style(kContactColor));
    space.taken.push_back(text_box(x, y, name, 11, "middle"));
  }
}

void draw_cof(std::string& out, double x, double y) {
  out += "<g class=\"cof\">\n<circle cx=\"" + px(x) + "\" cy=\"" + px(y) +
         "\" r=\"5\" fill=\"#ffffff\" stroke=\"#000000\" stroke-width=\"1.5\"/>\n" +
         "<line x1=\"" + px(x - 5) + "\" y1=\"" + px(y) + "\" x2=\"" + px(x + 5) + "\" y2=\"" +
         px(y) + "\" stroke=\"#000000\"/>\n<line x1=\"" + px(x) + "\" y1=\"" + px(y - 5) +
         "\" x2=\"" + px(x) + "\" y2=\"" + px(y + 5) + "\" stroke=\"#000000\"/>\n</g>\n";
}

/// One drawn mark of an extremal direction: a dot at a rotation center, or an arrow at
/// the border towards a center off the window (hollow for centers at infinity).
struct Mark {
  std::string cls;    ///< extremal-ccw, extremal-cw or extremal-translation
  const char* color;
  std::string label;
  bool dot;
  double x, y;        ///< the dot, or the arrow's tip
  double tail_x, tail_y;
  bool hollow;
  std::size_t direction;  ///< index into region.extremal
};

/// The marks of all extremal directions, in the order of region.extremal; a translation
/// gives two (its ccw and its cw centers at infinity). Translations are numbered t1,
/// t2, ... as in the legend's compass.
std::vector<Mark> extremal_marks(const Window& w, const StableRegion& region) {
  std::vector<Mark> marks;
  std::size_t marks_of = 0;  // the direction whose marks are being made
  // An arrow 30 px long whose tip is just inside the border where the ray from the COF
  // in direction u leaves the window.
  auto border_arrow = [&](const std::string& cls, const char* color, const std::string& label,
                          const Vec2& u, bool hollow) {
    const Vec2 e = exit_point(w, u);
    const double ex = w.to_px_x(e.x), ey = w.to_px_y(e.y);
    const auto [ux, uy] = pixel_direction(u);
    marks.push_back({cls, color, label, false, ex - 2 * ux, ey - 2 * uy, ex - 30 * ux,
                     ey - 30 * uy, hollow, marks_of});
  };
  int translation = 0;
  for (std::size_t k = 0; k < region.extremal.size(); ++k) {
    const ExtremalDirection& d = region.extremal[k];
    marks_of = k;
    if (d.kind == MotionKind::kTranslation) {
      const std::string name = "t" + std::to_string(++translation);
      border_arrow("extremal-translation", kCcwMark, name + " ccw at \u221e", {-d.v.y, d.v.x}, true);
      border_arrow("extremal-translation", kCwMark, name + " cw at \u221e", {d.v.y, -d.v.x}, true);
      continue;
    }
    const bool is_ccw = d.kind == MotionKind::kCounterclockwise;
    const char* color = is_ccw ? kCcwMark : kCwMark;
    const std::string cls = is_ccw ? "extremal-ccw" : "extremal-cw";
    const std::string label = std::string(is_ccw ? "ccw " : "cw ") + point_text(*d.cor);
    if (in_window(w, *d.cor)) {
      const double x = w.to_px_x(d.cor->x), y = w.to_px_y(d.cor->y);
      marks.push_back({cls, color, label, true, x, y, x, y, false, k});
    } else {
      border_arrow(cls, color, label, *d.cor, false);
    }
  }
  return marks;
}

/// The extremal directions: rotation centers as dots (or border arrows towards them
/// when off the window), translations as hollow arrows at the two border points where
/// their ccw and cw centers at infinity lie. Every mark is reserved before any label
/// is placed, so labels keep off all of them. A direction's arrows form one group.
void draw_extremal(std::string& out, const Window& w, const StableRegion& region,
                   LabelSpace& space) {
  const std::vector<Mark> marks = extremal_marks(w, region);
  const std::size_t first_mark = space.taken.size();
  for (const Mark& m : marks)
    space.taken.push_back({std::min(m.x, m.tail_x) - 6, std::min(m.y, m.tail_y) - 6,
                           std::max(m.x, m.tail_x) + 6, std::max(m.y, m.tail_y) + 6});
  for (std::size_t i = 0; i < marks.size(); ++i) {
    const Mark& m = marks[i];
    if (m.dot) {
      out += "<circle class=\"" + m.cls + "\" cx=\"" + px(m.x) + "\" cy=\"" + px(m.y) +
             "\" r=\"5.5\" fill=\"" + m.color + "\" stroke=\"#ffffff\" stroke-width=\"1.5\"/>\n";
      label_near(out, w, m.x, m.y, m.label, m.color, space, first_mark + i);
      continue;
    }
    if (i == 0 || marks[i - 1].direction != m.direction) out += "<g class=\"" + m.cls + "\">\n";
    arrow(out, m.tail_x, m.tail_y, m.x, m.y, m.color, 2.5, m.hollow);
    // The label just beyond the arrow's tail, on the interior side.
    const double lx = m.tail_x + (m.tail_x - m.x) / 7, ly = m.tail_y + (m.tail_y - m.y) / 7;
    label_near(out, w, lx, ly, m.label, m.color, space, first_mark + i);
    if (i + 1 == marks.size() || marks[i + 1].direction != m.direction) out += "</g>\n";
  }
}

/// The stable translations (the cone's intersection with w = 0), exact; {0} if none.
PolyhedralCone translation_cone(const PolyhedralCone& cone) {
  if (cone.empty()) return PolyhedralCone();
  std::vector<Vec3> normals = cone.halfspaces();
  normals.push_back({Rational(0), Rational(0), Rational(1)});
  normals.push_back({Rational(0), Rational(0), Rational(-1)});
  return PolyhedralCone::FromHalfspaces(normals);
}

/// Compass inset: the extremal translation velocities (vx, vy) as arrows from a point,
/// over the shaded fan of all stable translations when there are several.
void draw_compass(std::string& out, double cx, double cy, const StableRegion& region) {
  const double radius = 36;
  out += "<g class=\"compass\">\n";
  text(out, cx - radius - 8, cy - radius - 24, "translation velocities (vx, vy)", 11);
  out += "<circle cx=\"" + px(cx) + "\" cy=\"" + px(cy) + "\" r=\"" + px(radius) +
         "\" fill=\"none\" stroke=\"#bbbbbb\" stroke-dasharray=\"2 3\"/>\n";
  const PolyhedralCone fan = translation_cone(region.cone);
  if (fan.dimension() == 2) {
    // The two rays of a planar pointed cone; sweep counterclockwise from one to the
    // other (the sector is less than a half turn).
    Vec2 r0{fan.rays()[0].x, fan.rays()[0].y}, r1{fan.rays()[1].x, fan.rays()[1].y};
    if (sign(cross(r0, r1)) < 0) std::swap(r0, r1);
    const double a0 = std::atan2(to_double(r0.y), to_double(r0.x));
    double a1 = std::atan2(to_double(r1.y), to_double(r1.x));
    if (a1 < a0) a1 += 2 * std::acos(-1.0);
    std::string pts = px(cx) + "," + px(cy);
    const int steps = 24;
    for (int i = 0; i <= steps; ++i) {
      const double a = a0 + (a1 - a0) * i / steps;
      pts += " " + px(cx + 0.85 * radius * std::cos(a)) + "," + px(cy - 0.85 * radius * std::sin(a));
    }
    out += "<polygon class=\"translation-fan\" points=\"" + pts +
           "\" fill=\"#999999\" fill-opacity=\"0.25\" stroke=\"none\"/>\n";
  }
  int translation = 0;
  LabelSpace names;
  for (const ExtremalDirection& d : region.extremal) {
    if (d.kind != MotionKind::kTranslation) continue;
    ++translation;
    const auto [ux, uy] = pixel_direction(Vec2{d.v.x, d.v.y});
    arrow(out, cx, cy, cx + radius * ux, cy + radius * uy, "#444444", 1.8, true);
    // Nearly parallel translations would stack their names: move later ones outwards.
    const std::string name = "t" + std::to_string(translation);
    Box box{};
    double lx = 0, ly = 0;
    for (double r = radius + 10; r < radius + 60; r += 12) {
      lx = cx + r * ux;
      ly = cy + r * uy + 4;
      box = text_box(lx, ly, name, 11, "middle");
      if (names.free(box)) break;
    }
    text(out, lx, ly, name, 11, "middle", "fill=\"#444444\"");
    names.taken.push_back(box);
  }
  if (translation == 0)
    text(out, cx - radius - 8, cy + 4, fan.empty() ? "no stable translation"
                                                   : "stable translations, none extremal", 10);
  out += "<circle cx=\"" + px(cx) + "\" cy=\"" + px(cy) + "\" r=\"2.5\" fill=\"#444444\"/>\n";
  out += "</g>\n";
}

/// One legend row: a 30 px swatch drawn by the caller's markup, then the text.
void legend_row(std::string& out, double x, double& y, const std::string& swatch,
                const std::string& label) {
  out += swatch;
  text(out, x + 40, y + 4, label, 11.5);
  y += 17;
}

std::string swatch_line(double x, double y, const char* color, double width, const char* dash) {
  return "<line x1=\"" + px(x) + "\" y1=\"" + px(y) + "\" x2=\"" + px(x + 30) + "\" y2=\"" +
         px(y) + "\" stroke=\"" + color + "\" stroke-width=\"" + px(width) + "\"" +
         (dash ? std::string(" stroke-dasharray=\"") + dash + "\"" : "") + "/>\n";
}

std::string swatch_rect(double x, double y, const char* fill, double opacity, const char* stroke,
                        const char* dash = nullptr) {
  return "<rect x=\"" + px(x) + "\" y=\"" + px(y - 6) + "\" width=\"30\" height=\"12\" fill=\"" +
         fill + "\" fill-opacity=\"" + px(opacity) + "\" stroke=\"" + stroke + "\"" +
         (dash ? std::string(" stroke-dasharray=\"") + dash + "\"" : "") + "/>\n";
}

std::string swatch_dot(double x, double y, const char* color) {
  return "<circle cx=\"" + px(x + 15) + "\" cy=\"" + px(y) + "\" r=\"5.5\" fill=\"" + color +
         "\" stroke=\"#ffffff\" stroke-width=\"1.5\"/>\n";
}

std::string swatch_arrow(double x, double y, const char* color, bool hollow) {
  std::string s;
  arrow(s, x, y, x + 30, y, color, 2.5, hollow);
  return s;
}

void draw_legend(std::string& out, double x, double y, const Slider& slider, bool support_drawn,
                 const StableRegion& region) {
  out += "<g class=\"legend\">\n";
  text(out, x, y + 4, "Legend (slider frame, y up)", 12, "start", "font-weight=\"bold\"");
  y += 22;
  legend_row(out, x, y, swatch_rect(x, y, kSliderFill, 1, kSliderStroke), "slider");
  if (support_drawn) {
    const bool points = slider.support().kind == SupportRegion::Kind::kPoints;
    const std::string swatch =
        points ? "<rect x=\"" + px(x + 11) + "\" y=\"" + px(y - 4) +
                     "\" width=\"8\" height=\"8\" fill=\"" + kSupportStroke + "\"/>\n"
               : swatch_rect(x, y, "none", 0, kSupportStroke, "4 3");
    legend_row(out, x, y, swatch, points ? "support points" : "support region");
  }
  {
    std::string contact = swatch_line(x, y + 4, kContactColor, 5, nullptr);
    arrow(contact, x + 15, y + 4, x + 15, y - 8, kContactColor, 2);
    legend_row(out, x, y, contact, "line contact a-b (arrow: inward normal)");
  }
  {
    std::string cof;
    draw_cof(cof, x + 15, y);
    legend_row(out, x, y, cof, "center of friction (origin)");
  }
  legend_row(out, x, y, swatch_line(x, y, kFrictionColor, 1.4, kFrictionDash),
             "friction-cone edge bands (fr, fl)");
  legend_row(out, x, y, swatch_line(x, y, kBisectorColor, 1.4, kBisectorDash),
             "perpendicular bisectors (a, b)");
  legend_row(out, x, y, swatch_line(x, y, kTipColor, 1.4, kTipDash),
             "tip lines at r\u00b2/p (a, b)");
  legend_row(out, x, y, swatch_rect(x, y, kCcwFill, 0.35, kCcwFill), "Stable region: ccw centers");
  legend_row(out, x, y, swatch_rect(x, y, kCwFill, 0.35, kCwFill), "Stable region: cw centers");
  legend_row(out, x, y, swatch_dot(x, y, kCcwMark), "extremal ccw rotation center");
  legend_row(out, x, y, swatch_dot(x, y, kCwMark), "extremal cw rotation center");
  legend_row(out, x, y, swatch_arrow(x, y, kCcwMark, false), "center off the window (towards it)");
  legend_row(out, x, y, swatch_arrow(x, y, kCwMark, true),
             "translation t: centers at infinity");

  y += 8;
  text(out, x, y + 4, "Extremal directions v = (vx, vy, w):", 11.5, "start", "font-weight=\"bold\"");
  y += 18;
  int translation = 0;
  for (const ExtremalDirection& d : region.extremal) {
    std::string line = vec3_text(d.v) + "  ";
    if (d.kind == MotionKind::kTranslation)
      line += "t" + std::to_string(++translation) + " translation";
    else
      line += std::string(to_string(d.kind)) + " about " + point_text(*d.cor);
    text(out, x + 6, y + 4, line, 11);
    y += 15;
  }
  if (region.extremal.empty()) {
    text(out, x + 6, y + 4, "none", 11);
    y += 15;
  }
  y += 16;
  if (!region.empty()) draw_compass(out, x + 60, y + 60, region);
  out += "</g>\n";
}

/// One panel: the COR diagram of one line contact with its title and legend.
void draw_panel(std::string& out, int index, double x0, double y0, const Case& c,
                const SliderDrawing& sd, const ContactSpec& spec, const StableRegion& region) {
  Window w;
  static_cast<CorWindow&>(w) = stable_cor_window(sd.box, region);
  w.origin_x = x0;
  w.origin_y = y0 + kTitleHeight;
  const std::string clip_id = "plot-clip-" + std::to_string(index);

  out += "<g class=\"panel\">\n";
  text(out, x0, y0 + 20,
       c.name + " \u2014 contact \u201c" + spec.id + "\u201d \u2014 \u03bc = " + to_string(c.mu) +
           " \u2014 pure force: " + to_string(region.composite.pure_force),
       14, "start", "font-weight=\"bold\"");
  out += "<clipPath id=\"" + clip_id + "\"><rect x=\"" + px(w.origin_x) + "\" y=\"" +
         px(w.origin_y) + "\" width=\"" + px(kPlot) + "\" height=\"" + px(kPlot) +
         "\"/></clipPath>\n";
  out += "<g clip-path=\"url(#" + clip_id + ")\">\n";
  draw_grid(out, w);
  draw_slider(out, w, c.slider, sd);
  const std::vector<Vec2> ccw = rotation_centers_in_window(region.cone, w, true);
  const std::vector<Vec2> cw = rotation_centers_in_window(region.cone, w, false);
  if (!ccw.empty())
    out += std::string("<polygon class=\"ccw-region\" points=\"") + polygon_points(w, ccw) +
           "\" fill=\"" + kCcwFill + "\" fill-opacity=\"0.35\" stroke=\"" + kCcwFill +
           "\" stroke-width=\"1\"/>\n";
  if (!cw.empty())
    out += std::string("<polygon class=\"cw-region\" points=\"") + polygon_points(w, cw) +
           "\" fill=\"" + kCwFill + "\" fill-opacity=\"0.35\" stroke=\"" + kCwFill +
           "\" stroke-width=\"1\"/>\n";
  LabelSpace space;
  const double cof_x = w.to_px_x(0.0), cof_y = w.to_px_y(0.0);
  space.taken.push_back({cof_x - 7, cof_y - 7, cof_x + 7, cof_y + 7});
  if (region.cone.dimension() < 3)  // room for the message drawn over the plot's top
    space.taken.push_back({w.origin_x + kPlot / 2 - 140, w.origin_y + 10,
                           w.origin_x + kPlot / 2 + 140, w.origin_y + 48});
  const std::vector<PendingLabel> band_labels = draw_bands(out, w, region);
  draw_contact(out, w, region.contact, space);
  draw_cof(out, cof_x, cof_y);
  draw_extremal(out, w, region, space);
  draw_band_labels(out, w, band_labels, space);
  out += "</g>\n";
  out += "<rect x=\"" + px(w.origin_x) + "\" y=\"" + px(w.origin_y) + "\" width=\"" + px(kPlot) +
         "\" height=\"" + px(kPlot) + "\" fill=\"none\" stroke=\"#555555\"/>\n";

  const double cx = w.origin_x + kPlot / 2;
  if (region.empty()) {
    out += "<rect x=\"" + px(cx - 130) + "\" y=\"" + px(w.origin_y + 14) +
           "\" width=\"260\" height=\"30\" fill=\"#ffffff\" fill-opacity=\"0.9\" stroke=\"#b00020\"/>\n";
    text(out, cx, w.origin_y + 35, "Stable finds no direction", 15, "middle",
         "class=\"no-direction\" fill=\"#b00020\" font-weight=\"bold\"");
  } else if (region.cone.dimension() < 3) {
    text(out, cx, w.origin_y + 35,
         "Stable region of dimension " + std::to_string(region.cone.dimension()) +
             ": no area to shade",
         13, "middle", "fill=\"#555555\"");
  }
  draw_legend(out, w.origin_x + kPlot + kLegendGap, w.origin_y, c.slider, sd.support_differs, region);
  out += "</g>\n";
}

/// Lines of the note on point contacts (which have no Stable region), a few per line.
std::vector<std::string> point_contact_note(const Case& c, const std::vector<ContactStable>& results) {
  std::vector<std::string> items;
  for (std::size_t i = 0; i < c.contacts.size(); ++i)
    if (c.contacts[i].type == ContactSpec::Type::kPoint)
      items.push_back("\u201c" + c.contacts[i].id + "\u201d at " +
                      point_text(c.contacts[i].point.at) +
                      " (pure force: " + to_string(results[i].pure_force) + ")");
  std::vector<std::string> lines;
  if (items.empty()) return lines;
  std::string line = "Point contacts (slider frame; Stable is defined for line contacts, no region drawn): ";
  std::size_t on_line = 0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (on_line == 4) {
      lines.push_back(line);
      line = "    ";
      on_line = 0;
    }
    line += items[i] + (i + 1 < items.size() ? ", " : "");
    ++on_line;
  }
  lines.push_back(line);
  return lines;
}

}  // namespace

std::string stable_svg(const Case& c, const std::vector<ContactStable>& results) {
  if (results.size() != c.contacts.size())
    throw std::invalid_argument("stable_svg: one result per contact is required");
  std::vector<std::size_t> lines;
  for (std::size_t i = 0; i < c.contacts.size(); ++i) {
    if (c.contacts[i].type != ContactSpec::Type::kLine) continue;
    if (!results[i].region)
      throw std::invalid_argument("stable_svg: line contact \"" + c.contacts[i].id +
                                  "\" has no Stable region");
    lines.push_back(i);
  }
  const std::vector<std::string> note = point_contact_note(c, results);

  const int panels = static_cast<int>(lines.size());
  const SliderDrawing sd = panels ? slider_drawing(c.slider) : SliderDrawing{};
  const int columns = std::max(1, std::min(kColumns, panels));
  const int rows = (panels + columns - 1) / columns;
  const double top = kHeaderHeight + kNoteLineHeight * static_cast<double>(note.size() + (panels ? 0 : 1));
  const double width = kPanelPad + columns * kPanelWidth;
  const double height = top + rows * kPanelHeight + kPanelPad / 2;

  std::string out;
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + px(width) + "\" height=\"" +
         px(height) + "\" viewBox=\"0 0 " + px(width) + " " + px(height) +
         "\" font-family=\"sans-serif\">\n";
  out += "<title>" + markup_escape("Stable rotation centers: " + c.name) + "</title>\n";
  out += "<rect x=\"0\" y=\"0\" width=\"" + px(width) + "\" height=\"" + px(height) +
         "\" fill=\"#ffffff\"/>\n";
  text(out, kPanelPad, 28,
       "Stable (Lynch & Mason 1996, Fig. 11C): rotation centers for case \u201c" + c.name + "\u201d",
       17, "start", "font-weight=\"bold\"");
  double y = kHeaderHeight;
  for (const std::string& line : note) {
    text(out, kPanelPad, y + 4, line, 12, "start", "class=\"point-contacts\" fill=\"#444444\"");
    y += kNoteLineHeight;
  }
  if (panels == 0) text(out, kPanelPad, y + 4, "No line contacts: nothing to draw.", 12);

  for (int k = 0; k < panels; ++k) {
    const std::size_t i = lines[static_cast<std::size_t>(k)];
    const double x0 = kPanelPad + (k % columns) * kPanelWidth;
    const double y0 = top + (k / columns) * kPanelHeight;
    draw_panel(out, k, x0, y0, c, sd, c.contacts[i], *results[i].region);
  }
  out += "</svg>\n";
  return out;
}

}  // namespace pushcert
