#pragma once
// The facets of a composite friction cone F as the adversary measures them: the slack of
// a pusher wrench f is min_k n_k . f / |n_k| over the unit inward facet normals n_k.
// Negative slack means that f lies outside F: sticking is impossible for the support
// distribution that demands f.

#include <vector>

#include "analysis/adversary/support_distribution.h"
#include "geometry/composite_friction_cone.h"
#include "geometry/exact.h"

namespace pushcert {

/// The facets of F: exact primitive inward normals and the same as unit doubles.
struct SlackFacets {
  std::vector<Vec3> normals;
  std::vector<Wrench> unit;
};

/// The half-spaces of F (facets for a full-dimensional cone; a pair of opposite
/// normals per equation otherwise). Throws std::invalid_argument for F = {0}.
SlackFacets slack_facets(const CompositeFrictionCone& F);

/// min_k unit_k . f (doubles).
double slack_of(const SlackFacets& facets, const Wrench& f);

}  // namespace pushcert
