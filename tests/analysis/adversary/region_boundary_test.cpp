#define BOOST_TEST_MODULE region_boundary
#include <boost/test/unit_test.hpp>

// The certified region by the boundary method and the compact choice of its extreme
// directions: section areas worked by hand, the choice on a regular octagon of centers,
// the region of the square against the reference map (coverage, extreme directions each
// Stable's or certified outside the strip, at most max_directions), determinism over
// thread counts, and seeded random sliders whose boundary regions are checked the same
// way against their maps.

#include <cmath>
#include <vector>

#include "analysis/adversary/certified_region.h"
#include "analysis/adversary/compact_region.h"
#include "analysis/adversary/envelope.h"
#include "geometry/random_polygon.h"
#include "geometry/seeded_random.h"
#include "geometry/velocity.h"
#include "tests/support/adversary_shapes.h"

using namespace pushcert;
using pushcert::test::q;

namespace {

EnlargeOptions reference(int grid) {
  EnlargeOptions o;
  o.method = RegionMethod::kReferenceMap;
  o.max_directions = 0;
  o.map.grid = grid;
  o.map.samples = 2000;
  o.map.translations = 24;
  return o;
}

// What every region must satisfy: each extreme direction is a ray of Stable's cone or
// has a certificate, outside Theorem 4's strip and outside Stable's cone; Stable's cone
// lies inside the region; at most max_directions of them.
void check_region(const Slider& slider, const StableRegion& stable, const CertifiedRegion& r, std::size_t max) {
  BOOST_TEST(r.extreme.size() <= std::max(max, stable.cone.rays().size()));
  std::vector<Vec3> rays;
  for (const RegionDirection& d : r.extreme) {
    rays.push_back(d.v);
    if (!d.envelope) {
      BOOST_TEST(stable.cone.contains(d.v));
    } else {
      BOOST_TEST(outside_theorem4_strip(slider, stable, d.v));
      BOOST_TEST(!stable.cone.contains(d.v));
      BOOST_TEST((d.envelope->v == d.v || primitive(d.envelope->v) == d.v));
    }
  }
  if (rays.empty()) return;
  const PolyhedralCone cone = PolyhedralCone::FromGenerators(rays);
  for (const Vec3& ray : stable.cone.rays()) BOOST_TEST(cone.contains(ray));
  // The found cone holds the kept one.
  const PolyhedralCone found = found_cone(r);
  for (const Vec3& ray : rays) BOOST_TEST(found.contains(ray));
}

}  // namespace

BOOST_AUTO_TEST_CASE(SectionAreasWorkedByHand) {
  const MapWindow w{q(-2), q(-2), q(4)};
  // Rotations ccw about the unit square's corners: the ccw section is that square.
  std::vector<Vec3> g;
  for (const Vec2& c : {Vec2{q(0), q(0)}, Vec2{q(1), q(0)}, Vec2{q(1), q(1)}, Vec2{q(0), q(1)}})
    g.push_back(rotation_about(c, q(1)));
  BOOST_TEST(section_area(g, w) == 1.0, boost::test_tools::tolerance(1e-12));
  // Clipped by the window: the square [1, 3]^2 keeps its quarter [1, 2]^2.
  std::vector<Vec3> far;
  for (const Vec2& c : {Vec2{q(1), q(1)}, Vec2{q(3), q(1)}, Vec2{q(3), q(3)}, Vec2{q(1), q(3)}})
    far.push_back(rotation_about(c, q(1)));
  BOOST_TEST(section_area(far, w) == 1.0, boost::test_tools::tolerance(1e-12));
  // Two generators span a plane: no area.
  BOOST_TEST(section_area({g[0], g[1]}, w) == 0.0);
  // Both senses: cw about (0, 0) and (1, 0) with ccw about (0, 1): the ccw section is
  // unbounded (combinations a v_ccw - b v_cw with a > b), clipped to the window.
  const double both = section_area({rotation_about({q(0), q(1)}, q(1)), rotation_about({q(0), q(0)}, q(-1)),
                                    rotation_about({q(1), q(0)}, q(-1))},
                                   w);
  BOOST_TEST(both > 0.5);
}

BOOST_AUTO_TEST_CASE(TheChoiceOnARegularOctagonTakesAlternateVertices) {
  // Centers on a regular octagon of radius 1 (to 1e-9), ccw: four of them cover at most
  // the inscribed square (2 r^2), the whole octagon is 2 sqrt(2) r^2.
  const MapWindow w{q(-2), q(-2), q(4)};
  std::vector<Vec3> cand;
  for (int k = 0; k < 8; ++k) {
    const double a = M_PI * k / 4;
    const Vec2 c{Rational(std::round(std::cos(a) * 1e9)) / Rational(1000000000),
                 Rational(std::round(std::sin(a) * 1e9)) / Rational(1000000000)};
    cand.push_back(rotation_about(c, q(1)));
  }
  const CompactChoice four = choose_extreme_directions({}, cand, w, 4);
  BOOST_TEST(four.chosen.size() == 4u);
  BOOST_TEST(four.area_all == 2 * std::sqrt(2.0), boost::test_tools::tolerance(1e-6));
  BOOST_TEST(four.area_chosen == 2.0, boost::test_tools::tolerance(1e-6));
  // Alternate vertices: the chosen indices have one parity.
  for (std::size_t i : four.chosen) BOOST_TEST(i % 2 == four.chosen[0] % 2);
  // Room for all: all; no room beyond Stable's rays: none.
  BOOST_TEST(choose_extreme_directions({}, cand, w, 0).chosen.size() == 8u);
  BOOST_TEST(choose_extreme_directions({}, cand, w, 8).kept() == 1.0);
  BOOST_TEST(choose_extreme_directions({cand[0], cand[1]}, cand, w, 2).chosen.empty());
}

BOOST_AUTO_TEST_CASE(TheSquaresBoundaryRegionCoversTheMapsCertifiedSet) {
  const test::Square s;
  EnlargeOptions o;  // the defaults: boundary method, 12 directions
  const CertifiedRegion r = certified_region(s.slider, s.region, o);
  BOOST_TEST((r.method == RegionMethod::kBoundary));
  BOOST_TEST(r.map.grid == 0);
  BOOST_TEST(!r.probes.empty());
  BOOST_TEST(r.extreme.size() == 12u);
  BOOST_TEST(r.found.size() > r.extreme.size());
  check_region(s.slider, s.region, r, 12);
  BOOST_TEST(r.area_kept >= 0.95 * r.area_found);
  // Against the map (40 x 40): the boundary region's cone covers nearly all of the
  // map's not-refuted set, and no refuted direction.
  const CertifiedRegion ref = certified_region(s.slider, s.region, reference(40));
  const RegionCoverage all = coverage(ref, found_cone(r));
  const RegionCoverage kept = coverage(ref, certified_cone(r));
  BOOST_TEST(all.share() >= ref.share_certified() - 0.02);
  BOOST_TEST(kept.share() >= 0.95 * all.share());
  BOOST_TEST(all.refuted_inside == 0u);
  // The map region's own cone is a negative control of the measure: Stable's cone alone
  // covers about a third of the set.
  BOOST_TEST(coverage(ref, s.region.cone).share() < 0.5);
}

BOOST_AUTO_TEST_CASE(OneThreadOrTwoGiveTheSameBoundaryRegion) {
  const test::OffsetRectangle rect;
  const StableRegion region = stable(rect.slider, rect.contact, q(1));
  EnlargeOptions one, two;
  one.map.threads = 1;
  two.map.threads = 2;
  const CertifiedRegion a = certified_region(rect.slider, region, one);
  const CertifiedRegion b = certified_region(rect.slider, region, two);
  BOOST_TEST_REQUIRE(a.probes.size() == b.probes.size());
  for (std::size_t i = 0; i < a.probes.size(); ++i) {
    BOOST_TEST((a.probes[i].center == b.probes[i].center));
    BOOST_TEST((a.probes[i].cls == b.probes[i].cls));
  }
  BOOST_TEST_REQUIRE(a.extreme.size() == b.extreme.size());
  for (std::size_t i = 0; i < a.extreme.size(); ++i) BOOST_TEST((a.extreme[i].v == b.extreme[i].v));
}

BOOST_AUTO_TEST_CASE(MaxDirectionsIsRespectedAndZeroKeepsAll) {
  const test::Square s;
  for (const std::size_t max : {std::size_t{4}, std::size_t{6}, std::size_t{9}}) {
    EnlargeOptions o;
    o.max_directions = max;
    const CertifiedRegion r = certified_region(s.slider, s.region, o);
    BOOST_TEST(r.extreme.size() <= max);
    check_region(s.slider, s.region, r, max);
  }
  EnlargeOptions all;
  all.max_directions = 0;
  const CertifiedRegion r = certified_region(s.slider, s.region, all);
  BOOST_TEST(r.extreme.size() == r.found.size());
}

BOOST_AUTO_TEST_CASE(SeededRandomSlidersAgainstTheirMaps) {
  SeededRandom rng(20261222);
  std::size_t contacts = 0;
  for (int k = 0; k < 6; ++k) {
    const std::vector<Vec2> v = random_convex_polygon(rng, static_cast<int>(rng.between(3, 7)), 60);
    const Slider slider(v, std::nullopt, std::nullopt);
    const std::size_t e = static_cast<std::size_t>(rng.below(v.size()));
    const Vec2 a = slider.to_slider_frame(v[e]), b = slider.to_slider_frame(v[(e + 1) % v.size()]);
    const Vec2 inward{-(b.y - a.y), b.x - a.x};
    const Rational mu = q(static_cast<long>(rng.between(1, 4)), 4);
    const StableRegion region = stable(slider, make_line_contact(a, b, inward), mu);
    if (region.composite.cone.empty()) continue;
    ++contacts;
    const CertifiedRegion r = certified_region(slider, region, EnlargeOptions{});
    check_region(slider, region, r, 12);
    const CertifiedRegion ref = certified_region(slider, region, reference(40));
    const RegionCoverage all = coverage(ref, found_cone(r));
    BOOST_TEST_MESSAGE("random slider " << k << ": map share " << ref.share_certified() << ", boundary region covers "
                                        << all.share() << ", " << r.extreme.size() << " of " << r.found.size()
                                        << " directions");
    // At a 40 x 40 map the cells are coarse: within 0.05 of the map's share.
    BOOST_TEST(all.share() >= ref.share_certified() - 0.05);
  }
  BOOST_TEST(contacts >= 4u);
}
