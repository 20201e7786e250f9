#pragma once
// Drawing in the rotation-center plane (slider frame), shared by the figures of
// `pushcert map` and `pushcert enlarge`: a square window mapped to a square panel, and
// the slider, its support region, the contact and the COF drawn over a panel. Doubles
// for drawing only.

#include <sstream>
#include <string>
#include <vector>

#include "geometry/exact.h"
#include "geometry/slider.h"
#include "geometry/stable.h"

namespace pushcert {

/// A panel of kCorPlot pixels per side showing the window [xmin, xmin + side] x
/// [ymin, ymin + side]; (x0, y0) its top-left pixel.
constexpr double kCorPlot = 480;
struct CorFrame {
  double x0, y0;
  double xmin, ymin, side;
  double X(double x) const { return x0 + (x - xmin) / side * kCorPlot; }
  double Y(double y) const { return y0 + (ymin + side - y) / side * kCorPlot; }
};

/// An SVG polygon element through the points, with the given attributes.
std::string cor_polygon(const CorFrame& f, const std::vector<Vec2>& pts, const std::string& style);

/// The slider's outline, its support region (dashed polygon or leg dots) when it is not
/// the slider, the contact in red, the COF as a black dot and the panel's title.
void cor_overlay(std::ostringstream& o, const CorFrame& f, const Slider& slider, const StableRegion& region,
                 const std::string& title);

/// Lines of 12-pixel text, one under the other from (x, y), 20 pixels apart (escaped).
void cor_text_lines(std::ostringstream& o, double x, double y, const std::vector<std::string>& lines);

}  // namespace pushcert
