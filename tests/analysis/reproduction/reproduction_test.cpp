#define BOOST_TEST_MODULE reproduction
#include <boost/test/unit_test.hpp>

#include <set>
#include <stdexcept>
#include <string>

#include "analysis/reproduction/experiments.h"
#include "analysis/reproduction/items.h"
#include "analysis/stable_analysis.h"
#include "tests/support/bundled_inputs.h"

// The paper's experiments (analysis/reproduction/): each one reproduces its claim on
// the bundled inputs, with its numbers and figures filled in; and each one can fail:
// wrong inputs make the item failed, tampered witnesses are rejected by the checks the
// experiments rely on.

using namespace pushcert;
using namespace pushcert::reproduction;

namespace {

const Inputs& inputs() {
  static const Inputs in = test::bundled_inputs();
  return in;
}

// The ids of one group's experiments.
std::set<std::string> ids(const std::vector<Experiment>& group) {
  std::set<std::string> out;
  for (const Experiment& e : group) out.insert(e.id);
  return out;
}

void expect_reproduced(const std::string& id) {
  const Experiment* e = find_experiment(id);
  BOOST_TEST_REQUIRE(e != nullptr, id);
  const ItemResult r = run_item(*e, inputs());
  BOOST_TEST_MESSAGE(id << ": " << to_string(r.status) << " (" << r.detail << ") in " << r.seconds << " s");
  BOOST_TEST(r.id == id);
  BOOST_TEST(to_string(r.status) == "reproduced", id << ": " << r.detail << " / " << r.result);
  BOOST_TEST(r.instances > 0);
  BOOST_TEST(!r.claim.empty());
  BOOST_TEST(!r.section.empty());
  BOOST_TEST(!r.experiment.empty());
  BOOST_TEST(!r.result.empty());
  BOOST_TEST(!r.detail.empty());
  BOOST_TEST(!r.facts.empty());
  for (const Figure& f : r.figures) {
    BOOST_TEST(!f.title.empty());
    BOOST_TEST(!f.caption.empty());
    std::size_t points = 0;
    for (const Series& s : f.series) points += s.points.size();
    BOOST_TEST(points > 0u, id << ": " << f.title);
  }
}

Inputs without_case(const std::string& name) {
  Inputs in = inputs();
  for (auto it = in.cases.begin(); it != in.cases.end(); ++it)
    if (it->name == name) {
      in.cases.erase(it);
      break;
    }
  return in;
}

}  // namespace

BOOST_AUTO_TEST_CASE(TheItemsAreThePapersClaimsInItsOrder) {
  std::vector<std::string> order;
  for (const Experiment& e : experiments()) order.push_back(e.id);
  const std::vector<std::string> paper = {"prop1", "prop2", "cor1", "prop3", "thm1", "prop4", "cor2",
                                          "prop5", "thm2",  "thm3", "prop6", "thm4", "thm5", "thm6", "thm7"};
  // The paper's items appear in its order (others, such as sec4 and the findings, may
  // sit between and after them).
  std::size_t k = 0;
  for (const std::string& id : order)
    if (k < paper.size() && id == paper[k]) ++k;
  BOOST_TEST(k == paper.size());
  BOOST_TEST(std::set<std::string>(order.begin(), order.end()).size() == order.size());  // ids are unique
  BOOST_TEST(find_experiment("prop4") != nullptr);
  BOOST_TEST(find_experiment("prop8") == nullptr);
  const ItemResult skipped = not_run(*find_experiment("thm7"));
  BOOST_TEST(to_string(skipped.status) == "not_run");
  BOOST_TEST(skipped.claim == find_experiment("thm7")->claim);
}

BOOST_AUTO_TEST_CASE(ControlSystemItemsReproduce) {
  for (const std::string& id : ids(control_system_experiments())) expect_reproduced(id);
}

BOOST_AUTO_TEST_CASE(PointContactItemsReproduce) {
  for (const std::string& id : ids(point_contact_experiments())) expect_reproduced(id);
}

BOOST_AUTO_TEST_CASE(StableControllabilityItemsReproduce) {
  for (const std::string& id : ids(stable_controllability_experiments())) expect_reproduced(id);
}

BOOST_AUTO_TEST_CASE(PlanningItemReproduces) { expect_reproduced("sec4"); }

BOOST_AUTO_TEST_CASE(AnotherSeedReproducesToo) {
  // The generated families are not tuned to one seed.
  Inputs in = inputs();
  in.seed = 77;
  for (const char* id : {"prop1", "cor1", "thm1", "prop4", "cor2", "thm5", "thm7"}) {
    const ItemResult r = run_item(*find_experiment(id), in);
    BOOST_TEST(to_string(r.status) == "reproduced", id << ": " << r.detail);
  }
}

BOOST_AUTO_TEST_CASE(AnExperimentThatStopsIsAFailure) {
  const Experiment broken{"broken", "a claim", "nowhere",
                          [](const Inputs&, ItemResult&) { throw std::runtime_error("out of cheese"); }};
  const ItemResult r = run_item(broken, inputs());
  BOOST_TEST(to_string(r.status) == "failed");
  BOOST_TEST(r.detail.find("out of cheese") != std::string::npos);
  // A missing input is such a failure, named.
  const ItemResult sec4 = run_item(*find_experiment("sec4"), Inputs{});
  BOOST_TEST(to_string(sec4.status) == "failed");
  BOOST_TEST(sec4.detail.find("fig13") != std::string::npos);
  const ItemResult thm3 = run_item(*find_experiment("thm3"), without_case("disk_offset"));
  BOOST_TEST(to_string(thm3.status) == "failed");
  BOOST_TEST(thm3.detail.find("disk_offset") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(AWrongPaperExampleFailsItsItem) {
  // Fig. 12's slider without friction: its bottom and top edges have pure forces only on
  // the boundary of their cones, so Theorem 7 does not apply, and thm7 must say so.
  Inputs in = without_case("fig12_slider");
  Case frictionless = inputs().find_case("fig12_slider");
  frictionless.mu = Rational(0);
  in.cases.push_back({"fig12_slider", frictionless});
  const ItemResult r = run_item(*find_experiment("thm7"), in);
  BOOST_TEST(to_string(r.status) == "failed", r.detail);
  BOOST_TEST(r.result.find("NOT certified") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(TamperedStlcWitnessesAreRejected) {
  const Case& c = inputs().find_case("fig12_slider");
  const std::vector<ContactStable> stable = analyze_stable(c);
  std::size_t bottom = 0, top = 0;
  for (std::size_t i = 0; i < c.contacts.size(); ++i) {
    if (c.contacts[i].id == "bottom") bottom = i;
    if (c.contacts[i].id == "top") top = i;
  }
  const SetVerdicts v = certify_set(c, stable, {std::min(bottom, top), std::max(bottom, top)});
  BOOST_TEST_REQUIRE(v.stlc);
  BOOST_TEST(stlc_witness_holds(stable, v.stlc_witness));

  StlcWitness w = v.stlc_witness;  // a negative coefficient
  for (Rational& q : w.pairs[0].plus)
    if (sign(q) != 0) {
      q = -q;
      break;
    }
  BOOST_TEST(!stlc_witness_holds(stable, w));

  w = v.stlc_witness;  // the pair no longer opposite
  w.pairs[1].minus = w.pairs[1].plus;
  BOOST_TEST(!stlc_witness_holds(stable, w));

  w = v.stlc_witness;  // a direction outside its contact's Stable cone
  w.directions[0].v = -w.directions[0].v;
  BOOST_TEST(!stlc_witness_holds(stable, w));

  w = v.stlc_witness;  // both pairs the same line
  w.pairs[1] = w.pairs[0];
  BOOST_TEST(!stlc_witness_holds(stable, w));

  w = v.stlc_witness;  // a direction dropped
  w.directions.pop_back();
  BOOST_TEST(!stlc_witness_holds(stable, w));
}
