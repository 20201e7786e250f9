#include "analysis/adversary/audit.h"

#include <algorithm>
#include <limits>
#include <random>
#include <stdexcept>

#include "geometry/polygon.h"
#include "geometry/polyhedral_cone.h"
#include "geometry/velocity.h"

namespace pushcert {

namespace {

struct Direction {
  Vec3 v;
  std::string where;
  bool vertex;
};

// Directions of a rotation-center polygon for one sense: vertices, points along the
// edges, and random interior points (rejection in the bounding box, exact test).
void polygon_directions(const std::vector<Vec2>& poly, const Rational& w, const std::string& sense,
                        const AuditOptions& o, std::mt19937& rng, std::vector<Direction>* out) {
  if (poly.empty()) return;
  if (poly.size() < 3) throw std::invalid_argument(sense + " rotation-center polygon needs at least 3 vertices");
  for (const Vec2& c : poly) out->push_back({rotation_about(c, w), sense + "_vertex", true});
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % poly.size()];
    for (int k = 1; k <= o.boundary_per_face; ++k) {
      const Rational t = Rational(k) / Rational(o.boundary_per_face + 1);
      out->push_back({rotation_about(a + t * (b - a), w), sense + "_boundary", false});
    }
  }
  Rational xlo = poly[0].x, xhi = poly[0].x, ylo = poly[0].y, yhi = poly[0].y;
  for (const Vec2& p : poly) {
    xlo = std::min(xlo, p.x);
    xhi = std::max(xhi, p.x);
    ylo = std::min(ylo, p.y);
    yhi = std::max(yhi, p.y);
  }
  std::uniform_int_distribution<int> u(0, 1 << 16);
  int found = 0;
  for (int tries = 0; found < o.interior && tries < 50 * o.interior; ++tries) {
    const Vec2 c{xlo + (xhi - xlo) * Rational(u(rng), 1 << 16), ylo + (yhi - ylo) * Rational(u(rng), 1 << 16)};
    if (locate_in_polygon(poly, c) != Location::kInside) continue;
    out->push_back({rotation_about(c, w), sense + "_interior", false});
    ++found;
  }
}

}  // namespace

AuditResult audit_claim(const Slider& slider, const CompositeFrictionCone& F, const ClaimedRegion& claim,
                        const AuditOptions& options) {
  std::mt19937 rng(options.seed);
  std::vector<Direction> dirs;
  if (claim.halfspaces) {
    PolyhedralCone cone;
    try {
      cone = PolyhedralCone::FromHalfspaces(*claim.halfspaces);
    } catch (const std::invalid_argument&) {
      throw std::invalid_argument(
          "halfspaces: the claimed set contains a line (both v and -v); a set of pushing directions is a pointed "
          "cone");
    }
    const std::vector<Vec3>& rays = cone.rays();
    for (const Vec3& r : rays) dirs.push_back({r, "extreme_ray", true});
    if (cone.dimension() >= 2)
      for (std::size_t i = 0; i < rays.size(); ++i) {
        if (rays.size() == 2 && i == 1) break;
        const Vec3& a = rays[i];
        const Vec3& b = rays[(i + 1) % rays.size()];
        for (int k = 1; k <= options.boundary_per_face; ++k)
          dirs.push_back({Rational(k) * a + Rational(options.boundary_per_face + 1 - k) * b, "boundary", false});
      }
    std::uniform_int_distribution<int> wgt(1, 64);
    if (cone.dimension() == 3)
      for (int k = 0; k < options.interior; ++k) {
        Vec3 v;
        for (const Vec3& r : rays) v = v + Rational(wgt(rng)) * r;
        dirs.push_back({v, "interior", false});
      }
  }
  polygon_directions(claim.ccw_centers, Rational(1), "ccw", options, rng, &dirs);
  polygon_directions(claim.cw_centers, Rational(-1), "cw", options, rng, &dirs);
  for (const Vec2& t : claim.translations) {
    if (sign(t.x) == 0 && sign(t.y) == 0) throw std::invalid_argument("a translation direction is zero");
    dirs.push_back({Vec3{t.x, t.y, Rational(0)}, "translation", true});
  }

  DiscreteAdversary discrete(sample_support(slider.support(), options.samples), slack_facets(F));
  ProbeOptions lp_only;
  lp_only.samples = options.samples;
  lp_only.global_evaluations = 0;
  lp_only.refine = false;
  ProbeOptions thorough = lp_only;
  thorough.global_evaluations = 5000;
  thorough.refine = true;
  thorough.seed = options.seed;
  AuditResult out;
  out.smallest_slack = std::numeric_limits<double>::infinity();
  for (const Direction& d : dirs) {
    if (d.vertex) ++out.extreme;
    else if (d.where.find("interior") != std::string::npos) ++out.interior;
    else ++out.boundary;
    ++out.searched;
    const bool deep = d.vertex && options.continuous_on_vertices;
    const ProbeResult r = probe(discrete, slider.support(), d.v, deep ? thorough : lp_only);
    if (r.refuted) out.refuted.push_back({d.v, d.where, r});
    else out.smallest_slack = std::min(out.smallest_slack, r.slack);
  }
  return out;
}

}  // namespace pushcert
