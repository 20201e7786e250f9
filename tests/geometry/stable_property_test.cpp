#define BOOST_TEST_MODULE stable_property
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "geometry/polygon.h"
#include "geometry/stable.h"

// Seeded property tests of Stable on random polygons, contacts and friction
// coefficients. Each property is a statement of the paper (Section 3.3.1) or of the
// construction (docs/stable.md).

using namespace pushcert;

namespace {

struct Instance {
  std::vector<Vec2> polygon;  // case frame
  Slider slider;
  LineContact contact;  // slider frame
  Rational mu;
};

// A random simple polygon: star-shaped about the origin, vertices at increasing
// angles with integer coordinates (rounded), kept when simple.
std::vector<Vec2> random_polygon(std::mt19937& rng, bool convex) {
  std::uniform_int_distribution<int> count(3, 9);
  std::uniform_real_distribution<double> angle_jitter(0.15, 0.85);
  std::uniform_real_distribution<double> radius(4.0, 20.0);
  for (;;) {
    const int n = count(rng);
    std::vector<Vec2> pts;
    for (int i = 0; i < n; ++i) {
      const double t = 2 * M_PI * (i + angle_jitter(rng)) / n;
      const double r = radius(rng);
      pts.push_back({Rational(static_cast<long>(std::lround(r * std::cos(t)))),
                     Rational(static_cast<long>(std::lround(r * std::sin(t))))});
    }
    if (convex) pts = convex_hull(pts);
    if (check_simple_polygon(pts).defect == PolygonDefect::kNone) return pts;
  }
}

Instance random_instance(std::mt19937& rng) {
  std::bernoulli_distribution coin(0.5);
  const std::vector<Vec2> poly = random_polygon(rng, coin(rng));
  std::optional<Vec2> cof;
  if (coin(rng)) {
    // A random interior point of the convex hull: a strictly positive combination of
    // three distinct hull vertices (the hull has no collinear vertices).
    const std::vector<Vec2> h = convex_hull(poly);
    std::vector<std::size_t> idx(h.size());
    for (std::size_t k = 0; k < idx.size(); ++k) idx[k] = k;
    std::shuffle(idx.begin(), idx.end(), rng);
    std::uniform_int_distribution<int> w(1, 10);
    const Rational w1(w(rng)), w2(w(rng)), w3(w(rng));
    const Rational total = w1 + w2 + w3;
    cof = (w1 / total) * h[idx[0]] + (w2 / total) * h[idx[1]] + (w3 / total) * h[idx[2]];
  }
  Slider slider(poly, cof, std::nullopt);
  const std::vector<Vec2>& hull = slider.hull();
  std::uniform_int_distribution<std::size_t> edge(0, hull.size() - 1);
  const std::size_t e = edge(rng);
  const Vec2 p = hull[e], q = hull[(e + 1) % hull.size()];
  Vec2 from = p, to = q;
  if (coin(rng)) {  // a sub-segment [t0, t1] of the edge
    std::uniform_int_distribution<int> t(0, 12);
    int t0 = t(rng), t1 = t(rng);
    if (t0 == t1) t1 = t0 == 12 ? 0 : t0 + 1;
    from = p + Rational(t0, 12) * (q - p);
    to = p + Rational(t1, 12) * (q - p);
  }
  const Rational mus[] = {Rational(0), Rational(1, 10), Rational(1, 4), Rational(1, 2),
                          Rational(1), Rational(3, 2), Rational(7, 3)};
  std::uniform_int_distribution<int> mu(0, 6);
  return {poly, slider, make_line_contact(from, to, perp(q - p)), mus[mu(rng)]};
}

// A random positive combination of the region's rays.
Vec3 random_inner(std::mt19937& rng, const std::vector<Vec3>& rays) {
  std::uniform_int_distribution<int> w(1, 20);
  Vec3 v;
  for (const Vec3& r : rays) v = v + Rational(w(rng)) * r;
  return v;
}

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
