#pragma once
// Rotation-center diagrams of Stable's results, in the style of Fig. 11C.

#include <string>
#include <vector>

#include "analysis/case.h"
#include "analysis/stable_analysis.h"

namespace pushcert {

/// A self-contained SVG document with one panel per line contact of `c`: the slider
/// (and its support region when it differs), the contact, the COF, Stable's bands
/// (friction-cone-edge bands, bisectors and tip lines), the Stable region shaded with
/// counterclockwise and clockwise rotation centers told apart, the translation
/// directions marked at the panel border, and a legend. Coordinates are drawn in the
/// slider frame. Doubles are used for drawing only. Deterministic output. O(n) once
/// per figure (the slider's box and radius by filtered scans, the doubles of its n
/// vertices and support points) plus O(n) text per panel for the outline.
std::string stable_svg(const Case& c, const std::vector<ContactStable>& results);

}  // namespace pushcert
