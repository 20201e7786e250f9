#include "analysis/planning/verify.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pushcert {

namespace {

double pose_gap(const Pose& a, const Pose& b) {
  return std::max(std::hypot(a.x - b.x, a.y - b.y), std::abs(wrap_angle(a.theta - b.theta)));
}

}  // namespace

PlanVerdict verify_plan(const Planner& planner, const Plan& plan) {
  PlanVerdict v;
  const Scene& sc = planner.scene();
  auto fail = [&](const std::string& what) {
    v.ok = false;
    v.problems.push_back(what);
  };
  const double step = sc.search.step;
  Pose at = sc.start;
  for (std::size_t i = 0; i < plan.segments.size(); ++i) {
    const PlanSegment& seg = plan.segments[i];
    const std::string name = "segment " + std::to_string(i);
    const auto cc = std::find_if(planner.controls().begin(), planner.controls().end(),
                                 [&](const ContactControls& c) { return c.contact == seg.contact; });
    if (cc == planner.controls().end()) {
      fail(name + ": its contact is not one of the pusher's contacts");
      continue;
    }
    const std::string& id = sc.slider_case.contacts[seg.contact].id;
    if (is_zero(seg.direction)) {
      fail(name + ": zero direction");
      continue;
    }
    const StableRegion& region = *planner.stable()[seg.contact].region;
    if (!region.cone.contains(seg.direction))
      fail(name + ": the direction is not in the Stable region of contact \"" + id + "\"");
    else if (!cc->usable.contains(seg.direction))
      fail(name + ": the direction is stable but not feasible for the " + to_string(sc.pusher.kind) + " pusher");
    double unit[3];
    unit_twist(seg.direction, planner.shape(), unit);
    if (std::abs(unit[0] - seg.twist[0]) + std::abs(unit[1] - seg.twist[1]) + std::abs(unit[2] - seg.twist[2]) > 1e-9)
      fail(name + ": the twist is not the unit twist of its exact direction");
    if (!(seg.length > 0) || !std::isfinite(seg.length)) {
      fail(name + ": the length must be positive");
      continue;
    }
    const int div = std::max(1, sc.search.near_goal_divisor);
    if (seg.step != step && seg.step != step / div) {
      fail(name + ": its step size is neither search.step nor the fine step near the goal");
      continue;
    }
    const long steps = static_cast<long>(std::ceil(seg.length / seg.step - 1e-9));
    if (steps != seg.steps) fail(name + ": charged " + std::to_string(seg.steps) + " steps, its length needs " + std::to_string(steps));
    if (pose_gap(seg.start, at) > 1e-9)
      fail(i == 0 ? name + ": does not start at the start pose" : name + ": does not start where segment " + std::to_string(i - 1) + " ends");
    const Pose end = advance(seg.start, seg.twist, seg.length);
    if (pose_gap(end, seg.end) > 1e-6) fail(name + ": integrating its twist does not land on its end pose");
    // Dense samples, then the sound swept check of each step-long piece.
    const long samples = std::max<long>(1, static_cast<long>(std::ceil(seg.length / (step / 16))));
    bool hit = false;
    for (long k = 0; k <= samples && !hit; ++k) {
      ++v.samples;
      if (!planner.collider().clear(advance(seg.start, seg.twist, seg.length * static_cast<double>(k) / static_cast<double>(samples)), 0)) {
        std::ostringstream m;
        m << name << ": PS touches an obstacle or a wall at length " << seg.length * static_cast<double>(k) / static_cast<double>(samples);
        fail(m.str());
        hit = true;
      }
    }
    for (long k = 0; k < seg.steps && !hit; ++k) {
      const double s0 = seg.length * static_cast<double>(k) / static_cast<double>(seg.steps);
      const double s1 = seg.length * static_cast<double>(k + 1) / static_cast<double>(seg.steps);
      if (!planner.collider().sweep_free(advance(seg.start, seg.twist, s0), seg.twist, s1 - s0, 10)) {
        fail(name + ": the swept check cannot certify step " + std::to_string(k) + " collision-free");
        hit = true;
      }
    }
    at = seg.end;
  }
  if (!in_goal(sc, at)) fail("the plan does not end in the goal neighbourhood");
  v.recomputed_cost = plan_cost(sc.cost, plan.segments);
  if (v.recomputed_cost < 0)
    fail("the plan changes contact but contact changes are not allowed (c is infinite)");
  else if (v.recomputed_cost != plan.cost)
    fail("the claimed cost " + std::to_string(plan.cost) + " differs from the recomputed cost " + std::to_string(v.recomputed_cost));
  return v;
}

CheckedPlan plan_and_verify(const Planner& planner, SearchOrder order, bool exact_goal) {
  CheckedPlan out{planner.plan(order), std::nullopt, std::nullopt};
  if (out.result.status != PlanStatus::kFound) return out;
  if (exact_goal) out.refinement = refine_to_goal(planner, out.result.plan);
  out.verdict = verify_plan(planner, out.refinement && out.refinement->refined ? out.refinement->plan : out.result.plan);
  return out;
}

}  // namespace pushcert
