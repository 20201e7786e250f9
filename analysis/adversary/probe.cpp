#include "analysis/adversary/probe.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "analysis/adversary/continuous_search.h"

namespace pushcert {

ProbeResult verify_discrete(const DiscreteAdversary& discrete, const SupportRegion& region, const Vec3& v,
                            const DiscreteAdversary::Result& d, const std::vector<char>* in_region) {
  if (is_zero(v)) throw std::invalid_argument("verify_discrete: zero velocity direction");
  const double vx = to_double(v.x), vy = to_double(v.y), w = to_double(v.z);
  const SlackFacets& facets = discrete.facets();
  ProbeResult out;
  out.sample_size = discrete.sample().size();
  out.discrete_bound = d.slack;
  out.slack = d.slack;
  out.source = "discrete";

  // The discrete vertex: exact sample points, exact weights.
  bool have_admissible = false;
  if (in_region != nullptr && in_region->size() != discrete.sample().size())
    throw std::invalid_argument("verify_discrete: in_region does not match the sample");
  const std::vector<Vec2>& sample_points = discrete.sample().points;
  // The masses come from sample points idx[0..count): those found in the region by
  // sample_in_region are not located again.
  auto consider = [&](const std::vector<PointMass>& masses, const std::size_t* idx, std::size_t count,
                      const char* source) {
    std::vector<char> known_inside(masses.size(), 0);
    if (in_region != nullptr)
      for (std::size_t i = 0; i < masses.size(); ++i)
        for (std::size_t k = 0; k < count; ++k)
          if ((*in_region)[idx[k]] != 0 && masses[i].at == sample_points[idx[k]]) known_inside[i] = 1;
    const WitnessCheck chk = check_witness(region, facets, v, masses, known_inside);
    if (chk.status == WitnessStatus::kRefutes) {
      out.refuted = true;
      out.witness = masses;
      out.facet = chk.facet;
      out.source = source;
      return true;
    }
    if (!have_admissible && (chk.status == WitnessStatus::kDoesNotRefute || chk.status == WitnessStatus::kUndecided)) {
      have_admissible = true;
      out.witness = masses;
      out.source = source;
    }
    return false;
  };
  {
    const std::vector<Vec2> pts = discrete.basis_points(d.lp);
    // Drop (near-)zero-weight basis points: they may block the exact solve.
    std::vector<std::vector<Vec2>> tries = {pts};
    std::vector<std::array<std::size_t, 3>> try_idx = {d.lp.basis};
    for (int i = 0; i < 3; ++i) {
      tries.push_back({pts[(i + 1) % 3], pts[(i + 2) % 3]});
      try_idx.push_back({d.lp.basis[(i + 1) % 3], d.lp.basis[(i + 2) % 3], d.lp.basis[(i + 2) % 3]});
    }
    for (std::size_t t = 0; t < tries.size(); ++t)
      if (auto m = origin_weights(tries[t])) {
        if (consider(*m, try_idx[t].data(), tries[t].size(), "discrete")) {
          out.slack = slack_of(facets, pusher_wrench(*m, v));
          return out;
        }
      }
  }
  if (!have_admissible) {
    // The double LP vertex is not exactly admissible (its triangle misses the origin
    // by a rounding error, typically with the origin on an edge). Keep two of its points
    // and try third points from the sample whose exact triangle contains the origin,
    // the lowest double slack first.
    const std::vector<Vec2> pts = discrete.basis_points(d.lp);
    const SupportSample& sample = discrete.sample();
    std::vector<std::pair<double, std::array<std::size_t, 3>>> repairs;
    for (int drop = 0; drop < 3; ++drop) {
      const Vec2& p1 = pts[(drop + 1) % 3];
      const Vec2& p2 = pts[(drop + 2) % 3];
      const double x1 = to_double(p1.x), y1 = to_double(p1.y), x2 = to_double(p2.x), y2 = to_double(p2.y);
      for (std::size_t j = 0; j < sample.size(); ++j) {
        const double tri[6] = {x1, y1, x2, y2, sample.x[j], sample.y[j]};
        double m[3];
        if (!origin_barycentric(tri, m) || m[0] < -1e-9 || m[1] < -1e-9 || m[2] < -1e-9) continue;
        std::array<double, 6> pp;
        std::copy(tri, tri + 6, pp.begin());
        repairs.push_back({three_point_slack(facets, pp, {m[0], m[1], m[2]}, vx, vy, w),
                           {d.lp.basis[(drop + 1) % 3], d.lp.basis[(drop + 2) % 3], j}});
      }
    }
    std::sort(repairs.begin(), repairs.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t k = 0; k < repairs.size() && k < 64 && !have_admissible; ++k)
      if (auto m = origin_weights({sample.points[repairs[k].second[0]], sample.points[repairs[k].second[1]],
                                   sample.points[repairs[k].second[2]]}))
        if (consider(*m, repairs[k].second.data(), 3, "discrete")) {
          out.slack = slack_of(facets, pusher_wrench(*m, v));
          return out;
        }
  }
  return out;
}

ProbeResult probe(DiscreteAdversary& discrete, const SupportRegion& region, const Vec3& v,
                  const ProbeOptions& options) {
  if (is_zero(v)) throw std::invalid_argument("probe: zero velocity direction");
  const double vx = to_double(v.x), vy = to_double(v.y), w = to_double(v.z);
  const SlackFacets& facets = discrete.facets();
  const DiscreteAdversary::Result d = discrete.solve(vx, vy, w);
  ProbeResult out = verify_discrete(discrete, region, v, d);
  if (out.refuted) return out;
  ThreePointCandidate lp;
  {
    std::vector<Vec2> pts = discrete.basis_points(d.lp);
    for (int i = 0; i < 3; ++i) {
      lp.p[2 * i] = to_double(pts[i].x);
      lp.p[2 * i + 1] = to_double(pts[i].y);
      lp.m[i] = d.lp.weights[i];
    }
    lp.slack = d.slack;
    lp.source = "discrete";
  }
  if (region.kind != SupportRegion::Kind::kPolygon) return out;  // legs: the LP is the whole problem

  std::vector<ThreePointCandidate> candidates;
  if (options.global_evaluations > 0) candidates.push_back(
        global_search(region, facets, vx, vy, w, lp, options.global_evaluations, options.seed));
  if (options.refine) {
    std::vector<ThreePointCandidate> refined;
    refined.push_back(refine_candidate(region, facets, vx, vy, w, lp));
    for (const ThreePointCandidate& c : candidates) refined.push_back(refine_candidate(region, facets, vx, vy, w, c));
    candidates.insert(candidates.end(), refined.begin(), refined.end());
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const ThreePointCandidate& a, const ThreePointCandidate& b) { return a.slack < b.slack; });
  for (const ThreePointCandidate& c : candidates) {
    if (!std::isfinite(c.slack)) continue;
    for (const std::vector<PointMass>& m : exact_distributions_near(c.p, c.m)) {
      const WitnessCheck chk = check_witness(region, facets, v, m);
      // The slack of the exact distribution (the raw candidate may violate its
      // constraints by the solver's tolerance).
      const double exact_slack = slack_of(facets, pusher_wrench(m, v));
      if (chk.status == WitnessStatus::kRefutes) {
        out.refuted = true;
        out.witness = m;
        out.facet = chk.facet;
        out.source = c.source;
        out.slack = exact_slack;
        return out;
      }
      if ((chk.status == WitnessStatus::kDoesNotRefute || chk.status == WitnessStatus::kUndecided) &&
          exact_slack < out.slack) {
        out.slack = exact_slack;
        out.witness = m;
        out.source = c.source;
      }
    }
  }
  return out;
}

ProbeResult probe(const Slider& slider, const CompositeFrictionCone& F, const Vec3& v, const ProbeOptions& options) {
  DiscreteAdversary discrete(sample_support(slider.support(), options.samples), slack_facets(F));
  return probe(discrete, slider.support(), v, options);
}

}  // namespace pushcert
