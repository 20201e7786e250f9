#define BOOST_TEST_MODULE pose
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>

#include "analysis/pose.h"

// Poses and their closed-form motion under a body twist (docs/conventions.md): known
// answers, and the invariances that any rigid motion has.

using namespace pushcert;

namespace {
Vec3 V(long x, long y, long z) { return {Rational(x), Rational(y), Rational(z)}; }
}  // namespace

BOOST_AUTO_TEST_CASE(IntegrationFollowsTheVelocityConvention) {
  // A ccw quarter turn about the body point (-3, 0) from the origin: the COF moves
  // around the world point (-3, 0) to (-3, 3).
  const Pose q = integrate(Pose{0, 0, 0}, V(0, 3, 1), M_PI / 2);
  BOOST_TEST(std::abs(q.x + 3) < 1e-12);
  BOOST_TEST(std::abs(q.y - 3) < 1e-12);
  BOOST_TEST(std::abs(q.theta - M_PI / 2) < 1e-12);
  // A translation along body (1, 2) at theta = pi/2 moves along world (-2, 1).
  const Pose t = integrate(Pose{1, 1, M_PI / 2}, V(1, 2, 0), 2);
  BOOST_TEST(std::abs(t.x - (1 - 4)) < 1e-12);
  BOOST_TEST(std::abs(t.y - (1 + 2)) < 1e-12);
}

BOOST_AUTO_TEST_CASE(TheRotationCenterStaysFixedAndDistancesAreKept) {
  // Under a rotation about the body point c = (-vy/w, vx/w) the world position of c does
  // not move, and every body point keeps its distance to it; following t1 then t2 is
  // following t1 + t2.
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> k(-9, 9);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int trial = 0; trial < 100; ++trial) {
    const Vec3 v = V(k(rng), k(rng), trial % 2 ? 1 : -2);
    const Pose start{u(rng), u(rng), u(rng)};
    const double t1 = std::abs(u(rng)), t2 = std::abs(u(rng));
    const Pose end = integrate(start, v, t1 + t2);
    const Pose mid = integrate(integrate(start, v, t1), v, t2);
    BOOST_TEST(pose_error(end, mid) < 1e-12);
    const PlanePoint c{-to_double(v.y) / to_double(v.z), to_double(v.x) / to_double(v.z)};
    const PlanePoint c0 = world_point(start, c), c1 = world_point(end, c);
    BOOST_TEST(std::hypot(c0.x - c1.x, c0.y - c1.y) < 1e-12);
    const PlanePoint r{u(rng), u(rng)};
    const PlanePoint r0 = world_point(start, r), r1 = world_point(end, r);
    BOOST_TEST(std::abs(std::hypot(r0.x - c0.x, r0.y - c0.y) - std::hypot(r1.x - c1.x, r1.y - c1.y)) < 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(AnglesWrapToOneTurnAndPoseErrorTakesTheLarger) {
  BOOST_TEST(std::abs(wrapped_angle(3 * M_PI / 2) + M_PI / 2) < 1e-15);
  BOOST_TEST(std::abs(wrapped_angle(-7 * M_PI / 2) - M_PI / 2) < 1e-15);
  BOOST_TEST(wrapped_angle(0.25) == 0.25);
  // 2 pi apart is the same orientation; the position error (3, 4) gives 5.
  BOOST_TEST(pose_error(Pose{0, 0, 0.1}, Pose{0, 0, 0.1 + 2 * M_PI}) < 1e-15);
  BOOST_TEST(pose_error(Pose{0, 0, 0}, Pose{3, 4, 1}) == 5);
  BOOST_TEST(std::abs(pose_error(Pose{0, 0, 0}, Pose{0.1, 0, -2}) - 2) < 1e-15);
  // The world point of the body point (1, 0) at theta = pi/2 from (2, 3) is (2, 4).
  const PlanePoint w = world_point(Pose{2, 3, M_PI / 2}, PlanePoint{1, 0});
  BOOST_TEST(std::abs(w.x - 2) < 1e-15);
  BOOST_TEST(std::abs(w.y - 4) < 1e-15);
}
