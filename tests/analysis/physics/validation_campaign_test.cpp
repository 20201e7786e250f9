#define BOOST_TEST_MODULE validation_campaign
#include <boost/test/unit_test.hpp>

// A small validation campaign (analysis/physics/validation_campaign.h) on two bundled
// cases: every push the theory predicts stuck sticks in the engine, every refuted one
// slips under its witness, the classes are all present, and the result does not depend
// on the number of threads.

#include <string>
#include <vector>

#include "analysis/physics/validation_campaign.h"
#include "reports/case_reader.h"

using namespace pushcert;

namespace {

Case read(const std::string& name) { return read_case_file(std::string(PUSHCERT_CASES_DIR) + "/" + name + ".json"); }

CampaignOptions small() {
  CampaignOptions o;
  o.random_feet_sets = 1;
  o.feet_per_set = 4;
  o.interior_directions = 1;
  o.refuted_directions = 2;
  o.refutation_grid = 5;
  return o;
}

}  // namespace

BOOST_AUTO_TEST_CASE(StableDirectionsStickAndRefutedOnesSlip) {
  // square: 4 rays, 1 interior and up to 2 certified directions beyond Stable, each
  // under the worst and one random set, and 2 refuted directions per contact; triangle
  // (cases/triangle.json) the same.
  const Case square = read("square"), triangle = read("triangle");
  const CampaignResult r = run_validation_campaign({{"square", &square}, {"triangle", &triangle}}, small());
  BOOST_TEST(r.contacts == 3u);  // the square's bottom and top, the triangle's bottom
  BOOST_TEST(r.stuck_total >= 24u);
  BOOST_TEST(r.slip_total == 6u);
  BOOST_TEST(r.stuck_agree == r.stuck_total);
  BOOST_TEST(r.slip_agree == r.slip_total);
  BOOST_TEST(r.largest_stuck_drift < 1);
  // A slipped run ends where its drift crossed the tolerance, within the push.
  BOOST_TEST(r.latest_slip > 0);
  BOOST_TEST(r.latest_slip <= 1);
  for (const CampaignRun& run : r.runs) {
    if (run.stuck) BOOST_TEST(run.pushed > 0.999, "a stuck run is pushed the whole distance");
    else BOOST_TEST(run.max_drift > run.tolerance);
  }
  bool interior = false, ray = false, certified = false;
  for (const CampaignRun& run : r.runs) {
    interior = interior || run.kind == CampaignClass::kStableInterior;
    ray = ray || run.kind == CampaignClass::kStableRay;
    certified = certified || run.kind == CampaignClass::kCertified;
    if (run.kind == CampaignClass::kRefuted) BOOST_TEST(run.slack < -small().resolution);
    // The square's translations (1, 2, 0) and (-1, 2, 0) at Stable's rays (mu = 1/2,
    // normal (0, 1)) put the pusher's force on the friction cone's edges: marginal.
    if (run.case_name == "square" && sign(run.direction.z) == 0 && run.kind != CampaignClass::kRefuted)
      BOOST_TEST((run.kind == CampaignClass::kMarginal) == (run.direction.x * run.direction.x * 4 == run.direction.y * run.direction.y));
  }
  BOOST_TEST(r.marginal_total > 0u);
  BOOST_TEST(interior);
  BOOST_TEST(ray);
  BOOST_TEST(certified);  // the square's contacts have certified directions beyond Stable
}

BOOST_AUTO_TEST_CASE(TheCampaignDoesNotDependOnTheThreadCount) {
  const Case square = read("square");
  CampaignOptions one = small(), two = small();
  one.threads = 1;
  two.threads = 2;
  const CampaignResult a = run_validation_campaign({{"square", &square}}, one);
  const CampaignResult b = run_validation_campaign({{"square", &square}}, two);
  BOOST_REQUIRE(a.runs.size() == b.runs.size());
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    BOOST_TEST(a.runs[i].max_drift == b.runs[i].max_drift);
    BOOST_TEST((a.runs[i].direction == b.runs[i].direction));
  }
}
