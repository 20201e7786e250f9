// The planning experiments of Section 4.4 (Figs. 13 and 15 to 18) as one item: each
// bundled scene planned with the paper's search order and with A*, each plan checked
// by the independent verifier, and the times set beside the paper's.

#include <chrono>
#include <string>
#include <vector>

#include "analysis/planning/search.h"
#include "analysis/planning/verify.h"
#include "analysis/reproduction/items.h"

namespace pushcert::reproduction {
namespace {

struct PaperScene {
  const char* name;
  const char* figure;
  const char* pusher;
  double paper_seconds;  // as the paper's text gives them (C on a Sparc 20)
};

const PaperScene kScenes[] = {
    {"fig13", "Fig. 13", "omnidirectional robot, one edge", 7},
    {"fig15", "Fig. 15", "car-like robot, one edge", 1},
    {"fig16", "Fig. 16", "arm, two edges, a = 1, b = 5, c = 0", 35},
    {"fig17", "Fig. 17", "arm, two edges, a = 0, b = 1, c = 10", 2},
    {"fig18", "Fig. 18", "arm, two edges, a = 0, b = 1, c = 10, cluttered", 43},
};

Series polygon(const std::vector<Vec2>& p, const std::string& label, int color) {
  Series s{label, Series::Style::kPolygon, color, {}};
  for (const Vec2& v : p) s.points.push_back({to_double(v.x), to_double(v.y)});
  return s;
}

/// The slider's outline at pose q (world frame), for figures.
Series outline(const Case& c, const Pose& q, const std::string& label, int color) {
  Series s{label, Series::Style::kPolygon, color, {}};
  for (const Vec2& v : c.slider.vertices()) {
    const PlanePoint p = world_point(q, {to_double(v.x), to_double(v.y)});
    s.points.push_back({p.x, p.y});
  }
  return s;
}

Figure plan_figure(const Scene& scene, const PaperScene& p, const Plan& plan) {
  Figure f;
  f.kind = Figure::Kind::kPlane;
  f.title = std::string(p.figure) + ": " + p.pusher;
  f.caption = "The plan found by the paper's search order (verified): the COF's path, the slider at the start "
              "(grey) and at the end (green), the goal (red dot), obstacles in dark grey.";
  f.x_label = "x";
  f.y_label = "y";
  const Vec2& lo = scene.workspace_min;
  const Vec2& hi = scene.workspace_max;
  f.series.push_back(polygon({lo, {hi.x, lo.y}, hi, {lo.x, hi.y}}, "", 7));
  for (const std::vector<Vec2>& o : scene.obstacles) f.series.push_back(polygon(o, "", 8));
  f.series.push_back(outline(scene.slider_case, scene.start, "start", 7));
  Series path{"COF path", Series::Style::kLine, 0, {{scene.start.x, scene.start.y}}};
  for (const PlanSegment& s : plan.segments) {
    // The unit twist moves the fastest point at unit speed: `length` is its time.
    const Vec3 unit{Rational(s.twist[0]), Rational(s.twist[1]), Rational(s.twist[2])};
    for (int k = 1; k <= 16; ++k) {
      const Pose at = integrate(s.start, unit, s.length * k / 16);
      path.points.push_back({at.x, at.y});
    }
  }
  f.series.push_back(path);
  if (!plan.segments.empty()) f.series.push_back(outline(scene.slider_case, plan.segments.back().end, "end", 2));
  f.series.push_back({"goal", Series::Style::kMarkers, 3, {{scene.goal.x, scene.goal.y}}});
  return f;
}

void run_sec4(const Inputs& in, ItemResult& r) {
  long found = 0, verified = 0, runs = 0;
  std::string summary;
  double total_ms = 0;
  int index = 0;
  for (const PaperScene& p : kScenes) {
    const Scene& scene = in.find_scene(p.name);
    const Planner planner(scene);
    std::string row;
    for (SearchOrder order : {SearchOrder::kPaper, SearchOrder::kAStar}) {
      const auto start = std::chrono::steady_clock::now();
      const PlanResult result = planner.plan(order);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      total_ms += ms;
      ++runs;
      const bool ok = result.status == PlanStatus::kFound;
      found += ok;
      bool checked = false;
      if (ok) {
        const PlanVerdict v = verify_plan(planner, result.plan);
        checked = v.ok && v.recomputed_cost == result.plan.cost;
        verified += checked;
      }
      const std::string name = order == SearchOrder::kPaper ? "paper's order" : "A*";
      r.facts.push_back({std::string(p.figure) + ", " + name,
                         ok ? "cost " + std::to_string(result.plan.cost) + ", " + count(result.expanded) +
                                  " expansions, " + fmt(ms) + " ms" + (checked ? ", verified" : ", NOT verified") +
                                  " (paper: " + fmt(p.paper_seconds) + " s)"
                            : std::string(to_string(result.status)) + ": " + result.reason});
      if (order == SearchOrder::kPaper) {
        row = std::string(p.figure) + " " + fmt(ms) + " ms against the paper's " + fmt(p.paper_seconds) + " s";
        if (ok) r.figures.push_back(plan_figure(scene, p, result.plan));
      }
    }
    summary += (summary.empty() ? "" : "; ") + row;
    in.report(++index / 5.0);
  }
  r.status = found == runs && verified == runs ? Status::kReproduced : Status::kFailed;
  r.instances = runs;
  r.experiment = "The five planning problems of Section 4.4 (bundled scenes fig13, fig15, fig16, fig17, fig18: the "
                 "paper's sliders, pushers, costs, goal regions and obstacles as far as the paper gives them) are "
                 "planned with the paper's search order (lowest cost first, first in first out within a cost) and "
                 "with A*, and every plan is checked by the independent verifier: exact stable directions, "
                 "continuity, goal, collision-freedom by dense sampling and the sound swept check, and the cost "
                 "recomputed.";
  r.result = count(found) + " of " + count(runs) + " searches found a plan and " + count(verified) +
             " plans passed the verifier. Times, paper's order: " + summary +
             " (this machine against a Sparc 20 of 1996; the scenes are reconstructions, so costs are not "
             "comparable one to one).";
  r.detail = count(verified) + "/" + count(runs) + " plans found and verified; " + fmt(total_ms) + " ms in all";
}

}  // namespace

std::vector<Experiment> planning_experiments() {
  return {{"sec4",
           "A best-first search over stable pushes finds pushing paths among obstacles quickly: the five examples of "
           "Figs. 13 and 15 to 18, with a single edge and with contact changes.",
           "Section 4.4, Figs. 13 and 15-18", run_sec4}};
}

}  // namespace pushcert::reproduction
