#pragma once
// The procedure Stable (Lynch and Mason 1996, Section 3.3.1, Fig. 11), computed exactly.
//
// Stable works in the plane of rotation centers (slider frame). Each of its lines is
// one side of a band {c : low <= d . c <= high}; a band whose counterclockwise side
// is "low" admits ccw centers with d . c <= low and cw centers with d . c >= high.
// With c = (-vy/w, vx/w), each side becomes a half-space through the origin of
// velocity space, and the union over both senses and the translations between them
// is the intersection of the band's two half-spaces:
//   ccw side low:   low*w - psi(v) >= 0  and  high*w - psi(v) >= 0,
//   ccw side high:  psi(v) - high*w >= 0 and  psi(v) - low*w >= 0,
// with psi(v) = d . (-vy, vx) = d.y*vx - d.x*vy (so that d . c = psi(v)/w).
// The Stable region is the intersection of the eight half-spaces of its four bands;
// docs/stable.md derives each band's sides.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "geometry/composite_friction_cone.h"
#include "geometry/contact.h"
#include "geometry/polyhedral_cone.h"
#include "geometry/slider.h"
#include "geometry/velocity.h"

namespace pushcert {

/// One band of rotation centers drawn by Stable: {c : low <= normal . c <= high}.
struct StableBand {
  enum class Source {
    kFrictionRight,  ///< step 1: perpendicular to the right friction-cone edge
    kFrictionLeft,   ///< step 1: perpendicular to the left friction-cone edge
    kEndpointA,      ///< step 2: the left end point a (tip line and bisector)
    kEndpointB,      ///< step 2: the right end point b
  };
  Source source;
  Vec2 normal;  ///< d (a friction-cone edge) or the end point p, slider frame
  Rational low;   ///< friction: min over support of d . x; end point: -r^2 (tip line)
  Rational high;  ///< friction: max over support of d . x; end point: |p|^2/2 (bisector)
  bool ccw_on_high_side = false;  ///< which side of the band counterclockwise centers take
};

/// "friction_right", "friction_left", "endpoint_a" or "endpoint_b".
const char* to_string(StableBand::Source s);

/// A half-space normal . v >= 0 of velocity space, with the band line it comes from.
struct StableConstraint {
  Vec3 normal;
  StableBand::Source source;
  bool from_high_line = false;  ///< the band's `high` line (else its `low` line)
  /// E.g. "friction_right.low" or "endpoint_a.bisector".
  std::string label() const;
};

/// An extreme ray of the Stable cone (an element of V_extremal).
struct ExtremalDirection {
  Vec3 v;                   ///< primitive integer direction (vx, vy, w)
  MotionKind kind;          ///< ccw, cw or translation
  std::optional<Vec2> cor;  ///< rotation center (slider frame); none for translations
};

/// The outcome of Stable for one line contact.
struct StableRegion {
  LineContact contact;               ///< slider frame, canonical labelling
  Rational mu;
  Rational r2;                       ///< squared farthest support distance
  std::vector<StableBand> bands;     ///< friction right, friction left, end point a, b
  std::vector<StableConstraint> constraints;  ///< two per band, in band order (low, high)
  std::vector<std::size_t> irredundant;       ///< indices into constraints
  PolyhedralCone cone;               ///< the set of stable pushing directions
  std::vector<ExtremalDirection> extremal;    ///< rays of `cone`, in its cyclic order
  CompositeFrictionCone composite;   ///< the contact's composite friction cone F
  /// Theorem 4's condition: every rotation center of the region lies outside the
  /// strip perpendicular to the contact that encloses the slider polygon (ccw centers
  /// on a's side, cw centers on b's side). Always true when the support region is the
  /// slider itself; a small support region (legs) can make it false, and then Theorem
  /// 4 does not by itself guarantee that the directions are stable.
  bool outside_theorem4_strip = true;
  /// True when Stable finds no direction (the cone is {0}).
  bool empty() const { return cone.empty(); }
};

/// Runs Stable for a line contact of `slider` (slider frame) with friction coefficient
/// mu >= 0. The bands and r use the slider's support region. Exact; O(n) in the
/// number n of support (and slider) vertices: a minimum and a maximum of d . x per
/// friction band and for Theorem 4's strip, by filtered scans (Slider::support_extremes),
/// and a constant amount of work for the eight half-spaces and their cone.
/// Throws std::invalid_argument for mu < 0.
StableRegion stable(const Slider& slider, const LineContact& contact, const Rational& mu);

/// Stable's four bands alone (steps 1 and 2): friction right, friction left, end point
/// a, end point b, as in StableRegion::bands. O(n) in the support's vertices.
/// Throws std::invalid_argument for mu < 0.
std::vector<StableBand> stable_bands_for(const Slider& slider, const LineContact& contact, const Rational& mu);

/// Sets a region's constraints and recomputes what follows from them: the cone, the
/// irredundant indices and the extremal directions. Used by Stable and by the robust
/// variants that intersect more half-spaces (analysis/design/robustness.h).
void set_constraints(StableRegion* region, std::vector<StableConstraint> constraints);

/// Stable's region with both tip lines drawn for the squared radius r2 / shrink instead
/// of r2 (shrink > 1): the end-point bands reach closer to the COF and the region grows.
/// Not a stable region: a deliberately too-large claim, for the adversary's campaigns
/// and the reproduction's findings to refute. Exact.
StableRegion with_tip_radius_shrunk(const StableRegion& region, const Rational& shrink);

/// The two velocity-space half-space normals (n . v >= 0) of the band
/// {c : low <= d . c <= high} whose ccw side is the given one (see the file comment),
/// the low line's first.
std::array<Vec3, 2> band_halfspaces(const Vec2& d, const Rational& low, const Rational& high,
                                    bool ccw_on_high_side);

/// The half-spaces of one of Stable's bands, with their sources, low line first.
std::vector<StableConstraint> band_constraints(const StableBand& band);

}  // namespace pushcert
