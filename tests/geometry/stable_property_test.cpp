#define BOOST_TEST_MODULE stable_property
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "geometry/cone_kernel.h"
#include "geometry/polygon.h"
#include "geometry/stable.h"
#include "tests/support/random_sliders.h"

// Seeded property tests of Stable on random polygons, contacts and friction
// coefficients. Each property is a statement of the paper (Section 3.3.1) or of the
// construction (docs/stable.md).

using namespace pushcert;

namespace {

// Random instances (star-shaped integer polygons, convex or not; COF at the centroid or
// a random interior point of the hull; a whole hull edge or a sub-segment; mu from 0 to
// 7/3) and random interior directions: the shared generator.
using Instance = test::RandomInstance;
using test::random_inner;
using test::random_instance;

constexpr int kInstances = 400;

}  // namespace

BOOST_AUTO_TEST_CASE(EveryExtremalDirectionSatisfiesEveryHalfspace) {
  std::mt19937 rng(1);
  for (int i = 0; i < kInstances; ++i) {
    const Instance in = random_instance(rng);
    const StableRegion r = stable(in.slider, in.contact, in.mu);
    for (const ExtremalDirection& d : r.extremal) {
      for (const StableConstraint& c : r.constraints) BOOST_TEST(sign(dot(c.normal, d.v)) >= 0);
      // ...and is tight at two independent ones (it is a ray, not an interior point).
      std::vector<Vec3> tight;
      for (const StableConstraint& c : r.constraints)
        if (sign(dot(c.normal, d.v)) == 0) tight.push_back(c.normal);
      BOOST_TEST(rank(tight) >= 2);
    }
    // The irredundant half-spaces alone describe the same cone.
    std::vector<Vec3> kept;
    for (std::size_t k : r.irredundant) kept.push_back(r.constraints[k].normal);
    BOOST_TEST((PolyhedralCone::FromHalfspaces(kept).rays() == r.cone.rays()));
  }
}

BOOST_AUTO_TEST_CASE(RotationCentersLieOutsideTheStripOfTheorem4) {
  // Theorem 4: the lines perpendicular to the contact that enclose the slider.
  std::mt19937 rng(2);
  int rotations = 0;
  for (int i = 0; i < kInstances; ++i) {
    const Instance in = random_instance(rng);
    const StableRegion r = stable(in.slider, in.contact, in.mu);
    const Vec2 t = in.contact.b - in.contact.a;
    const Rational lo = in.slider.slider_min(t), hi = in.slider.slider_max(t);
    std::vector<Vec3> samples = r.cone.rays();
    for (int k = 0; k < 5 && !r.empty(); ++k) samples.push_back(random_inner(rng, r.cone.rays()));
    for (const Vec3& v : samples) {
      if (sign(v.z) == 0) continue;
      ++rotations;
      const Rational s = dot(t, rotation_center(v));
      BOOST_TEST((s <= lo || s >= hi));
    }
    BOOST_TEST(r.outside_theorem4_strip);  // the exact check over the whole cone agrees
  }
  BOOST_TEST(rotations > kInstances);  // the property was exercised
}

BOOST_AUTO_TEST_CASE(TranslationsInTheRegionAreExactlyThePureForcesOfF) {
  // "Stable ... finds all translations belonging to V_F": a translation is in the
  // region iff its pure force (vx, vy, 0) is in F.
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> c(-30, 30);
  int inside = 0;
  for (int i = 0; i < kInstances; ++i) {
    const Instance in = random_instance(rng);
    const StableRegion r = stable(in.slider, in.contact, in.mu);
    std::vector<Vec3> samples;
    for (const Vec3& v : r.cone.rays())
      if (sign(v.z) == 0) samples.push_back(v);
    for (int k = 0; k < 20; ++k) samples.push_back({Rational(c(rng)), Rational(c(rng)), Rational(0)});
    for (const Vec3& v : samples) {
      if (is_zero(v)) continue;
      const bool in_region = r.cone.contains(v);
      inside += in_region;
      BOOST_TEST(in_region == r.composite.cone.contains(v));
    }
  }
  BOOST_TEST(inside > 0);
}

BOOST_AUTO_TEST_CASE(TheRegionsShapeFollowsThePureForcesOfF) {
  // Section 3.3.1: no pure force in F gives no direction (Prop. 6); a pure force only
  // on the boundary gives a single translation; a pure force in the interior gives a
  // region with nonempty interior and a range of translations.
  std::mt19937 rng(4);
  int counts[3] = {0, 0, 0};
  for (int i = 0; i < 3 * kInstances; ++i) {
    const Instance in = random_instance(rng);
    const StableRegion r = stable(in.slider, in.contact, in.mu);
    int translations = 0;
    for (const Vec3& v : r.cone.rays()) translations += sign(v.z) == 0;
    switch (r.composite.pure_force) {
      case PureForce::kNone:
        ++counts[0];
        BOOST_TEST(r.empty());
        break;
      case PureForce::kBoundary:
        ++counts[1];
        BOOST_TEST(r.cone.rays().size() == 1u);
        BOOST_TEST(translations == 1);
        break;
      case PureForce::kInterior:
        ++counts[2];
        BOOST_TEST(r.cone.dimension() == 3);
        BOOST_TEST(translations == 2);
        break;
    }
  }
  BOOST_TEST_MESSAGE("none " << counts[0] << ", boundary " << counts[1] << ", interior " << counts[2]);
  BOOST_TEST(counts[0] > 0);
  BOOST_TEST(counts[1] > 0);
  BOOST_TEST(counts[2] > 0);
}

BOOST_AUTO_TEST_CASE(TheBandsFromTheSupportsExtremesAreTheBandsOfTheWholeSupport) {
  // stable() hands the kernel only the support points extreme along the two friction
  // edges; the kernel on the whole support must give the same four bands.
  std::mt19937 rng(424242);
  for (int k = 0; k < kInstances; ++k) {
    const Instance inst = random_instance(rng);
    std::vector<Vec2T<Rational>> support;
    for (const Vec2& x : inst.slider.support().vertices) support.push_back({x.x, x.y});
    StableInputT<Rational> in;
    in.support = &support;
    in.r2 = inst.slider.r2();
    in.a = {inst.contact.a.x, inst.contact.a.y};
    in.b = {inst.contact.b.x, inst.contact.b.y};
    in.normal = {inst.contact.normal.x, inst.contact.normal.y};
    in.mu = inst.mu;
    const std::array<BandT<Rational>, 4> full = stable_bands(in);
    const StableRegion r = stable(inst.slider, inst.contact, inst.mu);
    for (std::size_t b = 0; b < 4; ++b) {
      BOOST_TEST((r.bands[b].normal == Vec2{full[b].d.x, full[b].d.y}));
      BOOST_TEST((r.bands[b].low == full[b].low));
      BOOST_TEST((r.bands[b].high == full[b].high));
    }
    // Theorem 4's strip from the filtered scans is the exact extent of the slider.
    const Vec2 t = inst.contact.b - inst.contact.a;
    Rational lo = dot(inst.slider.vertices()[0], t), hi = lo;
    for (const Vec2& x : inst.slider.vertices()) {
      lo = std::min(lo, dot(x, t));
      hi = std::max(hi, dot(x, t));
    }
    BOOST_TEST((inst.slider.slider_min(t) == lo));
    BOOST_TEST((inst.slider.slider_max(t) == hi));
  }
}
