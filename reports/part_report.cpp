#include "reports/part_report.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "reports/certificate_json.h"
#include "reports/markup.h"
#include "reports/part_overview_svg.h"
#include "reports/stable_json.h"

namespace pushcert {

namespace {

struct U3 {
  double x, y, z;
};

U3 unit(const Vec3& v) {
  const double x = to_double(v.x), y = to_double(v.y), z = to_double(v.z);
  const double n = std::sqrt(x * x + y * y + z * z);
  return {x / n, y / n, z / n};
}

std::string show(const Vec3& v) { return "(" + to_string(v.x) + ", " + to_string(v.y) + ", " + to_string(v.z) + ")"; }
std::string show(const Vec2& p) { return "(" + to_string(p.x) + ", " + to_string(p.y) + ")"; }
// Exact numbers as a reader can take them in: " = " and the exact text when it is short,
// else " ≈ " and decimals with the exact text on hover (an imported drawing's float
// noise makes the COF's coordinates fractions of hundreds of digits; the case file
// holds them).
bool short_text(const Rational& q) { return to_string(q).size() <= 24; }
std::string hovered(const Rational& q) {
  return "<span title=\"" + to_string(q) + "\">" + display_number(to_double(q)) + "</span>";
}
std::string is_value(const Rational& q) { return short_text(q) ? " = " + to_string(q) : " &asymp; " + hovered(q); }
std::string is_value(const Vec2& p) {
  if (short_text(p.x) && short_text(p.y)) return " = " + show(p);
  return " &asymp; (" + hovered(p.x) + ", " + hovered(p.y) + ")";
}

std::string approx(const Vec2& p) {
  return "(" + display_number(to_double(p.x)) + ", " + display_number(to_double(p.y)) + ")";
}

const char* kColors[] = {"#3b6fb6", "#c0504d", "#4f9a59", "#8064a2", "#d08a2e", "#3aa6a6", "#8c6d46", "#b0467e"};
const char* color_of(std::size_t contact) { return kColors[contact % 8]; }

// The equirectangular map of the velocity sphere, in map units: 720 x 360, longitude
// = direction of (vx, vy) from -pi (left) to pi, latitude asin(w/|v|) from pi/2 (top)
// to -pi/2. Cones are shaded by testing the centers of 4 x 4 cells against their
// half-spaces (a drawing adapter in doubles), one stroked run per row of cells.
constexpr int kMapWidth = 720, kMapHeight = 360, kCell = 4;
constexpr double kPi = 3.14159265358979323846;

double map_x(double lon) { return (lon + kPi) / (2 * kPi) * kMapWidth; }
double map_y(double lat) { return (kPi / 2 - lat) / kPi * kMapHeight; }
struct MapPoint {
  double x, y;
};
MapPoint map_point(const Vec3& v) {
  const U3 u = unit(v);
  return {map_x(std::atan2(u.y, u.x)), map_y(std::asin(std::max(-1.0, std::min(1.0, u.z))))};
}

// The unit vectors at the centres of the map's cells, computed once: every cone of
// every report is shaded by testing the same cells, and the trigonometry would
// otherwise dominate a report's cost.
struct MapGrid {
  static constexpr int kCols = kMapWidth / kCell, kRows = kMapHeight / kCell;
  std::vector<U3> cells;  // row-major
  MapGrid() {
    cells.reserve(static_cast<std::size_t>(kCols) * kRows);
    for (int r = 0; r < kRows; ++r) {
      const double lat = kPi / 2 - (r + 0.5) * kPi / kRows;
      for (int col = 0; col < kCols; ++col) {
        const double lon = -kPi + (col + 0.5) * 2 * kPi / kCols;
        cells.push_back({std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)});
      }
    }
  }
  const U3& at(int r, int col) const { return cells[static_cast<std::size_t>(r) * kCols + static_cast<std::size_t>(col)]; }
};

const MapGrid& map_grid() {
  static const MapGrid grid;
  return grid;
}

// The shading of one cone on the map: a path of horizontal runs, each drawn as a line
// of width kCell through the middle of its row of cells, in relative moves.
std::string cone_runs(const PolyhedralCone& cone) {
  if (cone.dimension() != 3) return "";
  std::vector<U3> normals;
  std::vector<double> horizontal;  // |n_xy| of each unit normal
  for (const Vec3& n : cone.halfspaces()) {
    normals.push_back(unit(n));
    horizontal.push_back(std::hypot(normals.back().x, normals.back().y));
  }
  const MapGrid& grid = map_grid();
  std::string d;
  int px = 0, py = 0;  // the pen after the last run
  for (int r = 0; r < MapGrid::kRows; ++r) {
    // A row whose cells all fail one half-space by a clear margin is skipped: over a
    // row (latitude fixed), n . v is at most cos(lat) |n_xy| + n_z sin(lat), and the
    // cells' computed values are within far less than 1e-9 of the exact ones.
    const U3& first = grid.at(r, 0);
    const double cos_lat = std::sqrt(first.x * first.x + first.y * first.y), sin_lat = first.z;
    bool row_outside = false;
    for (std::size_t k = 0; k < normals.size() && !row_outside; ++k)
      row_outside = cos_lat * horizontal[k] + normals[k].z * sin_lat < -1e-9;
    if (row_outside) continue;
    int run = -1;
    for (int col = 0; col <= MapGrid::kCols; ++col) {
      bool inside = false;
      if (col < MapGrid::kCols) {
        const U3& v = grid.at(r, col);
        inside = true;
        for (const U3& n : normals) inside = inside && n.x * v.x + n.y * v.y + n.z * v.z >= 0;
      }
      if (inside && run < 0) run = col;
      if (!inside && run >= 0) {
        const int x = run * kCell, y = r * kCell + kCell / 2, w = (col - run) * kCell;
        d += d.empty() ? "M" + std::to_string(x) + " " + std::to_string(y)
                       : "m" + std::to_string(x - px) + " " + std::to_string(y - py);
        d += "h" + std::to_string(w);
        px = x + w;
        py = y;
        run = -1;
      }
    }
  }
  return d;
}

// One contact's cone on the map (shading and dotted extreme rays), in its colour.
std::string cone_group(const PolyhedralCone& cone, std::size_t contact, const std::string& id_attr) {
  const char* color = color_of(contact);
  std::string s = "<g class=\"cone\"" + id_attr + ">";
  const std::string runs = cone_runs(cone);
  if (!runs.empty()) {
    s += std::string("<path d=\"") + runs + "\" stroke=\"" + color + "\" stroke-opacity=\".45\" stroke-width=\"" +
         std::to_string(kCell) + "\" fill=\"none\"/>";
  } else if (cone.rays().size() >= 2) {
    // Too thin for a cell: its outline, the great-circle arcs between consecutive rays
    // (split where an arc crosses the map's left and right edge).
    std::string d;
    const std::vector<Vec3>& rays = cone.rays();
    const std::size_t arcs = rays.size() == 2 ? 1 : rays.size();
    for (std::size_t k = 0; k < arcs; ++k) {
      const U3 a = unit(rays[k]), b = unit(rays[(k + 1) % rays.size()]);
      // One segment per 10 degrees of arc: the map's curvature shows, short arcs stay short.
      const double angle = std::acos(std::max(-1.0, std::min(1.0, a.x * b.x + a.y * b.y + a.z * b.z)));
      const int steps = std::max(1, static_cast<int>(std::ceil(angle / (kPi / 18))));
      double last_x = -1e9;
      std::string last;
      for (int t = 0; t <= steps; ++t) {
        const double f = static_cast<double>(t) / steps;
        const double x = (1 - f) * a.x + f * b.x, y = (1 - f) * a.y + f * b.y, z = (1 - f) * a.z + f * b.z;
        const double n = std::sqrt(x * x + y * y + z * z);
        const MapPoint p{map_x(std::atan2(y, x)), map_y(std::asin(std::max(-1.0, std::min(1.0, z / n))))};
        const std::string at = svg_whole(p.x) + " " + svg_whole(p.y);
        const bool jump = t == 0 || std::abs(p.x - last_x) > kMapWidth / 2;
        if (jump || at != last) d += (jump ? "M" : "L") + at;
        last_x = p.x;
        last = at;
      }
    }
    s += "<path d=\"" + d + "\" stroke=\"" + color + "\" stroke-width=\"3\" fill=\"none\"/>";
  }
  std::string dots;  // each ray a round dot: a zero-length segment with round caps
  for (const Vec3& ray : cone.rays()) {
    const MapPoint p = map_point(ray);
    dots += "M" + svg_whole(p.x) + " " + svg_whole(p.y) + "h0";
  }
  if (!dots.empty())
    s += "<path class=\"rays\" d=\"" + dots + "\" stroke=\"" + color + "\" stroke-width=\"10\" stroke-linecap=\"round\"/>";
  return s + "</g>\n";
}

// The map's frame: background, the equator (translations) and the meridians of the
// axis directions; `labels` adds their names.
std::string map_frame(bool labels) {
  std::string s = "<rect width=\"720\" height=\"360\" fill=\"#fafafa\" stroke=\"#444\"/>"
                  "<path d=\"M0 180h720\" stroke=\"#888\" stroke-dasharray=\"4 3\"/>"
                  "<path d=\"M180 0v360M360 0v360M540 0v360\" stroke=\"#ddd\"/>";
  if (labels) {
    const char* lon_labels[5] = {"-x", "-y", "+x", "+y", "-x"};
    s += "<g fill=\"#666\" text-anchor=\"middle\">";
    for (int q = 0; q <= 4; ++q) s += "<text x=\"" + std::to_string(180 * q) + "\" y=\"376\">" + lon_labels[q] + "</text>";
    s += "</g><g fill=\"#444\"><text x=\"726\" y=\"184\">w = 0</text><text x=\"726\" y=\"10\">ccw</text>"
         "<text x=\"726\" y=\"360\">cw</text></g>";
  }
  return s;
}

// The witness directions of a set's verdicts: v1, v2 when controllable, d1.. when STLC.
std::vector<std::pair<Vec3, std::string>> witness_directions(const SetVerdicts& v) {
  std::vector<std::pair<Vec3, std::string>> marks;
  if (v.controllable) {
    marks.push_back({v.controllability.v1.v, "v1"});
    marks.push_back({v.controllability.v2.v, "v2"});
  }
  if (v.stlc)
    for (std::size_t k = 0; k < v.stlc_witness.directions.size(); ++k)
      marks.push_back({v.stlc_witness.directions[k].v, "d" + std::to_string(k + 1)});
  return marks;
}

// Crosses at the witness directions, in map units; `size` is the half-width of a cross.
// With `mark` a drawing id of the page, each cross is a use of it.
std::string witness_marks(const SetVerdicts& v, double size, bool labels, const char* mark = nullptr) {
  const auto marks = witness_directions(v);
  std::string s;
  for (std::size_t k = 0; k < marks.size(); ++k) {
    const MapPoint p = map_point(marks[k].first);
    if (mark) {
      s += std::string("<use class=\"witness\" href=\"#") + mark + "\" x=\"" + svg_whole(p.x) + "\" y=\"" + svg_whole(p.y) + "\"/>";
      continue;
    }
    s += "<g class=\"witness\"><path d=\"M" + svg_whole(p.x - size) + " " + svg_whole(p.y - size) + "l" + svg_whole(2 * size) + " " +
         svg_whole(2 * size) + "m0 " + svg_whole(-2 * size) + "l" + svg_whole(-2 * size) + " " + svg_whole(2 * size) +
         "\" stroke=\"#000\" stroke-width=\"" + svg_whole(size / 2.5) + "\"/>";
    if (labels)
      s += "<text x=\"" + svg_whole(p.x + 6) + "\" y=\"" + svg_whole(p.y - 6 - 12 * (k % 2)) + "\">" + marks[k].second + "</text>";
    s += "</g>";
  }
  return s + "\n";
}

// The set's map: the frame and each contact's cone (`cone_href` gives the id of a
// contact's cone group drawn once elsewhere in the page; empty: draw it here), the
// witnesses, and a key of the contacts' colours.
std::string sphere_plot(const Case& c, const std::vector<ContactStable>& stable, const SetVerdicts& v, bool shared) {
  std::ostringstream s;
  const int key_rows = static_cast<int>((v.contacts.size() + 5) / 6);
  const int height = 440 + 18 * key_rows;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"sphere\" viewBox=\"0 0 820 " << height << "\" width=\"820\" height=\""
    << height << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<text x=\"50\" y=\"18\" fill=\"#222\">The direction set on the velocity sphere: longitude = direction of (vx, vy), "
       "latitude = asin(w/|v|); x marks the witness directions</text>\n<g transform=\"translate(50 30)\">"
    << (shared ? "<use href=\"#map-frame\"/>" : map_frame(true)) << "\n";
  for (std::size_t i : v.contacts)
    s << (shared ? "<use href=\"#cone-" + std::to_string(i) + "\"/>" : cone_group(stable[i].region->cone, i, ""));
  s << "\n" << witness_marks(v, 5, true) << "</g>\n";
  for (std::size_t k = 0; k < v.contacts.size(); ++k) {
    const std::size_t i = v.contacts[k];
    const int x = 50 + 120 * static_cast<int>(k % 6), y = 420 + 18 * static_cast<int>(k / 6);
    s << "<rect x=\"" << x << "\" y=\"" << y << "\" width=\"12\" height=\"12\" fill=\"" << color_of(i)
      << "\" fill-opacity=\".6\"/><text x=\"" << x + 16 << "\" y=\"" << y + 10 << "\">" << markup_escape(c.contacts[i].id)
      << "</text>";
  }
  s << "\n</svg>\n";
  return s.str();
}

}  // namespace

std::string direction_sphere_svg(const Case& c, const std::vector<ContactStable>& stable, const SetVerdicts& v) {
  return sphere_plot(c, stable, v, false);
}

namespace {

// The window of a COR-plane panel: a square around the slider, its support, the COF
// and (for one contact's panel) its extremal rotation centers that are not far,
// enlarged by a quarter of its extent on every side. The slider is drawn once, in the
// window without centers, and each panel uses it through window_transform.
struct PlaneWindow {
  double xmin = 0, ymin = 0, side = 1;
  double size = 200;  // pixels
  double px(double x) const { return (x - xmin) / side * size; }
  double py(double y) const { return (ymin + side - y) / side * size; }
  std::string at(const Vec2& p) const { return svg_whole(px(to_double(p.x))) + " " + svg_whole(py(to_double(p.y))); }
};

// The slider's box and squared radius about the COF (the origin), the same for every
// window of one part: computed once.
struct SliderExtent {
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0, radius2 = 0;
  void take(const Vec2& p) {
    const double x = to_double(p.x), y = to_double(p.y);
    xmin = std::min(xmin, x), xmax = std::max(xmax, x), ymin = std::min(ymin, y), ymax = std::max(ymax, y);
  }
};

SliderExtent slider_extent(const Slider& slider) {
  SliderExtent e;
  for (const Vec2& p : slider.vertices()) {
    e.take(p);
    e.radius2 = std::max(e.radius2, to_double(squared_length(p)));
  }
  for (const Vec2& p : slider.support().vertices) e.take(p);
  return e;
}

PlaneWindow plane_window(SliderExtent e, const StableRegion* region = nullptr) {
  // The extremal centers within six slider radii (farther ones would shrink the
  // slider to a dot; they are listed in words).
  if (region)
    for (const ExtremalDirection& d : region->extremal)
      if (d.cor && to_double(squared_length(*d.cor)) <= 36 * e.radius2) e.take(*d.cor);
  const double extent = std::max(e.xmax - e.xmin, e.ymax - e.ymin);
  PlaneWindow w;
  w.side = 1.5 * extent;
  w.xmin = (e.xmin + e.xmax) / 2 - w.side / 2;
  w.ymin = (e.ymin + e.ymax) / 2 - w.side / 2;
  return w;
}

// The transform that maps the drawing of window `from` onto window `to` (same size).
std::string window_transform(const PlaneWindow& from, const PlaneWindow& to) {
  const double s = from.side / to.side;
  const double tx = (from.xmin - to.xmin) / to.side * to.size;
  const double ty = ((to.ymin + to.side) - (from.ymin + from.side)) / to.side * to.size;
  char buf[96];
  std::snprintf(buf, sizeof buf, "translate(%s %s) scale(%.4g)", svg_whole(tx).c_str(), svg_whole(ty).c_str(), s);
  return buf;
}

// The ccw (or cw) rotation centers of a 3-dimensional cone inside the window, as a
// polygon in pixels: the window clipped by each half-space n . v >= 0, which for
// v = (w cy, -w cx, w) reads w (-n.y cx + n.x cy + n.z) >= 0 (doubles, drawing only).
std::vector<std::pair<double, double>> rotation_centers(const PolyhedralCone& cone, const PlaneWindow& w, bool ccw) {
  if (cone.dimension() != 3) return {};
  std::vector<std::pair<double, double>> poly = {
      {w.xmin, w.ymin}, {w.xmin + w.side, w.ymin}, {w.xmin + w.side, w.ymin + w.side}, {w.xmin, w.ymin + w.side}};
  for (const Vec3& n : cone.halfspaces()) {
    const U3 u = unit(n);
    const double s = ccw ? 1 : -1, a = -s * u.y, b = s * u.x, k = s * u.z;
    std::vector<std::pair<double, double>> out;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const auto p = poly[i], q = poly[(i + 1) % poly.size()];
      const double fp = a * p.first + b * p.second + k, fq = a * q.first + b * q.second + k;
      if (fp >= 0) out.push_back(p);
      if ((fp < 0) != (fq < 0)) {
        const double t = fp / (fp - fq);
        out.push_back({p.first + t * (q.first - p.first), p.second + t * (q.second - p.second)});
      }
    }
    poly = out;
    if (poly.size() < 3) return {};
  }
  double area = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const auto p = poly[i], q = poly[(i + 1) % poly.size()];
    area += p.first * q.second - p.second * q.first;
  }
  if (std::abs(area) < 1e-9 * w.side * w.side) return {};
  for (auto& p : poly) p = {w.px(p.first), w.py(p.second)};
  return poly;
}

std::string points_attr(const std::vector<std::pair<double, double>>& poly) {
  std::string s;
  for (const auto& p : poly) s += (s.empty() ? "" : " ") + svg_whole(p.first) + "," + svg_whole(p.second);
  return s;
}

std::string outline(const PlaneWindow& w, const std::vector<Vec2>& pts) {
  std::string d;
  for (const Vec2& p : pts) d += (d.empty() ? "M" : "L") + w.at(p);
  return d + "z";
}

// The page's shared drawings, referenced by <use> from the figures: the map frame,
// each line contact's cone on the map, and the slider in the COR-plane window.
std::string shared_defs(const Case& c, const std::vector<ContactStable>& stable, const std::vector<std::size_t>& lines,
                        const PlaneWindow& w) {
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"0\" height=\"0\" style=\"position:absolute\" "
                  "aria-hidden=\"true\"><defs>\n<g id=\"map-frame\" font-family=\"sans-serif\" font-size=\"12\">" +
                  map_frame(true) + "</g>\n<g id=\"map-grid\">" + map_frame(false) +
                  "</g>\n<path id=\"mark\" d=\"M-12 -12l24 24m0 -24l-24 24\" stroke=\"#000\" stroke-width=\"5\"/>\n";
  for (std::size_t i : lines) s += cone_group(stable[i].region->cone, i, " id=\"cone-" + std::to_string(i) + "\"");
  s += "<g id=\"slider\"><path d=\"" + outline(w, c.slider.vertices()) +
       "\" fill=\"#e4e4e4\" stroke=\"#333\" vector-effect=\"non-scaling-stroke\"/>";
  const SupportRegion& support = c.slider.support();
  if (support.kind == SupportRegion::Kind::kPoints) {
    for (const Vec2& p : support.vertices)
      s += "<rect x=\"" + svg_whole(w.px(to_double(p.x)) - 2) + "\" y=\"" + svg_whole(w.py(to_double(p.y)) - 2) +
           "\" width=\"4\" height=\"4\" fill=\"#2a7f2a\"/>";
  } else if (support.vertices != c.slider.vertices()) {
    s += "<path d=\"" + outline(w, support.vertices) +
         "\" fill=\"none\" stroke=\"#2a7f2a\" stroke-dasharray=\"4 3\" vector-effect=\"non-scaling-stroke\"/>";
  }
  s += "</g>\n";
  return s + "</defs></svg>\n";
}

// A direction in words: exactly, with its rotation center to four significant digits
// (the exact center follows from v and is in the certificate).
std::string describe_direction(const Case& c, const SetDirection& d) {
  std::string text = show(d.v) + " from " + markup_escape(c.contacts[d.contact].id);
  if (sign(d.v.z) == 0) return text + " (translation)";
  return text + " (" + (sign(d.v.z) > 0 ? "ccw" : "cw") + " about " + approx(rotation_center(d.v)) + ")";
}

// The contacts' figure: one panel per line contact with its Stable region in the COR
// plane (ccw and cw centers, the extremal centers inside the window, the contact) and
// its cone on the velocity sphere with the witnesses of the contact alone, when that
// set is among `sets`.
std::string contacts_figure(const Case& c, const std::vector<ContactStable>& stable,
                            const std::vector<std::size_t>& lines, const std::vector<SetVerdicts>& sets,
                            const PlaneWindow& base, const SliderExtent& extent) {
  const int columns = lines.size() > 1 ? 2 : 1, rows = static_cast<int>((lines.size() + 1) / 2);
  const int pw = 490, ph = 240, width = columns * pw, height = rows * ph;
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"contacts\" viewBox=\"0 0 " << width << " " << height
    << "\" width=\"" << width << "\" height=\"" << height << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const std::size_t i = lines[k];
    const StableRegion& region = *stable[i].region;
    const int x0 = static_cast<int>(k % 2) * pw, y0 = static_cast<int>(k / 2) * ph;
    s << "<g class=\"panel\" transform=\"translate(" << x0 << " " << y0 << ")\"><text y=\"14\"><tspan font-weight=\"bold\">"
      << markup_escape(c.contacts[i].id) << "</tspan>: pure force " << to_string(region.composite.pure_force)
      << (region.empty() ? "; Stable finds no direction" : "") << "</text>\n<g transform=\"translate(0 24)\">"
      << "<rect width=\"200\" height=\"200\" fill=\"#fff\" stroke=\"#555\"/>";
    const PlaneWindow w = plane_window(extent, &region);
    const std::string t = window_transform(base, w);
    s << "<svg width=\"200\" height=\"200\"><use href=\"#slider\""
      << (t == "translate(0 0) scale(1)" ? "" : " transform=\"" + t + "\"") << "/>";
    const auto ccw = rotation_centers(region.cone, w, true), cw = rotation_centers(region.cone, w, false);
    if (!ccw.empty())
      s << "<polygon class=\"ccw-region\" points=\"" << points_attr(ccw) << "\" fill=\"#3b7dd8\" fill-opacity=\".35\"/>";
    if (!cw.empty())
      s << "<polygon class=\"cw-region\" points=\"" << points_attr(cw) << "\" fill=\"#e8590c\" fill-opacity=\".35\"/>";
    s << "<path d=\"M" << w.at(region.contact.a) << "L" << w.at(region.contact.b)
      << "\" stroke=\"#b00020\" stroke-width=\"3\"/>";
    for (const ExtremalDirection& d : region.extremal) {
      if (!d.cor) continue;
      const double x = w.px(to_double(d.cor->x)), y = w.py(to_double(d.cor->y));
      if (x < 0 || x > w.size || y < 0 || y > w.size) {
        // Off the window: a wedge at the border, pointing towards the center.
        const double ox = w.px(0), oy = w.py(0), dx = x - ox, dy = y - oy, len = std::hypot(dx, dy);
        const double ux = dx / len, uy = dy / len;
        double t = 1e300;
        if (ux > 0) t = std::min(t, (w.size - ox) / ux);
        if (ux < 0) t = std::min(t, -ox / ux);
        if (uy > 0) t = std::min(t, (w.size - oy) / uy);
        if (uy < 0) t = std::min(t, -oy / uy);
        const double tx = ox + t * ux, ty = oy + t * uy, bx = tx - 9 * ux, by = ty - 9 * uy;
        s << "<path d=\"M" << svg_whole(tx) << " " << svg_whole(ty) << "L" << svg_whole(bx - 4 * uy) << " " << svg_whole(by + 4 * ux) << "L"
          << svg_whole(bx + 4 * uy) << " " << svg_whole(by - 4 * ux) << "z\" fill=\""
          << (d.kind == MotionKind::kCounterclockwise ? "#173f8a" : "#9c3a06") << "\"/>";
        continue;
      }
      s << "<circle cx=\"" << svg_whole(x) << "\" cy=\"" << svg_whole(y) << "\" r=\"3\" fill=\""
        << (d.kind == MotionKind::kCounterclockwise ? "#173f8a" : "#9c3a06") << "\"/>";
    }
    s << "<circle cx=\"" << svg_whole(w.px(0)) << "\" cy=\"" << svg_whole(w.py(0)) << "\" r=\"3\"/></svg></g>\n<g transform=\"translate(220 24) scale(.35)\"><use href=\"#map-grid\"/><use href=\"#cone-" << i << "\"/>";
    for (const SetVerdicts& v : sets)
      if (v.contacts.size() == 1 && v.contacts[0] == i) s << witness_marks(v, 12, false, "mark");
    s << "</g></g>\n";
  }
  s << "</svg>\n";
  return s.str();
}

// Each line contact's Stable region in words: its extremal directions, as rotation
// centers and translation directions to four significant digits (the exact rays are in
// the certificates and in `pushcert stable --json`).
std::string contacts_table(const Case& c, const std::vector<ContactStable>& stable, const std::vector<std::size_t>& lines) {
  std::ostringstream s;
  s << "<table><tr><th>contact</th><th>pure force</th><th>extremal directions of Stable's cone: rotation centers "
       "(slider frame) and unit translation directions</th></tr>\n";
  for (std::size_t i : lines) {
    const StableRegion& region = *stable[i].region;
    s << "<tr><td>" << markup_escape(c.contacts[i].id) << "</td><td>" << to_string(region.composite.pure_force) << "</td><td>";
    if (region.extremal.empty()) s << "none: Stable finds no direction";
    for (std::size_t k = 0; k < region.extremal.size(); ++k) {
      const ExtremalDirection& d = region.extremal[k];
      s << (k ? "; " : "");
      if (d.cor) {
        s << to_string(d.kind) << " about " << approx(*d.cor);
      } else {  // the unit direction of the translation
        const double x = to_double(d.v.x), y = to_double(d.v.y), n = std::hypot(x, y);
        s << "translation (" << display_number(std::round(x / n * 1000) / 1000) << ", "
          << display_number(std::round(y / n * 1000) / 1000) << ")";
      }
    }
    s << "</td></tr>\n";
  }
  s << "</table>\n";
  return s.str();
}

std::string ids(const Case& c, const std::vector<std::size_t>& set) {
  std::string out;
  for (std::size_t i : set) out += (out.empty() ? "" : ", ") + c.contacts[i].id;
  return "{" + out + "}";
}

// A set's name in headings and table rows: its ids, or for a large set the first few
// and how many (the whole list is in its certificate and its section).
std::string set_name(const Case& c, const std::vector<std::size_t>& set) {
  if (set.size() <= 12) return ids(c, set);
  std::size_t lines = 0;
  for (const ContactSpec& spec : c.contacts) lines += spec.type == ContactSpec::Type::kLine;
  if (set.size() == lines) return "all " + std::to_string(lines) + " line contacts";
  std::string out = "{";
  for (std::size_t k = 0; k < 6; ++k) out += c.contacts[set[k]].id + ", ";
  return out + "... (" + std::to_string(set.size()) + " contacts)}";
}

std::string verdict_text(const Case& c, const SetVerdicts& v) {
  std::ostringstream s;
  const ControllabilityWitness& cw = v.controllability;
  if (v.controllable) {
    s << "<p><b>Controllable</b> (Prop. 2): v1 = " << describe_direction(c, cw.v1) << " and v2 = "
      << describe_direction(c, cw.v2) << ", not both translations and not opposite.</p>\n";
  } else if (cw.kind == ControllabilityWitness::Kind::kTranslationsOnly) {
    s << "<p><b>Not controllable</b> (" << cw.reason << "): every direction is a translation (bounds with normals "
      << "(0,0,1) and (0,0,-1) on every contact); the slider cannot rotate (Prop. 1).</p>\n";
  } else {
    s << "<p><b>Not controllable</b> (" << cw.reason << "): every direction lies on the line through " << show(cw.line)
      << " (Prop. 1).</p>\n";
  }
  const StlcWitness& sw = v.stlc_witness;
  if (v.stlc) {
    s << "<p><b>Small-time locally controllable</b> (Prop. 4): ";
    for (std::size_t k = 0; k < sw.directions.size(); ++k)
      s << (k ? ", " : "") << "d" << k + 1 << " = " << describe_direction(c, sw.directions[k]);
    s << " positively span a great circle outside w = 0.</p>\n";
  } else if (sw.kind == StlcWitness::Kind::kOneSense) {
    s << "<p><b>Not small-time locally controllable</b> (Prop. 4): every direction has "
      << (sign(sw.normals[0].z) > 0 ? "w &gt;= 0: it turns counterclockwise only" : "w &lt;= 0: it turns clockwise only")
      << ".</p>\n";
  } else {
    s << "<p><b>Not small-time locally controllable</b> (Prop. 4): every direction v has n . v &gt;= 0 and m . v &gt;= 0 "
         "for n = "
      << show(sw.normals[0]) << ", m = " << show(sw.normals[1]) << ": a wedge, no great circle.</p>\n";
  }
  if (!v.theorems.theorem5_contacts.empty())
    s << "<p>Theorem 5 holds for " << markup_escape(ids(c, v.theorems.theorem5_contacts))
      << " (a pure force inside F).</p>\n";
  if (v.theorems.theorem7)
    s << "<p>Theorem 7 holds: the interior pure forces positively span the plane of pure forces.</p>\n";
  return s.str();
}

std::string describe_push(const Case& c, const ForcePush& p) {
  const Vec3 w = p.wrench();
  return "force " + show(p.force) + " at " + show(p.at) + " by " + markup_escape(c.contacts[p.contact].id) +
         " (moment " + to_string(w.z) + ")";
}

std::string point_verdict_text(const Case& c, const PointSetVerdicts& v) {
  std::ostringstream s;
  s << "<p>Point pushing (Section 3.2), for any bounded support distribution. ";
  using CK = PointSetVerdicts::ControlKind;
  if (v.controllable)
    s << "<b>Controllable</b> (Prop. 5): the pusher can apply the " << describe_push(c, v.f1) << " and the "
      << describe_push(c, v.f2) << ", not both through the COF and not opposite.";
  else if (v.control_kind == CK::kPureOnly)
    s << "<b>Not controllable</b>: every force the pusher can apply passes through the COF.";
  else
    s << "<b>Not controllable</b>: every force the pusher can apply has the wrench direction " << show(v.line) << ".";
  s << "</p>\n<p>";
  using SK = PointSetVerdicts::StlcKind;
  switch (v.stlc_kind) {
    case SK::kOppositePairs:
      s << "<b>Small-time locally controllable</b>: opposite force pairs ";
      for (std::size_t k = 0; k < v.pairs.size(); ++k)
        s << (k ? "; " : "") << describe_push(c, v.pairs[k].plus) << " against the " << describe_push(c, v.pairs[k].minus);
      s << (v.spin.empty() ? " map to two pairs of opposite velocities spanning a great circle outside w = 0"
                           : ", with forces of both moment signs, positively span the velocity sphere")
        << " (Theorem 3's argument, Prop. 4).";
      break;
    case SK::kPureOnly:
      s << "<b>Not small-time locally controllable</b>: the slider cannot rotate.";
      break;
    case SK::kOneSense:
      s << "<b>Not small-time locally controllable</b>: every force has a moment of one sign, so the slider turns "
        << (v.ccw_only ? "counterclockwise" : "clockwise") << " only.";
      break;
    case SK::kOneLine:
      s << "<b>Not small-time locally controllable</b>: every force has the wrench direction " << show(v.line)
        << " or its opposite, so the velocities lie on one line.";
      break;
    case SK::kUndetermined:
      s << "STLC <b>undetermined</b>: the forces give no two independent opposite pairs and turn both ways; the "
           "answer depends on the support distribution.";
      break;
  }
  s << "</p>\n";
  return s.str();
}

// Above this many contacts alone, their rows, panels and sections come folded.
constexpr std::size_t kUnfoldedContacts = 12;

// The contacts alone as a compact grid, folded: one cell per contact in its verdict's
// colour, linking its certificate, with the checker's word; open when a certificate
// was rejected, so that it is not missed.
std::string singles_grid(const Case& c, const std::vector<ContactStable>& stable, const std::vector<SetVerdicts>& sets,
                         const std::vector<CheckerResult>& checks) {
  std::size_t stlc = 0, controllable = 0, total = 0, rejected = 0;
  std::ostringstream cells;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const SetVerdicts& v = sets[k];
    if (v.contacts.size() != 1) continue;
    ++total;
    stlc += v.stlc;
    controllable += v.controllable;
    const ContactAlone a = contact_alone(stable, sets, v.contacts[0]);
    const char* cls = a == ContactAlone::kStlc           ? "stlc"
                      : a == ContactAlone::kControllable ? "ctl"
                      : a == ContactAlone::kNoDirection  ? "none"
                                                         : "dirs";
    const bool bad = k < checks.size() && checks[k].exit_code != 0;
    rejected += bad;
    cells << "<div class=\"cell " << cls << "\">" << markup_escape(c.contacts[v.contacts[0]].id) << "<br><small>"
          << (v.stlc ? "STLC" : v.controllable ? "controllable" : "neither");
    if (k < checks.size())
      cells << " &middot; <a href=\"" << markup_escape(checks[k].certificate_file) << "\">"
            << (bad ? "REJECTED" : "accepted") << "</a>";
    cells << "</small></div>";
  }
  std::ostringstream s;
  s << "<details" << (rejected ? " open" : "") << "><summary>Each of the " << total << " line contacts alone: " << stlc
    << " STLC, " << controllable << " controllable; "
    << (rejected ? std::to_string(rejected) + " certificate(s) REJECTED" : std::string("every certificate checked"))
    << "</summary>\n<div class=\"grid\">" << cells.str() << "</div></details>\n";
  return s.str();
}

}  // namespace

std::string part_report_html(const Case& c, const std::vector<ContactStable>& stable,
                             const std::vector<SetVerdicts>& sets, const std::vector<CheckerResult>& checks,
                             const MinimalSets& minimal, const std::vector<PointSetVerdicts>& point_sets,
                             const std::vector<CheckerResult>& point_checks, const PartReportOptions& options) {
  const bool certified_directions = options.certified_directions;
  std::ostringstream s;
  s << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>pushcert: "
    << markup_escape(c.name) << "</title><style>" << report_stylesheet() << "</style></head><body>\n";
  s << "<h1>Part " << markup_escape(c.name) << "</h1>\n";
  if (!c.comment.empty()) s << "<p>" << markup_escape(c.comment) << "</p>\n";
  s << "<p>Pusher-slider friction &mu; = " << to_string(c.mu) << "; center of friction"
    << is_value(c.slider.cof_case()) << " (case frame); "
    << (c.slider.circle() ? "a disk of radius" + is_value(c.slider.circle()->radius)
                          : "r<sup>2</sup>" + is_value(c.slider.r2()))
    << ". All geometry below is in the slider frame (origin at the COF). Case fingerprint <code>"
    << c.fingerprint << "</code>.</p>\n";
  if (certified_directions)
    s << "<p><strong>Directions: certified regions.</strong> Every set below is decided over each line contact's "
         "certified region (<code>pushcert enlarge</code>, docs/adversary.md): Stable's cone and the directions "
         "proved stable beyond it for every support distribution, each with its envelope certificate in the set's "
         "certificate file. The margins are over the regions certified for &mu; &minus; &delta; and the certified "
         "directions that hold for every COF within &epsilon;.</p>\n";
  // The overview first: the part, its contacts where they are, coloured by what each
  // does alone, and the set that the index lists (the first minimal STLC set) marked.
  const std::vector<std::size_t> marked = minimal.stlc.empty() ? std::vector<std::size_t>{} : minimal.stlc.front();
  const std::string overview =
      part_overview_svg(c, stable, sets, marked, "first minimal STLC set: " + ids(c, marked), options.best_stlc,
                        "best-ranked minimal STLC set: " + ids(c, options.best_stlc));
  if (!overview.empty())
    s << "<figure class=\"overview\">" << overview << "<figcaption>The part in the slider frame, every candidate "
      << "contact where it is, coloured by its verdict alone (hover a contact for its name and verdict)"
      << (marked.empty() ? std::string() : "; outlined in black: the first minimal STLC set, " +
                                               markup_escape(ids(c, marked)) + ", whose margins the index lists")
      << (options.best_stlc.empty()
              ? std::string()
              : "; under a gold halo: the best-ranked minimal STLC set, " + markup_escape(ids(c, options.best_stlc)) +
                    " (" + markup_escape(options.best_stlc_margins) + ")")
      << ".</figcaption></figure>\n";
  // With many contacts the contacts alone come folded, as a compact grid, so that the
  // sets of several contacts and the minimal sets are read first.
  std::size_t singles = 0;
  for (const SetVerdicts& v : sets) singles += v.contacts.size() == 1;
  const bool fold = singles > kUnfoldedContacts;
  s << "<h2>Summary</h2>\n";
  if (fold) s << singles_grid(c, stable, sets, checks);
  s << "<table><tr><th>contact set</th><th>controllable</th><th>STLC</th><th>certificate</th>"
       "<th>pushcert-check</th></tr>\n";
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const SetVerdicts& v = sets[k];
    if (fold && v.contacts.size() == 1) continue;
    s << "<tr><td>" << markup_escape(set_name(c, v.contacts)) << "</td><td class=\"" << (v.controllable ? "yes" : "no") << "\">"
      << (v.controllable ? "yes" : "no") << "</td><td class=\"" << (v.stlc ? "yes" : "no") << "\">" << (v.stlc ? "yes" : "no")
      << "</td>";
    if (k < checks.size())
      s << "<td><a href=\"" << markup_escape(checks[k].certificate_file) << "\">" << markup_escape(checks[k].certificate_file)
        << "</a></td><td>" << (checks[k].exit_code == 0 ? "accepted" : "REJECTED (exit " + std::to_string(checks[k].exit_code) + ")")
        << "</td>";
    else
      s << "<td>-</td><td>-</td>";
    s << "</tr>\n";
  }
  s << "</table>\n";
  auto list_sets = [&](const std::vector<std::vector<std::size_t>>& found) {
    if (found.empty()) return std::string("none");
    std::string out;
    for (const auto& set : found) out += (out.empty() ? "" : ", ") + markup_escape(ids(c, set));
    return out;
  };
  s << "<p>Minimal controllable sets: " << list_sets(minimal.controllable) << ".<br>Minimal STLC sets: "
    << list_sets(minimal.stlc) << "."
    << (options.best_stlc.empty()
            ? std::string()
            : "<br>Best-ranked minimal STLC set (as <code>pushcert design</code> ranks them: friction margin, then COF "
              "margin, then size): " +
                  markup_escape(ids(c, options.best_stlc)) + ", " + markup_escape(options.best_stlc_margins) + ".")
    << "</p>\n";
  const nlohmann::ordered_json t6 = theorem6_json(c);
  s << "<p>Theorem 6: " << t6["qualifying_hull_edges"].size() << " of " << t6["hull_edges"].get<std::size_t>()
    << " convex-hull edges qualify (pushing the whole edge is controllable by Stable's pushes).</p>\n";
  std::vector<std::size_t> lines;
  for (std::size_t i = 0; i < c.contacts.size(); ++i)
    if (c.contacts[i].type == ContactSpec::Type::kLine && stable[i].region) lines.push_back(i);
  s << "<p>How the verdicts read: a set is controllable when it has two directions that are not both translations "
       "and not opposite (Prop. 2; then the slider can be pushed from any pose to any other in the obstacle-free "
       "plane, and it is accessible and small-time accessible), and small-time locally controllable when the positive "
       "span of its directions contains a great circle outside w = 0 (Prop. 4, Corollary 2). Each verdict below names "
       "its witness exactly; the certificates hold the same witnesses for pushcert-check.</p>\n";
  if (!lines.empty()) {
    const SliderExtent extent = slider_extent(c.slider);
    const PlaneWindow w = plane_window(extent);
    s << shared_defs(c, stable, lines, w);
    s << "<h2>Line contacts</h2>\n";
    if (lines.size() > kUnfoldedContacts)
      s << "<details><summary>The " << (certified_directions ? "certified" : "Stable") << " region of each of the "
        << lines.size() << " line contacts</summary>\n";
    s << (certified_directions
              ? "<p>Each line contact's certified region (Stable's region, Section 3.3.1, and the directions proved "
                "stable beyond it): "
              : "<p>Each line contact's Stable region (procedure Stable, Section 3.3.1, Fig. 11): ")
      << "left, the rotation centers of its stable pushing directions in the slider frame (blue ccw, orange cw; dots: "
         "the extremal centers; red: the contact; black: the COF); right, the same directions on "
         "the velocity sphere (the map of the contact sets below) with the witnesses of the contact alone. Wedges "
         "at a panel's border point towards extremal centers beyond it. The "
         "detailed construction of each region (bands, bisectors, tip lines): <code>pushcert stable CASE.json --svg "
         "OUT.svg</code>.</p>\n"
      << contacts_figure(c, stable, lines, sets, w, extent) << contacts_table(c, stable, lines);
    if (lines.size() > kUnfoldedContacts) s << "</details>\n";
  }
  bool in_fold = false;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const SetVerdicts& v = sets[k];
    const bool folded = fold && v.contacts.size() == 1;
    if (folded != in_fold)
      s << (folded ? "<details><summary>The verdicts of each contact alone, with their witnesses</summary>\n"
                   : "</details>\n");
    in_fold = folded;
    s << "<h2>Contact set " << markup_escape(set_name(c, v.contacts)) << "</h2>\n";
    if (v.contacts.size() > 12) s << "<p>Its contacts: " << markup_escape(ids(c, v.contacts)) << ".</p>\n";
    if (v.contacts.size() > 1) s << sphere_plot(c, stable, v, !lines.empty());
    else s << "<p>Its directions: the panel of " << markup_escape(c.contacts[v.contacts[0]].id) << " above.</p>\n";
    s << verdict_text(c, v);
    if (k < checks.size())
      s << "<p class=\"" << (checks[k].exit_code == 0 ? "checked" : "unchecked") << "\">pushcert-check <a href=\""
        << markup_escape(checks[k].certificate_file) << "\">" << markup_escape(checks[k].certificate_file)
        << "</a>: " << markup_escape(checks[k].message) << "</p>\n";
    else  // no certificate file beside the report: the certificate itself
      s << "<details><summary>Certificate</summary><pre>" << markup_escape(format_json(certificate_json(c, stable, v)))
        << "</pre></details>\n";
  }
  if (in_fold) s << "</details>\n";
  for (std::size_t k = 0; k < point_sets.size(); ++k) {
    const PointSetVerdicts& v = point_sets[k];
    s << "<h2>Point pushing: " << markup_escape(ids(c, v.contacts)) << "</h2>\n" << point_verdict_text(c, v);
    if (k < point_checks.size())
      s << "<p class=\"" << (point_checks[k].exit_code == 0 ? "checked" : "unchecked") << "\">pushcert-check <a href=\""
        << markup_escape(point_checks[k].certificate_file) << "\">" << markup_escape(point_checks[k].certificate_file)
        << "</a>: " << markup_escape(point_checks[k].message) << "</p>\n";
    else
      s << "<details><summary>Certificate</summary><pre>" << markup_escape(format_json(point_certificate_json(c, v)))
        << "</pre></details>\n";
  }
  s << "</body></html>\n";
  return s.str();
}


}  // namespace pushcert
