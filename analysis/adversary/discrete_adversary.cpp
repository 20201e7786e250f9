#include "analysis/adversary/discrete_adversary.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "analysis/adversary/kernels.h"

namespace pushcert {

DiscreteAdversary::DiscreteAdversary(SupportSample sample, SlackFacets facets)
    : sample_(std::move(sample)), facets_(std::move(facets)), lp_(sample_.x, sample_.y) {
  warm_.assign(facets_.unit.size(), lp_.initial_basis());
  const std::size_t n = sample_.size();
  gx_.resize(n);
  gy_.resize(n);
  gm_.resize(n);
  if (n > kWorkingSetThreshold) {
    // The coarse working set: every stride-th point and the points extreme in eight
    // directions (so that its hull, like the sample's, contains the origin).
    const std::size_t stride = n / kCoarseSize;
    in_ws_.assign(n, 0);
    auto add = [&](std::size_t j) {
      if (in_ws_[j]) return;
      in_ws_[j] = 1;
      ws_idx_.push_back(j);
      ws_x_.push_back(sample_.x[j]);
      ws_y_.push_back(sample_.y[j]);
    };
    for (int dir = 0; dir < 8; ++dir) {
      const double a = dir * M_PI / 4, cx = std::cos(a), cy = std::sin(a);
      std::size_t best = 0;
      for (std::size_t j = 0; j < n; ++j)
        if (cx * sample_.x[j] + cy * sample_.y[j] > cx * sample_.x[best] + cy * sample_.y[best]) best = j;
      add(best);
    }
    for (std::size_t j = 0; j < n; j += stride) add(j);
    for (std::size_t j : lp_.initial_basis()) add(j);
    coarse_size_ = ws_idx_.size();
    try {
      const OriginLp coarse(ws_x_, ws_y_);
      ws_initial_ = coarse.initial_basis();
      ws_warm_.assign(facets_.unit.size(), ws_initial_);
      use_ws_ = true;
      build_blocks();
    } catch (const std::invalid_argument&) {
      use_ws_ = false;  // the coarse hull misses the origin: price the whole sample
    }
  }
}

void DiscreteAdversary::restart() {
  warm_.assign(facets_.unit.size(), lp_.initial_basis());
  last_facet_ = 0;
  if (!use_ws_) return;
  for (std::size_t j = coarse_size_; j < ws_idx_.size(); ++j) in_ws_[ws_idx_[j]] = 0;
  ws_idx_.resize(coarse_size_);
  ws_x_.resize(coarse_size_);
  ws_y_.resize(coarse_size_);
  ws_warm_.assign(facets_.unit.size(), ws_initial_);
}

DiscreteAdversary::Result DiscreteAdversary::solve(double vx, double vy, double w) {
  if (use_ws_) return solve_working_set(vx, vy, w);
  const std::size_t n = sample_.size();
  const double* x = sample_.x.data();
  const double* y = sample_.y.data();
  kernels::unit_wrenches(x, y, n, vx, vy, w, gx_.data(), gy_.data(), gm_.data());
  Result out;
  out.slack = std::numeric_limits<double>::infinity();
  // The facet that was smallest last time first: its value is then a cutoff that lets
  // the other facets stop after one pricing pass (their LP value is proven larger).
  const std::size_t nf = facets_.unit.size();
  for (std::size_t step = 0; step < nf; ++step) {
    const std::size_t k = (last_facet_ + step) % nf;
    bool cut = false;
    OriginLpResult r = lp_.solve_wrenches(gx_.data(), gy_.data(), gm_.data(), facets_.unit[k], warm_[k], out.slack, &cut);
    if (!cut && !r.optimal)
      r = lp_.solve_wrenches(gx_.data(), gy_.data(), gm_.data(), facets_.unit[k], lp_.initial_basis(), out.slack, &cut);
    warm_[k] = r.basis;
    out.pivots += r.pivots;
    if (!cut && r.value < out.slack) {
      out.slack = r.value;
      out.facet = k;
      out.lp = r;
    }
  }
  last_facet_ = out.facet;
  return out;
}

// Column generation over a working set: the LPs are solved over the working set (the
// coarse points and the points added so far), then one fused pass over the whole sample
// prices all facets with their duals. A facet is settled when no sample point has a
// negative reduced cost (its working-set optimum is then the optimum over the whole
// sample) or when its weak-duality bound (value + min reduced cost) shows it cannot be
// the smallest; otherwise its most negative points join the working set and it is
// solved again.
DiscreteAdversary::Result DiscreteAdversary::solve_working_set(double vx, double vy, double w) {
  const std::size_t nf = facets_.unit.size();
  const std::size_t n = sample_.size();
  if (ws_idx_.size() > coarse_size_ + kWorkingSetExtra) prune_working_set();
  auto refresh = [&](std::size_t from) {
    const std::size_t m = ws_idx_.size();
    ws_gx_.resize(m);
    ws_gy_.resize(m);
    ws_gm_.resize(m);
    kernels::unit_wrenches(ws_x_.data() + from, ws_y_.data() + from, m - from, vx, vy, w, ws_gx_.data() + from,
                           ws_gy_.data() + from, ws_gm_.data() + from);
  };
  refresh(0);
  Result out;
  out.slack = std::numeric_limits<double>::infinity();
  // Scratch space is kept across directions (no allocation per direction).
  std::vector<OriginLpResult>& res = scratch_res_;
  std::vector<char>& active = scratch_active_;
  std::vector<char>& settled = scratch_settled_;
  std::vector<char>& solve_now = scratch_solve_now_;
  res.assign(nf, OriginLpResult{});
  active.assign(nf, 1);
  settled.assign(nf, 0);
  // Round 0: with box bounds, every facet is solved over the working set first (a few
  // cheap pivots), so that its optimal duals make the bounds tight and the pass over the
  // sample evaluates few boxes (measured: a third of the sample per direction instead
  // of two thirds, 1.7 s instead of 2.3 s for the bench's ccw half). Without them, only
  // the facet that was smallest last time is solved; the others are priced over the
  // whole sample with their warm bases' duals, and most of them are then dropped by
  // weak duality without a single pivot.
  solve_now.assign(nf, blocks_.empty() ? 0 : 1);
  solve_now[last_facet_ < nf ? last_facet_ : 0] = 1;
  std::vector<double>& buf = scratch_buf_;
  std::vector<std::size_t>& act = scratch_act_;
  std::vector<double>& mn = scratch_mn_;
  std::vector<double>& tols = scratch_tols_;
  std::vector<std::pair<double, std::size_t>>& found = scratch_found_;
  for (int round = 0; round < 64; ++round) {
    buf.resize(ws_idx_.size());
    for (std::size_t k = 0; k < nf; ++k) {
      if (!active[k]) continue;
      bool cut = false;
      const UnitWrenchCosts costs{ws_gx_.data(), ws_gy_.data(), ws_gm_.data(), facets_.unit[k]};
      if (round > 0) solve_now[k] = 1;
      if (!solve_now[k]) {
        res[k] = origin_lp_basis(ws_x_.data(), ws_y_.data(), costs, ws_warm_[k]);
        continue;
      }
      res[k] = solve_origin_lp(ws_x_.data(), ws_y_.data(), ws_idx_.size(), costs, ws_warm_[k],
                               std::numeric_limits<double>::infinity(), buf.data(), &cut);
      if (!res[k].optimal)
        res[k] = solve_origin_lp(ws_x_.data(), ws_y_.data(), ws_idx_.size(), costs, ws_initial_,
                                 std::numeric_limits<double>::infinity(), buf.data(), &cut);
      ws_warm_[k] = res[k].basis;
      out.pivots += res[k].pivots;
    }
    // One fused pass over the whole sample for (up to) four active facets at a time.
    act.clear();
    for (std::size_t k = 0; k < nf; ++k)
      if (active[k]) act.push_back(k);
    mn.assign(nf, 0.0);
    tols.assign(nf, 0.0);
    for (std::size_t k : act) tols[k] = 1e-11 * (1 + std::abs(res[k].value));
    if (!blocks_.empty()) {
      blocked_pass(vx, vy, w, act, res, tols, mn, out);
    } else {
      if (act.size() == 1) {
        const std::size_t k = act[0];
        mn[k] = kernels::price_one_facet(sample_.x.data(), sample_.y.data(), n, vx, vy, w, facets_.unit[k].data(),
                                         res[k].dual.data());
        ++out.full_passes;
        out.pass_points += n;
      }
      for (std::size_t b = 0; b < act.size() && act.size() > 1; b += 4) {
        double nrm[4][3], dual[4][3], m4[4];
        for (int q = 0; q < 4; ++q) {
          const std::size_t k = act[std::min(b + q, act.size() - 1)];
          for (int t = 0; t < 3; ++t) {
            nrm[q][t] = facets_.unit[k][t];
            dual[q][t] = res[k].dual[t];
          }
        }
        kernels::price_four_facets(sample_.x.data(), sample_.y.data(), n, vx, vy, w, nrm, dual, m4);
        ++out.full_passes;
        out.pass_points += n;
        for (int q = 0; q < 4 && b + q < act.size(); ++q) mn[act[b + q]] = m4[q];
      }
    }
    bool more = false;
    for (std::size_t k : act) {
      const double tol = tols[k];
      // No negative reduced cost over the whole sample and a feasible basis: optimal.
      if (mn[k] >= -tol && std::min({res[k].weights[0], res[k].weights[1], res[k].weights[2]}) >= -1e-9) {
        res[k].optimal = true;
        active[k] = 0;
        settled[k] = 1;
        if (res[k].value < out.slack) {
          out.slack = res[k].value;
          out.facet = k;
          out.lp = res[k];
        }
      }
    }
    for (std::size_t k : act) {
      if (!active[k]) continue;
      if (res[k].value + mn[k] >= out.slack) {
        active[k] = 0;  // cannot be the smallest
        continue;
      }
      more = true;
    }
    if (!more) break;
    // The most negative points of each active facet join the working set.
    const std::size_t before = ws_idx_.size();
    for (std::size_t k = 0; k < nf; ++k) {
      if (!active[k]) continue;
      const double keep = mn[k] / 3;
      ++out.full_passes;
      found.clear();
      if (!blocks_.empty()) {
        // Only the boxes whose bound (from the pass above) is below `keep`.
        const std::size_t slot = static_cast<std::size_t>(std::find(act.begin(), act.end(), k) - act.begin());
        full_r_.resize(n);
        for (std::size_t b = 0; b < blocks_.size(); ++b) {
          if (bounds_[slot * blocks_.size() + b] >= keep) continue;
          const Block& B = blocks_[b];
          kernels::reduced_costs(bx_.data() + B.begin, by_.data() + B.begin, B.end - B.begin, vx, vy, w,
                                 facets_.unit[k].data(), res[k].dual.data(), full_r_.data());
          out.pass_points += B.end - B.begin;
          for (std::size_t j = B.begin; j < B.end; ++j)
            if (full_r_[j - B.begin] < keep && !in_ws_[perm_[j]]) found.push_back({full_r_[j - B.begin], perm_[j]});
        }
      } else {
        full_r_.resize(n);
        kernels::reduced_costs(sample_.x.data(), sample_.y.data(), n, vx, vy, w, facets_.unit[k].data(),
                               res[k].dual.data(), full_r_.data());
        out.pass_points += n;
        for (std::size_t j = 0; j < n; ++j)
          if (full_r_[j] < keep && !in_ws_[j]) found.push_back({full_r_[j], j});
      }
      std::sort(found.begin(), found.end());
      if (found.size() > kAddPerRound) found.resize(kAddPerRound);
      for (const auto& f : found) {
        in_ws_[f.second] = 1;
        ws_idx_.push_back(f.second);
        ws_x_.push_back(sample_.x[f.second]);
        ws_y_.push_back(sample_.y[f.second]);
      }
    }
    if (ws_idx_.size() == before) break;  // nothing left to add (rounding): keep what we have
    refresh(before);
  }
  // Facets left unsettled (round limit or rounding) keep their working-set value, an
  // upper bound of their LP value over the sample.
  for (std::size_t k = 0; k < nf; ++k)
    if (!settled[k] && active[k] && res[k].value < out.slack) {
      out.slack = res[k].value;
      out.facet = k;
      out.lp = res[k];
    }
  last_facet_ = out.facet;
  for (std::size_t& b : out.lp.basis) b = ws_idx_[b];  // global sample indices
  return out;
}

void DiscreteAdversary::build_blocks() {
  const std::size_t n = sample_.size();
  // About kPerBox points per box (measured on the bench: 12, 24, 48 and 96 points gave
  // 4.1, 3.1, 2.7 and 2.6 s for the ccw half before round 0 solved every facet; 48
  // keeps the bounds tight while their cost stays small).
  constexpr double kPerBox = 48;
  const double xlo = *std::min_element(sample_.x.begin(), sample_.x.end());
  const double xhi = *std::max_element(sample_.x.begin(), sample_.x.end());
  const double ylo = *std::min_element(sample_.y.begin(), sample_.y.end());
  const double yhi = *std::max_element(sample_.y.begin(), sample_.y.end());
  const long g = std::max<long>(1, std::lround(std::sqrt(static_cast<double>(n) / kPerBox)));
  auto cell = [&](double v, double lo, double hi) {
    const long c = hi > lo ? static_cast<long>((v - lo) / (hi - lo) * static_cast<double>(g)) : 0;
    return std::clamp<long>(c, 0, g - 1);
  };
  std::vector<std::vector<std::size_t>> members(static_cast<std::size_t>(g * g));
  for (std::size_t j = 0; j < n; ++j)
    members[static_cast<std::size_t>(cell(sample_.y[j], ylo, yhi) * g + cell(sample_.x[j], xlo, xhi))].push_back(j);
  blocks_.clear();
  box_px_.clear();
  box_py_.clear();
  box_hx_.clear();
  box_hy_.clear();
  box_hr_.clear();
  bx_.clear();
  by_.clear();
  perm_.clear();
  for (const std::vector<std::size_t>& m : members) {
    if (m.empty()) continue;
    Block b;
    b.begin = perm_.size();
    double x0 = sample_.x[m[0]], x1 = x0, y0 = sample_.y[m[0]], y1 = y0;
    for (std::size_t j : m) {
      perm_.push_back(j);
      bx_.push_back(sample_.x[j]);
      by_.push_back(sample_.y[j]);
      x0 = std::min(x0, sample_.x[j]);
      x1 = std::max(x1, sample_.x[j]);
      y0 = std::min(y0, sample_.y[j]);
      y1 = std::max(y1, sample_.y[j]);
    }
    b.end = perm_.size();
    b.px = (x0 + x1) / 2;
    b.py = (y0 + y1) / 2;
    // Half-widths, slightly enlarged so that rounding of the center cannot leave a
    // point outside the box.
    b.hx = (x1 - x0) / 2 * (1 + 1e-12) + 1e-300;
    b.hy = (y1 - y0) / 2 * (1 + 1e-12) + 1e-300;
    blocks_.push_back(b);
    box_px_.push_back(b.px);
    box_py_.push_back(b.py);
    box_hx_.push_back(b.hx);
    box_hy_.push_back(b.hy);
    box_hr_.push_back(std::hypot(b.hx, b.hy) * (1 + 1e-12));
  }
}

// The bound of a box (kernels::box_bounds_four). Slider frame, twist (vx, vy, w) with
// w != 0: rotation center c = (-vy/w, vx/w), sense s = sign w. For a point x write
// d = x - c = rho e. The unit-mass wrench is g = s (-e_y, e_x, x . e), and x . e =
// rho + c . e, so a facet's cost is n . g = s n2 rho + b . e with
// b = s (n1 + n2 c_x, n2 c_y - n0). Its gradient is s n2 e + (b - (b . e) e) / rho. Its
// Hessian: that of rho has norm 1/rho; b . e = |b| cos(theta - phi) is a function of
// the polar angle theta alone, whose Hessian h'' grad(theta) grad(theta)^T +
// h' Hess(theta) has norm at most (|h''| + |h'|) / rho^2 <= 2 |b| / rho^2. Over a box
// with center p, half-widths (hx, hy), hr = |(hx, hy)| and rho >= rho_min = |p - c| - hr
// > 0 on it, Taylor's theorem with the segment from p (inside the box) gives
//   r(x) >= r(p) - |dr/dx(p)| hx - |dr/dy(p)| hy - (|n2| / rho_min + 2 |b| / rho_min^2) hr^2 / 2
// for the reduced cost r = n . g - l0 - l1 x - l2 y, minus a margin for rounding. For
// a translation (w = 0) the cost is affine and the curvature term vanishes.

void DiscreteAdversary::blocked_pass(double vx, double vy, double w, const std::vector<std::size_t>& act,
                                     const std::vector<OriginLpResult>& res, const std::vector<double>& tol,
                                     std::vector<double>& mn, Result& out) {
  const std::size_t na = act.size(), nb = blocks_.size();
  const std::size_t groups = (na + 3) / 4;
  bounds_.assign(4 * groups * nb, 0.0);
  for (std::size_t k : act) mn[k] = std::numeric_limits<double>::infinity();
  out.full_passes += static_cast<int>(groups);
  auto group_arrays = [&](std::size_t g, double nrm[4][3], double dual[4][3]) {
    for (std::size_t q = 0; q < 4; ++q) {
      const std::size_t k = act[std::min(4 * g + q, na - 1)];
      for (int t = 0; t < 3; ++t) {
        nrm[q][t] = facets_.unit[k][t];
        dual[q][t] = res[k].dual[t];
      }
    }
  };
  for (std::size_t g = 0; g < groups; ++g) {
    double nrm[4][3], dual[4][3];
    group_arrays(g, nrm, dual);
    kernels::box_bounds_four(box_px_.data(), box_py_.data(), box_hx_.data(), box_hy_.data(), box_hr_.data(), nb, vx,
                             vy, w, nrm, dual, bounds_.data() + 4 * g * nb);
  }
  for (std::size_t bi = 0; bi < nb; ++bi) {
    const Block& B = blocks_[bi];
    // The facets whose bound does not settle this box.
    std::size_t need[64], nneed = 0;
    for (std::size_t q = 0; q < na; ++q)
      if (bounds_[q * nb + bi] < -tol[act[q]]) {
        if (nneed < 64) need[nneed] = q;
        ++nneed;
      }
    if (nneed > 0) {
      // Evaluate the box for those facets (one alone, or four at a time); its exact
      // minima replace the bounds.
      const std::size_t len = B.end - B.begin;
      if (nneed == 1) {
        const std::size_t q = need[0];
        bounds_[q * nb + bi] = kernels::price_one_facet(bx_.data() + B.begin, by_.data() + B.begin, len, vx, vy, w,
                                                        facets_.unit[act[q]].data(), res[act[q]].dual.data());
        out.pass_points += len;
      } else {
        for (std::size_t g = 0; g < groups; ++g) {
          double nrm[4][3], dual[4][3], m4[4];
          group_arrays(g, nrm, dual);
          kernels::price_four_facets(bx_.data() + B.begin, by_.data() + B.begin, len, vx, vy, w, nrm, dual, m4);
          out.pass_points += len;
          for (std::size_t q = 4 * g; q < na && q < 4 * g + 4; ++q) bounds_[q * nb + bi] = m4[q - 4 * g];
        }
      }
    }
    for (std::size_t q = 0; q < na; ++q) mn[act[q]] = std::min(mn[act[q]], bounds_[q * nb + bi]);
  }
}

void DiscreteAdversary::prune_working_set() {
  // Keep the coarse points and the current bases; remap the bases.
  std::vector<std::size_t> keep(ws_idx_.begin(), ws_idx_.begin() + static_cast<long>(coarse_size_));
  for (std::size_t j = coarse_size_; j < ws_idx_.size(); ++j) in_ws_[ws_idx_[j]] = 0;
  std::vector<std::array<std::size_t, 3>> global(ws_warm_.size());
  for (std::size_t k = 0; k < ws_warm_.size(); ++k)
    for (int i = 0; i < 3; ++i) global[k][i] = ws_idx_[ws_warm_[k][i]];
  ws_idx_ = keep;
  ws_x_.resize(coarse_size_);
  ws_y_.resize(coarse_size_);
  for (auto& g : global)
    for (std::size_t j : g)
      if (!in_ws_[j]) {
        in_ws_[j] = 1;
        ws_idx_.push_back(j);
        ws_x_.push_back(sample_.x[j]);
        ws_y_.push_back(sample_.y[j]);
      }
  for (std::size_t k = 0; k < ws_warm_.size(); ++k)
    for (int i = 0; i < 3; ++i)
      ws_warm_[k][i] = static_cast<std::size_t>(
          std::find(ws_idx_.begin(), ws_idx_.end(), global[k][i]) - ws_idx_.begin());
}

std::vector<Vec2> DiscreteAdversary::basis_points(const OriginLpResult& lp) const {
  return {sample_.points[lp.basis[0]], sample_.points[lp.basis[1]], sample_.points[lp.basis[2]]};
}

}  // namespace pushcert
