#define BOOST_TEST_MODULE control_system
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>

#include "analysis/controllability/control_system.h"

using namespace pushcert;

namespace {

Vec3 V(long x, long y, long z) { return {Rational(x), Rational(y), Rational(z)}; }

// X_u(q) in doubles, for a numerical bracket by central differences.
void field(const Vec3& v, double theta, double out[3]) {
  const double vx = to_double(v.x), vy = to_double(v.y), w = to_double(v.z);
  out[0] = std::cos(theta) * vx - std::sin(theta) * vy;
  out[1] = std::sin(theta) * vx + std::cos(theta) * vy;
  out[2] = w;
}

// [X, Y] = (dY/dq) X - (dX/dq) Y, derivatives by central differences in theta (the
// fields do not depend on the position).
void numerical_bracket(const Vec3& x, const Vec3& y, double theta, double out[3]) {
  const double h = 1e-6;
  double xp[3], xm[3], yp[3], ym[3], xq[3], yq[3];
  field(x, theta + h, xp);
  field(x, theta - h, xm);
  field(y, theta + h, yp);
  field(y, theta - h, ym);
  field(x, theta, xq);
  field(y, theta, yq);
  for (int i = 0; i < 3; ++i) out[i] = (yp[i] - ym[i]) / (2 * h) * xq[2] - (xp[i] - xm[i]) / (2 * h) * yq[2];
}

}  // namespace

BOOST_AUTO_TEST_CASE(TheClosedFormBracketMatchesANumericalBracket) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> c(-9, 9);
  // Pythagorean orientations (3,4,5), (5,12,13), (8,15,17) and their signs.
  const long triples[][3] = {{3, 4, 5}, {5, 12, 13}, {8, 15, 17}, {1, 0, 1}, {0, 1, 1}};
  for (int trial = 0; trial < 100; ++trial) {
    const Vec3 v1 = V(c(rng), c(rng), c(rng)), v2 = V(c(rng), c(rng), c(rng));
    const long* t = triples[trial % 5];
    const Rational cs(t[0], t[2]), sn(trial % 2 ? -t[1] : t[1], t[2]);
    const Vec3 b = lie_bracket(v1, v2, cs, sn);
    double num[3];
    numerical_bracket(v1, v2, std::atan2(to_double(sn), to_double(cs)), num);
    BOOST_TEST(std::abs(to_double(b.x) - num[0]) < 1e-6);
    BOOST_TEST(std::abs(to_double(b.y) - num[1]) < 1e-6);
    BOOST_TEST(std::abs(to_double(b.z) - num[2]) < 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(TheDeterminantOfSection2_3IsExactAtEveryConfiguration) {
  std::mt19937 rng(8);
  std::uniform_int_distribution<int> c(-9, 9);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 v1 = V(c(rng), c(rng), c(rng)), v2 = V(c(rng), c(rng), c(rng));
    const Rational cs(trial % 3 ? 3 : 5, trial % 3 ? 5 : 13), sn(trial % 3 ? 4 : -12, trial % 3 ? 5 : 13);
    const Rational d = det(vector_field(v1, cs, sn), vector_field(v2, cs, sn), lie_bracket(v1, v2, cs, sn));
    BOOST_TEST(to_string(d) == to_string(accessibility_determinant(v1, v2)));
    // Prop. 1: nonzero iff not both translations and not parallel.
    const bool lie_rank = sign(accessibility_determinant(v1, v2)) != 0;
    const bool prop1 = (sign(v1.z) != 0 || sign(v2.z) != 0) && !is_zero(cross(v1, v2));
    BOOST_TEST(lie_rank == prop1);
  }
}

BOOST_AUTO_TEST_CASE(AConfigurationMustBeAUnitRotation) {
  BOOST_CHECK_THROW(vector_field(V(1, 0, 0), Rational(1), Rational(1)), std::invalid_argument);
}
