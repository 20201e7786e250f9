#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include <unistd.h>

#include "analysis/adversary/certified_region.h"
#include "analysis/planning/refine.h"
#include "analysis/planning/search.h"
#include "analysis/planning/verify.h"
#include "app/commands.h"
#include "app/progress_bar.h"
#include "reports/output_files.h"
#include "reports/plan_json.h"
#include "reports/plan_svg.h"
#include "reports/scene_reader.h"
#include "reports/stable_json.h"

namespace pushcert::cli {

namespace {

const char* kPlanUsage =
    "usage: pushcert plan SCENE.json [--json] [--svg OUT.svg] [--search astar|paper] [--exact-goal]\n"
    "         [--directions stable|certified [--grid N] [--samples N]]\n"
    "\n"
    "Plans a stable pushing path among obstacles (Section 4) for the scene (docs/scenes.md)\n"
    "and verifies it before printing: Stable membership of every push (exact), continuity\n"
    "to the goal neighbourhood, collision-freedom (dense samples and a sound swept check)\n"
    "and the cost. --search paper is the paper's best-first search; astar (the default)\n"
    "adds an admissible heuristic. --exact-goal backs up along the plan to a pose from\n"
    "which one stable push reaches the goal itself (Section 4.5). Exit 0 when the search ran (found or no_path), 2 for a\n"
    "bad scene or an invalid start or goal, 1 if the verifier rejects the plan.\n"
    "--directions certified plans with each contact's certified region (pushcert enlarge:\n"
    "Stable's cone and at most 12 directions proved stable beyond it, docs/adversary.md) in\n"
    "place of Stable's cone, by the boundary method, or by the map when --grid N (centers\n"
    "per side, default 200) or --samples N (default 10000) is given; a car keeps the\n"
    "individually certified directions of its feasible family. Stable's own controls stay,\n"
    "as the search's lower tier: the plan costs at most what it costs with Stable's\n"
    "(docs/planning.md).\n";

// The planner over the certified regions of the pusher's contacts, with Stable's controls
// as its lower tier: its plans then cost at most what Stable's cost (search.h). The
// check of single directions is used while the controls are built (a car's), not kept.
std::unique_ptr<Planner> certified_planner(Scene scene, int grid, std::size_t samples, bool map,
                                           std::ostream& err) {
  const Case c = scene.slider_case;  // a copy: the scene moves into the planner below
  const std::vector<ContactStable> paper = analyze_stable(c);
  EnlargeOptions eo;
  eo.map.grid = grid;
  eo.map.samples = samples;
  if (map) eo.method = RegionMethod::kReferenceMap;
  RegionProgress progress;
  if (isatty(STDERR_FILENO) != 0)
    progress = [&err, &c](std::size_t k, const char* phase, std::size_t done, std::size_t total) {
      draw_progress_bar(err, c.contacts[k].id + " " + phase, done, total, "");
    };
  const std::vector<std::optional<CertifiedRegion>> region_of =
      certified_regions(c.slider, paper, scene.pusher.contacts, eo, progress);
  const std::vector<const CertifiedRegion*> regions = region_pointers(region_of);
  std::vector<std::unique_ptr<EnvelopeCertifier>> certifiers(c.contacts.size());
  for (std::size_t k = 0; k < regions.size(); ++k)
    if (regions[k]) certifiers[k] = std::make_unique<EnvelopeCertifier>(c.slider, *paper[k].region);
  std::vector<ContactStable> certified = with_certified_cones(paper, regions);
  // A direction on its own: in Stable's region, or an envelope certificate with its
  // center outside Theorem 4's strip.
  const IndividuallyStable check = [&paper, &certifiers, &c](std::size_t k, const Vec3& v) {
    const StableRegion& r = *paper.at(k).region;
    if (r.cone.contains(v)) return true;
    const auto& certifier = certifiers.at(k);
    return certifier && outside_theorem4_strip(c.slider, r, v) && certifier->certify(v).has_value();
  };
  const MovingShape shape = moving_shape(scene);
  std::vector<ContactControls> controls = plan_controls(scene, certified, shape, check);
  // Stable's controls, where it has some for every contact (a car may have none within
  // its turning radius that Stable holds, and certified ones): then no plan of Stable's
  // exists to compare with, and the certified controls are one tier.
  std::vector<ContactControls> stable_controls;
  try {
    stable_controls = plan_controls(scene, paper, shape);
  } catch (const std::invalid_argument&) {
  }
  if (!stable_controls.empty()) controls = tiered_controls(stable_controls, controls);
  return std::make_unique<Planner>(std::move(scene), std::move(certified), std::move(controls));
}

}  // namespace

int run_plan(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  std::string scene_file, svg_file;
  bool json = false, exact_goal = false, certified = false;
  int grid = 200;
  bool map_settings = false;  // --grid or --samples: the regions by the map
  std::size_t samples = 10000;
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
    } else if (a == "--svg" || a == "--search" || a == "--directions" || a == "--grid" || a == "--samples") {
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
    } else if (a == "--directions") {
      if (value != "stable" && value != "certified") {
        err << "pushcert plan: --directions: expected stable or certified, got '" << value << "'\n";
        return kExitBadInput;
      }
      certified = value == "certified";
    } else if (a == "--grid" || a == "--samples") {
      char* end = nullptr;
      const long n = std::strtol(value.c_str(), &end, 10);
      const long lo = a == "--grid" ? 1 : 3, hi = a == "--grid" ? 2000 : 1000000;
      if (value.empty() || *end != '\0' || n < lo || n > hi) {
        err << "pushcert plan: " << a << " takes an integer from " << lo << " to " << hi << " (got '" << value
            << "')\n";
        return kExitBadInput;
      }
      if (a == "--grid")
        grid = static_cast<int>(n);
      else
        samples = static_cast<std::size_t>(n);
      map_settings = true;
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
    Scene scene = read_scene_file(scene_file);
    planner = certified ? certified_planner(std::move(scene), grid, samples, map_settings, err)
                        : std::make_unique<Planner>(std::move(scene));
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
  if (json) {
    nlohmann::ordered_json doc = plan_json(*planner, result, order, v, g);
    if (certified) doc["directions"] = "certified";
    out << format_json(doc) << "\n";
  } else {
    std::string summary = plan_summary(*planner, result, order, v, g);
    if (certified) {
      out << "directions: certified regions (Stable's cone and the certified directions beyond it)\n";
      const std::string paper = "Stable membership (exact)";
      const std::size_t at = summary.find(paper);
      if (at != std::string::npos) summary.replace(at, paper.size(), "certified-region membership (exact)");
    }
    out << summary;
  }
  if (result.status == PlanStatus::kInvalidStart || result.status == PlanStatus::kInvalidGoal) {
    err << "pushcert plan: " << scene_file << ": " << (result.status == PlanStatus::kInvalidStart ? "start" : "goal")
        << ": " << result.reason << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace pushcert::cli
