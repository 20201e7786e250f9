#define BOOST_TEST_MODULE envelope
#include <boost/test/unit_test.hpp>

// Envelope certificates and the certified region (analysis/adversary/envelope.h,
// certified_region.h): hand-derived answers on the 2x2 square (Stable's ccw apex at
// (-3, 0); the ccw rotation about (-3/2, 0) refuted by the two far corners), every
// refuted map cell left without a certificate (each has an exact witness, so a
// certificate there would be a proof of something false), seeded random distributions
// that never push a certified direction's facet value below its bound, the covers
// re-checked on a dense sample of the support (with a control that the sample catches a
// wrong bound), and the region's invariants: Stable inside it, its extreme directions
// generating every certified cell, the same result for one thread and two.

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "analysis/adversary/certified_region.h"
#include "analysis/adversary/envelope.h"
#include "analysis/adversary/slack_facets.h"
#include "analysis/adversary/support_distribution.h"
#include "geometry/polygon.h"
#include "geometry/polyhedral_cone.h"
#include "geometry/velocity.h"
#include "tests/support/adversary_shapes.h"

using namespace pushcert;
using pushcert::test::OffsetRectangle;
using pushcert::test::q;
using pushcert::test::Square;

namespace {

// The facet value n . g(x) of a unit mass at x, in long double (x != c).
long double facet_value(const Vec3& n, const Vec3& v, long double x, long double y) {
  const long double vx = to_double(v.x), vy = to_double(v.y), w = to_double(v.z);
  const long double ux = vx - w * y, uy = vy + w * x;
  const long double r = std::sqrt(ux * ux + uy * uy);
  return (to_double(n.x) * ux + to_double(n.y) * uy + to_double(n.z) * (x * uy - y * ux)) / r;
}

// The smallest h = n . g - alpha - beta . x of a facet over a dense grid of the support
// polygon (points in or on it, decided exactly), skipping the rotation center.
long double dense_minimum(const Slider& slider, const Vec3& v, const EnvelopeFacet& f, int per_side) {
  const std::vector<Vec2>& poly = slider.support().vertices;
  const BoundingBox bb = bounding_box(poly);
  const Vec2 c = rotation_center(v);
  long double lo = 1e300;
  for (int i = 0; i <= per_side; ++i)
    for (int j = 0; j <= per_side; ++j) {
      const Vec2 p{bb.xlo + Rational(i) * (bb.xhi - bb.xlo) / Rational(per_side),
                   bb.ylo + Rational(j) * (bb.yhi - bb.ylo) / Rational(per_side)};
      if (p == c || locate_in_polygon(poly, p) == Location::kOutside) continue;
      const long double x = to_double(p.x), y = to_double(p.y);
      const long double h = facet_value(f.normal, v, x, y) - to_double(f.alpha) - to_double(f.beta.x) * x -
                            to_double(f.beta.y) * y;
      lo = std::min(lo, h);
    }
  return lo;
}

// The reference method (the map) at a small grid.
EnlargeOptions small(int grid, int threads = 2) {
  EnlargeOptions o;
  o.method = RegionMethod::kReferenceMap;
  o.max_directions = 0;
  o.map.grid = grid;
  o.map.samples = 1500;
  o.map.translations = 24;
  o.map.threads = threads;
  return o;
}

}  // namespace

BOOST_AUTO_TEST_CASE(HandDerivedDirectionsOfTheSquare) {
  const Square s;
  EnvelopeCertifier certifier(s.slider, s.region);
  EnvelopeFailure why = EnvelopeFailure::kNone;
  // Translations are decided exactly elsewhere.
  BOOST_TEST(!certifier.certify(Vec3{q(0), q(1), q(0)}, &why));
  BOOST_TEST((why == EnvelopeFailure::kTranslation));
  // The ccw rotation about (-3/2, 0) is refuted by two corners of the square with weight
  // 1/2 each (docs/adversary.md), so no certificate may exist.
  BOOST_TEST(!certifier.certify(rotation_about({q(-3, 2), q(0)}, q(1)), &why));
  BOOST_TEST((why != EnvelopeFailure::kNone));
  // Stable's ccw apex (-3, 0) and a center far along the same axis: certified, outside
  // Theorem 4's strip (x < -1 for ccw centers of the bottom edge).
  for (const Vec2& c : {Vec2{q(-3), q(0)}, Vec2{q(-30), q(0)}}) {
    const Vec3 v = rotation_about(c, q(1));
    const auto cert = certifier.certify(v, &why);
    BOOST_TEST_REQUIRE(cert.has_value());
    BOOST_TEST((why == EnvelopeFailure::kNone));
    BOOST_TEST(cert->facets.size() == s.facets.normals.size());
    for (const EnvelopeFacet& f : cert->facets) {
      BOOST_TEST(sign(f.alpha) >= 0);
      BOOST_TEST(f.leaves >= 1u);
    }
    BOOST_TEST(outside_theorem4_strip(s.slider, s.region, v));
  }
  // (-5/2, 0): outside Stable's region (its apex is at -3), inside the not-refuted
  // wedge that begins near (-2.1, 0): a direction Stable misses, certified.
  const Vec3 missed = rotation_about({q(-5, 2), q(0)}, q(1));
  BOOST_TEST(!s.region.cone.contains(missed));
  BOOST_TEST(certifier.certify(missed).has_value());
  BOOST_TEST(outside_theorem4_strip(s.slider, s.region, missed));
  // The same center in the cw sense lies on a's side: outside the strip only for ccw.
  BOOST_TEST(!outside_theorem4_strip(s.slider, s.region, rotation_about({q(-5, 2), q(0)}, q(-1))));
}

BOOST_AUTO_TEST_CASE(RefutedCellsNeverGetACertificateAndCertifiedOnesHoldOnTheSupport) {
  const OffsetRectangle r;
  const StableRegion region = stable(r.slider, r.contact, q(1));
  const ConservatismMap map = conservatism_map(r.slider, region, small(30).map);
  EnvelopeCertifier certifier(r.slider, region);
  std::size_t refuted = 0, certified = 0, checked_dense = 0;
  long double worst = 1e300;
  for (const auto* cells : {&map.ccw, &map.cw}) {
    for (const MapCell& c : *cells) {
      const auto cert = certifier.certify(c.v);
      if (c.refuted) {
        ++refuted;
        BOOST_TEST(!cert.has_value(), "a refuted direction got a certificate");
        continue;
      }
      if (!cert) continue;
      ++certified;
      if (certified % 7 == 0) {
        ++checked_dense;
        for (const EnvelopeFacet& f : cert->facets) worst = std::min(worst, dense_minimum(r.slider, c.v, f, 60));
      }
    }
  }
  BOOST_TEST(refuted > 1000u);
  BOOST_TEST(certified > 100u);
  BOOST_TEST(checked_dense > 10u);
  BOOST_TEST(worst >= -1e-12L);
}

BOOST_AUTO_TEST_CASE(TheDenseSampleCatchesAWrongBound) {
  // The control of the dense check above: the affine bound raised by a tenth above a
  // certified facet's smallest value is caught.
  const Square s;
  EnvelopeCertifier certifier(s.slider, s.region);
  const Vec3 v = rotation_about({q(-5, 2), q(0)}, q(1));
  const auto cert = certifier.certify(v);
  BOOST_TEST_REQUIRE(cert.has_value());
  bool caught = false;
  for (EnvelopeFacet f : cert->facets) {
    const long double m = dense_minimum(s.slider, v, f, 60);
    BOOST_TEST(m >= -1e-12L);
    f.alpha = Rational(static_cast<double>(m)) + q(1, 10);
    caught = caught || dense_minimum(s.slider, v, f, 60) < 0;
  }
  BOOST_TEST(caught);
}

BOOST_AUTO_TEST_CASE(RandomDistributionsRespectTheBounds) {
  // Seeded: three random support points whose triangle holds the COF, weighted by the
  // COF's barycentric coordinates: n . f(v) = sum m_i n . g(x_i) >= alpha for every
  // certified direction and facet.
  const OffsetRectangle r;
  const StableRegion region = stable(r.slider, r.contact, q(1));
  const ConservatismMap map = conservatism_map(r.slider, region, small(16).map);
  EnvelopeCertifier certifier(r.slider, region);
  std::mt19937 rng(20261220);
  const std::vector<Vec2>& poly = r.slider.support().vertices;
  const BoundingBox bb = bounding_box(poly);
  std::uniform_real_distribution<double> ux(to_double(bb.xlo), to_double(bb.xhi)), uy(to_double(bb.ylo), to_double(bb.yhi));
  std::size_t directions = 0, distributions = 0;
  long double worst = 1e300;
  for (const MapCell& c : map.ccw) {
    if (c.refuted) continue;
    const auto cert = certifier.certify(c.v);
    if (!cert) continue;
    ++directions;
    for (int trial = 0; trial < 300; ++trial) {
      long double px[3], py[3];
      for (int i = 0; i < 3; ++i) {
        for (;;) {
          const Vec2 p{Rational(ux(rng)), Rational(uy(rng))};
          if (locate_in_polygon(poly, p) == Location::kOutside) continue;
          px[i] = to_double(p.x);
          py[i] = to_double(p.y);
          break;
        }
      }
      // Barycentric coordinates of the origin.
      const long double d = (px[1] - px[0]) * (py[2] - py[0]) - (px[2] - px[0]) * (py[1] - py[0]);
      if (std::fabs(d) < 1e-9L) continue;
      const long double l1 = ((-px[0]) * (py[2] - py[0]) - (px[2] - px[0]) * (-py[0])) / d;
      const long double l2 = ((px[1] - px[0]) * (-py[0]) - (-px[0]) * (py[1] - py[0])) / d;
      const long double m[3] = {1 - l1 - l2, l1, l2};
      if (m[0] < 0 || m[1] < 0 || m[2] < 0) continue;
      ++distributions;
      for (const EnvelopeFacet& f : cert->facets) {
        long double value = 0;
        for (int i = 0; i < 3; ++i) value += m[i] * facet_value(f.normal, c.v, px[i], py[i]);
        worst = std::min(worst, value - static_cast<long double>(to_double(f.alpha)));
      }
    }
  }
  BOOST_TEST(directions > 10u);
  BOOST_TEST(distributions > 500u);
  BOOST_TEST(worst >= -1e-12L);
}

BOOST_AUTO_TEST_CASE(TheRegionHoldsStableAndIsGeneratedByItsExtremeDirections) {
  const Square s;
  const CertifiedRegion region = certified_region(s.slider, s.region, small(40));
  BOOST_TEST(region.directions == region.map.directions);
  BOOST_TEST(region.certified + region.strip + region.undecided + region.refuted == region.directions);
  BOOST_TEST(region.refuted == region.map.refuted);
  BOOST_TEST(region.stable == region.map.stable);
  // Stable misses part of the not-refuted set of the square (the map's share is about
  // a third); the certified region is strictly larger than Stable's.
  BOOST_TEST(region.certified > region.stable);
  BOOST_TEST(region.share_certified() >= 0.95);
  BOOST_TEST_REQUIRE(!region.extreme.empty());
  std::vector<Vec3> rays;
  for (const RegionDirection& d : region.extreme) {
    rays.push_back(d.v);
    if (!d.envelope) {
      BOOST_TEST(s.region.cone.contains(d.v));
    } else {
      BOOST_TEST(outside_theorem4_strip(s.slider, s.region, d.v));
      BOOST_TEST(!s.region.cone.contains(d.v));
    }
  }
  const PolyhedralCone cone = PolyhedralCone::FromGenerators(rays);
  for (const Vec3& r : s.region.cone.rays()) BOOST_TEST(cone.contains(r));
  std::size_t inside = 0;
  for (const auto& [cells, cls] : {std::pair{&region.map.ccw, &region.ccw}, std::pair{&region.map.cw, &region.cw}})
    for (std::size_t i = 0; i < cells->size(); ++i)
      if ((*cls)[i] == RegionClass::kCertified || (*cls)[i] == RegionClass::kStable) {
        BOOST_TEST(cone.contains((*cells)[i].v));
        ++inside;
      }
  const std::size_t translations =
      static_cast<std::size_t>(std::count(region.translations.begin(), region.translations.end(), RegionClass::kStable));
  BOOST_TEST(inside + translations == region.certified);
}

BOOST_AUTO_TEST_CASE(OneThreadOrTwoGiveTheSameRegion) {
  const OffsetRectangle r;
  const StableRegion region = stable(r.slider, r.contact, q(1));
  const CertifiedRegion one = certified_region(r.slider, region, small(24, 1));
  const CertifiedRegion two = certified_region(r.slider, region, small(24, 2));
  BOOST_TEST((one.ccw == two.ccw));
  BOOST_TEST((one.cw == two.cw));
  BOOST_TEST_REQUIRE(one.extreme.size() == two.extreme.size());
  for (std::size_t i = 0; i < one.extreme.size(); ++i) {
    BOOST_TEST((one.extreme[i].v == two.extreme[i].v));
    BOOST_TEST_REQUIRE(one.extreme[i].envelope.has_value() == two.extreme[i].envelope.has_value());
    if (!one.extreme[i].envelope) continue;
    const auto& a = one.extreme[i].envelope->facets;
    const auto& b = two.extreme[i].envelope->facets;
    BOOST_TEST_REQUIRE(a.size() == b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      BOOST_TEST(a[k].tree == b[k].tree);
      BOOST_TEST((a[k].beta == b[k].beta));
    }
  }
}
