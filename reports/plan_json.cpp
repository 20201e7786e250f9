#include "reports/plan_json.h"

#include <cmath>
#include <sstream>

#include "analysis/planning/motion.h"
#include "reports/stable_json.h"

namespace pushcert {

double pose_degrees(double theta) {
  const double d = wrap_angle(theta) * 180 / M_PI;
  return d == 0 ? 0 : d;  // no "-0"
}

namespace {

nlohmann::ordered_json pose_array(const Pose& q) { return nlohmann::ordered_json::array({q.x, q.y, pose_degrees(q.theta)}); }

const char* order_name(SearchOrder o) { return o == SearchOrder::kPaper ? "paper" : "astar"; }

}  // namespace

nlohmann::ordered_json plan_json(const Planner& planner, const PlanResult& r, SearchOrder order, const PlanVerdict* verdict,
                                 const GoalRefinement* refinement) {
  const Scene& sc = planner.scene();
  nlohmann::ordered_json doc;
  doc["scene"] = sc.name;
  doc["status"] = to_string(r.status);
  doc["search"] = order_name(order);
  const Plan& plan = refinement && refinement->refined ? refinement->plan : r.plan;
  if (r.status == PlanStatus::kFound) doc["cost"] = plan.cost;
  doc["expanded"] = r.expanded;
  doc["expanded_per_tier"] = r.expanded_per_tier;
  doc["generated"] = r.generated;
  doc["time_ms"] = std::round(r.time_ms * 1000) / 1000;
  if (r.status != PlanStatus::kFound) doc["reason"] = r.reason;
  if (verdict) doc["verified"] = verdict->ok;
  if (refinement) {
    nlohmann::ordered_json e;
    e["refined"] = refinement->refined;
    if (refinement->refined) {
      e["backed_up_steps"] = refinement->backed_up_steps;
      e["landing_error"] = refinement->landing_error;
      e["search_cost"] = r.plan.cost;
    } else {
      e["reason"] = refinement->reason;
    }
    doc["exact_goal"] = e;
  }
  doc["controls"] = nlohmann::ordered_json::array();
  for (const ContactControls& cc : planner.controls())
    for (const PlanControl& c : cc.controls)
      doc["controls"].push_back({{"contact", sc.slider_case.contacts[c.contact].id},
                                 {"direction", exact_json(c.direction)},
                                 {"role", c.role},
                                 {"tier", c.tier}});
  doc["segments"] = nlohmann::ordered_json::array();
  for (const PlanSegment& s : plan.segments)
    doc["segments"].push_back({{"contact", sc.slider_case.contacts[s.contact].id},
                               {"twist", nlohmann::ordered_json::array({s.twist[0], s.twist[1], s.twist[2]})},
                               {"direction", exact_json(s.direction)},
                               {"length", s.length},
                               {"steps", s.steps},
                               {"step", s.step},
                               {"start", pose_array(s.start)},
                               {"end", pose_array(s.end)}});
  return doc;
}

std::string plan_summary(const Planner& planner, const PlanResult& r, SearchOrder order, const PlanVerdict* verdict,
                         const GoalRefinement* refinement) {
  const Plan& plan = refinement && refinement->refined ? refinement->plan : r.plan;
  const Scene& sc = planner.scene();
  std::ostringstream out;
  out << "scene " << sc.name << " (" << to_string(sc.pusher.kind) << " pusher, " << to_string(sc.collision)
      << " collisions, " << order_name(order) << " search): " << to_string(r.status);
  if (r.status == PlanStatus::kFound) out << ", cost " << plan.cost << ", " << plan.segments.size() << " pushes";
  out << "\n  expanded " << r.expanded << ", generated " << r.generated << ", " << r.time_ms << " ms\n";
  if (r.status != PlanStatus::kFound) out << "  " << r.reason << "\n";
  if (refinement) {
    if (refinement->refined)
      out << "  exact goal (Section 4.5): the last " << refinement->backed_up_steps
          << " steps replaced by one stable push landing within " << refinement->landing_error
          << " of the goal (search cost " << r.plan.cost << ")\n";
    else
      out << "  exact goal (Section 4.5): not reached: " << refinement->reason << "\n";
  }
  for (const PlanSegment& s : plan.segments) {
    out << "  push " << sc.slider_case.contacts[s.contact].id << " along (" << to_string(s.direction.x) << ", "
        << to_string(s.direction.y) << ", " << to_string(s.direction.z) << ") for " << s.length << " (" << s.steps
        << " step" << (s.steps == 1 ? "" : "s") << ") -> (" << s.end.x << ", " << s.end.y << ", "
        << pose_degrees(s.end.theta) << " deg)\n";
  }
  if (verdict) {
    if (verdict->ok)
      out << "  verified: Stable membership (exact), continuity, goal, collisions (" << verdict->samples
          << " samples and the swept check), cost " << verdict->recomputed_cost << "\n";
    else
      for (const std::string& p : verdict->problems) out << "  VERIFIER: " << p << "\n";
  }
  return out.str();
}

}  // namespace pushcert
