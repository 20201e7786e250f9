#pragma once
// What the line-contact experiments share (mechanics_items.cpp: prop6, thm4;
// finding_items.cpp: the adversary's findings): line-contact instances from the bundled
// cases and from seeded generators, seeded support distributions with their COF exactly
// at the origin, the adversary's verdict on one direction re-checked exactly, and
// Theorem 4's verdict on one simulation.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "analysis/adversary/probe.h"
#include "analysis/adversary/quasistatic.h"
#include "analysis/adversary/support_distribution.h"
#include "analysis/reproduction/reproduction.h"
#include "geometry/seeded_random.h"
#include "geometry/slider.h"

namespace pushcert::reproduction {

/// One line contact of a slider, slider frame, with the pusher's friction coefficient.
struct LineInstance {
  std::string label;  ///< "square/bottom", "random 3/e1", ...
  Slider slider;
  LineContact contact;
  Rational mu;
};

/// Every line contact of the named bundled cases, in case and contact order. Throws
/// std::invalid_argument (Inputs::find_case) for a missing case.
std::vector<LineInstance> bundled_line_instances(const Inputs& in, const std::vector<std::string>& cases);

/// A seeded random instance: a strictly convex integer polygon of 3 to 8 vertices
/// (every third one with notches cut into its edges, so non-convex with the same
/// hull), the COF at the area centroid or at a random interior point of the hull, a
/// whole hull edge or a sub-segment of it, mu in {1/4, 1/2, 1, 3/2}. `index` names it.
LineInstance random_line_instance(SeededRandom& rng, int index);

/// A random distribution of point masses with its COF exactly at the origin: a mixture,
/// with random integer coefficients 1..9, of up to three triangles of sample points
/// that contain the origin (origin_weights, exact). Empty if no such triangle was drawn
/// in 2000 tries.
std::vector<PointMass> random_origin_distribution(SeededRandom& rng, const SupportSample& sample);

/// A random positive combination (integer weights 1..20) of rays: a direction interior
/// to their cone when the rays span it.
Vec3 random_inner_direction(SeededRandom& rng, const std::vector<Vec3>& rays);

/// Whether a weighted mass sits exactly at the rotation center of v (there its force is
/// set-valued and the simulator refuses the twist).
bool mass_at_rotation_center(const std::vector<PointMass>& masses, const Vec3& v);

/// The adversary's verdict on one direction, with the exact re-check of its witness.
struct DirectionProbe {
  ProbeResult result;
  /// result.refuted and check_witness accepted result.witness again (kRefutes).
  bool refuted_exactly = false;
  /// result.refuted but the re-check did not accept the witness (a defect to report).
  bool recheck_failed = false;
  bool searched_continuously = false;  ///< the LP alone did not refute; NLopt and Ipopt ran
};

/// Probes v with the LP over the adversary's sample; if that does not refute, again with
/// the continuous search (`global_evaluations` ISRES evaluations and Ipopt, 0: never).
/// Every refutation is re-checked with check_witness.
DirectionProbe probe_direction(DiscreteAdversary& adversary, const SupportRegion& region, const Vec3& v,
                               int global_evaluations, unsigned seed);

/// Theorem 4's verdict on one simulation of simulate_line_push.
enum class StickingVerdict {
  kStickingOnly,  ///< sticking consistent (exactly), the four other modes certified inconsistent
  kUndecided,     ///< no contradiction, but some mode undecided
  kContradicted,  ///< sticking inconsistent, or another mode certified consistent
};

/// "sticking_only", "undecided", "contradicted".
const char* to_string(StickingVerdict v);

struct Theorem4Check {
  StickingVerdict verdict = StickingVerdict::kUndecided;
  Simulation simulation;
  std::string detail;  ///< the modes that are not as Theorem 4 says, with their states
};

/// Simulates the push v (slider frame) of `contact` with the distribution `masses` (COF
/// exactly at the origin, none at v's rotation center) and classifies the outcome.
/// Throws as simulate_line_push.
Theorem4Check theorem4_check(const std::vector<PointMass>& masses, const LineContact& contact, const Rational& mu,
                             const Vec3& v);

/// A nonzero exact direction near a double one (each component rounded to a multiple
/// of 2^-20 of the largest). For directions that a double computation (the limit
/// surface, a sphere) proposes; the direction is then used exactly. Precondition: v
/// nonzero and finite (throws std::invalid_argument otherwise).
Vec3 dyadic_direction(const std::array<double, 3>& v);

/// "(vx, vy, w)" of an exact direction, exactly.
std::string direction_text(const Vec3& v);

}  // namespace pushcert::reproduction
