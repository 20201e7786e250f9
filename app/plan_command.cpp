#include <iostream>
#include <memory>
#include <optional>

#include "analysis/planning/refine.h"
#include "analysis/planning/search.h"
#include "analysis/planning/verify.h"
#include "app/commands.h"
#include "reports/output_files.h"
#include "reports/plan_json.h"
#include "reports/plan_svg.h"
#include "reports/scene_reader.h"
#include "reports/stable_json.h"

namespace pushcert::cli {

namespace {

const char* kPlanUsage =
    "usage: pushcert plan SCENE.json [--json] [--svg OUT.svg] [--search astar|paper] [--exact-goal]\n"
    "\n"
    "Plans a stable pushing path among obstacles (Section 4) for the scene (docs/scenes.md)\n"
    "and verifies it before printing: Stable membership of every push (exact), continuity\n"
    "to the goal neighbourhood, collision-freedom (dense samples and a sound swept check)\n"
    "and the cost. --search paper is the paper's best-first search; astar (the default)\n"
    "adds an admissible heuristic. --exact-goal backs up along the plan to a pose from\n"
    "which one stable push reaches the goal itself (Section 4.5). Exit 0 when the search ran (found or no_path), 2 for a\n"
    "bad scene or an invalid start or goal, 1 if the verifier rejects the plan.\n";

}  // namespace

int run_plan(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  std::string scene_file, svg_file;
  bool json = false, exact_goal = false;
  SearchOrder order = SearchOrder::kAStar;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string a = args[i], value;
    if (a == "--help" || a == "-h") {
      out << kPlanUsage;
      return kExitOk;
    }
    const std::size_t eq = a.find('=');
    if (a.rfind("--", 0) == 0 && eq != std::string::npos) {
      value = a.substr(eq + 1);
      a = a.substr(0, eq);
    } else if (a == "--svg" || a == "--search") {
      if (i + 1 >= args.size()) {
        err << "pushcert plan: " << a << " needs a value\n\n" << kPlanUsage;
        return kExitBadInput;
      }
      value = args[++i];
    }
    if (a == "--json") {
      json = true;
    } else if (a == "--exact-goal") {
      exact_goal = true;
    } else if (a == "--svg") {
      if (value.empty()) {
        err << "pushcert plan: --svg needs a file name\n";
        return kExitBadInput;
      }
      svg_file = value;
    } else if (a == "--search") {
      if (value == "astar")
        order = SearchOrder::kAStar;
      else if (value == "paper")
        order = SearchOrder::kPaper;
      else {
        err << "pushcert plan: --search: expected astar or paper, got '" << value << "'\n";
        return kExitBadInput;
      }
    } else if (!a.empty() && a[0] == '-') {
      err << "pushcert plan: unknown option '" << a << "'\n\n" << kPlanUsage;
      return kExitBadInput;
    } else if (scene_file.empty()) {
      scene_file = a;
    } else {
      err << "pushcert plan: one scene file at a time\n\n" << kPlanUsage;
      return kExitBadInput;
    }
  }
  if (scene_file.empty()) {
    err << "pushcert plan: needs SCENE.json\n\n" << kPlanUsage;
    return kExitBadInput;
  }
  std::unique_ptr<Planner> planner;
  try {
    planner = std::make_unique<Planner>(read_scene_file(scene_file));
  } catch (const SceneError& e) {
    err << "pushcert: error: " << scene_file << ": " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    err << "pushcert: error: " << scene_file << ": pusher: " << e.what() << "\n";
    return kExitBadInput;
  }
  const CheckedPlan checked = plan_and_verify(*planner, order, exact_goal);
  const PlanResult& result = checked.result;
  const std::optional<GoalRefinement>& refinement = checked.refinement;
  const std::optional<PlanVerdict>& verdict = checked.verdict;
  if (verdict && !verdict->ok) {
    err << "pushcert plan: internal error: the verifier rejects the plan:\n";
    for (const std::string& p : verdict->problems) err << "  " << p << "\n";
    return kExitFailure;
  }
  if (!svg_file.empty()) {
    try {
      PlanResult drawn = result;
      if (refinement && refinement->refined) drawn.plan = refinement->plan;
      write_file_atomically(svg_file, plan_svg(*planner, drawn));
    } catch (const std::exception& e) {
      err << "pushcert plan: " << e.what() << "\n";
      return kExitFailure;
    }
  }
  const PlanVerdict* v = verdict ? &*verdict : nullptr;
  const GoalRefinement* g = refinement ? &*refinement : nullptr;
  if (json)
    out << format_json(plan_json(*planner, result, order, v, g)) << "\n";
  else
    out << plan_summary(*planner, result, order, v, g);
  if (result.status == PlanStatus::kInvalidStart || result.status == PlanStatus::kInvalidGoal) {
    err << "pushcert plan: " << scene_file << ": " << (result.status == PlanStatus::kInvalidStart ? "start" : "goal")
        << ": " << result.reason << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace pushcert::cli
