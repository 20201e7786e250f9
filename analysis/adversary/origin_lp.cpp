#include "analysis/adversary/origin_lp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "analysis/adversary/kernels.h"

namespace pushcert {

namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
constexpr int kMaxPivots = 5000;
constexpr int kDegenerateBeforeBland = 50;

// Inverse of the basis matrix M (columns (1, x_i, y_i)); false if singular.
bool invert_basis(const double* x, const double* y, const std::array<std::size_t, 3>& b, double inv[3][3]) {
  const double m[3][3] = {{1, 1, 1}, {x[b[0]], x[b[1]], x[b[2]]}, {y[b[0]], y[b[1]], y[b[2]]}};
  const double c00 = m[1][1] * m[2][2] - m[1][2] * m[2][1];
  const double c01 = m[1][2] * m[2][0] - m[1][0] * m[2][2];
  const double c02 = m[1][0] * m[2][1] - m[1][1] * m[2][0];
  const double det = m[0][0] * c00 + m[0][1] * c01 + m[0][2] * c02;
  if (det == 0 || !std::isfinite(det)) return false;
  const double id = 1 / det;
  inv[0][0] = c00 * id;
  inv[1][0] = c01 * id;
  inv[2][0] = c02 * id;
  inv[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) * id;
  inv[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) * id;
  inv[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) * id;
  inv[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) * id;
  inv[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) * id;
  inv[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) * id;
  return true;
}

}  // namespace

OriginLp::OriginLp(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)) {
  if (x_.size() != y_.size() || x_.size() < 3) throw std::invalid_argument("OriginLp: need at least 3 points");
  // a = the farthest point; b = the point of largest angle from a on its left (up to
  // pi), c = the point of largest clockwise angle from a on its right. The origin lies
  // in the triangle abc when it is interior to the hull of the points.
  std::size_t a = kNone;
  double far = -1;
  for (std::size_t i = 0; i < x_.size(); ++i) {
    const double d = x_[i] * x_[i] + y_[i] * y_[i];
    if (d > far) {
      far = d;
      a = i;
    }
  }
  std::size_t b = kNone, c = kNone;
  double best_b = -1, best_c = 1;
  for (std::size_t i = 0; i < x_.size(); ++i) {
    if (x_[i] == 0 && y_[i] == 0) continue;
    const double cr = x_[a] * y_[i] - y_[a] * x_[i];
    const double dt = x_[a] * x_[i] + y_[a] * y_[i];
    const double ang = std::atan2(cr, dt);
    if (ang > 0 && ang > best_b) {
      best_b = ang;
      b = i;
    }
    if (ang < 0 && ang < best_c) {
      best_c = ang;
      c = i;
    }
  }
  if (b == kNone || c == kNone || best_b - best_c < M_PI)
    throw std::invalid_argument("OriginLp: the origin is not interior to the points' convex hull");
  initial_ = {a, b, c};
  double inv[3][3];
  if (!invert_basis(x_.data(), y_.data(), initial_, inv))
    throw std::invalid_argument("OriginLp: degenerate starting triangle");
}

namespace {

// Costs given as an array.
struct ArrayCosts {
  const double* c;
  double at(std::size_t j) const { return c[j]; }
  // One pricing pass: r_j = c_j - l0 - l1 x_j - l2 y_j into r, returns min_j r_j.
  double price(const double* x, const double* y, std::size_t n, double l0, double l1, double l2, double* r) const {
    return kernels::price_costs(c, x, y, n, l0, l1, l2, r);
  }
};

// Costs c_j = n . g_j of unit-mass wrenches g_j = (gx_j, gy_j, gm_j), fused into the pass.
struct WrenchCosts {
  const double *gx, *gy, *gm;
  double n0, n1, n2;
  double at(std::size_t j) const { return n0 * gx[j] + n1 * gy[j] + n2 * gm[j]; }
  double price(const double* x, const double* y, std::size_t n, double l0, double l1, double l2, double* r) const {
    return kernels::price_wrenches(gx, gy, gm, n0, n1, n2, x, y, n, l0, l1, l2, r);
  }
};

WrenchCosts wrench_costs(const UnitWrenchCosts& c) { return {c.gx, c.gy, c.gm, c.n[0], c.n[1], c.n[2]}; }

// The revised simplex on the 3x3 basis. `cutoff`: stop as soon as the LP value is
// proven >= cutoff (the weak-duality bound value + min_j r_j, valid because the
// weights sum to 1); the result then has optimal = false and value = that bound.
template <class Costs>
OriginLpResult simplex(const double* x, const double* y, std::size_t n, const Costs& costs,
                       const std::array<std::size_t, 3>& start, double cutoff, double* r_buf, bool* cut) {
  OriginLpResult r;
  *cut = false;
  std::array<std::size_t, 3> B = start;
  int degenerate = 0;
  bool bland = false;
  double inv[3][3];
  constexpr std::size_t kCandidates = 48;
  std::size_t cand[kCandidates];
  std::size_t ncand = 0;
  for (int it = 0; it <= kMaxPivots; ++it) {
    if (!invert_basis(x, y, B, inv)) break;
    const double m[3] = {inv[0][0], inv[1][0], inv[2][0]};
    const double cb[3] = {costs.at(B[0]), costs.at(B[1]), costs.at(B[2])};
    // lambda = inv^T c_B: lambda_r = sum_i inv[i][r] c_B[i]
    const double l0 = inv[0][0] * cb[0] + inv[1][0] * cb[1] + inv[2][0] * cb[2];
    const double l1 = inv[0][1] * cb[0] + inv[1][1] * cb[1] + inv[2][1] * cb[2];
    const double l2 = inv[0][2] * cb[0] + inv[1][2] * cb[1] + inv[2][2] * cb[2];
    r.value = m[0] * cb[0] + m[1] * cb[1] + m[2] * cb[2];
    r.basis = B;
    r.weights = {m[0], m[1], m[2]};
    r.dual = {l0, l1, l2};
    r.pivots = it;
    const double tol = 1e-12 * (1 + std::abs(cb[0]) + std::abs(cb[1]) + std::abs(cb[2]));
    std::size_t e = kNone;
    if (ncand > 0 && !bland) {
      // Partial pricing: the candidates of the last full pass first.
      double best = -tol;
      for (std::size_t k = 0; k < ncand; ++k) {
        const std::size_t j = cand[k];
        const double rc = costs.at(j) - l0 - l1 * x[j] - l2 * y[j];
        if (rc < best) {
          best = rc;
          e = j;
        }
      }
      if (e == kNone) ncand = 0;  // exhausted: a full pass decides
    }
    if (e == kNone) {
    const double mn = costs.price(x, y, n, l0, l1, l2, r_buf);
    if (mn >= -tol) {
      // Optimal for the basis; trusted only if the basis is (numerically) feasible.
      r.optimal = std::min({m[0], m[1], m[2]}) >= -1e-9;
      return r;
    }
    if (r.value + mn >= cutoff && std::min({m[0], m[1], m[2]}) >= -1e-9) {
      r.value = r.value + mn;
      *cut = true;
      return r;
    }
    if (it == kMaxPivots) break;
    if (!bland) {
      // The entering point (the most negative) and the candidates for the next pivots:
      // points with a reduced cost below a third of the minimum.
      std::size_t first_min = kNone;
      ncand = kernels::collect_below(r_buf, n, mn / 3, mn, cand, kCandidates, &first_min);
      if (e == kNone) e = first_min;
    } else {
      for (std::size_t j = 0; j < n; ++j)
        if (r_buf[j] < -tol) {
          e = j;
          break;
        }
    }
    }
    if (e == kNone) break;
    const double d[3] = {inv[0][0] + inv[0][1] * x[e] + inv[0][2] * y[e],
                         inv[1][0] + inv[1][1] * x[e] + inv[1][2] * y[e],
                         inv[2][0] + inv[2][1] * x[e] + inv[2][2] * y[e]};
    // Ratio test with a pivot tolerance: a row whose entry d_i is tiny would give a
    // nearly singular basis (the entering point almost on the line of the other two);
    // it is skipped, at the price of a weight below zero by at most ratio * 1e-9.
    const double dmax = std::max({std::abs(d[0]), std::abs(d[1]), std::abs(d[2])});
    int leave = -1;
    double ratio = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i) {
      if (d[i] <= 1e-9 * dmax) continue;
      const double q = std::max(m[i], 0.0) / d[i];
      if (q < ratio - 1e-15 || (q <= ratio + 1e-15 && leave >= 0 &&
                                (bland ? B[i] < B[leave] : d[i] > d[leave]))) {
        ratio = q;
        leave = i;
      }
    }
    if (leave < 0) break;  // cannot happen for a feasible basis (the d_i sum to 1)
    if (ratio <= 1e-15 && ++degenerate > kDegenerateBeforeBland) bland = true;
    B[leave] = e;
  }
  r.optimal = false;
  return r;
}

// The value, weights and duals of a basis, without pricing (optimal stays false).
template <class Costs>
OriginLpResult basis_only(const double* x, const double* y, const Costs& costs, const std::array<std::size_t, 3>& B) {
  OriginLpResult r;
  r.basis = B;
  double inv[3][3];
  if (!invert_basis(x, y, B, inv)) {
    r.value = std::numeric_limits<double>::infinity();
    r.weights = {-1, -1, -1};
    return r;
  }
  const double cb[3] = {costs.at(B[0]), costs.at(B[1]), costs.at(B[2])};
  r.weights = {inv[0][0], inv[1][0], inv[2][0]};
  r.value = inv[0][0] * cb[0] + inv[1][0] * cb[1] + inv[2][0] * cb[2];
  r.dual = {r.value, inv[0][1] * cb[0] + inv[1][1] * cb[1] + inv[2][1] * cb[2],
            inv[0][2] * cb[0] + inv[1][2] * cb[1] + inv[2][2] * cb[2]};
  return r;
}

}  // namespace

OriginLpResult OriginLp::solve(const double* c, const std::array<std::size_t, 3>& start) const {
  buffer_.resize(x_.size());
  bool cut = false;
  return simplex(x_.data(), y_.data(), x_.size(), ArrayCosts{c}, start,
                 std::numeric_limits<double>::infinity(), buffer_.data(), &cut);
}

OriginLpResult OriginLp::solve_wrenches(const double* gx, const double* gy, const double* gm, const Wrench& n,
                                        const std::array<std::size_t, 3>& start, double cutoff, bool* cut) const {
  buffer_.resize(x_.size());
  return solve_origin_lp(x_.data(), y_.data(), x_.size(), {gx, gy, gm, n}, start, cutoff, buffer_.data(), cut);
}

OriginLpResult solve_origin_lp(const double* x, const double* y, std::size_t n, const UnitWrenchCosts& costs,
                               const std::array<std::size_t, 3>& start, double cutoff, double* r_buf, bool* cut) {
  return simplex(x, y, n, wrench_costs(costs), start, cutoff, r_buf, cut);
}

OriginLpResult origin_lp_basis(const double* x, const double* y, const UnitWrenchCosts& costs,
                               const std::array<std::size_t, 3>& B) {
  return basis_only(x, y, wrench_costs(costs), B);
}

}  // namespace pushcert
