#pragma once
// Seeded random and near-degenerate case files for differential testing of the three
// arithmetics of the verdict pipeline (filtered, rational, double): the places where
// rounding in doubles goes wrong and an error-bounded filter has to fall back to exact
// arithmetic. Families, by instance index modulo kDegenerateFamilies:
//   random      a strictly convex polygon of 3 to 10 vertices, integers in [-1000, 1000];
//   collinear   the same with 1 to 4 extra vertices on its edges (consecutive collinear
//               vertices, each sub-edge a line contact of its own);
//   tiny_edge   a corner cut off at 10^-3 to 10^-12 of the adjacent edges' lengths;
//   huge        coordinates times 10^6 to 10^40, shifted by as much again;
//   tiny        coordinates times 10^-6 to 10^-40;
//   mu_near_0   mu = 10^-2 to 10^-15, or exactly 0;
//   cof_near_hull  the COF at 10^-2 to 10^-12 of the way from an edge's midpoint or a
//               vertex towards the inside;
//   mixed       a tiny edge, a COF near the hull and a small mu together.
// Every hull edge is a line contact ("edge": i), so every family exercises Stable's
// cone for each edge and the verdicts of the sets the benchmark asks about. Valid by
// construction: every instance reads (tests check it). Exact throughout; the same
// (seed, index) gives the same text on every platform (geometry/seeded_random.h).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/exact.h"
#include "geometry/random_polygon.h"
#include "geometry/seeded_random.h"

namespace pushcert::test {

inline constexpr std::size_t kDegenerateFamilies = 8;

inline const char* degenerate_family_name(std::size_t family) {
  static const char* const names[kDegenerateFamilies] = {"random", "collinear",  "tiny_edge",     "huge",
                                                         "tiny",   "mu_near_0", "cof_near_hull", "mixed"};
  return names[family % kDegenerateFamilies];
}

struct DegenerateCase {
  std::size_t family = 0;
  std::string text;  // the case file
};

namespace detail {

inline Rational power_of_ten(int e) {
  Rational p(1);
  for (int k = 0; k < (e < 0 ? -e : e); ++k) p *= Rational(10);
  return e < 0 ? Rational(1) / p : p;
}

inline std::string number(const Rational& q) { return "\"" + to_string(q) + "\""; }

inline std::string point(const Vec2& p) { return "[" + number(p.x) + ", " + number(p.y) + "]"; }

// The corner at vertex k cut off at the fraction `eps` of both adjacent edges: the polygon
// stays strictly convex and gains an edge of length about eps times theirs.
inline std::vector<Vec2> cut_corner(const std::vector<Vec2>& v, std::size_t k, const Rational& eps) {
  const std::size_t n = v.size();
  const Vec2 &prev = v[(k + n - 1) % n], &at = v[k], &next = v[(k + 1) % n];
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < n; ++i) {
    if (i != k) {
      out.push_back(v[i]);
      continue;
    }
    out.push_back({at.x + eps * (prev.x - at.x), at.y + eps * (prev.y - at.y)});
    out.push_back({at.x + eps * (next.x - at.x), at.y + eps * (next.y - at.y)});
  }
  return out;
}

}  // namespace detail

/// Instance `index` of the campaign with `seed`; its family is index % kDegenerateFamilies.
inline DegenerateCase degenerate_case(std::uint64_t seed, std::size_t index) {
  using detail::power_of_ten;
  SeededRandom rng(derived_seed(seed, index));
  DegenerateCase out;
  out.family = index % kDegenerateFamilies;
  const std::string family = degenerate_family_name(out.family);
  std::vector<Vec2> v = random_convex_polygon(rng, static_cast<int>(rng.between(3, 10)), 1000);
  static const int mu_num[] = {0, 1, 1, 1, 1, 2}, mu_den[] = {1, 10, 4, 2, 1, 1};
  const std::size_t m = static_cast<std::size_t>(rng.below(6));
  Rational mu(mu_num[m], mu_den[m]);
  bool cof_given = false;
  Vec2 cof;
  auto tiny_edge = [&] {
    const std::size_t k = static_cast<std::size_t>(rng.below(v.size()));
    v = detail::cut_corner(v, k, power_of_ten(-static_cast<int>(rng.between(3, 12))));
  };
  auto cof_near_hull = [&] {
    Vec2 inside{Rational(0), Rational(0)};  // the vertex average: strictly inside
    for (const Vec2& p : v) inside = {inside.x + p.x, inside.y + p.y};
    inside = {inside.x / Rational(static_cast<long>(v.size())), inside.y / Rational(static_cast<long>(v.size()))};
    const std::size_t k = static_cast<std::size_t>(rng.below(v.size()));
    Vec2 near = v[k];
    if (rng.percent(50)) {  // an edge's midpoint, else the vertex itself
      const Vec2& next = v[(k + 1) % v.size()];
      near = {(near.x + next.x) / Rational(2), (near.y + next.y) / Rational(2)};
    }
    const Rational eps = power_of_ten(-static_cast<int>(rng.between(2, 12)));
    cof = {near.x + eps * (inside.x - near.x), near.y + eps * (inside.y - near.y)};
    cof_given = true;
  };
  if (family == "collinear") {
    const int extra = static_cast<int>(rng.between(1, 4));
    for (int e = 0; e < extra; ++e) {
      const std::size_t k = static_cast<std::size_t>(rng.below(v.size()));
      const Vec2 a = v[k], b = v[(k + 1) % v.size()];
      const Rational t = Rational(static_cast<long>(rng.between(1, 6))) / Rational(7);
      v.insert(v.begin() + static_cast<std::ptrdiff_t>(k + 1), Vec2{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    }
  } else if (family == "tiny_edge") {
    tiny_edge();
  } else if (family == "huge") {
    const Rational scale = power_of_ten(static_cast<int>(rng.between(6, 40)));
    const Rational shift = power_of_ten(static_cast<int>(rng.between(6, 40)));
    for (Vec2& p : v) p = {p.x * scale + shift, p.y * scale - shift};
  } else if (family == "tiny") {
    const Rational scale = power_of_ten(-static_cast<int>(rng.between(6, 40)));
    for (Vec2& p : v) p = {p.x * scale, p.y * scale};
  } else if (family == "mu_near_0") {
    mu = rng.percent(25) ? Rational(0) : power_of_ten(-static_cast<int>(rng.between(2, 15)));
  } else if (family == "cof_near_hull") {
    cof_near_hull();
  } else if (family == "mixed") {
    tiny_edge();
    cof_near_hull();
    mu = power_of_ten(-static_cast<int>(rng.between(2, 8)));
  }
  std::string vertices, contacts;
  for (std::size_t k = 0; k < v.size(); ++k) {
    vertices += (k ? ", " : "") + detail::point(v[k]);
    contacts += (k ? ", " : "") + std::string(R"({"id": "e)") + std::to_string(k) + R"(", "type": "line", "edge": )" +
                std::to_string(k) + "}";
  }
  out.text = R"({"name": ")" + family + "_" + std::to_string(index) + R"(", "slider": {"vertices": [)" + vertices +
             "]" + (cof_given ? ", \"center_of_friction\": " + detail::point(cof) : std::string()) + "}, \"mu\": " +
             detail::number(mu) + R"(, "contacts": [)" + contacts + "]}";
  return out;
}

}  // namespace pushcert::test
