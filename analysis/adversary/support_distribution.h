#pragma once
// Support friction distributions and the pusher wrench they demand (Section 3.1).
//
// Slider frame throughout: origin at the nominal center of friction (COF). A support
// point x with weight m (pressure times support friction coefficient) moving with
// u = (vx - w*y, vy + w*x) under the twist v feels the friction force -m*u/|u|;
// quasistatically the pusher must supply its negative, so a distribution of point
// masses demands the wrench
//   f(v) = sum_i m_i * (u_i/|u_i|, x_i cross u_i/|u_i|)      (moment about the COF).
// A point exactly at the rotation center (u_i = 0) can carry any force in the disk of
// radius m_i: the wrench is then set-valued. The double-precision helpers here give
// such a point the zero force (one admissible choice); the exact adversary check
// (analysis/adversary/exact_witness.h) refuses witnesses with a point at the rotation center.

#include <array>
#include <cstddef>
#include <vector>

#include "analysis/adversary/wrench.h"
#include "geometry/exact.h"
#include "geometry/slider.h"

namespace pushcert {

/// A point mass of support friction: position (slider frame) and weight >= 0.
struct PointMass {
  Vec2 at;
  Rational weight;
};

/// The center of friction sum m_i x_i / sum m_i of point masses, exact.
/// Precondition: positive total weight (throws std::invalid_argument otherwise).
Vec2 center_of_friction(const std::vector<PointMass>& masses);

/// The pusher wrench demanded by a unit mass at (px, py) under the twist (vx, vy, w):
/// (u/|u|, p cross u/|u|). Zero when the point is at the rotation center (see the file
/// comment).
Wrench unit_mass_wrench(double px, double py, double vx, double vy, double w);

/// f(v) of point masses, in doubles (the weights are used as given, not normalised).
Wrench pusher_wrench(const std::vector<PointMass>& masses, const Vec3& v);

/// A simple polygon (slider frame) with a uniform pressure (times support friction) on it.
struct PressureCell {
  std::vector<Vec2> polygon;  ///< simple (convex or not), either orientation
  Rational pressure;          ///< >= 0
};

/// Point masses approximating a pressure distribution over cells by quadrature: each
/// cell is cut into triangles (a fan for a convex cell, an exact ear-clipping
/// triangulation, geometry/triangulation.h, for a non-convex one), each triangle cut into k^2 congruent triangles, and
/// each small triangle's mass (pressure times area) put at its centroid. Exact rationals.
/// The rule is exact for linear integrands, so the total weight and the center of
/// friction of the masses are exactly those of the pressure distribution. For f(v) the
/// integrand u/|u| is smooth away from the rotation center, with second derivatives of
/// order 1/d^2 at distance d from it: the error of f(v) is O(h^2) for a rotation center
/// outside the cells and O(h^2 log(1/h)) for one inside (h = cell diameter / k).
/// Throws std::invalid_argument for a cell that is not a simple polygon of nonzero area,
/// a negative pressure or k < 1.
std::vector<PointMass> pressure_masses(const std::vector<PressureCell>& cells, int k);

/// The same masses shifted so that their (exact) center of friction is the origin:
/// the slider frame of that distribution.
std::vector<PointMass> centered(const std::vector<PointMass>& masses);

/// The velocity direction a wrench produces, and how well it was matched.
struct MotionForWrench {
  std::array<double, 3> v{};     ///< unit twist (vx, vy, w)
  std::array<double, 2> cor{};   ///< rotation center (-vy/w, vx/w); meaningful when w != 0
  bool rotation = false;         ///< |w| > 1e-12
  double angle_error = 0;        ///< angle (radians) between f(v) and the given wrench
  bool converged = false;        ///< Ipopt reported success (re-checked by angle_error)
};

/// v(f): the inverse of the limit surface map by power minimisation (Peshkin and
/// Sanderson 1988b, Section 3.1): minimise P(v) = sum_i m_i |u_i(v)| subject to
/// f . v = 1 with Ipopt (exact gradient and Hessian; |u| smoothed by 1e-12 so that a
/// mass at the rotation center does not break the derivatives). At the optimum the
/// gradient of P, which is f(v), is parallel to f: the velocity direction for the
/// applied wrench f. `angle_error` re-checks that in doubles. Precondition: positive
/// total weight, f nonzero.
MotionForWrench motion_for_wrench(const std::vector<PointMass>& masses, const Wrench& f);

/// A finite sample of a support region: exact points and their double coordinates.
/// For a polygon region: its vertices, points spaced along its edges and its holes'
/// edges, and the points of a regular grid that lie in the region (inside or on the
/// polygon and strictly inside no hole, decided exactly). For a
/// point-set region (legs): exactly its points, so the discrete adversary over this
/// sample is the exact adversary over all distributions on the legs.
struct SupportSample {
  std::vector<Vec2> points;
  std::vector<double> x;
  std::vector<double> y;
  std::size_t size() const { return points.size(); }
};

/// About `target` sample points of `region` (slider frame); at least the vertices.
/// Grid coordinates are rational (dyadic fractions of the bounding box), so every
/// sample point is exact. Deterministic.
SupportSample sample_support(const SupportRegion& region, std::size_t target);

}  // namespace pushcert
