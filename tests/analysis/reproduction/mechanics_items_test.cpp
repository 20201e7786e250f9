#define BOOST_TEST_MODULE mechanics_items
#include <boost/test/unit_test.hpp>

// The reproduction items of the line-contact mechanics (prop6, thm4) and of the
// adversary's findings (finding_tipline, finding_conservatism, finding_claims), run on
// the bundled cases: each reproduces its claim with a count of instances and says what
// it ran and found. Negative controls: Proposition 6's experiment on a contact whose
// cone has a pure force must fail (Stable's translation there is not refutable), and
// Theorem 4's check on a direction the adversary refutes, with the refuting
// distribution, must not report sticking as the only consistent mode.

#include <chrono>
#include <iostream>
#include <map>
#include <string>

#include "analysis/adversary/probe.h"
#include "analysis/adversary/slack_facets.h"
#include "analysis/reproduction/line_contact_support.h"
#include "analysis/reproduction/experiments.h"
#include "geometry/stable.h"
#include "geometry/velocity.h"
#include "reports/case_reader.h"
#include "tests/support/bundled_inputs.h"

using namespace pushcert;
using namespace pushcert::reproduction;

namespace {

Rational q(long n, long d = 1) { return Rational(n) / Rational(d); }

Case bundled_case(const std::string& path) { return read_case_file(std::string(PUSHCERT_CASES_DIR) + "/" + path); }

Inputs bundled_inputs() { return test::bundled_inputs(); }

const std::string* fact(const ItemResult& r, const std::string& name) {
  for (const Fact& f : r.facts)
    if (f.name == name) return &f.value;
  return nullptr;
}

void print(const ItemResult& r) {
  std::cout << r.id << ": " << to_string(r.status) << ", instances " << r.instances << ", " << r.seconds << " s\n  "
            << r.detail << "\n  " << r.result << "\n";
  for (const Fact& f : r.facts) std::cout << "    " << f.name << ": " << f.value << "\n";
  for (const Figure& f : r.figures) {
    std::size_t points = 0;
    for (const Series& s : f.series) points += s.points.size();
    std::cout << "    figure \"" << f.title << "\": " << f.series.size() << " series, " << points << " points\n";
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(EveryItemReproducesItsClaimOnTheBundledInputs) {
  const Inputs in = bundled_inputs();
  double total = 0;
  for (const char* id : {"prop6", "thm4", "finding_tipline", "finding_conservatism", "finding_claims"}) {
    const Experiment* e = find_experiment(id);
    BOOST_REQUIRE_MESSAGE(e != nullptr, id << " is not registered");
    const ItemResult r = run_item(*e, in);
    print(r);
    total += r.seconds;
    BOOST_TEST((r.status == Status::kReproduced), id << ": " << r.detail);
    BOOST_TEST(r.instances > 0, id);
    BOOST_TEST(!r.experiment.empty(), id);
    BOOST_TEST(!r.result.empty(), id);
    BOOST_TEST(!r.detail.empty(), id);
    BOOST_TEST(!r.facts.empty(), id);
    BOOST_TEST(!r.claim.empty(), id);
  }
  std::cout << "five items: " << total << " s\n";
}

BOOST_AUTO_TEST_CASE(Prop6FailsOnAContactWhoseConeHasAPureForce) {
  // single_pure_force: the contact [1/2, 1] of the square with mu = 1/2 can push
  // through the COF along the friction edge (-1/2, 1) from (1/2, -1), on F's boundary;
  // Stable finds that translation (-1, 2, 0), whose wrench lies on F for every
  // distribution (slack exactly 0): not refutable. Run as if it were no_pure_force, the
  // experiment must not claim every direction refuted.
  Inputs in = bundled_inputs();
  for (NamedCase& c : in.cases)
    if (c.name == "no_pure_force") c.value = bundled_case("single_pure_force.json");
  const ItemResult r = run_item(*find_experiment("prop6"), in);
  print(r);
  BOOST_TEST((r.status == Status::kFailed));
  const std::string* not_refuted = fact(r, "not refuted");
  BOOST_REQUIRE(not_refuted != nullptr);
  BOOST_TEST(*not_refuted != "0");
  const std::string* stable_dirs = fact(r, "directions: Stable (refuted / tried)");
  BOOST_REQUIRE(stable_dirs != nullptr);
  BOOST_TEST(*stable_dirs == "0 / 1");
}

BOOST_AUTO_TEST_CASE(Theorem4CheckRejectsDirectionsTheAdversaryRefutes) {
  // The square, bottom edge, mu = 1/2 (cases/square.json). Outside Stable: the
  // translation (1, 1) (outside the friction cone: every distribution demands the pure
  // force (1, 1)/sqrt 2, outside F) and the ccw rotation about (-3/2, 0), which the far
  // corners refute (docs/adversary.md). With the refuting distribution, sticking is
  // inconsistent, so Theorem 4's check must say contradicted, not sticking only.
  const Case sq = bundled_case("square.json");
  const LineContact& bottom = sq.contacts[0].line;
  const StableRegion region = stable(sq.slider, bottom, sq.mu);
  DiscreteAdversary adversary(sample_support(sq.slider.support(), 1000), slack_facets(region.composite));
  const Vec3 inside{q(0), q(1), q(0)};  // straight up: in Stable
  BOOST_REQUIRE(region.cone.contains(inside));
  for (const Vec3& v : {Vec3{q(1), q(1), q(0)}, rotation_about(Vec2{q(-3, 2), q(0)}, q(1))}) {
    BOOST_REQUIRE(!region.cone.contains(v));
    const DirectionProbe p = probe_direction(adversary, sq.slider.support(), v, 2000, 1);
    BOOST_REQUIRE_MESSAGE(p.refuted_exactly, direction_text(v) << " not refuted");
    const Theorem4Check outside = theorem4_check(p.result.witness, bottom, sq.mu, v);
    BOOST_TEST((outside.verdict == StickingVerdict::kContradicted), direction_text(v) << ": " << outside.detail);
    BOOST_TEST((outside.simulation.modes[0].state == ModeState::kInconsistent));
    // The same distribution pushed straight up sticks, and only sticks (Theorem 4).
    const Theorem4Check up = theorem4_check(p.result.witness, bottom, sq.mu, inside);
    BOOST_TEST((up.verdict == StickingVerdict::kStickingOnly), up.detail);
  }
}

BOOST_AUTO_TEST_CASE(TheSameSeedGivesTheSameRecordAndAnotherSeedReproducesToo) {
  // The generated families come from SeededRandom streams of Inputs::seed alone.
  const Inputs in = bundled_inputs();
  for (const char* id : {"prop6", "thm4"}) {
    const ItemResult a = run_item(*find_experiment(id), in);
    const ItemResult b = run_item(*find_experiment(id), in);
    BOOST_TEST(a.detail == b.detail, id);
    BOOST_TEST(a.result == b.result, id);
    Inputs other = in;
    other.seed = in.seed + 1;
    const ItemResult c = run_item(*find_experiment(id), other);
    BOOST_TEST((c.status == Status::kReproduced), id << ": " << c.detail);
    BOOST_TEST(c.result != a.result, id << ": another seed, other instances");
  }
}
