#pragma once
// PolyhedralCone: the one representation of a closed convex polyhedral cone of R^3,
// used for sets of velocity directions (v = (vx, vy, w), slider frame) and for
// composite friction cones (wrenches (fx, fy, m) about the center of friction).
// Both descriptions are kept exactly: half-spaces a . v >= 0 and extreme rays.

#include <cstddef>
#include <optional>
#include <vector>

#include "geometry/exact.h"

namespace pushcert {

/// A closed convex pointed polyhedral cone in R^3 with exact half-spaces and rays.
///
/// Pointed means it contains no line; the cone {0} (no rays) is allowed and is how an
/// empty set of directions is represented. Value type, cheap to copy for small cones.
class PolyhedralCone final {
 public:
  /// The cone {0}.
  PolyhedralCone() = default;

  /// The cone { v : a_i . v >= 0 for all i }. Zero normals are ignored.
  /// Throws std::invalid_argument if that set contains a line (is not pointed).
  /// O(k^3) for k half-spaces; meant for the handful of constraints of Stable.
  static PolyhedralCone FromHalfspaces(const std::vector<Vec3>& normals);

  /// The conic hull of the given generators (zero generators are ignored).
  /// Throws std::invalid_argument if the hull contains a line.
  static PolyhedralCone FromGenerators(const std::vector<Vec3>& generators);

  /// Extreme rays, each primitive (coprime integers); for a cone of dimension 3 in
  /// counterclockwise cyclic order seen from outside, starting from the
  /// lexicographically smallest. Empty for the cone {0}.
  const std::vector<Vec3>& rays() const { return rays_; }

  /// Inward normals n of an irredundant description { v : n . v >= 0 }, each primitive.
  /// For dimension 3 these are exactly the facets, in the cyclic order of the rays
  /// (facet i contains rays i and i+1). Lower dimensions add a pair of opposite
  /// normals per independent linear equation.
  const std::vector<Vec3>& halfspaces() const { return halfspaces_; }

  /// Dimension of the linear span: 0 for {0}, 1 for a ray, 2, or 3.
  int dimension() const { return dimension_; }

  bool empty() const { return rays_.empty(); }

  /// Whether v lies in the closed cone. Exact.
  bool contains(const Vec3& v) const;

  /// Whether v lies in the interior of the cone (in R^3; a cone of dimension < 3 has
  /// no interior). Exact.
  bool contains_in_interior(const Vec3& v) const;

 private:
  void SetRays(std::vector<Vec3> rays);
  std::vector<Vec3> rays_;
  std::vector<Vec3> halfspaces_;
  int dimension_ = 0;
};

/// Indices of an irredundant subset of `normals` (a_i . v >= 0) describing the same
/// pointed cone, in increasing order; a normal is dropped when the cone of the
/// others (still pointed) has the same extreme rays, trying the last index first so
/// the earliest of duplicated normals is kept. Zero normals are always dropped.
std::vector<std::size_t> irredundant_halfspaces(const std::vector<Vec3>& normals);

/// The same, given the cone those normals describe (PolyhedralCone::FromHalfspaces of
/// them), so that its extreme rays are not computed again. Same result.
std::vector<std::size_t> irredundant_halfspaces(const std::vector<Vec3>& normals, const PolyhedralCone& cone);

/// The primitive vectors n = +-(a_i x a_j) over all pairs i < j with n . a_k >= 0 for
/// every k, sorted and deduplicated. For normals of rank 3 these are the extreme rays of
/// the cone { v : a . v >= 0 }; for generators of rank 3 they are the facet normals of
/// their conic hull (the generators of its dual). Exact, with a 128-bit integer fast
/// path for small primitive components and GMP otherwise. O(k^3).
std::vector<Vec3> pairwise_feasible_crosses(const std::vector<Vec3>& a);

/// Rank (0..3) of a set of vectors.
int rank(const std::vector<Vec3>& vectors);

}  // namespace pushcert

namespace pushcert {

/// Nonnegative coefficients c (one per generator, at most three nonzero) with
/// sum c_i * g_i = target, or nullopt when target is not in the conic hull of the
/// generators (which may contain a line). Exact; tries supports of size 1, 2, 3 in
/// lexicographic order, so the answer is deterministic. O(k^3) for k generators.
std::optional<std::vector<Rational>> conic_combination(const std::vector<Vec3>& generators,
                                                       const Vec3& target);

}  // namespace pushcert
