#include "analysis/planning/search.h"

#include <chrono>
#include <climits>
#include <cmath>
#include <cstdint>
#include <deque>
#include <stdexcept>

namespace pushcert {

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::kFound: return "found";
    case PlanStatus::kNoPath: return "no_path";
    case PlanStatus::kInvalidStart: return "invalid_start";
    case PlanStatus::kInvalidGoal: return "invalid_goal";
  }
  return "?";
}

long plan_cost(const PlanCost& cost, const std::vector<PlanSegment>& segments) {
  long total = 0;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    total += cost.a * segments[i].steps;
    if (i == 0) continue;
    const bool contact_change = segments[i].contact != segments[i - 1].contact;
    if (contact_change || segments[i].direction != segments[i - 1].direction) total += cost.b;
    if (contact_change) {
      if (!cost.c) return -1;
      total += *cost.c;
    }
  }
  return total;
}

bool in_goal(const Scene& scene, const Pose& q) {
  return std::hypot(q.x - scene.goal.x, q.y - scene.goal.y) <= scene.goal_position_tolerance &&
         std::abs(wrap_angle(q.theta - scene.goal.theta)) <= scene.goal_angle_tolerance;
}

Planner::Planner(Scene scene) : scene_(std::move(scene)) {
  stable_ = analyze_stable(scene_.slider_case);
  shape_ = moving_shape(scene_);
  controls_ = plan_controls(scene_, stable_, shape_);
  collider_ = std::make_unique<PlanCollider>(scene_, shape_);
}

Planner::Planner(Scene scene, std::vector<ContactStable> stable, std::vector<ContactControls> controls)
    : scene_(std::move(scene)), stable_(std::move(stable)), controls_(std::move(controls)) {
  const std::vector<std::size_t>& contacts = scene_.pusher.contacts;
  if (controls_.size() != contacts.size())
    throw std::invalid_argument("the controls are not of the pusher's contacts");
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    if (controls_[i].contact != contacts[i])
      throw std::invalid_argument("the controls are not of the pusher's contacts");
    if (controls_[i].controls.empty())
      throw std::invalid_argument("contact \"" + scene_.slider_case.contacts.at(contacts[i]).id + "\" has no control");
    for (const PlanControl& c : controls_[i].controls)
      if (c.tier < 0) throw std::invalid_argument("a control of negative tier");
  }
  shape_ = moving_shape(scene_);
  collider_ = std::make_unique<PlanCollider>(scene_, shape_);
}

namespace {

struct Move {
  StepDisplacement d;
  double cos_turn, sin_turn;  // of d.dtheta
};

struct Flat {
  int slot;  // index into Planner::controls()
  const PlanControl* control;
  Move move[2];  // one step of the scene's size, one fine step (near the goal)
};

Move move_of(const double t[3], double s) {
  Move m{step_displacement(t, s), 0, 0};
  m.cos_turn = std::cos(m.d.dtheta);
  m.sin_turn = std::sin(m.d.dtheta);
  return m;
}

double norm(double x, double y) { return std::sqrt(x * x + y * y); }

struct Node {
  Pose q;
  long g;
  int parent;
  int control;  // index into the flat controls, -1 at the start
  int slot;     // -1 at the start
  std::int64_t cell;
  bool fine;    // reached by a fine step
  int tier;     // the highest tier of the controls of its path (0 at the start)
};

// The lowest cost at which each grid cell was reached: open addressing with linear
// probing (a dense grid of the whole configuration space costs more to allocate than
// most searches take).
class CellCosts {
 public:
  CellCosts() : keys_(1 << 14, -1), values_(1 << 14, INT32_MAX) {}
  std::int32_t get(std::int64_t key) const { return values_[find(key)]; }
  void set(std::int64_t key, std::int32_t v) {
    std::size_t i = find(key);
    if (keys_[i] < 0) {
      if (2 * (++size_ + 1) > keys_.size()) {
        grow();
        i = find(key);
      }
      keys_[i] = key;
    }
    values_[i] = v;
  }

 private:
  std::size_t find(std::int64_t key) const {
    const std::size_t mask = keys_.size() - 1;
    std::size_t i = static_cast<std::size_t>((static_cast<std::uint64_t>(key) * 0x9E3779B97F4A7C15ull) >> 20) & mask;
    while (keys_[i] >= 0 && keys_[i] != key) i = (i + 1) & mask;
    return i;
  }
  void grow() {
    std::vector<std::int64_t> keys(keys_.size() * 2, -1);
    std::vector<std::int32_t> values(keys_.size() * 2, INT32_MAX);
    keys.swap(keys_);
    values.swap(values_);
    for (std::size_t j = 0; j < keys.size(); ++j)
      if (keys[j] >= 0) {
        const std::size_t i = find(keys[j]);
        keys_[i] = keys[j];
        values_[i] = values[j];
      }
  }
  std::vector<std::int64_t> keys_;
  std::vector<std::int32_t> values_;
  std::size_t size_ = 0;
};

// The bucket queue of Section 4.2.2: one FIFO list per integral priority (grown on demand).
class BucketQueue {
 public:
  BucketQueue() = default;
  void push(long priority, int node) {
    if (priority >= static_cast<long>(buckets_.size())) buckets_.resize(static_cast<std::size_t>(priority) + 64);
    buckets_[static_cast<std::size_t>(priority)].items.push_back(node);
    if (priority < current_) current_ = priority;
  }
  // The next node, or -1 when empty.
  int pop() {
    while (current_ < static_cast<long>(buckets_.size())) {
      Bucket& b = buckets_[static_cast<std::size_t>(current_)];
      if (b.head < b.items.size()) return b.items[b.head++];
      ++current_;
    }
    return -1;
  }

 private:
  struct Bucket {
    std::vector<int> items;
    std::size_t head = 0;
  };
  std::vector<Bucket> buckets_;
  long current_ = 0;
};

}  // namespace

PlanResult Planner::plan(SearchOrder order) const {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult res;
  auto finish = [&](PlanStatus s, std::string why) {
    res.status = s;
    res.reason = std::move(why);
    res.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return res;
  };
  const Scene& sc = scene_;
  if (!collider_->clear(sc.start, 0)) return finish(PlanStatus::kInvalidStart, "the slider (or pusher) at the start touches an obstacle or a wall");
  if (!collider_->clear(sc.goal, 0)) return finish(PlanStatus::kInvalidGoal, "the slider (or pusher) at the goal touches an obstacle or a wall");

  const int div = std::max(1, sc.search.near_goal_divisor);
  const double step_size[2] = {sc.search.step, sc.search.step / div};
  std::vector<Flat> flat;
  int tiers = 1;
  for (const ContactControls& cc : controls_)
    for (const PlanControl& c : cc.controls) tiers = std::max(tiers, c.tier + 1);
  // Per tier t, the largest one-step chord and turn (of the larger step: a fine step
  // moves and turns less) of the controls of tiers up to t: the heuristic of a pose of
  // tier t is the one the search of those controls alone gives it.
  std::vector<double> chord(static_cast<std::size_t>(tiers), 0), turn(static_cast<std::size_t>(tiers), 0);
  for (std::size_t k = 0; k < controls_.size(); ++k)
    for (const PlanControl& c : controls_[k].controls) {
      Flat f{static_cast<int>(k), &c, {move_of(c.twist, step_size[0]), move_of(c.twist, step_size[1])}};
      for (std::size_t t = static_cast<std::size_t>(c.tier); t < chord.size(); ++t) {
        chord[t] = std::max(chord[t], std::hypot(f.move[0].d.dx, f.move[0].d.dy));
        turn[t] = std::max(turn[t], std::abs(f.move[0].d.dtheta));
      }
      flat.push_back(f);
    }
  // The grid of Section 4.2.3, one layer per contact.
  // Near the goal (4.5) a second grid with cells divided like the step, after the first.
  const double x0 = to_double(sc.workspace_min.x), y0 = to_double(sc.workspace_min.y);
  struct Grid {
    double gx, gy, gt;
    std::int64_t nx, ny, nt, offset;
  } grids[2];
  std::int64_t offset = 0;
  for (int f = 0; f < 2; ++f) {
    Grid& g = grids[f];
    const double d = f == 0 ? 1 : div;
    g.gx = sc.search.grid[0] / d;
    g.gy = sc.search.grid[1] / d;
    g.gt = sc.search.grid[2] * M_PI / 180 / d;
    g.nx = static_cast<std::int64_t>(std::ceil((to_double(sc.workspace_max.x) - x0) / g.gx)) + 1;
    g.ny = static_cast<std::int64_t>(std::ceil((to_double(sc.workspace_max.y) - y0) / g.gy)) + 1;
    g.nt = static_cast<std::int64_t>(std::ceil(2 * M_PI / g.gt));
    g.offset = offset;
    offset += g.nx * g.ny * g.nt * static_cast<std::int64_t>(controls_.size());
  }
  res.expanded_per_tier.assign(static_cast<std::size_t>(tiers), 0);
  // best[t]: the lowest cost at which each cell was reached by an arrival of tier t or
  // lower (with one tier, one table as in the paper).
  std::vector<CellCosts> best(static_cast<std::size_t>(tiers));
  auto cell_of = [&](const Pose& q, int slot, bool fine) -> std::int64_t {
    const Grid& g = grids[fine ? 1 : 0];
    const std::int64_t ix = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((q.x - x0) / g.gx)), 0, g.nx - 1);
    const std::int64_t iy = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((q.y - y0) / g.gy)), 0, g.ny - 1);
    double th = std::fmod(q.theta, 2 * M_PI);
    if (th < 0) th += 2 * M_PI;
    const std::int64_t it = std::min<std::int64_t>(static_cast<std::int64_t>(th / g.gt), g.nt - 1);
    return g.offset + slot * g.nx * g.ny * g.nt + (it * g.ny + iy) * g.nx + ix;
  };
  auto near_goal = [&](const Pose& q) {
    return div > 1 && norm(q.x - sc.goal.x, q.y - sc.goal.y) <= sc.search.near_goal_radius;
  };
  const bool astar = order == SearchOrder::kAStar;
  const long a = sc.cost.a;
  // The heuristic of the A* order, admissible and consistent:
  // - steps: no step moves the COF farther than `chord` or turns more than `turn`;
  // - a control change: holding the current control forever traces a ray or a circle;
  //   if that cannot pass through the goal neighbourhood, at least one more change
  //   (cost b) is needed. Along one control the test can only go from "can reach" to
  //   "cannot" as the pose advances on the same ray or circle, and a change pays b.
  const double cg = std::cos(sc.goal.theta), sg = std::sin(sc.goal.theta);
  auto reach = [&](const Pose& q, double cs, double sn, const PlanControl& c) -> bool {
    const double* t = c.twist;
    if (t[2] == 0) {
      if (std::abs(wrap_angle(q.theta - sc.goal.theta)) > sc.goal_angle_tolerance + 1e-9) return false;
      const double ux = cs * t[0] - sn * t[1], uy = sn * t[0] + cs * t[1];
      const double gx0 = sc.goal.x - q.x, gy0 = sc.goal.y - q.y;
      const double along = std::max(0.0, (gx0 * ux + gy0 * uy) / (ux * ux + uy * uy));
      return norm(gx0 - along * ux, gy0 - along * uy) <= sc.goal_position_tolerance + 1e-6;
    }
    // Rotation center (-vy/w, vx/w) in the world; where the COF is when theta = goal.
    const double bx = -t[1] / t[2], by = t[0] / t[2];
    const double cx = q.x + cs * bx - sn * by, cy = q.y + sn * bx + cs * by;
    // cos and sin of (goal theta - theta).
    const double cd = cg * cs + sg * sn, sd = sg * cs - cg * sn;
    const double rx = q.x - cx, ry = q.y - cy, r = norm(rx, ry);
    const double px = cx + cd * rx - sd * ry, py = cy + sd * rx + cd * ry;
    return norm(px - sc.goal.x, py - sc.goal.y) <= sc.goal_position_tolerance + r * sc.goal_angle_tolerance + 1e-6;
  };
  auto h = [&](const Pose& q, double cs, double sn, const PlanControl& c, int tier) -> long {
    if (!astar) return 0;
    long out = 0;
    const double dp = norm(q.x - sc.goal.x, q.y - sc.goal.y) - sc.goal_position_tolerance;
    const double da = std::abs(wrap_angle(q.theta - sc.goal.theta)) - sc.goal_angle_tolerance;
    if (a > 0) {
      const double ch = chord[static_cast<std::size_t>(tier)], tu = turn[static_cast<std::size_t>(tier)];
      long steps = 0;
      if (dp > 0 && ch > 0) steps = std::max(steps, static_cast<long>(std::ceil(dp / ch - 1e-9)));
      if (da > 0 && tu > 0) steps = std::max(steps, static_cast<long>(std::ceil(da / tu - 1e-9)));
      out += a * steps;
    }
    if (sc.cost.b > 0 && (dp > 0 || da > 0) && !reach(q, cs, sn, c)) out += sc.cost.b;
    return out;
  };

  std::deque<Node> nodes;  // chunked: growing never copies
  nodes.push_back({sc.start, 0, -1, -1, -1, -1, false, 0});
  BucketQueue open;
  open.push(0, 0);
  int goal_node = -1;
  for (int id; (id = open.pop()) >= 0;) {
    const Node n = nodes[static_cast<std::size_t>(id)];
    if (n.cell >= 0 && n.g > best[static_cast<std::size_t>(n.tier)].get(n.cell)) continue;  // superseded
    if (in_goal(sc, n.q)) {
      goal_node = id;
      break;
    }
    if (res.expanded >= sc.search.max_configurations) {
      res.reason = "the search explored search.max_configurations (" + std::to_string(sc.search.max_configurations) +
                   ") configurations without reaching the goal";
      return finish(PlanStatus::kNoPath, res.reason);
    }
    ++res.expanded;
    ++res.expanded_per_tier[static_cast<std::size_t>(n.tier)];
    const double pc = std::cos(n.q.theta), ps = std::sin(n.q.theta);
    const bool fine = near_goal(n.q);
    const double s = step_size[fine ? 1 : 0];
    for (std::size_t k = 0; k < flat.size(); ++k) {
      const Flat& f = flat[k];
      const Move& m = f.move[fine ? 1 : 0];
      long g = n.g + a;
      if (n.control >= 0 && n.control != static_cast<int>(k)) g += sc.cost.b;
      if (n.slot >= 0 && n.slot != f.slot) {
        if (!sc.cost.c) continue;
        g += *sc.cost.c;
      }
      if (g > sc.search.max_cost) continue;
      const Pose q{n.q.x + pc * m.d.dx - ps * m.d.dy, n.q.y + ps * m.d.dx + pc * m.d.dy, n.q.theta + m.d.dtheta};
      const std::int64_t cell = cell_of(q, f.slot, fine);
      const int tier = std::max(n.tier, f.control->tier);
      if (g >= best[static_cast<std::size_t>(tier)].get(cell)) continue;  // reached with the same or lower cost
      const double qc = pc * m.cos_turn - ps * m.sin_turn, qs = ps * m.cos_turn + pc * m.sin_turn;
      const long prio = g + h(q, qc, qs, *f.control, tier);
      if (prio > sc.search.max_cost) continue;
      if (!collider_->step_free(n.q, q, qc, qs, f.control->twist, s)) continue;
      best[static_cast<std::size_t>(tier)].set(cell, static_cast<std::int32_t>(g));
      for (std::size_t t = static_cast<std::size_t>(tier) + 1; t < best.size(); ++t)
        if (g < best[t].get(cell)) best[t].set(cell, static_cast<std::int32_t>(g));
      nodes.push_back({q, g, id, static_cast<int>(k), f.slot, cell, fine, tier});
      open.push(prio, static_cast<int>(nodes.size() - 1));
      ++res.generated;
    }
  }
  if (goal_node < 0)
    return finish(PlanStatus::kNoPath, "no configuration within search.max_cost (" + std::to_string(sc.search.max_cost) +
                                           ") is left to explore: the goal is unreachable at this resolution");
  std::vector<int> chain;
  for (int id = goal_node; nodes[static_cast<std::size_t>(id)].parent >= 0; id = nodes[static_cast<std::size_t>(id)].parent)
    chain.push_back(id);
  std::reverse(chain.begin(), chain.end());
  Plan& plan = res.plan;
  for (int id : chain) {
    const Node& n = nodes[static_cast<std::size_t>(id)];
    const Node& p = nodes[static_cast<std::size_t>(n.parent)];
    const Flat& f = flat[static_cast<std::size_t>(n.control)];
    const double s = step_size[n.fine ? 1 : 0];
    if (!plan.segments.empty() && p.control == n.control && plan.segments.back().step == s) {
      PlanSegment& last = plan.segments.back();
      ++last.steps;
      last.length = static_cast<double>(last.steps) * s;
      last.end = n.q;
      continue;
    }
    PlanSegment seg;
    seg.contact = f.control->contact;
    seg.direction = f.control->direction;
    for (int i = 0; i < 3; ++i) seg.twist[i] = f.control->twist[i];
    seg.length = s;
    seg.steps = 1;
    seg.step = s;
    seg.start = p.q;
    seg.end = n.q;
    plan.segments.push_back(seg);
  }
  plan.cost = nodes[static_cast<std::size_t>(goal_node)].g;
  return finish(PlanStatus::kFound, "");
}

}  // namespace pushcert
