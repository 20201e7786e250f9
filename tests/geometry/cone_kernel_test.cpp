#define BOOST_TEST_MODULE cone_kernel
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "geometry/cone_kernel.h"
#include "geometry/polygon.h"
#include "geometry/stable.h"

// The number-type-generic kernel: the Bounded filter's enclosures are sound (checked
// exactly in rationals), its certain signs are the exact signs, it says "uncertain"
// where it must, and the kernel in Rational reproduces Stable's cone.

using namespace pushcert;

namespace {

// |exact - b.value| <= b.error, decided in rationals.
bool encloses(const Bounded& b, const Rational& exact) {
  if (!std::isfinite(b.value()) || !std::isfinite(b.error())) return true;  // claims nothing certain
  Rational d = exact - Rational(b.value());
  if (sign(d) < 0) d = -d;
  return !(Rational(b.error()) < d);
}

Rational random_rational(std::mt19937& rng) {
  std::uniform_int_distribution<long> num(-1000000, 1000000), den(1, 999983);
  return Rational(num(rng), den(rng));
}

Vec3T<Bounded> bounded(const Vec3& v) { return from_rational<Bounded>(v); }

}  // namespace

BOOST_AUTO_TEST_CASE(conversions_are_exact_where_they_can_be) {
  BOOST_TEST(Bounded::From(Rational(0)).error() == 0.0);
  BOOST_TEST(Bounded::From(Rational(-12345)).error() == 0.0);
  BOOST_TEST(Bounded::From(Rational(-12345)).value() == -12345.0);
  const Bounded tenth = Bounded::From(Rational(1, 10));
  BOOST_TEST(tenth.error() > 0.0);
  BOOST_TEST(encloses(tenth, Rational(1, 10)));
  BOOST_TEST(tenth.sign() == 1);
  // 2^60 + 1 is an integer a double cannot hold.
  Rational big(1);
  for (int i = 0; i < 60; ++i) big = big * Rational(2);
  big = big + Rational(1);
  BOOST_TEST(Bounded::From(big).error() > 0.0);
  BOOST_TEST(encloses(Bounded::From(big), big));
}

BOOST_AUTO_TEST_CASE(a_zero_that_is_not_structural_is_uncertain) {
  // 1/10 + 2/10 - 3/10 is exactly zero; the filter cannot know that.
  const Bounded z = Bounded::From(Rational(1, 10)) + Bounded::From(Rational(2, 10)) - Bounded::From(Rational(3, 10));
  BOOST_TEST(z.sign() == Bounded::kUncertain);
  BOOST_TEST(encloses(z, Rational(0)));
  // A structural zero times anything is an exact zero.
  BOOST_TEST((Bounded::Exact(0.0) * Bounded::From(Rational(1, 3))).sign() == 0);
  const Bounded a[3] = {Bounded::From(Rational(1, 10)), Bounded::From(Rational(2, 10)), Bounded::Exact(0.0)};
  const Bounded b[3] = {Bounded::From(Rational(2, 1)), Bounded::From(Rational(-1, 1)), Bounded::From(Rational(7, 3))};
  BOOST_TEST(dot3_sign(a, b) == Bounded::kUncertain);  // 1/5 - 1/5 + 0
  const Bounded c[3] = {Bounded::Exact(0.0), Bounded::Exact(0.0), Bounded::From(Rational(1, 3))};
  const Bounded d[3] = {Bounded::From(Rational(1, 7)), Bounded::From(Rational(2, 7)), Bounded::Exact(0.0)};
  BOOST_TEST(dot3_sign(c, d) == 0);
}

BOOST_AUTO_TEST_CASE(operations_enclose_the_exact_result, *boost::unit_test::timeout(60)) {
  std::mt19937 rng(20261213);
  for (int trial = 0; trial < 3000; ++trial) {
    const Rational x = random_rational(rng), y = random_rational(rng), z = random_rational(rng);
    const Bounded bx = Bounded::From(x), by = Bounded::From(y), bz = Bounded::From(z);
    const Rational exact[] = {x + y, x - y, x * y, x * y - z * x, (x - y) * (y - z) * (z - x), x < y ? x : y,
                              x < y ? y : x};
    const Bounded approx[] = {bx + by, bx - by, bx * by, bx * by - bz * bx, (bx - by) * (by - bz) * (bz - bx),
                              min(bx, by), max(bx, by)};
    for (std::size_t k = 0; k < std::size(exact); ++k) {
      BOOST_TEST_REQUIRE(encloses(approx[k], exact[k]), "operation " << k << " trial " << trial);
      const int s = approx[k].sign();
      if (s != Bounded::kUncertain) BOOST_TEST_REQUIRE(s == sign(exact[k]));
    }
  }
}

BOOST_AUTO_TEST_CASE(dot_sign_is_the_exact_sign_when_certain, *boost::unit_test::timeout(60)) {
  // Random vectors, and near-degenerate ones: b orthogonal to a exactly, then nudged
  // by a tiny rational, so that the filter must either decide correctly or abstain.
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> nudge_exp(0, 60);
  int certain = 0, uncertain = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const Vec3 a{random_rational(rng), random_rational(rng), random_rational(rng)};
    Vec3 b{random_rational(rng), random_rational(rng), random_rational(rng)};
    if (trial % 2) {
      b = cross(a, b);  // exactly orthogonal to a
      Rational eps(1);
      for (int e = nudge_exp(rng); e > 0; --e) eps = eps / Rational(4);
      if (trial % 4 == 1) b.x = b.x + eps;
    }
    const Vec3T<Bounded> ba = bounded(a), bb = bounded(b);
    const Bounded pa[3] = {ba.x, ba.y, ba.z}, pb[3] = {bb.x, bb.y, bb.z};
    const int s = dot3_sign(pa, pb);
    if (s == Bounded::kUncertain) {
      ++uncertain;
      continue;
    }
    ++certain;
    BOOST_TEST_REQUIRE(s == sign(dot(a, b)), "trial " << trial);
  }
  BOOST_TEST(certain > 2000);
  BOOST_TEST(uncertain > 100);  // the exactly orthogonal ones cannot be certified
}

BOOST_AUTO_TEST_CASE(kernel_rays_in_rationals_are_stables_cone) {
  // Random convex and nonconvex sliders: the kernel's rays, made primitive and
  // deduplicated, are exactly the extreme rays of stable()'s cone; the filtered rays,
  // when decided, enclose them one for one.
  std::mt19937 rng(99);
  std::uniform_int_distribution<int> count(3, 12), coord(-30, 30), mu_num(0, 8);
  int decided = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<Vec2> pts;
    for (int k = 0, n = count(rng); k < n; ++k) pts.push_back({Rational(coord(rng)), Rational(coord(rng))});
    const std::vector<Vec2> hull = convex_hull(pts);
    if (hull.size() < 3) continue;
    const Slider slider(hull, std::nullopt, std::nullopt);
    const Rational mu(mu_num(rng), 4);
    const std::size_t h = slider.hull_indices().size();
    for (std::size_t e = 0; e < h; ++e) {
      const Vec2 p = slider.hull_vertex(e), q = slider.hull_vertex((e + 1) % h);
      const LineContact contact = make_line_contact(p, q, perp(q - p));
      const StableRegion region = stable(slider, contact, mu);

      std::vector<Vec2T<Rational>> support;
      for (const Vec2& x : slider.support().vertices) support.push_back({x.x, x.y});
      StableInputT<Rational> in{&support, slider.r2(), {contact.a.x, contact.a.y}, {contact.b.x, contact.b.y},
                                {contact.normal.x, contact.normal.y}, mu};
      std::vector<Vec3T<Rational>> rays;
      BOOST_TEST_REQUIRE(stable_cone_rays(stable_halfspace_normals(stable_bands(in)), &rays));
      std::vector<Vec3> got;
      for (const Vec3T<Rational>& r : rays) got.push_back(primitive(Vec3{r.x, r.y, r.z}));
      std::sort(got.begin(), got.end(), lex_less);
      got.erase(std::unique(got.begin(), got.end()), got.end());
      std::vector<Vec3> want = region.cone.rays();
      std::sort(want.begin(), want.end(), lex_less);
      BOOST_TEST_REQUIRE((got == want), "trial " << trial << " edge " << e);

      std::vector<Vec2T<Bounded>> bsupport;
      for (const Vec2& x : slider.support().vertices) bsupport.push_back(from_rational<Bounded>(x));
      StableInputT<Bounded> bin{&bsupport, from_rational<Bounded>(slider.r2()), from_rational<Bounded>(contact.a),
                                from_rational<Bounded>(contact.b), from_rational<Bounded>(contact.normal),
                                from_rational<Bounded>(mu)};
      std::vector<Vec3T<Bounded>> brays;
      if (!stable_cone_rays(stable_halfspace_normals(stable_bands(bin)), &brays)) continue;
      ++decided;
      BOOST_TEST_REQUIRE(brays.size() == rays.size());
      for (std::size_t r = 0; r < rays.size(); ++r) {
        BOOST_TEST_REQUIRE(encloses(brays[r].x, rays[r].x));
        BOOST_TEST_REQUIRE(encloses(brays[r].y, rays[r].y));
        BOOST_TEST_REQUIRE(encloses(brays[r].z, rays[r].z));
      }
    }
  }
  BOOST_TEST(decided > 500);
}

BOOST_AUTO_TEST_CASE(span_facts_known_answers) {
  using V = Vec3T<Rational>;
  auto facts = [](std::vector<V> g) { return span_facts(g); };
  const Rational o(0), l(1), m(-1);
  // The six signed axes span everything: STLC and a rotation pair.
  SpanFacts all = facts({{l, o, o}, {m, o, o}, {o, l, o}, {o, m, o}, {o, o, l}, {o, o, m}});
  BOOST_TEST(all.decided);
  BOOST_TEST(all.rotation_pair);
  BOOST_TEST(all.spans_rotating_plane);
  // Translations only: no rotation; the plane w = 0 does not count.
  SpanFacts trans = facts({{l, o, o}, {m, o, o}, {o, l, o}, {o, m, o}});
  BOOST_TEST(trans.decided);
  BOOST_TEST(!trans.has_rotation);
  BOOST_TEST(!trans.spans_rotating_plane);
  // The plane x = 0 positively spanned by (0, +-1, 0), (0, 0, +-1): STLC.
  SpanFacts plane = facts({{o, l, o}, {o, m, o}, {o, o, l}, {o, o, m}});
  BOOST_TEST(plane.spans_rotating_plane);
  // The half-space w >= 0 (translations spanning w = 0 plus one rotation): not STLC.
  SpanFacts half = facts({{l, o, o}, {m, o, o}, {o, l, o}, {o, m, o}, {o, o, l}});
  BOOST_TEST(half.decided);
  BOOST_TEST(half.rotation_pair);
  BOOST_TEST(!half.spans_rotating_plane);
  // The half-space x >= 0 with its boundary plane x = 0 spanned: L = {x = 0}, STLC.
  SpanFacts halfx = facts({{o, l, o}, {o, m, o}, {o, o, l}, {o, o, m}, {l, o, o}});
  BOOST_TEST(halfx.spans_rotating_plane);
  // One antipodal pair of rotations: no pair, no plane.
  SpanFacts line = facts({{l, o, l}, {m, o, m}});
  BOOST_TEST(line.has_rotation);
  BOOST_TEST(!line.rotation_pair);
  BOOST_TEST(!line.spans_rotating_plane);
  // Empty: nothing.
  SpanFacts none = facts({});
  BOOST_TEST(none.decided);
  BOOST_TEST(!none.has_rotation);
}
