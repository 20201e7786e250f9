#define BOOST_TEST_MODULE steering
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>

#include "analysis/controllability/steering.h"

// Prop. 2's constructive proof: plans built from two directions land on any goal when
// integrated in closed form.

using namespace pushcert;

namespace {
Vec3 V(long x, long y, long z) { return {Rational(x), Rational(y), Rational(z)}; }
}  // namespace

BOOST_AUTO_TEST_CASE(PlansLandOnRandomGoals) {
  // Pairs from the square pushed on its bottom edge (Stable's extremal directions):
  // a rotation with a translation (Fig. 4), two rotations of opposite senses and two
  // of the same sense (Fig. 5).
  const std::pair<Vec3, Vec3> pairs[] = {{V(0, 3, 1), V(1, 2, 0)},
                                         {V(-1, 2, 0), V(0, 3, -1)},
                                         {V(0, 3, 1), V(0, 3, -1)},
                                         {V(0, 3, 1), V(-47, 324, 64)},
                                         {V(1, 17, 6), V(-1, 8, -1)}};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> pos(-20, 20), ang(-M_PI, M_PI);
  double worst = 0;
  for (const auto& p : pairs) {
    for (int trial = 0; trial < 200; ++trial) {
      const Pose start{pos(rng), pos(rng), ang(rng)}, goal{pos(rng), pos(rng), ang(rng)};
      const std::vector<PushSegment> plan = steer(p.first, p.second, start, goal);
      for (const PushSegment& s : plan) {
        BOOST_TEST(s.t > 0);  // forward only: pushing cannot pull
        BOOST_TEST((s.v == (s.control == 0 ? p.first : p.second)));
      }
      const double e = pose_error(integrate(start, plan), goal);
      worst = std::max(worst, e);
      BOOST_TEST(e < 1e-8);
    }
  }
  BOOST_TEST_MESSAGE("worst landing error " << worst);
}

BOOST_AUTO_TEST_CASE(ARotationAndATranslationNeedAtMostThreePushes) {
  const std::vector<PushSegment> plan = steer(V(0, 3, 1), V(1, 2, 0), Pose{0, 0, 0}, Pose{5, -7, 2});
  BOOST_TEST(plan.size() <= 3u);
}

BOOST_AUTO_TEST_CASE(DirectionsThatCannotSteerAreRejected) {
  BOOST_CHECK_THROW(steer(V(1, 2, 0), V(-1, 2, 0), Pose{}, Pose{1, 1, 1}), std::invalid_argument);
  BOOST_CHECK_THROW(steer(V(0, 3, 1), V(0, -3, -1), Pose{}, Pose{1, 1, 1}), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(LargeComponentsSteerAsTheirRays) {
  // Witness directions are primitive integer vectors and can have huge components: a
  // whole turn then takes a tiny time, and must not be dropped as a push of no length.
  // The same rays scaled down give the same motion.
  const Vec3 v1{Rational("-270998195690975419"), Rational("66865881743549492"), Rational("-4224962105569236")};
  const Vec3 v2{Rational(-539051), Rational(10998), Rational(0)};
  const Pose start{-4.2354412378815631, -3.2638634414743417, 1.5541049547123427};
  const Pose goal{-0.66004441246193757, -3.90148178261156, 0.64620997985738171};
  const std::vector<PushSegment> plan = steer(v1, v2, start, goal);
  BOOST_TEST(plan.size() == 3u);
  BOOST_TEST(pose_error(integrate(start, plan), goal) < 1e-8);
  const Vec3 small = Rational(1) / Rational("4224962105569236") * v1;
  BOOST_TEST(pose_error(integrate(start, steer(small, v2, start, goal)), goal) < 1e-8);
}
