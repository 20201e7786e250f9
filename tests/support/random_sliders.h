#pragma once
// Seeded random sliders and line contacts for property tests: star-shaped integer
// polygons (convex or not), the COF at the centroid or a random interior point of the
// hull, a whole hull edge or a sub-segment, mu from 0 to 7/3. Shared by
// tests/geometry/stable_property_test.cpp and the adversary's tests.

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include "geometry/contact.h"
#include "geometry/polygon.h"
#include "geometry/slider.h"

namespace pushcert::test {

struct RandomInstance {
  std::vector<Vec2> polygon;  // case frame
  Slider slider;
  LineContact contact;  // slider frame
  Rational mu;
};

inline std::vector<Vec2> random_polygon(std::mt19937& rng, bool convex) {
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

/// `min_mu_index` 0..6 restricts mu to the list's tail (e.g. 1: mu > 0).
inline RandomInstance random_instance(std::mt19937& rng, int min_mu_index = 0) {
  std::bernoulli_distribution coin(0.5);
  const std::vector<Vec2> poly = random_polygon(rng, coin(rng));
  std::optional<Vec2> cof;
  if (coin(rng)) {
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
  const std::size_t hull_size = slider.hull_indices().size();
  std::uniform_int_distribution<std::size_t> edge(0, hull_size - 1);
  const std::size_t e = edge(rng);
  const Vec2 p = slider.hull_vertex(e), q = slider.hull_vertex((e + 1) % hull_size);
  Vec2 from = p, to = q;
  if (coin(rng)) {
    std::uniform_int_distribution<int> t(0, 12);
    int t0 = t(rng), t1 = t(rng);
    if (t0 == t1) t1 = t0 == 12 ? 0 : t0 + 1;
    from = p + Rational(t0, 12) * (q - p);
    to = p + Rational(t1, 12) * (q - p);
  }
  const Rational mus[] = {Rational(0), Rational(1, 10), Rational(1, 4), Rational(1, 2),
                          Rational(1), Rational(3, 2), Rational(7, 3)};
  std::uniform_int_distribution<int> mu(min_mu_index, 6);
  return {poly, slider, make_line_contact(from, to, perp(q - p)), mus[mu(rng)]};
}

/// A random positive combination of rays (an interior direction of their cone).
inline Vec3 random_inner(std::mt19937& rng, const std::vector<Vec3>& rays) {
  std::uniform_int_distribution<int> w(1, 20);
  Vec3 v;
  for (const Vec3& r : rays) v = v + Rational(w(rng)) * r;
  return v;
}

}  // namespace pushcert::test
