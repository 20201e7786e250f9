// The push planner (Section 4): known answers derived by hand, the verifier's negative
// controls, A* against the paper's search, exact against disk collision checking.
#define BOOST_TEST_MODULE plan
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/planning/refine.h"
#include "analysis/planning/search.h"
#include "analysis/planning/verify.h"
#include "reports/scene_reader.h"

using namespace pushcert;
using nlohmann::json;

namespace {

const std::string kCases = PUSHCERT_CASES_DIR;

// An obstacle-free scene with the omni pusher on the Fig. 12-like slider's bottom edge.
json base_scene() {
  return json::parse(R"({"name": "t", "case": "library/fig12_slider.json",
    "workspace": {"min": [0, 0], "max": [40, 25]}, "obstacles": [],
    "start": [10, 5, 0], "goal": [10, 15, 0],
    "goal_tolerance": {"position": 0.3, "angle_deg": 2},
    "pusher": {"kind": "omni", "contacts": ["bottom"]},
    "cost": {"a": 1, "b": 5, "c": null},
    "search": {"step": 0.5, "grid": [0.25, 0.25, 2], "max_configurations": 200000, "max_cost": 100000},
    "collision": "exact"})");
}

Scene scene_of(const json& j) { return read_scene(j.dump(), kCases); }

Scene scene_file(const std::string& name) { return read_scene_file(kCases + "/scenes/" + name + ".json"); }

bool has_problem(const PlanVerdict& v, const std::string& part) {
  for (const std::string& p : v.problems)
    if (p.find(part) != std::string::npos) return true;
  return false;
}

}  // namespace

BOOST_AUTO_TEST_CASE(straight_push_to_a_goal_straight_ahead) {
  // Stable's translations of the bottom edge are (1, 2) and (-1, 2) (body frame). A
  // translation moves every point at the same speed, so its unit twist is (1, 2, 0)/sqrt 5
  // and 10 steps of 0.5 move the COF by 5 along (1, 2)/sqrt 5. No step moves the COF
  // farther than 0.5 and the goal tolerance is 0.3, so 10 steps are needed; any change
  // costs 5 more: the optimum is this one push, cost 10.
  json j = base_scene();
  j["goal"] = {10 + std::sqrt(5.0), 5 + 2 * std::sqrt(5.0), 0};
  Planner p(scene_of(j));
  for (SearchOrder order : {SearchOrder::kPaper, SearchOrder::kAStar}) {
    const PlanResult r = p.plan(order);
    BOOST_TEST_REQUIRE(to_string(r.status) == "found");
    BOOST_TEST(r.plan.cost == 10);
    BOOST_TEST_REQUIRE(r.plan.segments.size() == 1u);
    const PlanSegment& s = r.plan.segments[0];
    BOOST_TEST((s.direction == Vec3{Rational(1), Rational(2), Rational(0)}));
    BOOST_TEST(s.steps == 10);
    BOOST_TEST(std::abs(s.twist[0] - 1 / std::sqrt(5.0)) < 1e-12);
    BOOST_TEST(std::abs(s.end.x - j["goal"][0].get<double>()) < 1e-9);
    BOOST_TEST(std::abs(s.end.y - j["goal"][1].get<double>()) < 1e-9);
    BOOST_TEST(verify_plan(p, r.plan).ok);
  }
}

BOOST_AUTO_TEST_CASE(an_arc_to_a_goal_on_its_circle) {
  // The ccw extremal direction v = (-14197, 188194, 33660) of the bottom edge turns
  // about its rotation center c = (-vy/w, vx/w) (slider frame). Its unit twist divides v
  // by the largest speed |(vx - w y, vy + w x)| over the slider's vertices. Pushing
  // 8 steps of 0.5 turns by w_unit * 4 about the world point start + c: the goal below is
  // that pose, computed here by hand from the rotation, not with the planner's code.
  const double vx = -14197, vy = 188194, w = 33660;
  const Case c = read_case_file(kCases + "/library/fig12_slider.json");
  double fastest = 0;
  for (const Vec2& p : c.slider.vertices())
    fastest = std::max(fastest, std::hypot(vx - w * to_double(p.y), vy + w * to_double(p.x)));
  const double wu = w / fastest, angle = wu * 4;
  const double cx = 10 - vy / w, cy = 5 + vx / w;  // start (10, 5, 0): world center
  const double gx = cx + std::cos(angle) * (10 - cx) - std::sin(angle) * (5 - cy);
  const double gy = cy + std::sin(angle) * (10 - cx) + std::cos(angle) * (5 - cy);
  json j = base_scene();
  j["goal"] = {gx, gy, angle * 180 / M_PI};
  j["goal_tolerance"] = {{"position", 0.1}, {"angle_deg", 0.5}};
  Planner p(scene_of(j));
  const PlanResult r = p.plan(SearchOrder::kAStar);
  BOOST_TEST_REQUIRE(to_string(r.status) == "found");
  BOOST_TEST_REQUIRE(r.plan.segments.size() == 1u);
  BOOST_TEST((r.plan.segments[0].direction == Vec3{Rational(-14197), Rational(188194), Rational(33660)}));
  BOOST_TEST(r.plan.segments[0].steps == 8);
  BOOST_TEST(r.plan.cost == 8);
  BOOST_TEST(std::hypot(r.plan.segments[0].end.x - gx, r.plan.segments[0].end.y - gy) < 1e-9);
  BOOST_TEST(verify_plan(p, r.plan).ok);
  BOOST_TEST(p.plan(SearchOrder::kPaper).plan.cost == 8);
}

BOOST_AUTO_TEST_CASE(verifier_rejects_bad_plans) {
  json j = base_scene();
  j["goal"] = {25, 20, 30};
  j["goal_tolerance"] = {{"position", 1.0}, {"angle_deg", 3}};
  j["search"]["grid"] = {0.5, 0.5, 3};
  Planner p(scene_of(j));
  const PlanResult r = p.plan(SearchOrder::kAStar);
  BOOST_TEST_REQUIRE(to_string(r.status) == "found");
  BOOST_TEST_REQUIRE(r.plan.segments.size() >= 2u);
  BOOST_TEST(verify_plan(p, r.plan).ok);
  {  // a twist outside Stable: pulling the slider backwards
    Plan bad = r.plan;
    bad.segments[0].direction = Vec3{Rational(0), Rational(-1), Rational(0)};
    unit_twist(bad.segments[0].direction, p.shape(), bad.segments[0].twist);
    const PlanVerdict v = verify_plan(p, bad);
    BOOST_TEST(!v.ok);
    BOOST_TEST(has_problem(v, "not in the Stable region"));
  }
  {  // just outside Stable: a translation slightly past the extremal (1, 2)
    Plan bad = r.plan;
    bad.segments[0].direction = Vec3{Rational(1001), Rational(2000), Rational(0)};
    unit_twist(bad.segments[0].direction, p.shape(), bad.segments[0].twist);
    BOOST_TEST(has_problem(verify_plan(p, bad), "not in the Stable region"));
  }
  {  // a twist that is not its direction's normalisation
    Plan bad = r.plan;
    bad.segments[0].twist[2] += 1e-3;
    BOOST_TEST(has_problem(verify_plan(p, bad), "not the unit twist"));
  }
  {  // discontinuous
    Plan bad = r.plan;
    bad.segments[1].start.x += 0.01;
    BOOST_TEST(has_problem(verify_plan(p, bad), "does not start where segment 0 ends"));
  }
  {  // a wrong end pose
    Plan bad = r.plan;
    bad.segments[0].end.y += 0.01;
    BOOST_TEST(!verify_plan(p, bad).ok);
  }
  {  // wrong cost, wrong steps
    Plan bad = r.plan;
    bad.cost += 1;
    BOOST_TEST(has_problem(verify_plan(p, bad), "differs from the recomputed cost"));
    Plan bad2 = r.plan;
    bad2.segments[0].steps += 1;
    BOOST_TEST(has_problem(verify_plan(p, bad2), "steps"));
  }
  {  // not reaching the goal
    Plan bad = r.plan;
    bad.segments.pop_back();
    bad.cost = plan_cost(p.scene().cost, bad.segments);
    BOOST_TEST(has_problem(verify_plan(p, bad), "goal neighbourhood"));
  }
  {  // the same plan in a scene with an obstacle on its path: clips it
    json k = j;
    const PlanSegment& s = r.plan.segments.back();
    const double mx = (s.start.x + s.end.x) / 2, my = (s.start.y + s.end.y) / 2;
    k["obstacles"] = {{{mx - 0.2, my - 0.2}, {mx + 0.2, my - 0.2}, {mx + 0.2, my + 0.2}, {mx - 0.2, my + 0.2}}};
    Planner q(scene_of(k));
    const PlanVerdict v = verify_plan(q, r.plan);
    BOOST_TEST(!v.ok);
    BOOST_TEST(has_problem(v, "touches an obstacle"));
  }
}

BOOST_AUTO_TEST_CASE(outcomes_are_values) {
  json j = base_scene();
  j["obstacles"] = {{{8, 3}, {12, 3}, {12, 7}, {8, 7}}};
  BOOST_TEST(to_string(Planner(scene_of(j)).plan(SearchOrder::kPaper).status) == "invalid_start");
  j = base_scene();
  j["goal"] = {39, 15, 0};  // the slider pokes through the right wall
  BOOST_TEST(to_string(Planner(scene_of(j)).plan(SearchOrder::kAStar).status) == "invalid_goal");
  j = base_scene();
  j["goal"] = {30, 20, 0};
  j["search"]["max_configurations"] = 50;
  const PlanResult r = Planner(scene_of(j)).plan(SearchOrder::kPaper);
  BOOST_TEST(to_string(r.status) == "no_path");
  BOOST_TEST(r.reason.find("max_configurations") != std::string::npos);
  BOOST_TEST(r.expanded == 50);
  j = base_scene();  // a closed room around the start: OPEN runs dry
  j["obstacles"] = {{{3, 0.5}, {17, 0.5}, {17, 1}, {3, 1}}, {{3, 11}, {17, 11}, {17, 11.5}, {3, 11.5}},
                    {{2.5, 0.5}, {3, 0.5}, {3, 11.5}, {2.5, 11.5}}, {{17, 0.5}, {17.5, 0.5}, {17.5, 11.5}, {17, 11.5}}};
  j["goal"] = {30, 20, 0};
  const PlanResult closed = Planner(scene_of(j)).plan(SearchOrder::kAStar);
  BOOST_TEST(to_string(closed.status) == "no_path");
  BOOST_TEST(closed.reason.find("left to explore") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(car_cannot_turn_left_as_in_fig14) {
  Planner p(scene_file("fig15"));
  BOOST_TEST_REQUIRE(p.controls().size() == 1u);
  bool straight = false;
  for (const PlanControl& c : p.controls()[0].controls) {
    BOOST_TEST(sign(c.direction.z) <= 0);  // no counterclockwise (left) turn
    if (sign(c.direction.z) == 0) straight = true;
    // Exact: the car's controls are stable directions of the bottom edge.
    BOOST_TEST(p.stable()[c.contact].region->cone.contains(c.direction));
  }
  BOOST_TEST(straight);
  const PlanResult r = p.plan(SearchOrder::kAStar);
  BOOST_TEST_REQUIRE(to_string(r.status) == "found");
  BOOST_TEST(verify_plan(p, r.plan).ok);
  // The omnidirectional robot on the same problem is at least as cheap (a superset of
  // directions, Section 4.4: the car takes a longer path).
  Planner omni(scene_file("fig13"));
  const PlanResult ro = omni.plan(SearchOrder::kAStar);
  BOOST_TEST_REQUIRE(to_string(ro.status) == "found");
  BOOST_TEST(verify_plan(omni, ro.plan).ok);
}

BOOST_AUTO_TEST_CASE(exact_mode_passes_a_gap_the_disk_cannot) {
  Planner pe(scene_file("gap"));
  const PlanResult re = pe.plan(SearchOrder::kAStar);
  BOOST_TEST_REQUIRE(to_string(re.status) == "found");
  BOOST_TEST(verify_plan(pe, re.plan).ok);
  Scene disk = scene_file("gap");
  disk.collision = CollisionMode::kDisk;
  Planner pd(std::move(disk));
  BOOST_TEST(to_string(pd.plan(SearchOrder::kAStar).status) == "no_path");
  BOOST_TEST(to_string(pd.plan(SearchOrder::kPaper).status) == "no_path");
}

BOOST_AUTO_TEST_CASE(exact_mode_never_touches_obstacles_seeded) {
  // Random boxes in the workspace; every plan the exact mode finds is verified (dense
  // exact samples and the sound swept check), and every step's swept region is clear.
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> X(6, 34), Y(6, 20), S(0.5, 2.5);
  int found = 0;
  for (int trial = 0; trial < 8; ++trial) {
    json j = base_scene();
    j["goal"] = {22, 20, 0};
    j["goal_tolerance"] = {{"position", 1.0}, {"angle_deg", 4}};
    j["search"]["grid"] = {0.5, 0.5, 4};
    j["search"]["max_configurations"] = 40000;
    j["obstacles"] = json::array();
    for (int k = 0; k < 4; ++k) {
      const double x = X(rng), y = Y(rng), s = S(rng);
      if (std::hypot(x - 10, y - 5) < 6 || std::hypot(x - 22, y - 20) < 6) continue;
      j["obstacles"].push_back({{x, y}, {x + s, y}, {x + s, y + s}, {x, y + s}});
    }
    Planner p(scene_of(j));
    const PlanResult r = p.plan(SearchOrder::kAStar);
    if (r.status != PlanStatus::kFound) continue;
    ++found;
    const PlanVerdict v = verify_plan(p, r.plan);
    BOOST_TEST(v.ok);
    for (const PlanSegment& s : r.plan.segments)
      for (long k = 0; k < s.steps; ++k)
        BOOST_TEST(p.collider().sweep_free(advance(s.start, s.twist, s.length * k / s.steps), s.twist,
                                           s.length / s.steps, 10));
  }
  BOOST_TEST(found >= 4);
}

BOOST_AUTO_TEST_CASE(astar_matches_the_paper_search_on_contact_changes) {
  // Section 4.3: with contact changes dominating the cost (a = 0, b = 1, c = 10, the
  // costs of Figs. 17 and 18) the paper's search finds the fewest contact changes; A*
  // finds the same cost with fewer expansions. With the cost the number of contact
  // changes alone (a = b = 0, c = 1) the heuristic is 0 and A* is the paper's search.
  for (const std::string name : {"fig17", "fig18"}) {
    Planner p(scene_file(name));
    const PlanResult paper = p.plan(SearchOrder::kPaper);
    const PlanResult astar = p.plan(SearchOrder::kAStar);
    BOOST_TEST_REQUIRE(to_string(paper.status) == "found");
    BOOST_TEST_REQUIRE(to_string(astar.status) == "found");
    BOOST_TEST(paper.plan.cost == astar.plan.cost, name);
    BOOST_TEST(astar.expanded < paper.expanded, name);
    BOOST_TEST(verify_plan(p, paper.plan).ok);
    BOOST_TEST(verify_plan(p, astar.plan).ok);
  }
  Scene sc = scene_file("fig17");
  sc.cost = PlanCost{0, 0, 1};
  Planner p(std::move(sc));
  const PlanResult paper = p.plan(SearchOrder::kPaper);
  const PlanResult astar = p.plan(SearchOrder::kAStar);
  BOOST_TEST_REQUIRE(to_string(paper.status) == "found");
  BOOST_TEST(paper.plan.cost == 1);  // one change of edge at this resolution
  BOOST_TEST(astar.plan.cost == paper.plan.cost);
  BOOST_TEST(astar.expanded == paper.expanded);
}

BOOST_AUTO_TEST_CASE(the_five_scenes_plan_and_verify) {
  for (const std::string name : {"fig13", "fig15", "fig16", "fig17", "fig18"}) {
    Planner p(scene_file(name));
    for (SearchOrder order : {SearchOrder::kPaper, SearchOrder::kAStar}) {
      const PlanResult r = p.plan(order);
      BOOST_TEST_REQUIRE(to_string(r.status) == "found", name);
      const PlanVerdict v = verify_plan(p, r.plan);
      BOOST_TEST(v.ok, name);
      BOOST_TEST(v.recomputed_cost == r.plan.cost);
    }
    const PlanResult paper = p.plan(SearchOrder::kPaper), astar = p.plan(SearchOrder::kAStar);
    BOOST_TEST(astar.plan.cost == paper.plan.cost, name);
    BOOST_TEST(astar.expanded < paper.expanded, name);
  }
}

BOOST_AUTO_TEST_CASE(cost_function) {
  // a per step, b per control change, c per contact change (which is also a control change).
  PlanSegment s1, s2, s3;
  s1.contact = 0;
  s1.direction = Vec3{Rational(1), Rational(2), Rational(0)};
  s1.steps = 3;
  s2 = s1;
  s2.direction = Vec3{Rational(-1), Rational(2), Rational(0)};
  s2.steps = 2;
  s3 = s2;
  s3.contact = 3;
  s3.steps = 1;
  BOOST_TEST(plan_cost(PlanCost{1, 5, 10}, {s1, s2, s3}) == 6 + 5 + 5 + 10);
  BOOST_TEST(plan_cost(PlanCost{0, 1, std::nullopt}, {s1, s2}) == 1);
  BOOST_TEST(plan_cost(PlanCost{1, 1, std::nullopt}, {s2, s3}) == -1);
}

BOOST_AUTO_TEST_CASE(goal_refinement_reaches_the_goal_itself) {
  // Section 4.5: back up along the plan to a pose from which one stable push reaches
  // the goal exactly; possible for pushers whose usable set has interior (omni, arm),
  // not for the car (a planar set of directions).
  for (const std::string name : {"fig13", "fig16", "fig17", "fig18"}) {
    Planner p(scene_file(name));
    const PlanResult r = p.plan(SearchOrder::kAStar);
    BOOST_TEST_REQUIRE(to_string(r.status) == "found");
    const GoalRefinement g = refine_to_goal(p, r.plan);
    BOOST_TEST_REQUIRE(g.refined, name);
    BOOST_TEST(g.landing_error < 1e-9, name);
    const PlanSegment& last = g.plan.segments.back();
    BOOST_TEST(std::hypot(last.end.x - p.scene().goal.x, last.end.y - p.scene().goal.y) < 1e-9);
    BOOST_TEST(p.stable()[last.contact].region->cone.contains(last.direction));
    const PlanVerdict v = verify_plan(p, g.plan);
    BOOST_TEST(v.ok, name);
    for (const std::string& s : v.problems) BOOST_TEST_MESSAGE(s);
  }
  Planner car(scene_file("fig15"));
  const PlanResult r = car.plan(SearchOrder::kAStar);
  BOOST_TEST_REQUIRE(to_string(r.status) == "found");
  const GoalRefinement g = refine_to_goal(car, r.plan);
  BOOST_TEST(!g.refined);
  BOOST_TEST(!g.reason.empty());
  BOOST_TEST(g.plan.cost == r.plan.cost);
}

BOOST_AUTO_TEST_CASE(pusher_outline_moves_with_the_slider) {
  // An omni robot's outline below the bottom edge (case frame): at the start it overlaps
  // a small obstacle that the slider alone clears, so the start is invalid with it and
  // valid without it; without obstacles the plan with the outline verifies (the
  // verifier checks the outline too).
  json j = base_scene();
  j["goal"] = {10 + std::sqrt(5.0), 5 + 2 * std::sqrt(5.0), 0};
  const double cx = 85.0 / 33, cy = 140.0 / 99;  // the COF in the case frame
  // World = case - COF + start: the outline spans world x 8..11, y 2..3.5 at the start.
  j["obstacles"] = {{{9, 2.2}, {9.6, 2.2}, {9.6, 2.8}, {9, 2.8}}};
  BOOST_TEST(to_string(Planner(scene_of(j)).plan(SearchOrder::kAStar).status) == "found");
  j["pusher"]["polygon"] = {{cx - 2, cy - 3}, {cx + 1, cy - 3}, {cx + 1, cy - 1.5}, {cx - 2, cy - 1.5}};
  BOOST_TEST(to_string(Planner(scene_of(j)).plan(SearchOrder::kAStar).status) == "invalid_start");
  j["obstacles"] = json::array();
  Planner p(scene_of(j));
  BOOST_TEST(p.shape().pusher.size() == 4u);
  const PlanResult r = p.plan(SearchOrder::kAStar);
  BOOST_TEST_REQUIRE(to_string(r.status) == "found");
  BOOST_TEST(verify_plan(p, r.plan).ok);
  // The outline is part of PS: it moves the fastest point, so the unit twists differ
  // from those of the slider alone.
  json bare = j;
  bare["pusher"].erase("polygon");
  Planner q(scene_of(bare));
  BOOST_TEST(p.shape().hull_x.size() == q.shape().hull_x.size() + 4);
}

BOOST_AUTO_TEST_CASE(finer_steps_near_the_goal) {
  // Section 4.5: a goal neighbourhood of 0.1 and 0.5 degrees, small against the step
  // of 1: one edge only, the coarse search gives up after 60000 configurations; with
  // steps and cells divided by 4 within 1.5 of the goal it finds a plan whose fine
  // pushes all start within that radius, and the plan verifies.
  json j = base_scene();
  j["goal"] = {25, 12, -20};
  j["goal_tolerance"] = {{"position", 0.1}, {"angle_deg", 0.5}};
  j["search"] = {{"step", 1}, {"grid", {0.5, 0.5, 4}}, {"max_configurations", 60000}, {"max_cost", 100000}};
  j["collision"] = "disk";
  const PlanResult coarse = Planner(scene_of(j)).plan(SearchOrder::kAStar);
  BOOST_TEST(to_string(coarse.status) == "no_path");
  j["search"]["near_goal"] = {{"radius", 1.5}, {"divisor", 4}};
  Planner p(scene_of(j));
  const PlanResult r = p.plan(SearchOrder::kAStar);
  BOOST_TEST_REQUIRE(to_string(r.status) == "found");
  BOOST_TEST(verify_plan(p, r.plan).ok);
  bool fine = false;
  for (const PlanSegment& s : r.plan.segments) {
    BOOST_TEST((s.step == 1.0 || s.step == 0.25));
    if (s.step == 0.25) {
      fine = true;
      BOOST_TEST(std::hypot(s.start.x - 25, s.start.y - 12) <= 1.5 + 1e-9);
    }
  }
  BOOST_TEST(fine);
  // A fine segment claimed with the coarse step size is rejected.
  Plan bad = r.plan;
  for (PlanSegment& s : bad.segments)
    if (s.step == 0.25) s.step = 0.5;
  BOOST_TEST(has_problem(verify_plan(p, bad), "step size"));
}

namespace {

// A random scene for the monotonicity tests: the arm on both parallel edges of the Fig. 12
// slider (12 controls), three to five random boxes, start and goal poses clear of them.
json random_arm_scene(std::mt19937& rng) {
  std::uniform_real_distribution<double> X(6, 34), Y(5, 20), S(1, 4), T(-180, 180);
  json j = base_scene();
  j["pusher"] = {{"kind", "arm"}, {"contacts", {"bottom", "top"}}};
  j["cost"] = {{"a", 1}, {"b", 5}, {"c", 0}};
  j["search"] = {{"step", 1}, {"grid", {1, 1, 5}}, {"max_configurations", 400000}, {"max_cost", 100000}};
  j["collision"] = "disk";
  j["goal_tolerance"] = {{"position", 0.7}, {"angle_deg", 2}};
  const double sx = X(rng), sy = Y(rng), gx = X(rng), gy = Y(rng);
  j["start"] = {sx, sy, T(rng)};
  j["goal"] = {gx, gy, T(rng)};
  j["obstacles"] = json::array();
  const int boxes = std::uniform_int_distribution<int>(3, 5)(rng);
  for (int k = 0; k < boxes; ++k) {
    const double x = X(rng), y = Y(rng), s = S(rng);
    if (std::hypot(x + s / 2 - sx, y + s / 2 - sy) < 7 || std::hypot(x + s / 2 - gx, y + s / 2 - gy) < 7) continue;
    j["obstacles"].push_back({{x, y}, {x + s, y}, {x + s, y + s}, {x, y + s}});
  }
  return j;
}

// Each contact's controls with some dropped at random (at least two kept per contact).
std::vector<ContactControls> random_subset(const std::vector<ContactControls>& all, std::mt19937& rng) {
  std::vector<ContactControls> out = all;
  for (ContactControls& cc : out) {
    std::vector<PlanControl> kept;
    for (const PlanControl& c : cc.controls)
      if (std::bernoulli_distribution(0.6)(rng)) kept.push_back(c);
    for (std::size_t i = 0; kept.size() < 2 && i < cc.controls.size(); ++i)
      if (std::none_of(kept.begin(), kept.end(), [&](const PlanControl& c) { return c.direction == cc.controls[i].direction; }))
        kept.push_back(cc.controls[i]);
    cc.controls = kept;
  }
  return out;
}

bool same_plan(const Plan& p, const Plan& q) {
  if (p.cost != q.cost || p.segments.size() != q.segments.size()) return false;
  for (std::size_t i = 0; i < p.segments.size(); ++i)
    if (p.segments[i].contact != q.segments[i].contact || p.segments[i].direction != q.segments[i].direction ||
        p.segments[i].steps != q.segments[i].steps || p.segments[i].end.x != q.segments[i].end.x ||
        p.segments[i].end.y != q.segments[i].end.y || p.segments[i].end.theta != q.segments[i].end.theta)
      return false;
  return true;
}

}  // namespace

BOOST_AUTO_TEST_CASE(tiered_controls_keep_the_lower_set_first_and_add_the_rest_a_tier_above) {
  Scene sc = scene_file("fig16");
  const std::vector<ContactStable> st = analyze_stable(sc.slider_case);
  const std::vector<ContactControls> all = plan_controls(sc, st, moving_shape(sc));
  std::mt19937 rng(7);
  const std::vector<ContactControls> some = random_subset(all, rng);
  const std::vector<ContactControls> tiers = tiered_controls(some, all);
  BOOST_TEST_REQUIRE(tiers.size() == all.size());
  for (std::size_t k = 0; k < all.size(); ++k) {
    BOOST_TEST(tiers[k].controls.size() == all[k].controls.size());
    for (std::size_t i = 0; i < tiers[k].controls.size(); ++i) {
      const bool lower = i < some[k].controls.size();
      BOOST_TEST(tiers[k].controls[i].tier == (lower ? 0 : 1));
      if (lower) BOOST_TEST((tiers[k].controls[i].direction == some[k].controls[i].direction));
    }
  }
  const std::vector<ContactControls> other_contacts(all.begin(), all.begin() + 1);
  BOOST_CHECK_THROW(tiered_controls(other_contacts, all), std::invalid_argument);
  std::vector<ContactControls> none = all;
  none[1].controls.clear();
  BOOST_CHECK_THROW(Planner(sc, st, none), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(more_controls_never_cost_more_seeded) {
  // The theorem of docs/planning.md ("Monotone in the controls"): for controls U (a random
  // subset of Stable's, per contact) and U' (all of Stable's) with U as the lower tier,
  // a plan over U' costs at most the plan over U, and when it uses only U's controls it
  // is U's plan itself. Both orders, seeded random scenes. Planned with U' as one tier
  // (the duplicate test that does not know U), the cost can be higher: the seeded
  // scenes hold such cases, so the property is not one that any search has.
  std::mt19937 rng(20240611);
  int compared = 0, flat_dearer = 0, lower_plans = 0;
  for (int trial = 0; trial < 14; ++trial) {
    const json j = random_arm_scene(rng);
    Scene sc = scene_of(j);
    const std::vector<ContactStable> st = analyze_stable(sc.slider_case);
    const std::vector<ContactControls> all = plan_controls(sc, st, moving_shape(sc));
    const std::vector<ContactControls> some = random_subset(all, rng);
    const Planner lower(sc, st, some), tiered(sc, st, tiered_controls(some, all)), flat(sc, st, all);
    if (!lower.collider().clear(sc.start, 0) || !lower.collider().clear(sc.goal, 0)) continue;
    for (SearchOrder order : {SearchOrder::kPaper, SearchOrder::kAStar}) {
      const PlanResult u = lower.plan(order);
      if (u.status != PlanStatus::kFound) continue;
      const PlanResult v = tiered.plan(order), w = flat.plan(order);
      ++compared;
      BOOST_TEST_REQUIRE(to_string(v.status) == "found", "trial " << trial);
      BOOST_TEST(v.plan.cost <= u.plan.cost, "trial " << trial << ": " << v.plan.cost << " > " << u.plan.cost);
      BOOST_TEST(verify_plan(tiered, v.plan).ok, "trial " << trial);
      bool only_lower = true;
      for (const PlanSegment& s : v.plan.segments) {
        for (const ContactControls& cc : some)
          if (cc.contact == s.contact)
            only_lower = only_lower && std::any_of(cc.controls.begin(), cc.controls.end(),
                                                   [&](const PlanControl& c) { return c.direction == s.direction; });
      }
      // The poses of the lower tier are expanded as in the search of U alone, in the
      // same order: all of them up to U's goal when the plan is U's, a prefix otherwise.
      BOOST_TEST_REQUIRE(v.expanded_per_tier.size() == 2u);
      if (only_lower) {
        ++lower_plans;
        BOOST_TEST(same_plan(v.plan, u.plan), "trial " << trial);
        BOOST_TEST(v.expanded_per_tier[0] == u.expanded, "trial " << trial);
      } else {
        BOOST_TEST(v.expanded_per_tier[0] <= u.expanded, "trial " << trial);
      }
      if (w.status != PlanStatus::kFound || w.plan.cost > u.plan.cost) ++flat_dearer;
    }
  }
  BOOST_TEST_MESSAGE(compared << " comparisons, " << lower_plans << " superset plans within the subset, " << flat_dearer
                              << " where the one-tier superset costs more");
  BOOST_TEST(compared >= 12);
  BOOST_TEST(flat_dearer >= 1);
}
