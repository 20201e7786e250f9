#pragma once
// The support-distribution adversary (docs/adversary.md): its three layers together.
//
// For a line contact with composite friction cone F = {f : n_k . f >= 0} and a velocity
// direction v (slider frame, origin at the COF), the adversary looks for a support
// distribution, inside the support region and with its center of friction exactly at
// the origin, whose pusher wrench f(v) (analysis/adversary/support_distribution.h) lies outside F.
// The slack of f is min_k n_k . f / |n_k| (unit facet normals, unit total weight);
// negative slack means sticking is impossible for that distribution, so v is not a
// stable pushing direction.
//
// Three layers:
//  - discrete: support restricted to a sample; for fixed v the wrench is linear in
//    the weights, and per facet the problem min c.m s.t. sum m = 1, sum m x = 0, m >= 0
//    is an LP with three equality rows. Its value is the lower convex envelope of the
//    lifted points (x_j, c_j) at the origin; its dual has three variables. Solved by a
//    dedicated revised simplex on the 3x3 basis (analysis/adversary/origin_lp.h), per
//    facet and direction by analysis/adversary/discrete_adversary.h.
//  - continuous: three point masses suffice (Caratheodory); NLopt's global ISRES over
//    their positions (weights = barycentric coordinates of the origin), then Ipopt
//    local refinement with exact first and second derivatives
//    (analysis/adversary/continuous_search.h).
//  - exact: a candidate is rationalised, its weights solved exactly so that its COF is
//    exactly the origin, its points checked exactly against the support region, and the
//    sign of each facet value decided exactly (analysis/adversary/exact_witness.h).
//    Only a witness passing this check refutes; no solver status is trusted.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "analysis/adversary/discrete_adversary.h"
#include "analysis/adversary/exact_witness.h"
#include "analysis/adversary/support_distribution.h"
#include "geometry/composite_friction_cone.h"
#include "geometry/exact.h"
#include "geometry/slider.h"

namespace pushcert {

/// Search settings.
struct ProbeOptions {
  std::size_t samples = 4000;     ///< support sample size for the discrete LP
  int global_evaluations = 20000; ///< NLopt ISRES budget (0: no continuous search)
  unsigned seed = 1;
  bool refine = true;             ///< Ipopt local refinement
};

/// The adversary's verdict for one (contact, direction).
struct ProbeResult {
  bool refuted = false;
  double slack = 0;            ///< best (smallest) slack found, double
  double discrete_bound = 0;   ///< the discrete LP's value over the sample
  /// refuted: the exactly verified witness (weights sum to 1). not_refuted: the best
  /// exactly admissible distribution found (its slack is >= 0 exactly, or undecided).
  std::vector<PointMass> witness;
  std::optional<std::size_t> facet;  ///< refuted: the violated facet of F
  std::string source;          ///< "discrete", "global" or "refined": where the witness came from
  std::size_t sample_size = 0;
};

/// The exact layer only, on a discrete result already computed for `v` (by
/// discrete.solve): the LP vertex (or a repaired neighbour) is checked exactly. Used by
/// the map, which solves its LPs in parallel first. `in_region`, if given, must be
/// sample_in_region(discrete.sample(), region): sample points it marks are not located
/// in the region again (the others are, as without it). Throws std::invalid_argument if
/// its size differs from the sample's.
ProbeResult verify_discrete(const DiscreteAdversary& discrete, const SupportRegion& region, const Vec3& v,
                            const DiscreteAdversary::Result& d, const std::vector<char>* in_region = nullptr);

/// Runs the discrete, continuous and exact layers for `v` against the contact with
/// composite friction cone F, support region of `slider`. Precondition: v nonzero.
ProbeResult probe(const Slider& slider, const CompositeFrictionCone& F, const Vec3& v,
                  const ProbeOptions& options = {});

/// The same with a prepared discrete adversary (its sample and facets; reused across
/// directions by the campaign and the map).
ProbeResult probe(DiscreteAdversary& discrete, const SupportRegion& region, const Vec3& v,
                  const ProbeOptions& options);

}  // namespace pushcert
