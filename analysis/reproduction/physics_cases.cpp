#include "analysis/reproduction/physics_cases.h"

#include <string>
#include <utility>

#include "analysis/reproduction/items.h"
#include "geometry/random_polygon.h"
#include "geometry/seeded_random.h"

namespace pushcert::reproduction {

// Neither notches nor a COF drawn inside the hull, as line_contact_support.cpp's
// generators have: random_feet's rejection sampling then at times finds no triangle of
// feet around the COF (a notch crowding it, a COF near a vertex) and the campaign
// stops; l_shape and offset_cof are the bundled cases for those.
std::vector<Case> physics_random_sliders(std::uint64_t seed, int count) {
  SeededRandom rng(seed);
  std::vector<Case> out;
  const Rational mus[] = {Rational(1, 4), Rational(1, 2), Rational(1), Rational(3, 2)};
  for (int i = 0; i < count; ++i) {
    const int n = 3 + static_cast<int>(rng.below(4));
    const std::vector<Vec2> poly = random_convex_polygon(rng, n, 24);
    const Rational mu = mus[rng.below(4)];
    out.push_back(hull_edge_case("random_" + std::to_string(i), poly, std::nullopt, mu));
  }
  return out;
}

// The ellipses' vertices are rational points on the ellipse: a rational tangent
// half-angle t gives ((1 - t^2) / (1 + t^2), 2t / (1 + t^2)) exactly on the unit
// circle; t near tan(k * 11.25 degrees) puts the vertices near multiples of 22.5 degrees.
std::vector<Case> pushing_benchmark_cases() {
  auto q = [](const char* text) { return Rational(text); };
  auto mm = [](long hundredths) { return Rational(static_cast<int>(hundredths), 100); };
  std::vector<std::pair<std::string, std::vector<Vec2>>> shapes;
  for (auto [w, h] : {std::pair<long, long>{9000, 9000}, {8991, 11258}, {13501, 8994}})
    shapes.push_back({"rect_" + std::to_string(w) + "x" + std::to_string(h),
                      {{mm(0), mm(0)}, {mm(w), mm(0)}, {mm(w), mm(h)}, {mm(0), mm(h)}}});
  for (auto [a, b] : {std::pair<long, long>{12587, 12590}, {12587, 15100}, {12561, 17650}})
    shapes.push_back({"tri_" + std::to_string(a) + "x" + std::to_string(b), {{mm(0), mm(0)}, {mm(a), mm(0)}, {mm(0), mm(b)}}});
  {
    const Rational r = mm(6050), half = Rational(1, 2), s3 = q("866025404/1000000000");
    shapes.push_back({"hexagon_6050",
                      {{r, Rational(0)}, {half * r, s3 * r}, {-(half * r), s3 * r}, {-r, Rational(0)},
                       {-(half * r), -(s3 * r)}, {half * r, -(s3 * r)}}});
  }
  for (long b : {10500L, 13089L, 15700L}) {
    const Rational ax = mm(10500) / 2, ay = mm(b) / 2;
    // The first quadrant from the x axis to the y axis, then mirrored.
    std::vector<Vec2> quarter;
    for (const char* t : {"0", "198912/1000000", "414214/1000000", "668179/1000000", "1"}) {
      const Rational tt = q(t), d = Rational(1) + tt * tt;
      quarter.push_back({ax * (Rational(1) - tt * tt) / d, ay * Rational(2) * tt / d});
    }
    std::vector<Vec2> poly;
    for (std::size_t i = 0; i + 1 < quarter.size(); ++i) poly.push_back(quarter[i]);
    for (std::size_t i = quarter.size() - 1; i > 0; --i) poly.push_back({-quarter[i].x, quarter[i].y});
    for (std::size_t i = 0; i + 1 < quarter.size(); ++i) poly.push_back({-quarter[i].x, -quarter[i].y});
    for (std::size_t i = quarter.size() - 1; i > 0; --i) poly.push_back({quarter[i].x, -quarter[i].y});
    shapes.push_back({"ellipse_10500x" + std::to_string(b), poly});
  }
  std::vector<Case> out;
  for (const auto& [name, poly] : shapes)
    for (const char* mu : {"1/4", "1"}) {
      const std::string label = name + (std::string(mu) == "1" ? "_mu1" : "_mu1_4");
      out.push_back(hull_edge_case(label, poly, std::nullopt, Rational(mu)));
    }
  return out;
}

}  // namespace pushcert::reproduction
