#pragma once
// PositiveSpan: the conic hull cone(G) of finitely many directions G of R^3, described as
// far as the controllability verdicts and their certificates need it: its rank, its
// lineality space L (the largest linear subspace inside it), vectors that generate its
// dual cone K* = {n : n . g >= 0 for all g in G}, and reversals -g = sum of generators.
//
// For many generators the description comes from the 3-D convex hull of G and the
// origin (CGAL, exact predicates filtered by intervals): the facets of that hull through
// the origin are exactly the facets of cone(G), so their inward normals generate K*, and
// L is the orthogonal complement of their span. Directions are the velocities of the
// slider frame or any other vectors: nothing here depends on what they mean.

#include <cstddef>
#include <memory>
#include <vector>

#include "geometry/exact.h"

namespace pushcert {

/// One term of a conic combination: `coefficient` (> 0) times generator `index`.
struct ConicTerm {
  std::size_t index = 0;
  Rational coefficient;
};

class PositiveSpan final {
 public:
  /// Describes cone(generators). Zero generators are allowed and ignored (they are in
  /// no term of a reversal). Exact. O(m log m) for m generators (the convex hull), with
  /// an O(m^3) method below a small size where it is faster.
  explicit PositiveSpan(std::vector<Vec3> generators);
  ~PositiveSpan();
  PositiveSpan(PositiveSpan&&) noexcept;
  PositiveSpan& operator=(PositiveSpan&&) noexcept;

  const std::vector<Vec3>& generators() const { return g_; }

  /// Rank (0..3) of the generators.
  int rank() const { return rank_; }

  /// Dimension (0..3) of the lineality space L of cone(G).
  int lineality_dimension() const { return lineality_dimension_; }

  /// Primitive vectors whose conic hull is the dual cone K*, sorted lexicographically,
  /// each once. For rank 3 these are the facet normals of cone(G) (empty when
  /// cone(G) = R^3). For rank < 3 they are the normals of the span (both signs) and the
  /// in-span normals of its bounding lines (the unit vectors e_x, e_y, e_w and their
  /// negatives for rank 0), in a fixed order that the certificates rely on.
  const std::vector<Vec3>& dual() const { return dual_; }

  /// Whether v lies in L (n . v = 0 for every dual vector n). Exact.
  bool lineality_contains(const Vec3& v) const;

  /// Prop. 4's condition: L is R^3, or a plane other than w = 0 (the third
  /// component is the rotation rate w).
  bool contains_rotating_plane() const;

  /// -g_t as a conic combination of at most three generators, none of them t, when
  /// g_t is a nonzero generator in L (throws std::invalid_argument otherwise). When
  /// some generator is a negative multiple of g_t, the combination is that one
  /// generator. Deterministic: the terms are in increasing generator order, and the
  /// same generators give the same terms. O(m) after construction (a scan of the hull's facets
  /// or of the generators in L).
  std::vector<ConicTerm> reversal(std::size_t t) const;

  /// For L = R^3 only (throws std::invalid_argument otherwise): -g_t written as
  /// sum of terms + lambda * g_a, the terms a conic combination of at most two
  /// generators, lambda of any sign: the reversal of g_t in the quotient of R^3 by the
  /// line through g_a. Needs g_t and g_a nonzero and not parallel. O(m).
  std::vector<ConicTerm> reversal_modulo(std::size_t t, std::size_t a, Rational* lambda) const;

 private:
  struct Hull;
  void describe_small();
  void describe_by_hull();
  void describe_low_rank();
  std::vector<ConicTerm> reversal_terms(std::size_t t) const;

  std::vector<Vec3> g_;
  int rank_ = 0;
  int lineality_dimension_ = 0;
  std::vector<Vec3> dual_;
  std::unique_ptr<Hull> hull_;  ///< facets of conv(G + origin), for rank 3 and many generators
};

}  // namespace pushcert
