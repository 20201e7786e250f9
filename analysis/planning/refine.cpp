#include "analysis/planning/refine.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace pushcert {

namespace {

// The constant body twists (any scale) that carry q to g: a rotation by phi about the
// center (I - R(phi))^-1 d, d = R(-theta) (g - q), for phi the wrapped angle difference
// and the one turning the other way round; or the translation d when there is no turn.
std::vector<std::pair<std::array<double, 3>, double>> pushes_to(const Pose& q, const Pose& g) {
  std::vector<std::pair<std::array<double, 3>, double>> out;  // twist, turn angle
  const double c = std::cos(q.theta), s = std::sin(q.theta);
  const double dx = c * (g.x - q.x) + s * (g.y - q.y), dy = -s * (g.x - q.x) + c * (g.y - q.y);
  const double turn = wrap_angle(g.theta - q.theta);
  if (std::abs(turn) < 1e-12) {
    if (std::hypot(dx, dy) > 0) out.push_back({{dx, dy, 0}, 0});
    return out;
  }
  for (double phi : {turn, turn > 0 ? turn - 2 * M_PI : turn + 2 * M_PI}) {
    const double omc = 1 - std::cos(phi), sn = std::sin(phi), det = 2 * omc;
    const double rx = (omc * dx - sn * dy) / det, ry = (sn * dx + omc * dy) / det;
    const double w = phi > 0 ? 1 : -1;
    out.push_back({{w * ry, -w * rx, w}, phi});
  }
  return out;
}


}  // namespace

GoalRefinement refine_to_goal(const Planner& planner, const Plan& plan, long max_back_steps) {
  GoalRefinement res;
  res.plan = plan;
  const Scene& sc = planner.scene();
  const double step = sc.search.step;
  long backed = 0;
  for (std::size_t i = plan.segments.size(); i-- > 0;) {
    const PlanSegment& seg = plan.segments[i];
    for (long k = seg.steps; k >= 0; --k, ++backed) {
      if (backed > max_back_steps) {
        res.reason = "no single stable push reaches the goal within " + std::to_string(max_back_steps) +
                     " steps back along the plan";
        return res;
      }
      if (k == 0 && i > 0) continue;  // the same pose as the previous segment's end
      std::vector<PlanSegment> prefix(plan.segments.begin(), plan.segments.begin() + static_cast<long>(i));
      const Pose q = k == 0 ? seg.start : advance(seg.start, seg.twist, seg.length * static_cast<double>(k) / static_cast<double>(seg.steps));
      if (k > 0) {
        PlanSegment cut = seg;
        cut.steps = k;
        cut.length = static_cast<double>(k) * seg.step;
        cut.end = q;
        prefix.push_back(cut);
      }
      for (const ContactControls& cc : planner.controls()) {
        if (!prefix.empty() && prefix.back().contact != cc.contact && !sc.cost.c) continue;
        for (const auto& [t, phi] : pushes_to(q, sc.goal)) {
          const Vec3 exact = primitive(Vec3{Rational(t[0]), Rational(t[1]), Rational(t[2])});
          if (!cc.usable.contains(exact)) continue;
          PlanSegment last;
          last.contact = cc.contact;
          last.direction = exact;
          unit_twist(exact, planner.shape(), last.twist);
          last.length = last.twist[2] != 0 ? phi / last.twist[2]
                                           : std::hypot(t[0], t[1]) / std::hypot(last.twist[0], last.twist[1]);
          if (!(last.length > 0)) continue;
          last.steps = static_cast<long>(std::ceil(last.length / step - 1e-9));
          last.step = step;
          last.start = q;
          last.end = advance(q, last.twist, last.length);
          if (pose_error(last.end, sc.goal) > 1e-6) continue;
          bool free = true;
          for (long p = 0; p < last.steps && free; ++p) {
            const double s0 = last.length * static_cast<double>(p) / static_cast<double>(last.steps);
            free = planner.collider().sweep_free(advance(q, last.twist, s0), last.twist,
                                                 last.length / static_cast<double>(last.steps), 8);
          }
          if (!free) continue;
          prefix.push_back(last);
          const long cost = plan_cost(sc.cost, prefix);
          if (cost < 0) continue;
          res.refined = true;
          res.plan.segments = std::move(prefix);
          res.plan.cost = cost;
          res.backed_up_steps = backed;
          res.landing_error = pose_error(last.end, sc.goal);
          return res;
        }
      }
    }
  }
  res.reason = "no single stable push from any configuration of the plan reaches the goal";
  return res;
}

}  // namespace pushcert
