#pragma once
// The experiments of analysis/reproduction/reproduction.h by theme, one source file
// each, and what they share: generated cases and small formatting helpers.

#include <optional>
#include <string>
#include <vector>

#include "analysis/case.h"
#include "analysis/controllability/controllability.h"
#include "analysis/reproduction/reproduction.h"
#include "geometry/seeded_random.h"

namespace pushcert::reproduction {

/// prop1, prop2, cor1, prop3, thm1, prop4, cor2: the control system of Section 2.
std::vector<Experiment> control_system_experiments();
/// prop5, thm2, thm3: pushing with point contact (Section 3.2).
std::vector<Experiment> point_contact_experiments();
/// prop6, thm4: what the support distribution decides (Section 3.3.1).
std::vector<Experiment> line_contact_mechanics_experiments();
/// thm5, thm6, thm7: controllability by Stable's pushes (Section 3.3.2).
std::vector<Experiment> stable_controllability_experiments();
/// sec4: the planning experiments of Section 4.4.
std::vector<Experiment> planning_experiments();
/// Findings beyond the paper.
std::vector<Experiment> finding_experiments();
/// physics: the model's verdicts held against the Box2D engine (docs/simulate.md).
std::vector<Experiment> physics_experiments();

/// A case with the given slider polygon (case frame, either orientation), COF
/// (nullopt: the area centroid) and friction coefficient, whose contacts are line
/// contacts on every convex-hull edge, named "e0", "e1", ... in hull order.
Case hull_edge_case(const std::string& name, const std::vector<Vec2>& vertices, const std::optional<Vec2>& cof,
                    const Rational& mu);

/// A case with no contacts yet (add them to `contacts`).
Case bare_case(const std::string& name, Slider slider, const Rational& mu);

/// n / d exactly. Precondition: d != 0.
Rational ratio(long long n, long long d);

/// Whether v lies in the contact's Stable cone (every constraint, exactly).
bool in_stable_cone(const ContactStable& s, const Vec3& v);

/// Whether an STLC witness holds exactly: its directions in their contacts' Stable
/// cones, two opposite pairs p and -p, q and -q as conic combinations of them, p and q
/// independent, one of them rotating (a great circle that is not w = 0).
bool stlc_witness_holds(const std::vector<ContactStable>& stable, const StlcWitness& w);

/// A uniform double in [lo, hi) from the seeded generator (figures and sampling only).
double uniform(SeededRandom& rng, double lo, double hi);

/// A rational in [lo, hi] with denominator `den`, drawn uniformly from that grid.
Rational grid_rational(SeededRandom& rng, long long lo_num, long long hi_num, long long den);

/// Short printing: "%.3g" of a double, and an integer with thousands separators.
std::string fmt(double x);
std::string count(long long n);
/// A double with `decimals` digits after the point.
std::string fixed(double x, int decimals);

}  // namespace pushcert::reproduction
