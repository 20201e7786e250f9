#define BOOST_TEST_MODULE controllability
#include <boost/test/unit_test.hpp>

#include <random>

#include "analysis/controllability/controllability.h"
#include "geometry/polygon.h"
#include "reports/case_reader.h"

// Verdicts and their witnesses. Each witness is re-verified here from its own
// definition (docs/certificates.md); pushcert-check does the same independently.

using namespace pushcert;

namespace {

Vec3 V(long x, long y, long z) { return {Rational(x), Rational(y), Rational(z)}; }

Case square_case(const std::string& mu, const std::string& contacts) {
  return read_case(R"({"name": "sq", "slider": {"vertices": [[-1,-1],[1,-1],[1,1],[-1,1]]}, "mu": )" +
                   mu + R"(, "contacts": [)" + contacts + "]}");
}
const std::string kEdges =
    R"({"id": "bottom", "type": "line", "edge": 0}, {"id": "right", "type": "line", "edge": 1},
       {"id": "top", "type": "line", "edge": 2}, {"id": "left", "type": "line", "edge": 3})";

bool in_cone(const ContactStable& s, const Vec3& v) { return s.region->cone.contains(v); }

// Checks a bound: normal = sum m_j * primitive(a_j), m_j >= 0.
void verify_bounds(const std::vector<ContactStable>& st, const std::vector<ConeBound>& bounds) {
  for (const ConeBound& b : bounds) {
    Vec3 sum;
    const std::vector<StableConstraint>& cs = st[b.contact].region->constraints;
    BOOST_REQUIRE(b.multipliers.size() == cs.size());
    for (std::size_t j = 0; j < cs.size(); ++j) {
      BOOST_TEST(sign(b.multipliers[j]) >= 0);
      sum = sum + b.multipliers[j] * primitive(cs[j].normal);
    }
    BOOST_TEST((sum == b.normal));
  }
}

void verify(const std::vector<ContactStable>& st, const SetVerdicts& v) {
  const ControllabilityWitness& c = v.controllability;
  if (v.controllable) {
    BOOST_TEST((c.kind == ControllabilityWitness::Kind::kPair));
    BOOST_TEST(in_cone(st[c.v1.contact], c.v1.v));
    BOOST_TEST(in_cone(st[c.v2.contact], c.v2.v));
    BOOST_TEST((sign(c.v1.v.z) != 0 || sign(c.v2.v.z) != 0));
    BOOST_TEST(!is_zero(cross(c.v1.v, c.v2.v)));
  } else {
    verify_bounds(st, c.bounds);
    BOOST_TEST(c.bounds.size() == v.contacts.size() * (c.kind == ControllabilityWitness::Kind::kOneLine ? 4 : 2));
  }
  const StlcWitness& s = v.stlc_witness;
  if (v.stlc) {
    BOOST_TEST((s.kind == StlcWitness::Kind::kOppositePairs));
    BOOST_TEST(s.directions.size() <= 4u);
    for (const SetDirection& d : s.directions) BOOST_TEST(in_cone(st[d.contact], d.v));
    BOOST_REQUIRE(s.pairs.size() == 2u);
    std::vector<Vec3> ps;
    for (const StlcWitness::Pair& p : s.pairs) {
      Vec3 plus, minus;
      for (std::size_t i = 0; i < s.directions.size(); ++i) {
        BOOST_TEST(sign(p.plus[i]) >= 0);
        BOOST_TEST(sign(p.minus[i]) >= 0);
        plus = plus + p.plus[i] * s.directions[i].v;
        minus = minus + p.minus[i] * s.directions[i].v;
      }
      BOOST_TEST(!is_zero(plus));
      BOOST_TEST(is_zero(plus + minus));
      ps.push_back(plus);
    }
    BOOST_TEST(!is_zero(cross(ps[0], ps[1])));
    BOOST_TEST((sign(ps[0].z) != 0 || sign(ps[1].z) != 0));
  } else {
    verify_bounds(st, s.bounds);
    if (s.kind == StlcWitness::Kind::kTwoNormals) BOOST_TEST(!is_zero(cross(s.normals[0], s.normals[1])));
    if (s.kind == StlcWitness::Kind::kOneSense)
      BOOST_TEST((s.normals[0] == V(0, 0, 1) || s.normals[0] == V(0, 0, -1)));
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(OneEdgeOfTheSquareIsControllableButNotStlc) {
  // Theorem 5 (pure force inside F) gives controllability; one edge cannot pull, so
  // every direction has vy > 0 and the positive span is a pointed cone.
  const Case c = square_case("\"1/2\"", kEdges);
  const std::vector<ContactStable> st = analyze_stable(c);
  const SetVerdicts v = certify_set(c, st, {0});
  BOOST_TEST(v.controllable);
  BOOST_TEST(!v.stlc);
  BOOST_TEST((v.stlc_witness.kind == StlcWitness::Kind::kTwoNormals));
  BOOST_TEST((v.theorems.theorem5_contacts == std::vector<std::size_t>{0}));
  BOOST_TEST(!v.theorems.theorem7);
  verify(st, v);
}

BOOST_AUTO_TEST_CASE(TwoOpposingEdgesMakeTheSquareStlc) {
  // Section 3.3.2: "any rectangular ... slider is STLC ... two opposing edges with
  // opposing pure forces in the interior of their friction cones" (Theorem 7).
  const Case c = square_case("\"1/2\"", kEdges);
  const std::vector<ContactStable> st = analyze_stable(c);
  const SetVerdicts v = certify_set(c, st, {0, 2});
  BOOST_TEST(v.controllable);
  BOOST_TEST(v.stlc);
  BOOST_TEST(v.theorems.theorem7);
  verify(st, v);
  // Two adjacent edges push in a quarter of the directions only: not STLC.
  const SetVerdicts adj = certify_set(c, st, {0, 1});
  BOOST_TEST(!adj.stlc);
  BOOST_TEST(!adj.theorems.theorem7);
  verify(st, adj);
  // All four edges: STLC, and the sets need not be given in order.
  const SetVerdicts all = certify_set(c, st, {3, 1, 0, 2});
  BOOST_TEST(all.stlc);
  BOOST_TEST((all.contacts == std::vector<std::size_t>{0, 1, 2, 3}));
  verify(st, all);
}

BOOST_AUTO_TEST_CASE(WithoutFrictionTheSquareTranslatesOnly) {
  // mu = 0: each edge gives the single translation along its normal; even all four
  // edges together cannot rotate the slider.
  const Case c = square_case("0", kEdges);
  const std::vector<ContactStable> st = analyze_stable(c);
  const SetVerdicts v = certify_set(c, st, {0, 1, 2, 3});
  BOOST_TEST(!v.controllable);
  BOOST_TEST(v.controllability.reason == "translations_only");
  BOOST_TEST(!v.stlc);
  BOOST_TEST((v.stlc_witness.kind == StlcWitness::Kind::kOneSense));
  verify(st, v);
}

BOOST_AUTO_TEST_CASE(AContactWithoutPureForceGivesAnEmptySet) {
  const Case c = square_case("\"1/4\"", R"({"id": "r", "type": "line", "from": ["1/2", -1], "to": [1, -1]})");
  const std::vector<ContactStable> st = analyze_stable(c);
  const SetVerdicts v = certify_set(c, st, {0});
  BOOST_TEST(!v.controllable);
  BOOST_TEST(v.controllability.reason == "empty");
  BOOST_TEST(!v.stlc);
  verify(st, v);
}

BOOST_AUTO_TEST_CASE(ASingleRotationDirectionLiesOnOneLine) {
  // Stable never yields a lone rotation, but the verdict logic must handle one (point
  // contacts will): a region that is the single ray of a ccw rotation about (-3, 0).
  const Case c = square_case("\"1/2\"", kEdges);
  std::vector<ContactStable> st = analyze_stable(c);
  StableRegion& r = *st[0].region;
  const Vec3 ray = V(0, 3, 1);  // rotation about (-3, 0)
  std::vector<Vec3> normals = {V(1, 0, 0), V(-1, 0, 0), V(0, 1, -3), V(0, -1, 3), V(0, 0, 1)};
  r.constraints.clear();
  for (const Vec3& n : normals) r.constraints.push_back({n, StableBand::Source::kFrictionRight, false});
  r.cone = PolyhedralCone::FromHalfspaces(normals);
  BOOST_REQUIRE(r.cone.rays().size() == 1u);
  BOOST_REQUIRE((r.cone.rays()[0] == ray));
  const SetVerdicts v = certify_set(c, st, {0});
  BOOST_TEST(!v.controllable);
  BOOST_TEST((v.controllability.kind == ControllabilityWitness::Kind::kOneLine));
  BOOST_TEST(v.controllability.reason == "one_direction");
  BOOST_TEST((v.stlc_witness.kind == StlcWitness::Kind::kOneSense));
  verify(st, v);
}

BOOST_AUTO_TEST_CASE(BadSetsAreRejected) {
  const Case c = read_case(R"({"name": "p", "slider": {"vertices": [[-1,-1],[1,-1],[1,1],[-1,1]]}, "mu": 0,
      "contacts": [{"id": "b", "type": "line", "edge": 0}, {"id": "p", "type": "point", "at": [0, 1]}]})");
  const std::vector<ContactStable> st = analyze_stable(c);
  BOOST_CHECK_THROW(certify_set(c, st, {}), std::invalid_argument);
  BOOST_CHECK_THROW(certify_set(c, st, {0, 0}), std::invalid_argument);
  BOOST_CHECK_THROW(certify_set(c, st, {1}), std::invalid_argument);
  BOOST_CHECK_THROW(certify_set(c, st, {2}), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(TheTheoremsNeverContradictTheDirectVerdicts) {
  // Theorems 5 and 7 are sufficient conditions; Theorem 6 promises a qualifying hull
  // edge whenever mu > 0. Seeded random convex polygons, every hull edge a contact.
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> coord(-12, 12);
  const char* mus[] = {"0", "1/10", "1/4", "1/2", "1", "2"};
  int stlc = 0, controllable = 0;
  for (int trial = 0; trial < 150; ++trial) {
    std::vector<Vec2> pts;
    for (int k = 0; k < 8; ++k) pts.push_back({Rational(coord(rng)), Rational(coord(rng))});
    std::vector<Vec2> hull = convex_hull(pts);
    if (hull.size() < 3) continue;
    std::string vertices, contacts;
    for (std::size_t k = 0; k < hull.size(); ++k) {
      vertices += (k ? "," : "") + std::string("[\"") + to_string(hull[k].x) + "\",\"" + to_string(hull[k].y) + "\"]";
      contacts += (k ? "," : "") + std::string(R"({"id": "e)") + std::to_string(k) + R"(", "type": "line", "edge": )" +
                  std::to_string(k) + "}";
    }
    const std::string mu = mus[trial % 6];
    const Case c = read_case(R"({"name": "r", "slider": {"vertices": [)" + vertices + R"(]}, "mu": ")" + mu +
                             R"(", "contacts": [)" + contacts + "]}");
    const std::vector<ContactStable> st = analyze_stable(c);
    if (mu != "0") BOOST_TEST(!theorem6_edges(c.slider, c.mu).empty());
    std::uniform_int_distribution<std::size_t> pick(0, hull.size() - 1);
    std::vector<std::size_t> set = {pick(rng), pick(rng), pick(rng)};
    std::sort(set.begin(), set.end());
    set.erase(std::unique(set.begin(), set.end()), set.end());
    const SetVerdicts v = certify_set(c, st, set);
    verify(st, v);
    if (!v.theorems.theorem5_contacts.empty()) BOOST_TEST(v.controllable);
    if (v.theorems.theorem7) BOOST_TEST(v.stlc);
    stlc += v.stlc;
    controllable += v.controllable;
  }
  BOOST_TEST(stlc > 0);
  BOOST_TEST(controllable > stlc);
}

BOOST_AUTO_TEST_CASE(QuickPropertiesAgreeWithTheCertifiedVerdictsOnEverySubsetOfTheSquare) {
  const Case c = square_case("\"1/2\"", kEdges);
  const std::vector<ContactStable> st = analyze_stable(c);
  for (std::size_t mask = 1; mask < 16; ++mask) {
    std::vector<std::size_t> s;
    for (std::size_t k = 0; k < 4; ++k)
      if (mask & (1u << k)) s.push_back(k);
    const SetProperties p = set_properties(st, s);
    const SetVerdicts v = certify_set(c, st, s);
    BOOST_TEST(p.controllable == v.controllable);
    BOOST_TEST(p.stlc == v.stlc);
  }
}
