// Scene files: the bundled scenes read, and every bad field is named by its JSON path.
#define BOOST_TEST_MODULE scene_reader
#include <boost/test/unit_test.hpp>

#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "reports/scene_reader.h"

using namespace pushcert;
using nlohmann::json;

namespace {

const std::string kCases = PUSHCERT_CASES_DIR;

json good() {
  return json::parse(R"({"name": "t", "case": "library/fig12_slider.json",
    "workspace": {"min": [0, 0], "max": [40, 25]}, "obstacles": [[[20, 20], [22, 20], [21, 22]]],
    "start": [10, 5, 0], "goal": [10, 15, "1/2"],
    "goal_tolerance": {"position": 0.3, "angle_deg": 2},
    "pusher": {"kind": "omni", "contacts": ["bottom"]},
    "cost": {"a": 1, "b": 5, "c": null},
    "search": {"step": 0.5, "grid": [0.25, 0.25, 2], "max_configurations": 1000, "max_cost": 1000},
    "collision": "disk"})");
}

// Expects reading the modified scene to fail at `path` with a reason containing `part`.
void expect_error(const std::function<void(json&)>& edit, const std::string& path, const std::string& part) {
  json j = good();
  edit(j);
  try {
    read_scene(j.dump(), kCases);
    BOOST_ERROR("accepted a bad scene; expected an error at " + path);
  } catch (const SceneError& e) {
    BOOST_TEST(e.path() == path);
    BOOST_TEST(e.reason().find(part) != std::string::npos, e.what());
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(reads_a_scene) {
  const Scene s = read_scene(good().dump(), kCases);
  BOOST_TEST(s.name == "t");
  BOOST_TEST(s.obstacles.size() == 1u);
  BOOST_TEST(s.pusher.contacts.size() == 1u);
  BOOST_TEST(s.slider_case.contacts[s.pusher.contacts[0]].id == "bottom");
  BOOST_TEST(!s.cost.c.has_value());
  BOOST_TEST(std::abs(s.goal.theta - 0.5 * M_PI / 180) < 1e-15);
  BOOST_TEST(std::abs(s.goal_angle_tolerance - 2 * M_PI / 180) < 1e-15);
  BOOST_TEST(std::string(to_string(s.collision)) == "disk");
}

BOOST_AUTO_TEST_CASE(reads_the_bundled_scenes) {
  for (const std::string name : {"fig13", "fig15", "fig16", "fig17", "fig18", "gap"}) {
    const Scene s = read_scene_file(kCases + "/scenes/" + name + ".json");
    BOOST_TEST(s.name == name);
    BOOST_TEST(s.slider_case.name == "fig12_slider");
  }
  // The costs and pushers of the paper's five experiments (Section 4.4, Figs. 13-18).
  const Scene f13 = read_scene_file(kCases + "/scenes/fig13.json");
  BOOST_TEST((f13.cost.a == 1 && f13.cost.b == 5 && !f13.cost.c));
  BOOST_TEST(std::string(to_string(f13.pusher.kind)) == "omni");
  BOOST_TEST(std::abs(f13.goal_position_tolerance - 0.25 * 7) < 1e-12);
  const Scene f15 = read_scene_file(kCases + "/scenes/fig15.json");
  BOOST_TEST(std::string(to_string(f15.pusher.kind)) == "car");
  const Scene f16 = read_scene_file(kCases + "/scenes/fig16.json");
  BOOST_TEST((f16.cost.a == 1 && f16.cost.b == 5 && f16.cost.c == 0L));
  BOOST_TEST(f16.pusher.contacts.size() == 2u);
  BOOST_TEST(std::abs(f16.goal_position_tolerance - 0.1 * 7) < 1e-12);
  const Scene f17 = read_scene_file(kCases + "/scenes/fig17.json");
  BOOST_TEST((f17.cost.a == 0 && f17.cost.b == 1 && f17.cost.c == 10L));
  const Scene f18 = read_scene_file(kCases + "/scenes/fig18.json");
  BOOST_TEST((f18.cost.a == 0 && f18.cost.b == 1 && f18.cost.c == 10L));
}

BOOST_AUTO_TEST_CASE(bad_fields_are_named) {
  expect_error([](json& j) { j["extra"] = 1; }, "extra", "unknown field");
  expect_error([](json& j) { j.erase("case"); }, "case", "missing");
  expect_error([](json& j) { j["case"] = "library/no_such_case.json"; }, "case", "cannot open");
  expect_error([](json& j) { j["workspace"]["max"] = {0, 25}; }, "workspace", "min must be below max");
  expect_error([](json& j) { j["workspace"]["min"] = {0}; }, "workspace.min", "expected a point");
  expect_error([](json& j) { j["workspace"]["max"] = {1e6, 25}; }, "workspace", "within [-10000, 10000]");
  expect_error([](json& j) { j["obstacles"][0] = {{0, 0}, {1, 1}}; }, "obstacles[0]", "at least 3");
  expect_error([](json& j) { j["obstacles"][0][1] = {20000, 0}; }, "obstacles[0][1]", "within [-10000, 10000]");
  expect_error([](json& j) { j["obstacles"][0] = {{0, 0}, {2, 2}, {2, 0}, {0, 2}}; }, "obstacles[0]", "self-intersecting");
  expect_error([](json& j) { j["start"] = {1, 2}; }, "start", "[x, y, theta_deg]");
  expect_error([](json& j) { j["goal"][2] = "abc"; }, "goal[2]", "");
  expect_error([](json& j) { j["goal_tolerance"]["position"] = 0; }, "goal_tolerance.position", "positive");
  expect_error([](json& j) { j["pusher"]["kind"] = "tank"; }, "pusher.kind", "\"omni\", \"car\" or \"arm\"");
  expect_error([](json& j) { j["pusher"]["contacts"] = {"nope"}; }, "pusher.contacts[0]", "no contact \"nope\"");
  expect_error([](json& j) { j["pusher"]["contacts"] = json::array(); }, "pusher.contacts", "at least one");
  expect_error([](json& j) { j["pusher"]["contacts"] = {"bottom", "top"}; }, "pusher.contacts", "arm");
  expect_error([](json& j) { j["pusher"] = {{"kind", "arm"}, {"contacts", {"top", "top"}}}; }, "pusher.contacts[1]", "twice");
  expect_error([](json& j) { j["pusher"]["kind"] = "car"; }, "pusher.min_turning_radius", "missing");
  expect_error([](json& j) { j["pusher"]["min_turning_radius"] = 3; }, "pusher.min_turning_radius", "only the \"car\"");
  expect_error(
      [](json& j) {
        j["pusher"] = {{"kind", "car"}, {"contacts", {"bottom"}}, {"min_turning_radius", 5}, {"heading", {0, -1}}};
      },
      "pusher.heading", "drive into the slider");
  expect_error([](json& j) { j["pusher"] = {{"kind", "arm"}, {"contacts", {"top"}}, {"polygon", {{0, 0}, {1, 0}, {0, 1}}}}; },
               "pusher.polygon", "negligible");
  expect_error([](json& j) { j["cost"]["a"] = -1; }, "cost.a", "must lie in");
  expect_error([](json& j) { j["cost"]["b"] = 0.5; }, "cost.b", "integer");
  expect_error([](json& j) { j["cost"].erase("c"); }, "cost.c", "missing");
  expect_error([](json& j) { j["search"]["step"] = -1; }, "search.step", "positive");
  expect_error([](json& j) { j["search"]["grid"] = {0.001, 0.001, 0.1}; }, "search.grid", "too many cells");
  expect_error([](json& j) { j["search"]["max_configurations"] = 0; }, "search.max_configurations", "must lie in");
  expect_error([](json& j) { j["collision"] = "fuzzy"; }, "collision", "\"exact\" or \"disk\"");
  expect_error([](json& j) { j["name"] = ""; }, "name", "empty");
  expect_error([](json& j) { j["search"]["near_goal"] = {{"radius", 1}}; }, "search.near_goal.divisor", "missing");
  expect_error([](json& j) { j["search"]["near_goal"] = {{"radius", 0}, {"divisor", 2}}; }, "search.near_goal.radius", "positive");
  expect_error([](json& j) { j["search"]["near_goal"] = {{"radius", 1}, {"divisor", 100}}; }, "search.near_goal.divisor", "must lie in");
}

BOOST_AUTO_TEST_CASE(sizes_beyond_the_limits_are_refused) {
  const json triangle = {{20, 20}, {22, 20}, {21, 22}};
  // One obstacle more than the limit; each is small, so only their number is too many.
  expect_error([&](json& j) { j["obstacles"] = json::array(); for (std::size_t i = 0; i <= kMaxSceneObstacles; ++i) j["obstacles"].push_back(triangle); },
               "obstacles", "more than 10000 obstacles (got 10001)");
  // Fewer obstacles, but more vertices in all than the limit: named at the first one
  // that crosses it, before any polygon is validated.
  json big = json::array();
  for (std::size_t k = 0; k < kMaxSceneObstacleVertices / 2; ++k) big.push_back({20 + k % 7, 20});
  expect_error([&](json& j) { j["obstacles"] = {big, big, triangle}; }, "obstacles[2]", "more than 100000 vertices in all");
  json pusher = json::array();
  for (std::size_t k = 0; k <= kMaxScenePusherVertices; ++k) pusher.push_back({k, 0});
  expect_error([&](json& j) { j["pusher"]["polygon"] = pusher; }, "pusher.polygon", "more than 1000 vertices (got 1001)");
  // At the limits exactly, the counts alone are accepted (what fails is the polygons).
  json many = json::array();
  for (std::size_t i = 0; i < kMaxSceneObstacles; ++i) many.push_back(triangle);
  json j = good();
  j["obstacles"] = many;
  BOOST_TEST(read_scene(j.dump(), kCases).obstacles.size() == kMaxSceneObstacles);
}

BOOST_AUTO_TEST_CASE(deep_nesting_and_non_numbers_are_refused) {
  // 100,000 levels of arrays: refused by the JSON reader at its depth limit, at once.
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  try {
    read_scene(deep, kCases);
    BOOST_ERROR("accepted 100,000 levels of nesting");
  } catch (const SceneError& e) {
    BOOST_TEST(e.reason().find("nested more than 512 levels deep") != std::string::npos, e.what());
  }
  expect_error([](json& j) { j["start"][0] = "NaN"; }, "start[0]", "");
  expect_error([](json& j) { j["goal"][1] = "Infinity"; }, "goal[1]", "");
  expect_error([](json& j) { j["workspace"]["max"][0] = "1e100000"; }, "workspace.max[0]", "");
}

BOOST_AUTO_TEST_CASE(malformed_json_and_missing_files) {
  try {
    read_scene("{\"name\": ", kCases);
    BOOST_ERROR("accepted malformed JSON");
  } catch (const SceneError& e) {
    BOOST_TEST(e.reason().find("malformed JSON") != std::string::npos);
  }
  BOOST_CHECK_THROW(read_scene_file("/nonexistent/scene.json"), SceneError);
}
