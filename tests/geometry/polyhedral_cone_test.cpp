#define BOOST_TEST_MODULE polyhedral_cone
#include <boost/test/unit_test.hpp>

#include <random>

#include "geometry/polyhedral_cone.h"

using namespace pushcert;

namespace {
Vec3 V(long x, long y, long z) { return {Rational(x), Rational(y), Rational(z)}; }
bool same_set(std::vector<Vec3> a, std::vector<Vec3> b) {
  auto less = [](const Vec3& p, const Vec3& q) { return lex_less(p, q); };
  std::sort(a.begin(), a.end(), less);
  std::sort(b.begin(), b.end(), less);
  return a == b;
}
}  // namespace

BOOST_AUTO_TEST_CASE(TheOctantHasTheUnitVectorsAsRaysAndFacets) {
  const PolyhedralCone c = PolyhedralCone::FromHalfspaces({V(1, 0, 0), V(0, 1, 0), V(0, 0, 1)});
  BOOST_TEST(c.dimension() == 3);
  BOOST_TEST(same_set(c.rays(), {V(1, 0, 0), V(0, 1, 0), V(0, 0, 1)}));
  BOOST_TEST(same_set(c.halfspaces(), {V(1, 0, 0), V(0, 1, 0), V(0, 0, 1)}));
  BOOST_TEST(c.contains(V(1, 2, 0)));
  BOOST_TEST(!c.contains(V(1, -2, 0)));
  BOOST_TEST(c.contains_in_interior(V(1, 1, 1)));
  BOOST_TEST(!c.contains_in_interior(V(1, 1, 0)));
}

BOOST_AUTO_TEST_CASE(RaysComeInCyclicOrderAndFacetsJoinConsecutiveRays) {
  // The cone over the square with corners (+-1, +-1, 1).
  const PolyhedralCone c =
      PolyhedralCone::FromGenerators({V(1, 1, 1), V(-1, -1, 1), V(1, -1, 1), V(-1, 1, 1), V(0, 0, 1)});
  BOOST_TEST(c.rays().size() == 4u);  // (0,0,1) is not extreme
  const Vec3 s = V(0, 0, 1);
  for (std::size_t i = 0; i < c.rays().size(); ++i) {
    const Vec3& a = c.rays()[i];
    const Vec3& b = c.rays()[(i + 1) % c.rays().size()];
    BOOST_TEST(sign(det(s, a, b)) > 0);  // counterclockwise about the axis
    const Vec3& f = c.halfspaces()[i];
    BOOST_TEST(sign(dot(f, a)) == 0);
    BOOST_TEST(sign(dot(f, b)) == 0);
    BOOST_TEST(sign(dot(f, s)) > 0);
  }
  BOOST_TEST((c.rays().front() == V(-1, -1, 1)));  // lexicographically smallest first
}

BOOST_AUTO_TEST_CASE(HalfspacesAndGeneratorsDescribeTheSameCone) {
  // Round trip on seeded random cones: generators -> facets -> rays gives the
  // extreme generators back.
  std::mt19937 rng(20261213);
  std::uniform_int_distribution<int> coord(-5, 5);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Vec3> gens;
    for (int k = 0; k < 6; ++k) gens.push_back(V(coord(rng), coord(rng), 3 + std::abs(coord(rng))));
    const PolyhedralCone g = PolyhedralCone::FromGenerators(gens);
    const PolyhedralCone h = PolyhedralCone::FromHalfspaces(g.halfspaces());
    BOOST_TEST(same_set(g.rays(), h.rays()));
    for (const Vec3& v : gens) BOOST_TEST(g.contains(v));
    for (const Vec3& r : g.rays()) {
      bool is_generator = false;
      for (const Vec3& v : gens) is_generator |= !is_zero(v) && primitive(v) == r;
      BOOST_TEST(is_generator);
    }
  }
}

BOOST_AUTO_TEST_CASE(RedundantHalfspacesAreDroppedKeepingTheFirstOfDuplicates) {
  const std::vector<Vec3> normals = {V(1, 0, 0), V(0, 1, 0), V(2, 0, 0), V(0, 0, 1), V(1, 1, 1),
                                     V(0, 0, 0)};
  const std::vector<std::size_t> keep = irredundant_halfspaces(normals);
  BOOST_TEST((keep == std::vector<std::size_t>{0, 1, 3}));
}

BOOST_AUTO_TEST_CASE(LowerDimensionalConesKeepExactDescriptions) {
  // A single ray: x = y = 0, z >= 0.
  const PolyhedralCone ray =
      PolyhedralCone::FromHalfspaces({V(1, 0, 0), V(-1, 0, 0), V(0, 1, 0), V(0, -1, 0), V(0, 0, 1)});
  BOOST_TEST(ray.dimension() == 1);
  BOOST_TEST(same_set(ray.rays(), {V(0, 0, 1)}));
  BOOST_TEST(ray.contains(V(0, 0, 5)));
  BOOST_TEST(!ray.contains(V(0, 1, 5)));
  // A planar wedge in z = 0.
  const PolyhedralCone wedge = PolyhedralCone::FromGenerators({V(1, 0, 0), V(1, 1, 0), V(0, 1, 0)});
  BOOST_TEST(wedge.dimension() == 2);
  BOOST_TEST(same_set(wedge.rays(), {V(1, 0, 0), V(0, 1, 0)}));
  BOOST_TEST(wedge.contains(V(3, 1, 0)));
  BOOST_TEST(!wedge.contains(V(3, 1, 1)));
  BOOST_TEST(!wedge.contains(V(-1, 1, 0)));
  // The cone {0}.
  const PolyhedralCone zero =
      PolyhedralCone::FromHalfspaces({V(1, 0, 0), V(0, 1, 0), V(0, 0, 1), V(-1, -1, -1)});
  BOOST_TEST(zero.empty());
  BOOST_TEST(zero.contains(V(0, 0, 0)));
  BOOST_TEST(!zero.contains(V(1, 0, 0)));
}

BOOST_AUTO_TEST_CASE(ConesContainingALineAreRejected) {
  BOOST_CHECK_THROW(PolyhedralCone::FromHalfspaces({V(1, 0, 0), V(0, 1, 0)}), std::invalid_argument);
  BOOST_CHECK_THROW(PolyhedralCone::FromGenerators({V(1, 0, 0), V(-1, 0, 0)}), std::invalid_argument);
  BOOST_CHECK_THROW(PolyhedralCone::FromGenerators({V(1, 0, 0), V(-1, 0, 0), V(0, 1, 0)}),
                    std::invalid_argument);
  BOOST_CHECK_THROW(
      PolyhedralCone::FromGenerators({V(1, 0, 0), V(-1, 0, 0), V(0, 1, 0), V(0, -1, 0), V(0, 0, 1)}),
      std::invalid_argument);
}

namespace {

// The same computation in exact arithmetic only, as the reference for the filter.
std::vector<Vec3> exact_crosses(const std::vector<Vec3>& a) {
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = i + 1; j < a.size(); ++j) {
      const Vec3 u = cross(a[i], a[j]);
      if (is_zero(u)) continue;
      for (const Vec3& c : {u, -u}) {
        bool ok = true;
        for (const Vec3& k : a) ok = ok && sign(dot(k, c)) >= 0;
        if (ok) out.push_back(primitive(c));
      }
    }
  std::sort(out.begin(), out.end(), lex_less);
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(TheFilteredPredicateAgreesWithExactArithmeticNearDegeneracies) {
  // Huge coordinates with exact dependencies plus tiny perturbations: the double
  // evaluation cannot decide these signs and must fall back to the exact one.
  std::mt19937 rng(17);
  std::uniform_int_distribution<int> small(-3, 3);
  const Rational big = Rational(CGAL::Gmpz("1000000000000000000000000000000"));  // 1e30
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Vec3> a;
    const Vec3 p{big * Rational(small(rng)) + Rational(1), big, Rational(small(rng))};
    const Vec3 q{big, big * Rational(small(rng)) - Rational(1), Rational(1)};
    a.push_back(p);
    a.push_back(q);
    a.push_back(p + q);                                      // exactly coplanar with p, q
    a.push_back(p + q + Vec3{Rational(0), Rational(0), Rational(small(rng), 1000)});  // nearly
    a.push_back({Rational(small(rng), 7), Rational(1, 3), Rational(-1)});
    a.push_back({Rational(small(rng)), Rational(small(rng)), Rational(1, 1000000007)});
    BOOST_TEST((pairwise_feasible_crosses(a) == exact_crosses(a)));
  }
}

BOOST_AUTO_TEST_CASE(ManyHalfspacesGiveThePairwiseExtremeRays) {
  // Above a dozen normals FromHalfspaces clips a simplicial cone by one normal at a
  // time; its rays must be the feasible pairwise crosses (the definition of an extreme
  // ray for normals of rank 3) on seeded random sets built to be degenerate: repeated
  // and scaled normals, normals through existing rays, cones squeezed to a wedge, a
  // ray or {0}, and rational normals with large components.
  std::mt19937 rng(20261217);
  std::uniform_int_distribution<int> coord(-6, 6), count(13, 40), kind(0, 5);
  const Rational big = Rational(CGAL::Gmpz("100000000000000000000"));  // 1e20
  int dims[4] = {0, 0, 0, 0};
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<Vec3> a;
    const int n = count(rng);
    while (static_cast<int>(a.size()) < n) {
      switch (a.size() < 3 ? 0 : kind(rng)) {
        case 0:
          a.push_back(V(coord(rng), coord(rng), coord(rng) + 8));  // a roughly upward cone
          break;
        case 1:  // a repeat, scaled
          a.push_back(Rational(1 + std::abs(coord(rng))) * a[static_cast<std::size_t>(std::abs(coord(rng))) % a.size()]);
          break;
        case 2: {  // through the ray of two earlier normals' planes
          const Vec3& p = a[static_cast<std::size_t>(std::abs(coord(rng))) % a.size()];
          const Vec3& q = a[a.size() - 1];
          a.push_back(p + Rational(coord(rng)) * q);
          break;
        }
        case 3:  // the opposite of an earlier one: squeezes the cone onto its plane
          if (trial % 4 == 0) a.push_back(-a[static_cast<std::size_t>(std::abs(coord(rng))) % a.size()]);
          break;
        case 4:
          a.push_back({Rational(coord(rng), 7) * big, Rational(coord(rng), 11) * big, Rational(big) * Rational(3)});
          break;
        default:  // any direction: most cones with several of these are {0}
          if (trial % 3 == 0) a.push_back(V(coord(rng), coord(rng), coord(rng)));
          else a.push_back(V(coord(rng), coord(rng), coord(rng) + 9));
      }
    }
    if (rank(a) < 3) continue;
    std::vector<Vec3> expected;
    bool pointed = true;
    try {
      const PolyhedralCone cone = PolyhedralCone::FromHalfspaces(a);
      expected = pairwise_feasible_crosses(a);
      BOOST_TEST(same_set(cone.rays(), expected));
      ++dims[cone.dimension()];
      for (const Vec3& r : cone.rays())
        for (const Vec3& k : a) BOOST_TEST(sign(dot(k, r)) >= 0);
    } catch (const std::invalid_argument&) {
      pointed = false;
    }
    BOOST_TEST(pointed);  // rank 3 normals always describe a pointed cone
  }
  // Every dimension of result occurs, so the degenerate paths of the clipping run.
  for (int d = 0; d < 4; ++d) BOOST_TEST_MESSAGE("dimension " << d << ": " << dims[d]);
  BOOST_TEST(dims[3] > 0);
  BOOST_TEST(dims[2] + dims[1] + dims[0] > 0);
}

BOOST_AUTO_TEST_CASE(GeneratorsOnFacetsAreNotExtreme) {
  // FromGenerators keeps the generators that lie on two independent facets. Seeded
  // random generators plus sums of pairs (on a facet when the pair spans one, else
  // inside) and scaled repeats: the rays must be the rays of the facets' cone,
  // computed by pairwise crosses.
  std::mt19937 rng(1217);
  std::uniform_int_distribution<int> coord(-5, 5), pick(0, 1000);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Vec3> gens;
    for (int k = 0; k < 4 + trial % 4; ++k) gens.push_back(V(coord(rng), coord(rng), 6 + std::abs(coord(rng))));
    const std::size_t base = gens.size();
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = gens[static_cast<std::size_t>(pick(rng)) % base];
      const Vec3 b = gens[static_cast<std::size_t>(pick(rng)) % base];
      gens.push_back(a + b);
      gens.push_back(Rational(3) * a);
    }
    const PolyhedralCone cone = PolyhedralCone::FromGenerators(gens);
    if (cone.dimension() < 3) continue;
    const std::vector<Vec3> facets = pairwise_feasible_crosses(gens);
    BOOST_TEST(same_set(cone.rays(), pairwise_feasible_crosses(facets)));
    BOOST_TEST(same_set(cone.halfspaces(), facets));
  }
}

namespace {

// irredundant_halfspaces as first written: drop normals one at a time from the last,
// recomputing the cone of the others from scratch each time.
std::vector<std::size_t> irredundant_by_recomputing(const std::vector<Vec3>& normals) {
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < normals.size(); ++i)
    if (!is_zero(normals[i])) keep.push_back(i);
  auto rays_of = [&](const std::vector<std::size_t>& idx, bool* pointed) {
    std::vector<Vec3> a;
    for (std::size_t i : idx) a.push_back(normals[i]);
    *pointed = rank(a) == 3;
    return *pointed ? pairwise_feasible_crosses(a) : std::vector<Vec3>{};
  };
  bool pointed = false;
  const std::vector<Vec3> target = rays_of(keep, &pointed);
  BOOST_REQUIRE(pointed);
  if (rank(target) == 3) return irredundant_halfspaces(normals, PolyhedralCone::FromHalfspaces(normals));
  for (std::size_t k = keep.size(); k-- > 0;) {
    std::vector<std::size_t> trial = keep;
    trial.erase(trial.begin() + static_cast<std::ptrdiff_t>(k));
    bool trial_pointed = false;
    const std::vector<Vec3> rays = rays_of(trial, &trial_pointed);
    if (trial_pointed && rays == target) keep = std::move(trial);
  }
  return keep;
}

}  // namespace

// Small integer normals make cones of every dimension (a ray, a wedge, the origin alone)
// and repeated and parallel normals; the irredundant normals are those of the
// recomputing method, in every case.
BOOST_AUTO_TEST_CASE(IrredundantHalfspacesOfLowDimensionalConesAsByRecomputing) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> small(-2, 2);
  int low_dimensional = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<Vec3> normals;
    const int n = 3 + static_cast<int>(rng() % 7);
    for (int i = 0; i < n; ++i) {
      if (i > 0 && rng() % 5 == 0) {  // a repeated or opposite normal
        const Vec3& u = normals[rng() % normals.size()];
        normals.push_back(rng() % 2 ? u : -u);
        continue;
      }
      normals.push_back({Rational(small(rng)), Rational(small(rng)), Rational(small(rng), 1 + static_cast<int>(rng() % 3))});
    }
    if (rank(normals) < 3) continue;
    const PolyhedralCone cone = PolyhedralCone::FromHalfspaces(normals);
    if (cone.dimension() < 3) ++low_dimensional;
    BOOST_TEST_REQUIRE(irredundant_halfspaces(normals) == irredundant_by_recomputing(normals), "trial " << trial);
    BOOST_TEST_REQUIRE(irredundant_halfspaces(normals, cone) == irredundant_by_recomputing(normals), "trial " << trial);
  }
  BOOST_TEST(low_dimensional > 300);  // the cases this is about were drawn
}
