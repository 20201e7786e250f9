#include "geometry/stable.h"

#include <stdexcept>

#include "geometry/approx_vec.h"
#include "geometry/cone_kernel.h"

namespace pushcert {

const char* to_string(StableBand::Source s) {
  switch (s) {
    case StableBand::Source::kFrictionRight:
      return "friction_right";
    case StableBand::Source::kFrictionLeft:
      return "friction_left";
    case StableBand::Source::kEndpointA:
      return "endpoint_a";
    case StableBand::Source::kEndpointB:
      return "endpoint_b";
  }
  return "unknown";
}

std::string StableConstraint::label() const {
  const bool endpoint =
      source == StableBand::Source::kEndpointA || source == StableBand::Source::kEndpointB;
  const char* line = endpoint ? (from_high_line ? "bisector" : "tip_line")
                              : (from_high_line ? "high" : "low");
  return std::string(to_string(source)) + "." + line;
}

std::array<Vec3, 2> band_halfspaces(const Vec2& d, const Rational& low, const Rational& high,
                                    bool ccw_on_high_side) {
  const std::array<Vec3T<Rational>, 2> n = band_halfspace_normals(BandT<Rational>{{d.x, d.y}, low, high, ccw_on_high_side});
  return {Vec3{n[0].x, n[0].y, n[0].z}, Vec3{n[1].x, n[1].y, n[1].z}};
}

std::vector<StableConstraint> band_constraints(const StableBand& band) {
  const std::array<Vec3, 2> n = band_halfspaces(band.normal, band.low, band.high, band.ccw_on_high_side);
  return {{n[0], band.source, false}, {n[1], band.source, true}};
}

void set_constraints(StableRegion* region, std::vector<StableConstraint> constraints) {
  std::vector<Vec3> normals;
  for (const StableConstraint& c : constraints) normals.push_back(c.normal);
  region->constraints = std::move(constraints);
  region->cone = PolyhedralCone::FromHalfspaces(normals);
  region->irredundant = irredundant_halfspaces(normals, region->cone);
  region->extremal.clear();
  for (const Vec3& r : region->cone.rays()) {
    ExtremalDirection d{r, motion_kind(r), std::nullopt};
    if (d.kind != MotionKind::kTranslation) d.cor = rotation_center(r);
    region->extremal.push_back(d);
  }
}

std::vector<StableBand> stable_bands_for(const Slider& slider, const LineContact& contact, const Rational& mu) {
  if (sign(mu) < 0) throw std::invalid_argument("stable: mu must be >= 0");
  // Steps 1 and 2 (geometry/cone_kernel.h computes the bands for every number type).
  // Step 1: for a force along a friction-cone edge d, the rotation center lies in the
  // band perpendicular to d enclosing the support; centers beyond the right edge's
  // band on its low side (and beyond the left edge's band on its high side) turn
  // counterclockwise with every force strictly inside the angular limits.
  // Step 2: for a force through end point p, the rotation center lies between the
  // perpendicular bisector of COF-p (p . c = |p|^2/2) and the tip line
  // (p . c = -r^2). Counterclockwise centers must lie beyond a's bisector and beyond
  // b's tip line, so that the force passes right of a and left of b.
  // The friction bands need only the extremes of d . x over the support for the two
  // friction-cone edges d = n +- mu J^T n (the directions stable_bands uses): the
  // kernel gets the support points attaining them (found in O(n) by filtered scans),
  // which give the same minima and maxima as the whole support.
  const Vec2 tangent{mu * contact.normal.y, -(mu * contact.normal.x)};
  const Vec2 right = contact.normal + tangent, left = contact.normal - tangent;
  std::vector<Vec2T<Rational>> extremes;
  for (const Vec2& d : {right, left}) {
    const Extremes e = slider.support_extremes(d);
    for (std::size_t i : {e.min, e.max})
      extremes.push_back({slider.support().vertices[i].x, slider.support().vertices[i].y});
  }
  StableInputT<Rational> in;
  in.support = &extremes;
  in.r2 = slider.r2();
  in.a = {contact.a.x, contact.a.y};
  in.b = {contact.b.x, contact.b.y};
  in.normal = {contact.normal.x, contact.normal.y};
  in.mu = mu;
  std::array<BandT<Rational>, 4> bands = stable_bands(in);
  const auto same = [](const Vec2T<Rational>& u, const Vec2& v) { return u.x == v.x && u.y == v.y; };
  if (!same(bands[0].d, right) || !same(bands[1].d, left)) {
    // The kernel's friction directions are not the ones above: give it everything.
    std::vector<Vec2T<Rational>> support;
    for (const Vec2& x : slider.support().vertices) support.push_back({x.x, x.y});
    in.support = &support;
    bands = stable_bands(in);
  }
  using S = StableBand::Source;
  const S sources[4] = {S::kFrictionRight, S::kFrictionLeft, S::kEndpointA, S::kEndpointB};
  std::vector<StableBand> out;
  for (std::size_t k = 0; k < 4; ++k)
    out.push_back({sources[k], Vec2{bands[k].d.x, bands[k].d.y}, bands[k].low, bands[k].high,
                   bands[k].ccw_on_high_side});
  return out;
}


StableRegion stable(const Slider& slider, const LineContact& contact, const Rational& mu) {
  StableRegion region;
  region.contact = contact;
  region.mu = mu;
  region.r2 = slider.r2();
  region.bands = stable_bands_for(slider, contact, mu);

  // Step 3: the intersection.
  std::vector<StableConstraint> constraints;
  for (const StableBand& band : region.bands)
    for (const StableConstraint& c : band_constraints(band)) constraints.push_back(c);
  set_constraints(&region, std::move(constraints));
  region.composite = composite_friction_cone(contact, mu);
  // Theorem 4's strip as a band along the contact direction t = b - a: ccw centers
  // must satisfy t . c <= min over the slider of t . x (the same band algebra).
  // Each sign filtered in doubles, exact where the bound cannot decide it.
  const Vec2 t = contact.b - contact.a;
  for (const Vec3& n : band_halfspaces(t, slider.slider_min(t), slider.slider_max(t), false)) {
    const ApproxVec an = approx_vec(n);
    for (const Vec3& r : region.cone.rays()) {
      if (!region.outside_theorem4_strip) break;
      int s = filtered_dot_sign(an, approx_vec(r));
      if (s == kFilterUndecided) s = sign(dot(n, r));
      if (s < 0) region.outside_theorem4_strip = false;
    }
  }
  return region;
}

StableRegion with_tip_radius_shrunk(const StableRegion& region, const Rational& shrink) {
  StableRegion out = region;
  std::vector<StableConstraint> constraints;
  for (StableBand& b : out.bands) {
    if (b.source == StableBand::Source::kEndpointA || b.source == StableBand::Source::kEndpointB)
      b.low = b.low / shrink;
    for (const StableConstraint& c : band_constraints(b)) constraints.push_back(c);
  }
  set_constraints(&out, constraints);
  return out;
}

}  // namespace pushcert
