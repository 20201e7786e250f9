// `pushcert plan`: as a user runs it.
#define BOOST_TEST_MODULE plan_cli
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/process.h"

using namespace pushcert::test;

namespace {

const std::string kBin = PUSHCERT_BINARY;
const std::string kScenes = std::string(PUSHCERT_CASES_DIR) + "/scenes/";

// A bundled scene with its case path made absolute, to be edited and written elsewhere.
nlohmann::json scene(const std::string& name) {
  nlohmann::json j = nlohmann::json::parse(slurp(kScenes + name + ".json"));
  j["case"] = std::string(PUSHCERT_CASES_DIR) + "/library/fig12_slider.json";
  return j;
}

}  // namespace

BOOST_AUTO_TEST_CASE(plans_verifies_and_draws) {
  const auto dir = scratch("plan_cli");
  const std::string svg = (dir / "fig13.svg").string();
  const Run r = run(kBin, "plan " + kScenes + "fig13.json --json --svg " + svg, dir);
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  BOOST_TEST(doc["status"] == "found");
  BOOST_TEST(doc["verified"] == true);
  BOOST_TEST(doc["search"] == "astar");
  BOOST_TEST(doc["cost"].get<long>() > 0);
  BOOST_TEST(!doc["segments"].empty());
  for (const auto& s : doc["segments"]) {
    BOOST_TEST(s["contact"] == "bottom");
    BOOST_TEST(s["twist"].size() == 3u);
    BOOST_TEST(s["direction"].size() == 3u);
    BOOST_TEST(s["length"].get<double>() > 0);
  }
  const std::string drawing = slurp(svg);
  BOOST_TEST(drawing.find("<svg") == 0u);
  BOOST_TEST(drawing.find("fig13") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(paper_search_and_text_output) {
  const auto dir = scratch("plan_cli");
  const Run r = run(kBin, "plan " + kScenes + "fig17.json --search paper", dir);
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  BOOST_TEST(r.out.find("paper search): found") != std::string::npos, r.out);
  BOOST_TEST(r.out.find("verified:") != std::string::npos);
  const Run gap = run(kBin, "plan " + kScenes + "gap.json --json", dir);
  BOOST_TEST_REQUIRE(gap.code == 0, gap.err);
  BOOST_TEST(nlohmann::json::parse(gap.out)["status"] == "found");
}

BOOST_AUTO_TEST_CASE(bad_input_exits_2_naming_the_field) {
  const auto dir = scratch("plan_cli");
  const std::filesystem::path bad = dir / "bad.json";
  {
    nlohmann::json j = scene("fig13");
    j["pusher"]["kind"] = "tank";
    std::ofstream(bad) << j.dump();
  }
  const std::string svg = (dir / "never.svg").string();
  const Run r = run(kBin, "plan " + bad.string() + " --svg " + svg, dir);
  BOOST_TEST(r.code == 2);
  BOOST_TEST(r.err.find("pusher.kind") != std::string::npos, r.err);
  BOOST_TEST(!std::filesystem::exists(svg));
  BOOST_TEST(run(kBin, "plan", dir).code == 2);
  BOOST_TEST(run(kBin, "plan " + kScenes + "fig13.json --frobnicate", dir).code == 2);
  BOOST_TEST(run(kBin, "plan " + kScenes + "fig13.json --search fast", dir).code == 2);
  BOOST_TEST(run(kBin, "plan /nonexistent.json", dir).code == 2);
}

BOOST_AUTO_TEST_CASE(invalid_start_is_bad_input_with_a_value) {
  const auto dir = scratch("plan_cli");
  const std::filesystem::path f = dir / "start.json";
  {
    nlohmann::json j = scene("fig13");
    j["start"] = {1, 6, 0};  // the slider pokes through the left wall
    std::ofstream(f) << j.dump();
  }
  const Run r = run(kBin, "plan " + f.string() + " --json", dir);
  BOOST_TEST(r.code == 2, r.err);
  BOOST_TEST(nlohmann::json::parse(r.out)["status"] == "invalid_start");
}

BOOST_AUTO_TEST_CASE(exact_goal_flag) {
  const auto dir = scratch("plan_cli");
  const Run r = run(kBin, "plan " + kScenes + "fig17.json --json --exact-goal", dir);
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  BOOST_TEST(doc["verified"] == true);
  BOOST_TEST(doc["exact_goal"]["refined"] == true);
  BOOST_TEST(doc["exact_goal"]["landing_error"].get<double>() < 1e-9);
  const auto& end = doc["segments"].back()["end"];
  BOOST_TEST(std::abs(end[0].get<double>() - 34) < 1e-9);
  BOOST_TEST(std::abs(end[1].get<double>() - 19) < 1e-9);
  const Run car = run(kBin, "plan " + kScenes + "fig15.json --json --exact-goal", dir);
  BOOST_TEST_REQUIRE(car.code == 0, car.err);
  BOOST_TEST(nlohmann::json::parse(car.out)["exact_goal"]["refined"] == false);
}

// The same scene planned twice: the same document (but for the measured "time_ms") and
// the same drawing, byte for byte.
BOOST_AUTO_TEST_CASE(the_same_scene_gives_the_same_plan) {
  const auto dir = scratch("plan_cli_again");
  std::string first_doc, first_svg;
  for (int k = 0; k < 2; ++k) {
    const std::string svg = (dir / ("gap" + std::to_string(k) + ".svg")).string();
    const Run r = run(kBin, "plan " + kScenes + "gap.json --json --svg " + svg, dir);
    BOOST_TEST_REQUIRE(r.code == 0, r.err);
    nlohmann::ordered_json doc = nlohmann::ordered_json::parse(r.out);
    BOOST_TEST_REQUIRE(doc.contains("time_ms"));
    doc.erase("time_ms");
    if (k == 0) {
      first_doc = doc.dump();
      first_svg = slurp(svg);
    } else {
      BOOST_TEST(doc.dump() == first_doc);
      BOOST_TEST(slurp(svg) == first_svg);
    }
  }
}

// docs/planning.md, "Monotone in the controls": with --directions certified, Stable's
// controls are the search's lower tier, so on every bundled scene the plan costs at
// most what Stable's costs, and the poses reached by Stable's controls alone are at
// most those of Stable's search. Regions at 50 x 50 centers and 2,000 samples keep the
// test short (about half a second a scene); the claim holds for any region containing
// Stable's. Before the tiers, fig16 cost 101 with these regions against 94 with Stable's.
BOOST_AUTO_TEST_CASE(certified_directions_never_cost_more_than_stables_on_the_bundled_scenes) {
  const auto dir = scratch("plan_cli_monotone");
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(kScenes))
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  BOOST_TEST_REQUIRE(files.size() >= 6u);
  for (const std::string& f : files) {
    const Run s = run(kBin, "plan " + f + " --json", dir);
    const Run c = run(kBin, "plan " + f + " --json --directions certified --grid 50 --samples 2000", dir);
    BOOST_TEST_REQUIRE(s.code == 0, f << ": " << s.err);
    BOOST_TEST_REQUIRE(c.code == 0, f << ": " << c.err);
    const nlohmann::json a = nlohmann::json::parse(s.out), b = nlohmann::json::parse(c.out);
    BOOST_TEST_REQUIRE(a["status"] == "found", f);
    BOOST_TEST_REQUIRE(b["status"] == "found", f);
    BOOST_TEST(a["verified"] == true, f);
    BOOST_TEST(b["verified"] == true, f);
    BOOST_TEST(b["cost"].get<long>() <= a["cost"].get<long>(), f << ": " << b["cost"] << " > " << a["cost"]);
    BOOST_TEST(b["expanded_per_tier"][0].get<long>() <= a["expanded"].get<long>(), f);
    // The lower tier is Stable's controls, in their order.
    std::vector<nlohmann::json> lower;
    for (const auto& k : b["controls"])
      if (k["tier"] == 0) lower.push_back(k);
    BOOST_TEST_REQUIRE(lower.size() == a["controls"].size(), f);
    for (std::size_t i = 0; i < lower.size(); ++i) BOOST_TEST(lower[i] == a["controls"][i], f);
  }
}
