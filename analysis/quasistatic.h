#pragma once
// A quasistatic simulator for a line contact and a known support distribution
// (Section 3.1.2): for a given pusher motion, which contact modes are consistent, and
// which one occurs.
//
// Slider frame at the distribution's COF (origin), at the current instant. The pusher
// moves with the twist v_p. The modes and their kinematics (t = b - a along the contact,
// pointing from the left end a to the right end b, n = perp(t) into the slider):
//  - sticking: the slider moves with the pusher, v = v_p; the pusher wrench may be
//    anywhere in the composite friction cone F;
//  - sliding right / left: both ends stay in contact and the slider slides along the
//    pusher towards b / a, v = v_p + s (t, 0) with s > 0 / s < 0; the wrench lies in the
//    cone of the two end points' friction edges opposing the slip (d_L for sliding right,
//    d_R for sliding left);
//  - rotating about a / b: the slider turns about the end point relative to the pusher
//    and the other end separates, v = v_p + s (a_y, -a_x, 1) with s > 0 (b lifts off) /
//    v = v_p + s (b_y, -b_x, 1) with s < 0 (a lifts off); the end point sticks, the
//    wrench lies in its friction cone.
// A mode is consistent when some slider twist of its kind demands a wrench f(v) (of
// the distribution, analysis/support_distribution.h) inside its wrench cone.
//
// Sticking is decided exactly (the exact facet signs of analysis/adversary.h, so the
// masses and v_p must be rational and the masses' COF exactly the origin). The other
// modes are decided in doubles: the wrench must lie in a planar cone, so the mode's
// one-parameter family of twists is scanned for sign changes of the plane's
// determinant, refined by bisection, and the wedge membership checked with a tolerance.
// Their verdicts are numerical, not certificates. Rotation-with-sliding modes are not
// modelled.

#include <optional>
#include <string>
#include <vector>

#include "analysis/support_distribution.h"
#include "geometry/contact.h"

namespace pushcert {

enum class ContactMode { kSticking, kSlidingRight, kSlidingLeft, kRotatingAboutA, kRotatingAboutB };

/// "sticking", "sliding_right", "sliding_left", "rotating_about_a", "rotating_about_b".
const char* to_string(ContactMode m);

/// One mode's verdict.
struct ModeVerdict {
  ContactMode mode;
  bool consistent = false;
  std::array<double, 3> twist{};  ///< a consistent slider twist (unit), when consistent
};

/// All five modes; `occurs` is the mode when exactly one is consistent (Coulomb
/// friction can leave several consistent: then none is singled out).
struct Simulation {
  std::vector<ModeVerdict> modes;
  std::optional<ContactMode> occurs;
};

/// Simulates one instant. `masses`: exact point masses with their COF exactly at the
/// origin (throws std::invalid_argument otherwise); `v_p`: the pusher twist (nonzero).
Simulation simulate_line_push(const std::vector<PointMass>& masses, const LineContact& contact, const Rational& mu,
                              const Vec3& v_p);

}  // namespace pushcert
