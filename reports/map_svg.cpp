#include "reports/map_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "reports/cor_plane_svg.h"
#include "reports/markup.h"

namespace pushcert {

namespace {

constexpr double kPad = 20;
constexpr double kTitle = 40;
constexpr double kLegend = 170;
constexpr int kLevels = 6;  // shades of slack per class

std::string px(double v) { return svg_px(v); }

std::string num(double v) { return display_number(v); }

// Colour of a class at a shade level (0 = slack near 0, kLevels - 1 = far from it).
std::string colour(int cls, int level, bool ccw) {
  // base colours: Stable ccw blue / cw orange (as in stable_svg), missed green,
  // refuted red, refuted Stable black.
  static const int base[5][3] = {{59, 125, 216}, {232, 89, 12}, {42, 140, 74}, {200, 40, 40}, {0, 0, 0}};
  const int* b = cls == 0 ? base[ccw ? 0 : 1] : base[cls + 1];
  const double t = 0.35 + 0.65 * (level + 1) / kLevels;  // darker for larger |slack|
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", static_cast<int>(255 - t * (255 - b[0])),
                static_cast<int>(255 - t * (255 - b[1])), static_cast<int>(255 - t * (255 - b[2])));
  return buf;
}

void panel(std::ostringstream& o, const CorFrame& f, const ConservatismMap& map, const std::vector<MapCell>& cells,
           bool ccw, const Slider& slider, const StableRegion& region, double smax) {
  const int n = map.grid;
  const double cell = kCorPlot / n;
  o << "<rect x=\"" << px(f.x0) << "\" y=\"" << px(f.y0) << "\" width=\"" << px(kCorPlot) << "\" height=\""
    << px(kCorPlot) << "\" fill=\"#ffffff\" stroke=\"#999999\"/>\n";
  for (int i = 0; i < n; ++i) {
    int j = 0;
    while (j < n) {
      auto key = [&](int jj) {
        const MapCell& c = cells[static_cast<std::size_t>(i) * n + jj];
        const int cls = c.refuted ? (c.in_stable ? 3 : 2) : (c.in_stable ? 0 : 1);
        const double mag = std::min(1.0, std::abs(c.slack) / smax);
        const int level = std::min(kLevels - 1, static_cast<int>(mag * kLevels));
        return cls * kLevels + level;
      };
      const int k = key(j);
      int e = j + 1;
      while (e < n && key(e) == k) ++e;
      const double y = f.y0 + (n - 1 - i) * cell;
      o << "<rect x=\"" << px(f.x0 + j * cell) << "\" y=\"" << px(y) << "\" width=\"" << px((e - j) * cell + 0.3)
        << "\" height=\"" << px(cell + 0.3) << "\" fill=\"" << colour(k / kLevels, k % kLevels, ccw) << "\"/>\n";
      j = e;
    }
  }
  cor_overlay(o, f, slider, region, ccw ? "counterclockwise rotation centers" : "clockwise rotation centers");
}

}  // namespace

std::string map_svg(const Case& c, const std::string& contact_id, const StableRegion& region,
                    const ConservatismMap& map) {
  double smax = 1e-12;
  for (const auto* cells : {&map.ccw, &map.cw})
    for (const MapCell& cell : *cells) smax = std::max(smax, std::abs(cell.slack));
  const double width = 2 * kCorPlot + 3 * kPad;
  const double height = kTitle + kCorPlot + kLegend + 2 * kPad;
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << px(width) << "\" height=\"" << px(height)
    << "\" viewBox=\"0 0 " << px(width) << " " << px(height) << "\" font-family=\"sans-serif\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"#fafafa\"/>\n";
  o << "<text x=\"" << px(kPad) << "\" y=\"24\" font-size=\"18\">"
    << markup_escape("Conservatism map: " + c.name + ", contact " + contact_id) << "</text>\n";
  const double xmin = to_double(map.xmin), ymin = to_double(map.ymin), side = to_double(map.side);
  panel(o, CorFrame{kPad, kTitle + kPad, xmin, ymin, side}, map, map.ccw, true, c.slider, region, smax);
  panel(o, CorFrame{2 * kPad + kCorPlot, kTitle + kPad, xmin, ymin, side}, map, map.cw, false, c.slider, region, smax);
  // Legend and numbers.
  double y = kTitle + kPad + kCorPlot + 26;
  const char* labels[4] = {"in Stable's region, not refuted (blue: ccw, orange: cw)",
                           "not refuted by the search, missed by Stable",
                           "refuted (exact witness)", "in Stable's region AND refuted (a finding)"};
  for (int k = 0; k < 4; ++k) {
    o << "<rect x=\"" << px(kPad) << "\" y=\"" << px(y - 11) << "\" width=\"14\" height=\"14\" fill=\""
      << colour(k == 0 ? 0 : k, kLevels - 1, true) << "\"/>\n";
    o << "<text x=\"" << px(kPad + 20) << "\" y=\"" << px(y) << "\" font-size=\"12\">" << labels[k] << "</text>\n";
    y += 20;
  }
  o << "<text x=\"" << px(kPad) << "\" y=\"" << px(y) << "\" font-size=\"12\">"
    << markup_escape("darker = larger |slack| (up to " + num(smax) + ")") << "</text>\n";
  o << "<text x=\"" << px(kPad) << "\" y=\"" << px(y + 18) << "\" font-size=\"12\">"
    << markup_escape("window [" + num(xmin) + ", " + num(xmin + side) + "] x [" + num(ymin) + ", " +
                     num(ymin + side) + "], " + std::to_string(map.grid) + " x " + std::to_string(map.grid) +
                     " centers per sense, " + std::to_string(map.samples) + " support samples")
    << "</text>\n";
  double y2 = kTitle + kPad + kCorPlot + 26;
  const double x2 = 2 * kPad + kCorPlot;
  const std::vector<std::string> lines = {
      "directions classified: " + std::to_string(map.directions) + " (incl. " +
          std::to_string(map.translations.size()) + " translations)",
      "in Stable: " + std::to_string(map.stable) + ", refuted: " + std::to_string(map.refuted) +
          ", not refuted: " + std::to_string(map.guaranteed),
      "share of the not-refuted set that Stable finds: " + num(map.share_found_by_stable()),
      "Stable directions refuted: " + std::to_string(map.stable_refuted.size()),
      "not refuted, missed by Stable, outside Theorem 4's strip: " +
          std::to_string(map.guaranteed_missed_outside_strip)};
  cor_text_lines(o, x2, y2, lines);
  o << "</svg>\n";
  return o.str();
}

}  // namespace pushcert
