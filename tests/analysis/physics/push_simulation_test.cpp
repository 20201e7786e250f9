#define BOOST_TEST_MODULE push_simulation
#include <boost/test/unit_test.hpp>

// Pushes simulated in Box2D held against the paper's model (docs/simulate.md): known
// answers on the square (cases/square.json: the 2 x 2 square, COF at its center,
// mu = 1/2, contact "bottom" from (-1,-1) to (1,-1), inward normal (0,1)), the
// engine's friction law at the feet, quasi-staticity, determinism and the caller
// errors. Worst-case feet come from the adversary (analysis/adversary/probe.h), random
// ones from random_feet.

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/adversary/probe.h"
#include "analysis/physics/feet.h"
#include "analysis/physics/push_simulation.h"
#include "analysis/reproduction/physics_cases.h"
#include "analysis/stable_analysis.h"
#include "geometry/seeded_random.h"
#include "geometry/velocity.h"
#include "reports/case_reader.h"

using namespace pushcert;

namespace {

Case read(const std::string& name) { return read_case_file(std::string(PUSHCERT_CASES_DIR) + "/" + name + ".json"); }

Rational q(long p, long d = 1) { return Rational(p, d); }

ProbeOptions quick() {
  ProbeOptions o;
  o.samples = 1500;
  o.global_evaluations = 3000;
  return o;
}

ProbeResult worst(const Case& c, std::size_t contact, const Vec3& v) {
  const std::vector<ContactStable> st = analyze_stable(c, {contact});
  return probe(c.slider, st[contact].region->composite, v, quick());
}

// Just beside the contact's end a = (-1, -1), on the contact line: the rotation ccw
// about (-11/10, -1). Its rotation center lies outside Stable's region (the ccw
// wedge's apex is (-3, 0)), and the adversary refutes it with two feet.
Vec3 beside_the_end() { return rotation_about({q(-11, 10), q(-1)}, q(1)); }

// The friction law at the feet over the frames after the ramp, for the feet sliding
// faster than a tenth of the push speed: the largest angle between a foot's force and
// the opposite of its velocity, and the range of |force| / cap.
struct Law {
  double worst_angle = 0;
  double min_ratio = 1e300;
  double max_ratio = 0;
  int samples = 0;
};
Law friction_law(const PushSimulation& r, const PushSimulationOptions& o) {
  const PushTrajectory& t = r.trajectory;
  Law law;
  for (Eigen::Index f = 0; f < t.time.size(); ++f) {
    if (t.time[f] <= o.ramp_time) continue;
    for (Eigen::Index j = 0; j < t.foot_force_cap.size(); ++j) {
      const double fx = t.foot_force(f, 2 * j), fy = t.foot_force(f, 2 * j + 1);
      const double ux = t.foot_velocity(f, 2 * j), uy = t.foot_velocity(f, 2 * j + 1);
      const double force = std::hypot(fx, fy), speed = std::hypot(ux, uy);
      law.max_ratio = std::max(law.max_ratio, force / t.foot_force_cap[j]);
      if (speed < 0.1 * o.speed) continue;
      const double cosine = std::clamp(-(fx * ux + fy * uy) / (force * speed), -1.0, 1.0);
      law.worst_angle = std::max(law.worst_angle, std::acos(cosine));
      law.min_ratio = std::min(law.min_ratio, force / t.foot_force_cap[j]);
      ++law.samples;
    }
  }
  return law;
}

}  // namespace

BOOST_AUTO_TEST_CASE(ATranslationAlongTheNormalSticksForAnyFeet) {
  // Under a translation every foot moves alike, so the support demands f = (0, 1, 0)
  // whatever the distribution (its moment about the COF vanishes): a pure normal force,
  // inside the composite friction cone. Sticking is the only consistent mode.
  const Case c = read("square");
  const Vec3 up{q(0), q(1), q(0)};
  std::vector<std::vector<PointMass>> sets = {worst(c, 0, up).witness};
  for (std::size_t n : {1, 2, 3, 7, 20}) sets.push_back(random_feet(c.slider, n, 100 + n));
  for (const std::vector<PointMass>& feet : sets) {
    const PushSimulation r = simulate_push(c, 0, up, feet, q(1, 2), q(2));
    BOOST_TEST(r.stuck, feet.size() << " feet: drift " << r.max_drift << " against " << r.tolerance);
    BOOST_TEST(r.max_drift <= r.tolerance);
    BOOST_TEST(r.max_rotation < 1e-4);
  }
}

BOOST_AUTO_TEST_CASE(StablesExtremeDirectionsStickUnderTheAdversarysWorstFeet) {
  // Stable's four extreme rays of the bottom contact, (-1,2,0), (1,2,0), (0,3,1) and
  // (0,3,-1) (cases/square.json), are stable for every distribution with the COF at the
  // center; the adversary's worst distribution for each does not refute it.
  const Case c = read("square");
  const std::vector<ContactStable> st = analyze_stable(c, {0});
  BOOST_REQUIRE(st[0].region->extremal.size() == 4u);
  for (const ExtremalDirection& e : st[0].region->extremal) {
    const ProbeResult w = worst(c, 0, e.v);
    BOOST_REQUIRE(!w.refuted);
    for (const std::vector<PointMass>& feet : {w.witness, random_feet(c.slider, 6, 7)}) {
      const PushSimulation r = simulate_push(c, 0, e.v, feet, q(1, 2), q(2));
      BOOST_TEST(r.stuck, to_string(e.v.x) << "," << to_string(e.v.y) << "," << to_string(e.v.z) << ": drift "
                                          << r.max_drift << " against " << r.tolerance);
    }
  }
}

BOOST_AUTO_TEST_CASE(ARotationJustBesideTheContactEndSlipsUnderTheAdversarysWitness) {
  const Case c = read("square");
  const Vec3 v = beside_the_end();
  const ProbeResult w = worst(c, 0, v);
  BOOST_REQUIRE(w.refuted);
  BOOST_TEST(w.witness.size() == 2u);
  const PushSimulation r = simulate_push(c, 0, v, w.witness, q(1, 2), q(2));
  BOOST_TEST(!r.stuck);
  // Not a marginal call: the slider leaves the rigid stuck motion by far more than the
  // tolerance (it turns away from the pusher about the contact end).
  BOOST_TEST(r.max_drift > 10 * r.tolerance);
  BOOST_TEST(r.max_rotation > 0.01);
  // Stopped when slipped, the same push ends at the first step beyond the tolerance:
  // the same verdict, the same trajectory up to there, fewer steps.
  PushSimulationOptions stop;
  stop.stop_when_slipped = true;
  const PushSimulation s = simulate_push(c, 0, v, w.witness, q(1, 2), q(2), stop);
  BOOST_TEST(!s.stuck);
  BOOST_TEST(s.steps < r.steps);
  BOOST_TEST(s.distance < r.distance);
  BOOST_TEST(s.max_drift > s.tolerance);
  BOOST_TEST(s.max_drift <= r.max_drift);
  BOOST_TEST(s.trajectory.time[s.trajectory.time.size() - 1] == static_cast<double>(s.steps) * stop.time_step);
  BOOST_TEST(s.trajectory.slider_pose(1, 0) == r.trajectory.slider_pose(1, 0));
}

BOOST_AUTO_TEST_CASE(AFrictionlessContactSlides) {
  // cases/frictionless.json: the square with mu = 0. The pusher's oblique translation
  // (1, 2) can only press along the normal (0, 1), so the slider moves up while the
  // pusher also moves sideways: the contact slides by the pusher's sideways travel,
  // 1/sqrt(5) of the distance 2 (about 0.89). The translation along the normal, whose
  // demanded force is the pure normal force, sticks.
  const Case c = read("frictionless");
  const std::vector<PointMass> feet = random_feet(c.slider, 5, 3);
  const PushSimulation oblique = simulate_push(c, 0, {q(1), q(2), q(0)}, feet, q(1, 2), q(2));
  BOOST_TEST(!oblique.stuck);
  BOOST_TEST(std::abs(oblique.max_slip - 2 / std::sqrt(5.0)) < 0.05);
  const PushSimulation normal = simulate_push(c, 0, {q(0), q(1), q(0)}, feet, q(1, 2), q(2));
  BOOST_TEST(normal.stuck);
}

BOOST_AUTO_TEST_CASE(EachFootsForceOpposesItsSlidingVelocityAndIsCappedByItsLoad) {
  // A rotation about Stable's apex (-3, 0): every foot slides over the table, so each
  // carries Coulomb's force, mu_support times its load against its velocity. The
  // tolerances (docs/simulate.md): 1e-3 rad for the direction (measured: under 2e-4
  // rad), |force| / cap within 1e-5 of 1 (float32). With the friction joint on the
  // slider itself the law fails by tenths of a radian: the joint's force follows
  // -K^-1 u, K its effective mass matrix at the foot, not -u.
  const Case c = read("square");
  const Vec3 v{q(0), q(3), q(1)};
  const std::vector<PointMass> feet = random_feet(c.slider, 9, 5);
  const PushSimulationOptions o;
  const Law law = friction_law(simulate_push(c, 0, v, feet, q(1, 2), q(2), o), o);
  BOOST_TEST(law.samples > 1000);
  BOOST_TEST(law.worst_angle < 1e-3);
  BOOST_TEST(law.min_ratio > 1 - 1e-5);
  BOOST_TEST(law.max_ratio < 1 + 1e-5);
  // While the slider slips (beside the end, under the witness) no foot exceeds its cap.
  const ProbeResult w = worst(c, 0, beside_the_end());
  const Law slipping = friction_law(simulate_push(c, 0, beside_the_end(), w.witness, q(1, 2), q(2), o), o);
  BOOST_TEST(slipping.max_ratio < 1 + 1e-5);
  PushSimulationOptions direct;
  direct.foot_bodies = false;
  const Law broken = friction_law(simulate_push(c, 0, v, feet, q(1, 2), q(2), direct), direct);
  BOOST_TEST(broken.worst_angle > 0.1);
}

BOOST_AUTO_TEST_CASE(EveryFootReachesTheSameFractionOfItsCapFromTheStartOfThePush) {
  // Two feet on the x axis with unequal loads, (1/4, 0) carrying 4/5 and (-1, 0) 1/5
  // (their mean is the COF), under the normal translation: Coulomb's law gives each
  // foot its cap as soon as it slides. The engine's friction joint reaches its cap only
  // after the solver has accumulated it, a foot body's mass times its velocity per
  // iteration, from the start of the ramp on; with the feet's masses shared by load
  // every foot is at the same fraction of its cap meanwhile, so the feet's forces keep
  // the distribution's proportions (and its mean at the COF). With equal foot masses
  // (the set-up before) the light foot saturates first and the heavy one lags at a
  // quarter of its fraction: an effective distribution off the COF, which made the
  // adversary's worst feet of short contacts slip at the start of the ramp
  // (docs/simulate.md, "Diagnosis").
  const Case c = read("square");
  const std::vector<PointMass> feet = {{{q(1, 4), q(0)}, q(4, 5)}, {{q(-1), q(0)}, q(1, 5)}};
  auto spread = [&](const PushSimulationOptions& o) {
    PushSimulationOptions frames = o;
    frames.max_frames = 100000;
    const PushSimulation r = simulate_push(c, 0, {q(0), q(1), q(0)}, feet, q(1, 2), q(1, 100), frames);
    const PushTrajectory& t = r.trajectory;
    double worst = 0;
    for (Eigen::Index f = 1; f < t.time.size(); ++f) {
      const double heavy = std::hypot(t.foot_force(f, 0), t.foot_force(f, 1)) / t.foot_force_cap[0];
      const double light = std::hypot(t.foot_force(f, 2), t.foot_force(f, 3)) / t.foot_force_cap[1];
      worst = std::max(worst, std::abs(heavy - light));
    }
    return worst;
  };
  BOOST_TEST(spread({}) < 0.05);  // measured 0.021
  PushSimulationOptions equal;
  equal.foot_mass_by_load = false;
  equal.foot_mass_fraction = 1e-3;
  BOOST_TEST(spread(equal) > 0.5, "equal masses: " << spread(equal));
}

BOOST_AUTO_TEST_CASE(TheRandomSlidersPushesThatSlippedEarlyStick) {
  // Two of the pushes that slipped early in the physics item's first campaign, re-run
  // with the item's random sliders and feet (reproduction seed 1996): random_10's
  // contact e3 at Stable's ray (-6251, -69378, 77) under the LP's worst feet (slack
  // 4.2e-3), and random_8's e0 (mu = 3/2) at its ray (21398774, 37749788, -6003) under
  // a random set (slack 3.1e-3). Both are stable, and stick with the calibration; at the
  // previous one (10 + 5 iterations, equal feet of 1/1000 of the slider's mass) the
  // first slipped after 0.1% of the push (its heavy foot under its cap during the ramp)
  // and the second after 3% (the 10-iteration solver lost the split of the normal force
  // between the contact's two points, all but 1.5% of it at one end).
  const std::vector<Case> sliders =
      reproduction::physics_random_sliders(derived_seed(1996, reproduction::kPhysicsRandomSliderStream), 11);
  PushSimulationOptions previous;
  previous.velocity_iterations = 10;
  previous.foot_mass_by_load = false;
  previous.foot_mass_fraction = 1e-3;
  previous.stop_when_slipped = true;
  PushSimulationOptions calibration;
  calibration.stop_when_slipped = true;
  auto contact = [](const Case& c, const std::string& id) {
    std::size_t k = 0;
    while (c.contacts.at(k).id != id) ++k;
    return k;
  };
  {
    const Case& c = sliders[10];
    const std::size_t k = contact(c, "e3");
    const Vec3 v{q(-6251), q(-69378), q(77)};
    ProbeOptions lp;
    lp.samples = 1500;
    lp.global_evaluations = 0;
    lp.refine = false;
    lp.seed = 1996;
    const std::vector<ContactStable> st = analyze_stable(c, {k});
    const ProbeResult w = probe(c.slider, st[k].region->composite, v, lp);
    BOOST_REQUIRE(!w.refuted);
    BOOST_TEST(w.slack > 4e-3);
    BOOST_TEST(simulate_push(c, k, v, w.witness, q(1, 2), default_push_distance(c.slider), calibration).stuck);
    BOOST_TEST(!simulate_push(c, k, v, w.witness, q(1, 2), default_push_distance(c.slider), previous).stuck);
  }
  {
    const Case& c = sliders[8];
    const std::size_t k = contact(c, "e0");
    const Vec3 v{q(21398774), q(37749788), q(-6003)};
    const std::vector<PointMass> feet = random_feet(c.slider, 6, 17606761078148093032ULL);
    BOOST_TEST(simulate_push(c, k, v, feet, q(1, 2), default_push_distance(c.slider), calibration).stuck);
    BOOST_TEST(!simulate_push(c, k, v, feet, q(1, 2), default_push_distance(c.slider), previous).stuck);
  }
}

BOOST_AUTO_TEST_CASE(InertiaDoesNotChangeTheOutcome) {
  // Quasi-static: the slider's inertial force stays a small fraction of the feet's
  // friction (the ramp's acceleration, 0.05 m/s over 1 s, against mu_support g, is
  // about 0.01), and four times the slider's mass at the same loads changes neither
  // verdict and moves the drift by far less than the tolerance.
  const Case c = read("square");
  const std::vector<PointMass> feet = random_feet(c.slider, 6, 21);
  PushSimulationOptions heavy;
  heavy.slider_mass *= 4;
  for (const Vec3& v : {Vec3{q(0), q(3), q(1)}, beside_the_end()}) {
    const std::vector<PointMass> f = sign(v.x) == 0 ? feet : worst(c, 0, v).witness;
    const PushSimulation light = simulate_push(c, 0, v, f, q(1, 2), q(2));
    const PushSimulation four = simulate_push(c, 0, v, f, q(1, 2), q(2), heavy);
    BOOST_TEST(light.stuck == four.stuck);
    if (light.stuck) BOOST_TEST(std::abs(light.max_drift - four.max_drift) < 0.1 * light.tolerance);
    BOOST_TEST(light.inertia_ratio < 0.05);
  }
}

BOOST_AUTO_TEST_CASE(TheSameInputGivesTheSameTrajectory) {
  const Case c = read("square");
  const std::vector<PointMass> feet = random_feet(c.slider, 4, 9);
  const PushSimulation a = simulate_push(c, 0, {q(1), q(4), q(1)}, feet, q(1, 2), q(1));
  const PushSimulation b = simulate_push(c, 0, {q(1), q(4), q(1)}, feet, q(1, 2), q(1));
  BOOST_TEST(a.max_drift == b.max_drift);
  BOOST_TEST((a.trajectory.slider_pose == b.trajectory.slider_pose));
  BOOST_TEST((a.trajectory.foot_force == b.trajectory.foot_force));
  BOOST_TEST(a.steps == b.steps);
}

BOOST_AUTO_TEST_CASE(WithoutRebasingFarFromTheOriginFloat32BreaksSticking) {
  // 10^4 m from the engine's origin a float32 position resolves about 1e-3 m, four
  // times a step's travel (0.05 m/s / 200 = 2.5e-4 m): the translation along the
  // normal, which sticks for any feet, drifts off when the origin stays put, and sticks
  // when it follows the slider.
  const Case c = read("square");
  const std::vector<PointMass> feet = random_feet(c.slider, 3, 2);
  PushSimulationOptions far;
  far.engine_start = 10000;
  BOOST_TEST(simulate_push(c, 0, {q(0), q(1), q(0)}, feet, q(1, 2), q(2), far).stuck);
  far.rebase_origin = false;
  BOOST_TEST(!simulate_push(c, 0, {q(0), q(1), q(0)}, feet, q(1, 2), q(2), far).stuck);
}

BOOST_AUTO_TEST_CASE(RandomFeetAreAdmissibleAndSeeded) {
  for (const char* name : {"square", "triangle", "legs", "offset_cof"}) {
    const Case c = read(name);
    for (std::size_t n : {1, 2, 3, 4, 5, 11}) {
      const std::vector<PointMass> feet = random_feet(c.slider, n, 42);
      BOOST_CHECK_NO_THROW(validate_feet(c.slider, feet));
      if (c.slider.support().kind == SupportRegion::Kind::kPolygon) BOOST_TEST(feet.size() == n);
      const std::vector<PointMass> again = random_feet(c.slider, n, 42);
      BOOST_REQUIRE(again.size() == feet.size());
      for (std::size_t i = 0; i < feet.size(); ++i) BOOST_TEST((again[i].at == feet[i].at && again[i].weight == feet[i].weight));
    }
    const std::vector<PointMass> a = random_feet(c.slider, 6, 1), b = random_feet(c.slider, 6, 2);
    BOOST_TEST(!(a.size() == b.size() && a[0].at == b[0].at));
  }
}

namespace {

// The message of the std::invalid_argument that `f` throws ("" if none).
template <class F>
std::string rejection(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

BOOST_AUTO_TEST_CASE(BadInputIsRejectedWithTheFieldAndTheReason) {
  const Case c = read("square");
  const Vec3 up{q(0), q(1), q(0)};
  const std::vector<PointMass> good = {{{q(1, 2), q(0)}, q(1)}, {{q(-1, 2), q(0)}, q(1)}};
  auto run = [&](const std::vector<PointMass>& feet, const Vec3& v, const Rational& mu_s, const Rational& d,
                 std::size_t contact = 0) { return [=, &c] { simulate_push(c, contact, v, feet, mu_s, d); }; };
  const std::vector<PointMass> off_center = {{{q(1, 2), q(0)}, q(1)}, {{q(-1, 4), q(0)}, q(1)}};
  BOOST_TEST(rejection(run(off_center, up, q(1), q(1))).find("feet: the weighted mean of the feet is (1/8, 0)") == 0u);
  const std::vector<PointMass> outside = {{{q(3), q(0)}, q(1)}, {{q(-3), q(0)}, q(1)}};
  BOOST_TEST(rejection(run(outside, up, q(1), q(1))).find("feet[0]: the point (3, 0)") == 0u);
  const std::vector<PointMass> negative = {{{q(1, 2), q(0)}, q(-1)}, {{q(-1, 2), q(0)}, q(1)}};
  BOOST_TEST(rejection(run(negative, up, q(1), q(1))).find("feet[0]: weight -1 is not positive") == 0u);
  BOOST_TEST(rejection(run({}, up, q(1), q(1))).find("feet: no feet") == 0u);
  BOOST_TEST(rejection(run(good, Vec3{}, q(1), q(1))).find("direction: the zero twist") == 0u);
  BOOST_TEST(rejection(run(good, up, q(0), q(1))).find("mu_support: 0 is not positive") == 0u);
  BOOST_TEST(rejection(run(good, up, q(1), q(-1))).find("distance: -1 is not positive") == 0u);
  BOOST_TEST(rejection(run(good, up, q(1), q(1), 7)).find("contact: index 7") == 0u);
  BOOST_TEST(rejection([&] { random_feet(c.slider, 0, 1); }).find("random feet: count 0") == 0u);
  PushSimulationOptions bad;
  bad.time_step = 0;
  BOOST_TEST(rejection([&] { simulate_push(c, 0, up, good, q(1), q(1), bad); }).find("time_step") !=
             std::string::npos);
}
