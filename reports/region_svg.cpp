#include "reports/region_svg.h"

#include <sstream>

#include "geometry/cor_window.h"
#include "geometry/velocity.h"
#include "reports/cor_plane_svg.h"
#include "reports/markup.h"

namespace pushcert {

namespace {

constexpr double kPad = 20;
constexpr double kTitle = 40;
constexpr double kLegend = 170;

std::string px(double v) { return svg_px(v); }

// Stable ccw blue / cw orange (as in stable_svg and the map), certified beyond Stable
// green, certified for V_F inside the strip yellow, refuted pale red, undecided grey.
const char* colour(RegionClass c, bool ccw) {
  switch (c) {
    case RegionClass::kStable: return ccw ? "#3b7dd8" : "#e8590c";
    case RegionClass::kCertified: return "#2a8c4a";
    case RegionClass::kStrip: return "#e0c020";
    case RegionClass::kRefuted: return "#f1c4c4";
    case RegionClass::kUndecided: return "#8a8a8a";
  }
  return "#ffffff";
}

void panel(std::ostringstream& o, const CorFrame& f, const CertifiedRegion& r, bool ccw, const Slider& slider,
           const StableRegion& region) {
  const int n = r.map.grid;
  const std::vector<RegionClass>& cls = ccw ? r.ccw : r.cw;
  const double cell = n > 0 ? kCorPlot / n : 0;
  const int sense = ccw ? 1 : -1;
  o << "<rect x=\"" << px(f.x0) << "\" y=\"" << px(f.y0) << "\" width=\"" << px(kCorPlot) << "\" height=\""
    << px(kCorPlot) << "\" fill=\"#ffffff\" stroke=\"#999999\"/>\n";
  // The kept region's section (the cone of its extreme directions), under the classes.
  const std::vector<Vec2> kept = rotation_centers_in_window(certified_cone(r), CorWindow{r.map.xmin, r.map.ymin, r.map.side}, ccw);
  if (kept.size() >= 3)
    o << cor_polygon(f, kept, "fill=\"#cfe9d6\" stroke=\"#2a8c4a\" stroke-width=\"1.5\" fill-opacity=\"0.7\"");
  for (const RegionProbe& p : r.probes) {
    if (p.sense != sense) continue;
    o << "<circle cx=\"" << px(f.X(to_double(p.center.x))) << "\" cy=\"" << px(f.Y(to_double(p.center.y)))
      << "\" r=\"2\" fill=\"" << colour(p.cls, ccw) << "\"/>\n";
  }
  for (int i = 0; i < n; ++i) {
    int j = 0;
    while (j < n) {
      const RegionClass k = cls[static_cast<std::size_t>(i) * n + j];
      int e = j + 1;
      while (e < n && cls[static_cast<std::size_t>(i) * n + e] == k) ++e;
      const double y = f.y0 + (n - 1 - i) * cell;
      o << "<rect x=\"" << px(f.x0 + j * cell) << "\" y=\"" << px(y) << "\" width=\"" << px((e - j) * cell + 0.3)
        << "\" height=\"" << px(cell + 0.3) << "\" fill=\"" << colour(k, ccw) << "\"/>\n";
      j = e;
    }
  }
  // Theorem 4's strip: the two lines perpendicular to the contact that hold the slider.
  const Vec2 t = region.contact.b - region.contact.a;
  const double tx = to_double(t.x), ty = to_double(t.y), tt = tx * tx + ty * ty;
  for (const Rational& level : {slider.slider_min(t), slider.slider_max(t)}) {
    // The line {x : t . x = level}: through p = level t/|t|^2, along perp(t), clipped
    // to the window by a long segment (the panel's clip path).
    const double l = to_double(level) / tt, L = 4 * f.side;
    const double ax = l * tx - L * ty, ay = l * ty + L * tx, bx = l * tx + L * ty, by = l * ty - L * tx;
    o << "<line x1=\"" << px(f.X(ax)) << "\" y1=\"" << px(f.Y(ay)) << "\" x2=\"" << px(f.X(bx)) << "\" y2=\""
      << px(f.Y(by)) << "\" stroke=\"#555555\" stroke-dasharray=\"6 4\" clip-path=\"url(#" << (ccw ? "ccw" : "cw")
      << "-clip)\"/>\n";
  }
  const std::vector<Vec2>& poly = ccw ? r.ccw_polygon : r.cw_polygon;
  if (poly.size() >= 3) o << cor_polygon(f, poly, "fill=\"none\" stroke=\"#0b4d22\" stroke-width=\"2\"");
  for (const RegionDirection& d : r.extreme) {
    if (sign(d.v.z) != sense) continue;
    const Vec2 c = rotation_center(d.v);
    const double x = to_double(c.x), y = to_double(c.y);
    if (x < f.xmin || x > f.xmin + f.side || y < f.ymin || y > f.ymin + f.side) continue;
    o << "<circle cx=\"" << px(f.X(x)) << "\" cy=\"" << px(f.Y(y)) << "\" r=\"4\" fill=\""
      << (d.envelope ? "#ffffff" : "#000000") << "\" stroke=\"#000000\" stroke-width=\"1.5\"/>\n";
  }
  cor_overlay(o, f, slider, region, ccw ? "counterclockwise rotation centers" : "clockwise rotation centers");
}

std::string share(double v) { return display_number(v); }

}  // namespace

std::string region_svg(const Case& c, const std::string& contact_id, const StableRegion& region,
                       const CertifiedRegion& r) {
  const double width = 2 * kCorPlot + 3 * kPad;
  const double height = kTitle + kCorPlot + kLegend + 2 * kPad;
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << px(width) << "\" height=\"" << px(height)
    << "\" viewBox=\"0 0 " << px(width) << " " << px(height) << "\" font-family=\"sans-serif\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"#fafafa\"/>\n";
  const double xmin = to_double(r.map.xmin), ymin = to_double(r.map.ymin), side = to_double(r.map.side);
  const CorFrame left{kPad, kTitle + kPad, xmin, ymin, side}, right{2 * kPad + kCorPlot, kTitle + kPad, xmin, ymin, side};
  o << "<defs>";
  for (const auto& [name, f] : {std::pair{"ccw", left}, std::pair{"cw", right}})
    o << "<clipPath id=\"" << name << "-clip\"><rect x=\"" << px(f.x0) << "\" y=\"" << px(f.y0) << "\" width=\""
      << px(kCorPlot) << "\" height=\"" << px(kCorPlot) << "\"/></clipPath>";
  o << "</defs>\n";
  o << "<text x=\"" << px(kPad) << "\" y=\"24\" font-size=\"18\">"
    << markup_escape("Certified region: " + c.name + ", contact " + contact_id) << "</text>\n";
  panel(o, left, r, true, c.slider, region);
  panel(o, right, r, false, c.slider, region);
  double y = kTitle + kPad + kCorPlot + 26;
  const std::pair<RegionClass, const char*> legend[] = {
      {RegionClass::kStable, "in Stable's region (blue: ccw, orange: cw)"},
      {RegionClass::kCertified, "certified beyond Stable (envelope certificate, outside Theorem 4's strip)"},
      {RegionClass::kStrip, "f(v) in F for every distribution, but inside Theorem 4's strip: not certified"},
      {RegionClass::kRefuted, "refuted (exact witness)"},
      {RegionClass::kUndecided, r.method == RegionMethod::kBoundary ? "tested, not certified"
                                                                     : "undecided: neither refuted nor certified"}};
  for (const auto& [k, label] : legend) {
    o << "<rect x=\"" << px(kPad) << "\" y=\"" << px(y - 11) << "\" width=\"14\" height=\"14\" fill=\""
      << colour(k, true) << "\"/>\n";
    o << "<text x=\"" << px(kPad + 20) << "\" y=\"" << px(y) << "\" font-size=\"12\">" << markup_escape(label)
      << "</text>\n";
    y += 20;
  }
  const std::string notes[] = {
      std::string(r.method == RegionMethod::kBoundary ? "small dots: the centers tested; " : "") +
          "pale green: the region (the cone of its extreme directions);",
      "dark green outline: hull of the certified centers; large dots: extreme directions",
      "(black Stable's, white certified); dashed: Theorem 4's strip"};
  for (const std::string& line : notes) {
    o << "<text x=\"" << px(kPad) << "\" y=\"" << px(y) << "\" font-size=\"12\">" << markup_escape(line)
      << "</text>\n";
    y += 16;
  }
  double y2 = kTitle + kPad + kCorPlot + 26;
  const double x2 = 2 * kPad + kCorPlot;
  const std::string kept_share = display_number(r.area_found > 0 ? r.area_kept / r.area_found : 1.0);
  const std::vector<std::string> lines =
      r.method == RegionMethod::kReferenceMap
          ? std::vector<std::string>{
                "the map: " + std::to_string(r.directions) + " directions (" + std::to_string(r.map.grid) + " x " +
                    std::to_string(r.map.grid) + " centers per sense, " + std::to_string(r.translations.size()) +
                    " translations, " + std::to_string(r.map.samples) + " support samples)",
                "in Stable " + std::to_string(r.stable) + ", certified " + std::to_string(r.certified) +
                    " (Stable's included)",
                "strip " + std::to_string(r.strip) + ", refuted " + std::to_string(r.refuted) + ", undecided " +
                    std::to_string(r.undecided),
                "certified / not refuted: " + share(r.share_certified()) + " (Stable alone: " +
                    share(r.map.share_found_by_stable()) + ")",
                "extreme directions: " + std::to_string(r.extreme.size()) + " of " + std::to_string(r.extreme_found) +
                    " (keeping " + kept_share + " of the area)"}
          : std::vector<std::string>{
                "the boundary method: " + std::to_string(r.directions) + " rotation centers tested",
                "in Stable " + std::to_string(r.stable) + ", certified beyond Stable " +
                    std::to_string(r.certified - r.stable),
                "strip " + std::to_string(r.strip) + ", not certified " + std::to_string(r.undecided),
                "extreme directions: " + std::to_string(r.extreme.size()) + " of " + std::to_string(r.extreme_found) +
                    " (keeping " + kept_share + " of the area)"};
  cor_text_lines(o, x2, y2, lines);
  o << "</svg>\n";
  return o.str();
}

}  // namespace pushcert
