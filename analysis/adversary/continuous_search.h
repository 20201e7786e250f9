#pragma once
// The adversary's continuous search. By Caratheodory's theorem three point masses
// suffice to reach any pusher wrench of a distribution with its COF at the origin, so
// the search runs over the positions of three points in the support's convex hull,
// their weights being the barycentric coordinates of the origin: NLopt's global ISRES
// first, then Ipopt's local refinement with exact first and second derivatives
// (hyper-dual numbers). Doubles throughout: the candidates are made exact and checked
// by analysis/adversary/exact_witness.h before anything is claimed.

#include <array>
#include <cstddef>
#include <limits>
#include <string>

#include "analysis/adversary/slack_facets.h"
#include "geometry/slider.h"

namespace pushcert {

/// Three point masses in doubles: points p = (x1, y1, x2, y2, x3, y3) (slider frame),
/// weights m, their slack and the search that found them.
struct ThreePointCandidate {
  std::array<double, 6> p{};
  std::array<double, 3> m{};
  double slack = std::numeric_limits<double>::infinity();
  std::string source;  ///< "discrete", "global" or "refined"
};

/// The slack of the three masses under the twist (vx, vy, w); *facet (if given) is set
/// to the facet attaining it.
double three_point_slack(const SlackFacets& facets, const std::array<double, 6>& p, const std::array<double, 3>& m,
                         double vx, double vy, double w, std::size_t* facet = nullptr);

/// The barycentric weights m[0..3) of the origin in the triangle p[0..6); false if the
/// triangle is degenerate. Doubles.
bool origin_barycentric(const double* p, double* m);

/// NLopt's ISRES over the three positions within the support's hull, from `start`,
/// with `evaluations` objective evaluations and the given seed. Returns `start` when
/// the best point found is not a valid candidate (degenerate or negative weights).
ThreePointCandidate global_search(const SupportRegion& region, const SlackFacets& facets, double vx, double vy,
                                  double w, const ThreePointCandidate& start, int evaluations, unsigned seed);

/// Ipopt's local refinement of `start` on the facet where its slack is smallest:
/// minimise sum_i m_i n . g(p_i) subject to sum m = 1, sum m p = 0, m >= 0 and each
/// point in the support's hull.
ThreePointCandidate refine_candidate(const SupportRegion& region, const SlackFacets& facets, double vx, double vy,
                                     double w, const ThreePointCandidate& start);

}  // namespace pushcert
