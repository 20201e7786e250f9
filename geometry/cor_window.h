#pragma once
// A square window of the rotation-center (COR) plane and the parts of a velocity cone's
// rotation centers inside it: Stable's regions are unbounded (cones and half-planes of
// centers), so every drawing of them (the SVG figures, the DXF export) clips them to
// the same exact window.

#include <vector>

#include "geometry/exact.h"
#include "geometry/polyhedral_cone.h"
#include "geometry/slider.h"
#include "geometry/stable.h"

namespace pushcert {

/// The closed square [xmin, xmin + side] x [ymin, ymin + side] of the COR plane, in the
/// slider frame (origin at the COF). Exact, so clipping and "inside" tests are exact.
struct CorWindow {
  Rational xmin, ymin, side;
  Rational xmax() const { return xmin + side; }
  Rational ymax() const { return ymin + side; }
};

/// The exact bounding box (slider frame) of a slider's vertices, its support region and
/// the COF, and the squared distance from the COF to its farthest vertex.
struct SliderBox {
  Rational xmin, xmax, ymin, ymax;
  Rational radius2;
};

/// The box of a polygon slider. Exact; O(n) filtered scans for n vertices and support
/// points. Precondition: a polygon slider (not a disk).
SliderBox slider_box(const Slider& slider);

/// Whether a rotation center lies so far from the COF (beyond six slider radii,
/// |cor|^2 > 36 radius2) that fitting it in a window would shrink the slider to a dot;
/// such centers are left out of the window (the figures draw a border arrow instead).
bool is_far_center(const Vec2& cor, const Rational& radius2);

/// The window of Stable's figures for one contact's region: a square around the
/// slider, its support region, the COF and the extremal rotation centers that are not
/// far, enlarged by a quarter of its extent on every side (so the regions beyond the
/// extremal centers show, and the side is at least 1.5 times the slider's size).
CorWindow stable_cor_window(const SliderBox& box, const StableRegion& region);

/// Whether p (slider frame) lies in the closed window. Exact.
bool in_window(const CorWindow& w, const Vec2& p);

/// The counterclockwise (ccw) or clockwise rotation centers of the velocity cone inside
/// the window, a convex polygon (counterclockwise vertex order, slider frame) whose
/// vertices are exactly Stable's centers where they lie in the window and exact points
/// of the window's border elsewhere. Empty unless the cone has dimension 3 and the part
/// has area. A velocity (vx, vy, w) rotates about (-vy/w, vx/w); n . v >= 0 with
/// n = (a, b, k) reads w (a cy - b cx + k) >= 0 at the center (cx, cy). O(h) clips of a
/// polygon of O(h) vertices for h half-spaces.
std::vector<Vec2> rotation_centers_in_window(const PolyhedralCone& cone, const CorWindow& w, bool ccw);

}  // namespace pushcert
