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
// the distribution, analysis/adversary/support_distribution.h) inside its wrench cone.
//
// What is proved. Sticking is decided exactly (the exact facet signs of
// analysis/adversary/exact_witness.h, so the masses and v_p must be rational and the masses' COF
// exactly the origin); `undecided` only if a facet sign exceeds the precision cap.
// Each other mode's family is parametrised without trigonometry,
//   v(t) = (1 - t) v_p + t d,  t in (0, 1)   (s = t / (1 - t) in (0, inf)),
// with its exact rational direction d (sliding right d = (b - a, 0), left its negative,
// rotating about a d = (a_y, -a_x, 1), about b d = (-b_y, b_x, -1)); f depends only on
// the directions of the points' velocities, so the scale of v does not matter. The
// wedge is cone(g1, g2) of the exact (unnormalised) edge wrenches; with n = g1 x g2,
// f is in it iff h = det(f, g1, g2) = 0, alpha = det(f, g2, n) >= 0 and
// beta = det(g1, f, n) >= 0. A certified branch and bound over t in [0, 1], in interval
// arithmetic with outward rounding (CGAL::Interval_nt), decides (v_p and d are first
// scaled by powers of two so that they move the masses at comparable speeds, which
// leaves the family's directions unchanged and spreads them evenly over t):
//  - inconsistent: [0, 1] is covered by intervals I on each of which the enclosure of
//    h excludes 0, or that of alpha or beta is certainly negative: for no t in (0, 1)
//    is f(v(t)) in the closed wedge. A proof. Where a mass may be at the rotation
//    center (its force set-valued: any force in the disk of its weight), its terms are
//    enclosed by the bound |c . (F, p x F)| <= w |(c_x - c_z p_y, c_y + c_z p_x)|, valid
//    for every admissible force, so the proof covers those t and forces too. One more
//    way to settle an interval [0, x] at the width limit (f(v_p) on the wedge's plane,
//    e.g. pushing along a friction edge): h(0) = 0 exactly (analysis/adversary/root_sign.h) and
//    the enclosure of h' on [0, x] excludes 0, so h != 0 on (0, x].
//  - consistent: an interval [ta, tb] inside (0, 1) on which every mass certainly moves
//    (f is continuous and single-valued), h(ta) and h(tb) have certain opposite signs
//    and alpha, beta are certainly > 0 throughout: by the intermediate value theorem
//    some t in it has f(v(t)) in the open wedge. A proof; the reported twist (a point of
//    the bracket, narrowed by bisection on the sign of h, in doubles) is informational.
//  - undecided: neither within the budget (a tangency of h, f on the wedge's boundary
//    at some t in (0, 1) or at t = 0 with h' vanishing there too, a consistent t only
//    where a mass is at the rotation center, a degenerate wedge g1 || g2 when mu = 0).
//    Nothing is claimed.
// A mass whose velocity under d is exactly zero (at d's rotation center, e.g. a mass at
// the pivot a) moves along a fixed direction for all t in [0, 1): its force is that
// constant. Rotation-with-sliding modes (the pivot slipping while the other end lifts
// off) are not modelled, so `occurs` is the occurring mode among the five modelled
// ones only.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "analysis/adversary/support_distribution.h"
#include "geometry/contact.h"

namespace pushcert {

enum class ContactMode { kSticking, kSlidingRight, kSlidingLeft, kRotatingAboutA, kRotatingAboutB };

/// "sticking", "sliding_right", "sliding_left", "rotating_about_a", "rotating_about_b".
const char* to_string(ContactMode m);

/// A mode's certified state (see the file comment for what each one proves).
enum class ModeState { kConsistent, kInconsistent, kUndecided };

/// "consistent", "inconsistent", "undecided".
const char* to_string(ModeState s);

/// One mode's verdict.
struct ModeVerdict {
  ContactMode mode = ContactMode::kSticking;
  ModeState state = ModeState::kUndecided;
  bool consistent = false;        ///< state == kConsistent (certified or exact)
  std::array<double, 3> twist{};  ///< a consistent slider twist (unit, informational), when consistent
  long intervals = 0;             ///< t-intervals examined by the branch and bound (0 for sticking)
  long evaluations = 0;           ///< interval evaluations of f (over intervals and at points)
  std::string detail;             ///< why undecided (empty otherwise)
};

/// All five modes; `occurs` is the mode when exactly one is consistent and the four
/// others are inconsistent, all certified (Coulomb friction can leave several
/// consistent, and an undecided mode leaves the answer open: then none is singled out).
struct Simulation {
  std::vector<ModeVerdict> modes;
  std::optional<ContactMode> occurs;
};

/// Limits of the branch and bound of one mode.
struct CertifyOptions {
  long max_intervals = 20000;   ///< t-intervals examined at most per mode
  double min_width = 0x1p-40;   ///< intervals of t this narrow are not bisected further
};

/// Simulates one instant. `masses`: exact point masses with their COF exactly at the
/// origin (throws std::invalid_argument otherwise); `v_p`: the pusher twist (nonzero;
/// throws std::invalid_argument if a weighted mass is at its rotation center).
Simulation simulate_line_push(const std::vector<PointMass>& masses, const LineContact& contact, const Rational& mu,
                              const Vec3& v_p, const CertifyOptions& options = {});

/// The certified decision of one family (the file comment): is there a t in (0, 1) with
/// f((1 - t) v_p + t d) in cone(g1, g2)? `mode` only labels the verdict. Slider frame,
/// exact inputs. Throws std::invalid_argument for a zero v_p or d, or a weighted mass at
/// v_p's rotation center. g1 parallel to g2 (or zero) gives kUndecided.
ModeVerdict certify_mode_family(ContactMode mode, const std::vector<PointMass>& masses, const Vec3& v_p,
                                const Vec3& d, const Vec3& g1, const Vec3& g2, const CertifyOptions& options = {});

/// A closed interval [lo, hi] of reals (doubles, rounded outward).
struct Enclosure {
  double lo = 0;
  double hi = 0;
};

/// An enclosure of each component (fx, fy, m) of f((1 - t) v_p + t d) over all t in
/// [t_lo, t_hi] (0 <= t_lo <= t_hi <= 1), by the interval evaluation the branch and
/// bound uses: each point's velocity is affine in t and enclosed exactly by its end
/// values, |u| by interval squares and sqrt. Where a mass may be at the rotation center
/// its term is enclosed by its disk bound (the file comment), so the enclosure also
/// holds for all its admissible forces and is finite (the whole line only if the
/// arithmetic overflows). A mass with zero velocity under d counts with its constant
/// force of t in [0, 1). Unscaled: t is the parameter of exactly this v_p and d. Throws
/// std::invalid_argument as certify_mode_family, or for a bad interval.
std::array<Enclosure, 3> enclose_wrench(const std::vector<PointMass>& masses, const Vec3& v_p, const Vec3& d,
                                        double t_lo, double t_hi);

}  // namespace pushcert
