#pragma once
// The slider: its polygon, convex hull, center of friction (COF) and support region,
// all in the slider frame (origin at the COF, axes of the case frame).

#include <optional>
#include <vector>

#include "geometry/exact.h"
#include "geometry/polygon.h"

namespace pushcert {

/// Where support friction may act. A polygon (by default the slider polygon) or a
/// finite set of points (legs). In the slider frame.
struct SupportRegion {
  enum class Kind { kPolygon, kPoints };
  Kind kind = Kind::kPolygon;
  std::vector<Vec2> vertices;  ///< polygon vertices, or the support points
  /// Holes of a polygon region: simple polygons strictly inside it, disjoint, none in
  /// another. Support friction acts nowhere strictly inside a hole (a hole's boundary
  /// belongs to the region). They leave the convex hull, the farthest support point and
  /// so Stable unchanged; they matter where a support distribution is searched for.
  std::vector<std::vector<Vec2>> holes{};
};

/// Whether p (the region's frame) lies in the support region: for a polygon, in the
/// closed polygon and strictly inside none of its holes; for points, one of them.
/// Exact; O(n) per polygon (CGAL's crossing test).
bool in_support_region(const SupportRegion& region, const Vec2& p);

/// An edge of the slider's convex hull, with its inward normal (not unit length).
struct HullEdge {
  Vec2 from;    ///< hull vertex, slider frame; the hull is counterclockwise
  Vec2 to;      ///< next hull vertex, slider frame
  Vec2 normal;  ///< perp(to - from): points into the slider
};

/// A disk slider (Theorem 3's exception needs one): center and radius.
struct Circle {
  Vec2 center;
  Rational radius;
};

/// A validated slider, expressed in its own frame: a simple polygon, or a disk (for
/// the point-pushing analysis only: it has no straight edge for a line contact).
///
/// Construction checks its preconditions and throws std::invalid_argument naming the
/// violated one; readers validate first so users see messages with their field names.
class Slider final {
 public:
  /// `vertices_case`: a simple polygon of nonzero area, either orientation, in the
  /// case frame. `cof_case`: the center of friction in the case frame (nullopt: the
  /// area centroid). `support_case`: support region in the case frame (nullopt: the
  /// slider polygon). The COF must lie in the interior of the convex hull of the support
  /// region (on its boundary all support friction would act along one line).
  Slider(const std::vector<Vec2>& vertices_case, const std::optional<Vec2>& cof_case,
         const std::optional<SupportRegion>& support_case);

  /// What a reader asserts when it has validated a polygon slider itself (to name the
  /// offending field in its messages): `check_simple_polygon` accepts the vertices and a
  /// support polygon, and the COF lies in the interior of the support's convex hull.
  struct Validated {};
  /// The constructor above without repeating those checks (they cost a sort and a
  /// sweep of the vertices): `check` is check_simple_polygon(vertices_case), which
  /// found no defect (its orientation and hull are used); `cof_case` is the resolved
  /// COF (given, or the area centroid). The remaining checks (a support that is not
  /// the COF alone) still run. O(n) exact operations (the move to the slider frame).
  /// The vertices are taken over (moved to the slider frame in place).
  Slider(Validated, const PolygonCheck& check, std::vector<Vec2> vertices_case, const Vec2& cof_case,
         const std::optional<SupportRegion>& support_case);

  /// A disk slider with center `circle_case.center` (case frame) and a positive radius;
  /// the COF defaults to the center and must lie strictly inside the disk. Its support
  /// region is the disk; it has no vertices, hull or support polygon, and r2() is not
  /// defined for it (throws).
  ///
  /// Polygon construction costs O(n log n) (validation and hull, filtered predicates)
  /// plus O(n) exact operations (the centroid and the move to the slider frame).
  Slider(const Circle& circle_case, const std::optional<Vec2>& cof_case);

  /// The disk (slider frame), for a disk slider.
  const std::optional<Circle>& circle() const { return circle_; }

  /// Polygon vertices in input order, slider frame. Edge i joins vertices i and i+1.
  const std::vector<Vec2>& vertices() const { return support_is_slider_ ? support_.vertices : vertices_; }
  /// Whether the input order is counterclockwise.
  bool counterclockwise() const { return ccw_; }
  /// The convex hull, counterclockwise, as indices of vertices() (the hull of a large
  /// convex polygon is all of it: it is not copied).
  const std::vector<std::size_t>& hull_indices() const { return hull_; }
  /// Hull vertex k (0 <= k < hull_indices().size()), slider frame.
  const Vec2& hull_vertex(std::size_t k) const { return vertices()[hull_[k]]; }
  /// The COF in the case frame (the slider frame's origin).
  const Vec2& cof_case() const { return cof_case_; }
  /// Support region, slider frame.
  const SupportRegion& support() const { return support_; }
  /// Squared distance from the COF to the farthest support point, r^2. Exact.
  /// Polygon sliders only (for a disk it is irrational in general; throws).
  const Rational& r2() const;

  /// Minimum of d . x over the support region (attained at a vertex or point). Exact;
  /// O(n) floating-point operations and a few exact ones (extreme_points).
  Rational support_min(const Vec2& d) const;
  /// Maximum of d . x over the support region. Exact; O(n), as support_min.
  Rational support_max(const Vec2& d) const;
  /// Indices into support().vertices of a minimiser and a maximiser of d . x. O(n).
  Extremes support_extremes(const Vec2& d) const;
  /// Minimum and maximum of d . x over the slider polygon itself. Exact; O(n).
  Rational slider_min(const Vec2& d) const;
  Rational slider_max(const Vec2& d) const;

  /// Double enclosures of vertices() and of support().vertices (same order), for
  /// filtered scans and for drawing (their values are to_double of the coordinates).
  const std::vector<ApproxPoint>& vertices_approx() const {
    return support_is_slider_ ? support_approx_ : vertices_approx_;
  }
  const std::vector<ApproxPoint>& support_approx() const { return support_approx_; }

  /// Inward normal (perp of the edge vector, oriented into the slider) of polygon
  /// edge i. Precondition: 0 <= i < n (throws).
  Vec2 edge_inward_normal(int i) const;

  /// The hull edge whose closed segment contains both points (slider frame), if any.
  /// Exact; O(h) filtered orientation tests.
  std::optional<HullEdge> hull_edge_containing(const Vec2& p, const Vec2& q) const;

  /// Converts a case-frame point to the slider frame (subtracts the COF).
  Vec2 to_slider_frame(const Vec2& p_case) const { return p_case - cof_case_; }

 private:
  // The polygon constructors' common part; `check`: the vertices' check, when the
  // caller validated the polygons and the COF's place (Validated).
  void build(std::vector<Vec2> vertices_case, const Vec2& cof_case,
             const std::optional<SupportRegion>& support_case, const PolygonCheck* check);
  // With the default support the polygon's vertices are kept once, in support_.
  bool support_is_slider_ = false;
  std::vector<Vec2> vertices_;
  bool ccw_ = true;
  std::vector<std::size_t> hull_;
  std::vector<ApproxPoint> vertices_approx_, support_approx_;
  Vec2 cof_case_;
  SupportRegion support_;
  Rational r2_;
  std::optional<Circle> circle_;
};

}  // namespace pushcert
