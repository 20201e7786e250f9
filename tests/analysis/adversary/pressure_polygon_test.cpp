#define BOOST_TEST_MODULE pressure_polygon
#include <boost/test/unit_test.hpp>

// Uniform pressure over non-convex polygons: pressure_masses
// triangulates a non-convex cell exactly (geometry/triangulation.h), so the total weight
// and the center of friction are exact as for convex cells. Known answers for the
// L-shape, the C-shape and the comb of the bundled cases; the adversary's exact check
// on the L-shape's uniform pressure: it never refutes Stable's directions, and it
// refutes a direction outside the friction cone (negative control).

#include <iostream>

#include "analysis/adversary/probe.h"
#include "analysis/adversary/support_distribution.h"
#include "geometry/polygon.h"
#include "geometry/stable.h"

using namespace pushcert;

namespace {

Rational q(long n, long d = 1) { return Rational(n) / Rational(d); }
std::vector<Vec2> pts(std::initializer_list<std::pair<long, long>> l) {
  std::vector<Vec2> out;
  for (const auto& p : l) out.push_back({q(p.first), q(p.second)});
  return out;
}
Rational total_weight(const std::vector<PointMass>& m) {
  Rational t(0);
  for (const PointMass& pm : m) t += pm.weight;
  return t;
}

const std::vector<Vec2> kL = pts({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});

}  // namespace

BOOST_AUTO_TEST_CASE(UniformPressureOverNonConvexPolygonsIsExact) {
  // L: area 3, centroid (5/6, 5/6) (by hand: the rectangles [0,2]x[0,1] and [0,1]x[1,2]).
  for (int k : {1, 3, 5}) {
    const std::vector<PointMass> m = pressure_masses({{kL, q(2)}}, k);
    BOOST_TEST((total_weight(m) == q(6)));
    BOOST_TEST((center_of_friction(m) == Vec2{q(5, 6), q(5, 6)}));
    BOOST_TEST(m.size() == static_cast<std::size_t>(4 * k * k));  // 4 triangles, k^2 each
    for (const PointMass& pm : m) BOOST_TEST((locate_in_polygon(kL, pm.at) == Location::kInside));
  }
  // Per cell: the L with pressure 1 and the square [2,3]x[0,1] with pressure 3: weight
  // 3 + 3, COF (3*(5/6,5/6) + 3*(5/2,1/2))/6 = (5/3, 2/3).
  const std::vector<PressureCell> cells = {{kL, q(1)}, {pts({{2, 0}, {3, 0}, {3, 1}, {2, 1}}), q(3)}};
  const std::vector<PointMass> two = pressure_masses(cells, 3);
  BOOST_TEST((total_weight(two) == q(6)));
  BOOST_TEST((center_of_friction(two) == Vec2{q(5, 3), q(2, 3)}));
  // C-shape and comb (cases/library): areas 10 and 48, centroids (17/10, 2) and (6, 5/2).
  const std::vector<Vec2> c = pts({{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {4, 3}, {4, 4}, {0, 4}});
  BOOST_TEST((total_weight(pressure_masses({{c, q(1, 10)}}, 2)) == q(1)));
  BOOST_TEST((center_of_friction(pressure_masses({{c, q(1, 10)}}, 2)) == Vec2{q(17, 10), q(2)}));
  const std::vector<Vec2> comb = pts(
      {{0, 0}, {12, 0}, {12, 6}, {10, 6}, {10, 2}, {7, 2}, {7, 6}, {5, 6}, {5, 2}, {2, 2}, {2, 6}, {0, 6}});
  BOOST_TEST((total_weight(pressure_masses({{comb, q(1)}}, 2)) == q(48)));
  BOOST_TEST((center_of_friction(pressure_masses({{comb, q(1)}}, 2)) == Vec2{q(6), q(5, 2)}));
  // A non-convex quadrilateral (a dart), clockwise: weight = pressure * area.
  const std::vector<Vec2> dart = {{q(0), q(0)}, {q(1), q(2)}, {q(1), q(1, 4)}, {q(2), q(0)}};
  BOOST_TEST((total_weight(pressure_masses({{dart, q(1)}}, 2)) == q(9, 8)));  // 7/8 + 1/4
  BOOST_TEST((center_of_friction(pressure_masses({{dart, q(1)}}, 2)) == area_centroid(dart)));
  // Not simple: rejected.
  BOOST_CHECK_THROW(pressure_masses({{pts({{0, 0}, {2, 2}, {2, 0}, {0, 2}}), q(1)}}, 2), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(NonConvexCellAgreesWithItsConvexPieces) {
  // The L as one cell and as its two rectangles: the same weight and COF exactly, and
  // f(v) converging to the same value (quadrature error O(h^2)).
  const std::vector<PressureCell> pieces = {{pts({{0, 0}, {2, 0}, {2, 1}, {0, 1}}), q(1)},
                                            {pts({{0, 1}, {1, 1}, {1, 2}, {0, 2}}), q(1)}};
  const Vec3 v{q(1), q(-2), q(1, 3)};  // rotation center (6, 3), outside
  const std::vector<PointMass> one = pressure_masses({{kL, q(1)}}, 16), two = pressure_masses(pieces, 16);
  BOOST_TEST((total_weight(one) == total_weight(two)));
  BOOST_TEST((center_of_friction(one) == center_of_friction(two)));
  const Wrench a = pusher_wrench(one, v), b = pusher_wrench(two, v);
  for (int i = 0; i < 3; ++i) BOOST_TEST(std::abs(a[i] - b[i]) < 1e-4);
}

BOOST_AUTO_TEST_CASE(AdversaryCheckOnTheLShapesUniformPressure) {
  // cases/l_shape.json, bottom edge, mu = 1/2. The slider frame has its origin at the
  // area centroid, so the uniform pressure has its COF exactly at the origin: an
  // admissible distribution for the adversary's exact check.
  const Slider slider(kL, std::nullopt, std::nullopt);
  const LineContact contact = make_line_contact(slider.to_slider_frame({q(0), q(0)}),
                                                slider.to_slider_frame({q(2), q(0)}), {q(0), q(1)});
  const StableRegion region = stable(slider, contact, q(1, 2));
  const SlackFacets facets = slack_facets(region.composite);
  std::vector<Vec2> frame;
  for (const Vec2& p : kL) frame.push_back(slider.to_slider_frame(p));
  const std::vector<PointMass> m = pressure_masses({{frame, q(1, 3)}}, 3);
  BOOST_TEST((total_weight(m) == q(1)));
  BOOST_TEST((center_of_friction(m) == Vec2{}));
  // Stable's extreme rays: sound for every distribution, so for this one.
  BOOST_TEST(!region.cone.rays().empty());
  for (const Vec3& v : region.cone.rays()) {
    const WitnessCheck c = check_witness(slider.support(), facets, v, m);
    BOOST_TEST(to_string(c.status) == std::string("does_not_refute"));
  }
  // Negative control: the sideways translation along the edge needs a tangential
  // force outside the friction cone; the uniform pressure refutes it exactly.
  const WitnessCheck side = check_witness(slider.support(), facets, Vec3{q(1), q(0), q(0)}, m);
  BOOST_TEST(to_string(side.status) == std::string("refutes"));
  std::cout << "L-shape uniform pressure (" << m.size() << " exact masses): " << region.cone.rays().size()
            << " Stable rays not refuted; the sideways translation refuted\n";
}
