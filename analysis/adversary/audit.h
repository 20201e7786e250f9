#pragma once
// Auditing a claimed set of pushing directions: a region claimed by
// another tool or paper is searched for counterexamples with the adversary
// (analysis/adversary/probe.h): its extreme rays, its boundary and its interior.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "analysis/adversary/probe.h"
#include "geometry/composite_friction_cone.h"
#include "geometry/slider.h"

namespace pushcert {

/// A claimed region, slider frame, velocity convention of docs/conventions.md. Either
/// half-spaces (A, B, C) meaning A*vx + B*vy + C*w >= 0, or rotation-center polygons
/// per sense plus translation directions (any of the three may be empty).
struct ClaimedRegion {
  std::optional<std::vector<Vec3>> halfspaces;
  std::vector<Vec2> ccw_centers;   ///< polygon of counterclockwise rotation centers
  std::vector<Vec2> cw_centers;    ///< polygon of clockwise rotation centers
  std::vector<Vec2> translations;  ///< translation directions (dx, dy)
};

struct AuditOptions {
  std::size_t samples = 4000;   ///< support sample of the LP
  int boundary_per_face = 8;    ///< directions per boundary face (edge of a polygon, 2-face of a cone)
  int interior = 32;            ///< random interior directions
  unsigned seed = 1;
  /// Continuous search (NLopt, Ipopt) on the extreme rays and vertices, which the LP
  /// alone leaves to the sample's resolution.
  bool continuous_on_vertices = true;
};

/// One refuted direction.
struct AuditFinding {
  Vec3 v;
  std::string where;  ///< "extreme_ray", "boundary", "interior", "ccw_vertex", "translation", ...
  ProbeResult result;
};

struct AuditResult {
  std::size_t searched = 0;
  std::size_t extreme = 0, boundary = 0, interior = 0;  ///< directions searched per kind
  std::vector<AuditFinding> refuted;
  double smallest_slack = 0;  ///< over the directions that were not refuted
};

/// Searches the claim. Throws std::invalid_argument for a half-space claim that
/// contains a line, a polygon with fewer than 3 vertices, or a zero translation.
AuditResult audit_claim(const Slider& slider, const CompositeFrictionCone& F, const ClaimedRegion& claim,
                        const AuditOptions& options);

}  // namespace pushcert
