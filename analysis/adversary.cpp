#include "analysis/adversary.h"

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpTNLP.hpp>
#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <utility>

#include "analysis/adversary_kernels.h"
#include "analysis/root_sign.h"
#include "geometry/polygon.h"
#include "geometry/velocity.h"

namespace pushcert {

// ---------------------------------------------------------------------------------------
// Facets

SlackFacets slack_facets(const CompositeFrictionCone& F) {
  SlackFacets out;
  for (const Vec3& n : F.cone.halfspaces()) {
    const double a = to_double(n.x), b = to_double(n.y), c = to_double(n.z);
    const double len = std::sqrt(a * a + b * b + c * c);
    out.normals.push_back(n);
    out.unit.push_back({a / len, b / len, c / len});
  }
  if (out.normals.empty()) throw std::invalid_argument("slack_facets: the composite friction cone is {0}");
  return out;
}

double slack_of(const SlackFacets& facets, const Wrench& f) {
  double best = std::numeric_limits<double>::infinity();
  for (const Wrench& n : facets.unit) best = std::min(best, n[0] * f[0] + n[1] * f[1] + n[2] * f[2]);
  return best;
}

// ---------------------------------------------------------------------------------------
// The dedicated LP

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
  return simplex(x_.data(), y_.data(), x_.size(), WrenchCosts{gx, gy, gm, n[0], n[1], n[2]}, start, cutoff,
                 buffer_.data(), cut);
}

// ---------------------------------------------------------------------------------------
// The same LP by Ipopt (for the benchmark and the agreement test)

namespace {

class OriginLpNlp : public Ipopt::TNLP {
 public:
  OriginLpNlp(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& c)
      : x_(x), y_(y), c_(c) {}
  double value = std::numeric_limits<double>::quiet_NaN();
  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = static_cast<Ipopt::Index>(x_.size());
    m = 3;
    nnz_jac = 3 * n;
    nnz_h = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index, Ipopt::Number* gl,
                       Ipopt::Number* gu) override {
    for (Ipopt::Index i = 0; i < n; ++i) {
      xl[i] = 0;
      xu[i] = 1e19;
    }
    gl[0] = gu[0] = 1;
    gl[1] = gu[1] = 0;
    gl[2] = gu[2] = 0;
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool, Ipopt::Number* x, bool, Ipopt::Number*, Ipopt::Number*,
                          Ipopt::Index, bool, Ipopt::Number*) override {
    for (Ipopt::Index i = 0; i < n; ++i) x[i] = 1.0 / n;
    return true;
  }
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = 0;
    for (Ipopt::Index i = 0; i < n; ++i) f += c_[i] * x[i];
    return true;
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number*, bool, Ipopt::Number* g) override {
    for (Ipopt::Index i = 0; i < n; ++i) g[i] = c_[i];
    return true;
  }
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) override {
    g[0] = g[1] = g[2] = 0;
    for (Ipopt::Index i = 0; i < n; ++i) {
      g[0] += x[i];
      g[1] += x_[i] * x[i];
      g[2] += y_[i] * x[i];
    }
    return true;
  }
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index, Ipopt::Index* rows,
                  Ipopt::Index* cols, Ipopt::Number* values) override {
    for (Ipopt::Index i = 0; i < n; ++i)
      for (int r = 0; r < 3; ++r) {
        const Ipopt::Index k = 3 * i + r;
        if (values == nullptr) {
          rows[k] = r;
          cols[k] = i;
        } else {
          values[k] = r == 0 ? 1.0 : (r == 1 ? x_[i] : y_[i]);
        }
      }
    return true;
  }
  bool eval_h(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Number, Ipopt::Index, const Ipopt::Number*, bool,
              Ipopt::Index, Ipopt::Index*, Ipopt::Index*, Ipopt::Number*) override {
    return true;  // linear: the Hessian has no entries
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                         Ipopt::Number f, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    value = f;
  }

 private:
  const std::vector<double>& x_;
  const std::vector<double>& y_;
  const std::vector<double>& c_;
};

Ipopt::SmartPtr<Ipopt::IpoptApplication> quiet_ipopt(double tol) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", tol);
  app->Options()->SetIntegerValue("max_iter", 500);
  if (app->Initialize() != Ipopt::Solve_Succeeded) throw std::runtime_error("Ipopt failed to initialise");
  return app;
}

}  // namespace

double solve_origin_lp_with_ipopt(const std::vector<double>& x, const std::vector<double>& y,
                                  const std::vector<double>& c) {
  // The barrier leaves an objective error of about (number of variables) * mu; a tight
  // tolerance keeps it below 1e-10 for the sample sizes used.
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = quiet_ipopt(1e-15);
  app->Options()->SetStringValue("jac_c_constant", "yes");
  app->Options()->SetStringValue("jac_d_constant", "yes");
  app->Options()->SetStringValue("hessian_constant", "yes");
  // No relaxation of m >= 0 (Ipopt's default relaxes bounds by 1e-8, which moves the
  // optimum by about that much).
  app->Options()->SetNumericValue("bound_relax_factor", 0.0);
  Ipopt::SmartPtr<OriginLpNlp> nlp = new OriginLpNlp(x, y, c);
  app->OptimizeTNLP(nlp);
  return nlp->value;
}

// ---------------------------------------------------------------------------------------
// The discrete adversary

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

namespace {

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
      const WrenchCosts costs{ws_gx_.data(), ws_gy_.data(), ws_gm_.data(), facets_.unit[k][0], facets_.unit[k][1],
                              facets_.unit[k][2]};
      if (round > 0) solve_now[k] = 1;
      if (!solve_now[k]) {
        res[k] = basis_only(ws_x_.data(), ws_y_.data(), costs, ws_warm_[k]);
        continue;
      }
      res[k] = simplex(ws_x_.data(), ws_y_.data(), ws_idx_.size(), costs, ws_warm_[k],
                       std::numeric_limits<double>::infinity(), buf.data(), &cut);
      if (!res[k].optimal)
        res[k] = simplex(ws_x_.data(), ws_y_.data(), ws_idx_.size(), costs, ws_initial_,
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

// ---------------------------------------------------------------------------------------
// Exact witnesses

const char* to_string(WitnessStatus s) {
  switch (s) {
    case WitnessStatus::kRefutes: return "refutes";
    case WitnessStatus::kDoesNotRefute: return "does_not_refute";
    case WitnessStatus::kNegativeWeight: return "negative_weight";
    case WitnessStatus::kZeroWeight: return "zero_total_weight";
    case WitnessStatus::kCofNotAtOrigin: return "cof_not_at_origin";
    case WitnessStatus::kOutsideSupport: return "outside_support";
    case WitnessStatus::kAtRotationCenter: return "at_rotation_center";
    case WitnessStatus::kUndecided: return "undecided";
  }
  return "undecided";
}

namespace {

// Inside or on the support polygon, or one of the support points: exact.
bool in_support(const SupportRegion& region, const Vec2& p) {
  if (region.kind == SupportRegion::Kind::kPolygon) return locate_in_polygon(region.vertices, p) != Location::kOutside;
  return std::find(region.vertices.begin(), region.vertices.end(), p) != region.vertices.end();
}

// check_witness; verified[i] != 0 says that masses[i].at was already found in the
// support region by in_support (so the test is not repeated). verified may be null.
WitnessCheck check_witness_impl(const SupportRegion& region, const SlackFacets& facets, const Vec3& v,
                                const std::vector<PointMass>& masses, const char* verified) {
  WitnessCheck out;
  Rational total(0);
  Vec2 moment;
  for (std::size_t i = 0; i < masses.size(); ++i) {
    if (sign(masses[i].weight) < 0) {
      out.status = WitnessStatus::kNegativeWeight;
      out.detail = "weight " + std::to_string(i) + " is negative";
      return out;
    }
    total += masses[i].weight;
    moment = moment + masses[i].weight * masses[i].at;
  }
  if (sign(total) <= 0) {
    out.status = WitnessStatus::kZeroWeight;
    out.detail = "the total weight is not positive";
    return out;
  }
  if (sign(moment.x) != 0 || sign(moment.y) != 0) {
    out.status = WitnessStatus::kCofNotAtOrigin;
    out.detail = "the center of friction is (" + to_string(moment.x / total) + ", " + to_string(moment.y / total) +
                 "), not the origin";
    return out;
  }
  // The facet value n . f = sum_i w_i (n . (u_i, p_i x u_i)) / |u_i| with u_i the velocity
  // of point i: first the certified double filter (analysis/root_sign.h) on Bounded
  // enclosures of w_i, u_i, p_i x u_i and |u_i|^2; the exact MPFR decision on exact
  // rationals only where it abstains. Both give the exact sign when they give one.
  const Bounded bvx = Bounded::From(v.x), bvy = Bounded::From(v.y), bvw = Bounded::From(v.z);
  std::vector<const PointMass*> active;
  std::vector<Bounded> bw, bq, bs;
  active.reserve(masses.size());
  bw.reserve(masses.size());
  bq.reserve(3 * masses.size());
  bs.reserve(masses.size());
  for (std::size_t i = 0; i < masses.size(); ++i) {
    const PointMass& pm = masses[i];
    if (sign(pm.weight) == 0) continue;
    const bool inside = (verified != nullptr && verified[i] != 0) || in_support(region, pm.at);
    if (!inside) {
      out.status = WitnessStatus::kOutsideSupport;
      out.detail = "point " + std::to_string(i) + " (" + to_string(pm.at.x) + ", " + to_string(pm.at.y) +
                   ") is outside the support region";
      return out;
    }
    // u = (vx - w py, vy + w px) (point_velocity), enclosed.
    const Bounded bpx = Bounded::From(pm.at.x), bpy = Bounded::From(pm.at.y);
    const Bounded ux = bvx - bvw * bpy, uy = bvy + bvw * bpx;
    // At the rotation center exactly when u = 0: certain if a component's sign is
    // certainly nonzero, decided exactly otherwise.
    auto certainly_nonzero = [](const Bounded& b) { return b.sign() == 1 || b.sign() == -1; };
    bool moving = certainly_nonzero(ux) || certainly_nonzero(uy);
    if (!moving) {
      const Vec2 exact_u = point_velocity(v, pm.at);
      moving = sign(exact_u.x) != 0 || sign(exact_u.y) != 0;
    }
    if (!moving) {
      out.status = WitnessStatus::kAtRotationCenter;
      out.detail = "point " + std::to_string(i) + " is at the rotation center (its force is set-valued)";
      return out;
    }
    active.push_back(&pm);
    bw.push_back(Bounded::From(pm.weight));
    bq.push_back(ux);
    bq.push_back(uy);
    bq.push_back(bpx * uy - bpy * ux);
    bs.push_back(ux * ux + uy * uy);
  }
  // Exact velocities and squared speeds, made only if the filter abstains.
  std::vector<Vec2> u;
  std::vector<Rational> s;
  std::vector<Bounded> ba(active.size());
  bool undecided = false;
  for (std::size_t k = 0; k < facets.normals.size(); ++k) {
    const Vec3& n = facets.normals[k];
    const Bounded bn[3] = {Bounded::From(n.x), Bounded::From(n.y), Bounded::From(n.z)};
    for (std::size_t i = 0; i < active.size(); ++i)
      ba[i] = bw[i] * ((bn[0] * bq[3 * i] + bn[1] * bq[3 * i + 1]) + bn[2] * bq[3 * i + 2]);
    std::optional<int> sg;
    const int filtered = filtered_sign_of_root_sum(ba.data(), bs.data(), active.size());
    if (filtered != Bounded::kUncertain) {
      sg = filtered;
    } else {
      if (u.empty())
        for (const PointMass* pm : active) {
          u.push_back(point_velocity(v, pm->at));
          s.push_back(squared_length(u.back()));
        }
      std::vector<Rational> a;
      for (std::size_t i = 0; i < active.size(); ++i) {
        const Vec2& p = active[i]->at;
        a.push_back(active[i]->weight * (n.x * u[i].x + n.y * u[i].y + n.z * cross(p, u[i])));
      }
      sg = sign_of_root_sum(a, s);
    }
    if (!sg) {
      undecided = true;
      continue;
    }
    if (*sg < 0) {
      out.status = WitnessStatus::kRefutes;
      out.facet = k;
      out.detail = "facet " + std::to_string(k) + " of F is violated";
      return out;
    }
  }
  out.status = undecided ? WitnessStatus::kUndecided : WitnessStatus::kDoesNotRefute;
  out.detail = undecided ? "a facet sign was not decided within the precision cap" : "f(v) lies in F";
  return out;
}

}  // namespace

WitnessCheck check_witness(const SupportRegion& region, const SlackFacets& facets, const Vec3& v,
                           const std::vector<PointMass>& masses) {
  if (is_zero(v)) throw std::invalid_argument("check_witness: zero velocity");
  return check_witness_impl(region, facets, v, masses, nullptr);
}

std::vector<char> sample_in_region(const SupportSample& sample, const SupportRegion& region) {
  std::vector<char> out(sample.size());
  for (std::size_t j = 0; j < sample.size(); ++j) out[j] = in_support(region, sample.points[j]) ? 1 : 0;
  return out;
}

std::optional<std::vector<PointMass>> origin_weights(const std::vector<Vec2>& pts) {
  std::vector<PointMass> out;
  if (pts.size() == 1) {
    if (sign(pts[0].x) != 0 || sign(pts[0].y) != 0) return std::nullopt;
    out.push_back({pts[0], Rational(1)});
    return out;
  }
  if (pts.size() == 2) {
    const Vec2 &p = pts[0], &q = pts[1];
    if (p == q || sign(cross(p, q)) != 0) return std::nullopt;
    // m p + (1 - m) q = 0  =>  m = q / (q - p) in a coordinate where they differ
    const Rational m = p.x != q.x ? q.x / (q.x - p.x) : q.y / (q.y - p.y);
    if (sign(m) < 0 || m > Rational(1)) return std::nullopt;
    const Vec2 c = m * p + (Rational(1) - m) * q;
    if (sign(c.x) != 0 || sign(c.y) != 0) return std::nullopt;
    if (sign(m) > 0) out.push_back({p, m});
    if (m < Rational(1)) out.push_back({q, Rational(1) - m});
    return out;
  }
  if (pts.size() == 3) {
    const Rational d = cross(pts[1] - pts[0], pts[2] - pts[0]);
    if (sign(d) == 0) return std::nullopt;
    const Rational m[3] = {cross(pts[1], pts[2]) / d, cross(pts[2], pts[0]) / d, cross(pts[0], pts[1]) / d};
    for (int i = 0; i < 3; ++i)
      if (sign(m[i]) < 0) return std::nullopt;
    for (int i = 0; i < 3; ++i)
      if (sign(m[i]) > 0) out.push_back({pts[i], m[i]});
    return out;
  }
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------
// Continuous search: three point masses

namespace {

// Hyper-dual numbers: exact first and second derivatives of a scalar function along
// two directions (a, b), to rounding.
struct HD {
  double v = 0, a = 0, b = 0, ab = 0;
};
HD operator+(HD x, HD y) { return {x.v + y.v, x.a + y.a, x.b + y.b, x.ab + y.ab}; }
HD operator-(HD x, HD y) { return {x.v - y.v, x.a - y.a, x.b - y.b, x.ab - y.ab}; }
HD operator*(HD x, HD y) {
  return {x.v * y.v, x.a * y.v + x.v * y.a, x.b * y.v + x.v * y.b, x.ab * y.v + x.a * y.b + x.b * y.a + x.v * y.ab};
}
HD operator*(double s, HD x) { return {s * x.v, s * x.a, s * x.b, s * x.ab}; }
HD apply(HD x, double f, double f1, double f2) { return {f, f1 * x.a, f1 * x.b, f1 * x.ab + f2 * x.a * x.b}; }
HD inv_sqrt(HD x) {
  const double r = 1 / std::sqrt(x.v);
  return apply(x, r, -0.5 * r / x.v, 0.75 * r / (x.v * x.v));
}

// h(p) = n . (u/|u|, p x u/|u|) with u = (vx - w py, vy + w px).
template <class T>
T facet_value(const T& px, const T& py, const Wrench& n, double vx, double vy, double w);

template <>
HD facet_value<HD>(const HD& px, const HD& py, const Wrench& n, double vx, double vy, double w) {
  const HD ux = HD{vx, 0, 0, 0} - w * py, uy = HD{vy, 0, 0, 0} + w * px;
  const HD il = inv_sqrt(ux * ux + uy * uy);
  const HD ex = ux * il, ey = uy * il;
  return n[0] * ex + n[1] * ey + n[2] * (px * ey - py * ex);
}

// Value, gradient and Hessian of h at (px, py).
struct Local {
  double h, gx, gy, hxx, hxy, hyy;
};
Local local_facet_value(double px, double py, const Wrench& n, double vx, double vy, double w) {
  const HD xx = facet_value<HD>(HD{px, 1, 1, 0}, HD{py, 0, 0, 0}, n, vx, vy, w);
  const HD yy = facet_value<HD>(HD{px, 0, 0, 0}, HD{py, 1, 1, 0}, n, vx, vy, w);
  const HD xy = facet_value<HD>(HD{px, 1, 0, 0}, HD{py, 0, 1, 0}, n, vx, vy, w);
  return {xx.v, xx.a, yy.a, xx.ab, xy.ab, yy.ab};
}

// The support's convex hull as half-planes e0*x + e1*y + e2 >= 0 (doubles).
std::vector<std::array<double, 3>> hull_halfplanes(const SupportRegion& region) {
  const std::vector<Vec2> hull = convex_hull(region.vertices);
  std::vector<std::array<double, 3>> out;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Vec2& a = hull[i];
    const Vec2& b = hull[(i + 1) % hull.size()];
    // cross(b - a, p - a) >= 0
    const double dx = to_double(b.x - a.x), dy = to_double(b.y - a.y);
    out.push_back({-dy, dx, dy * to_double(a.x) - dx * to_double(a.y)});
  }
  return out;
}

struct Candidate {
  std::array<double, 6> p{};
  std::array<double, 3> m{};
  double slack = std::numeric_limits<double>::infinity();
  std::string source;
};

double candidate_slack(const SlackFacets& facets, const std::array<double, 6>& p, const std::array<double, 3>& m,
                       double vx, double vy, double w, std::size_t* facet = nullptr) {
  Wrench f{0, 0, 0};
  for (int i = 0; i < 3; ++i) {
    const Wrench g = unit_mass_wrench(p[2 * i], p[2 * i + 1], vx, vy, w);
    for (int k = 0; k < 3; ++k) f[k] += m[i] * g[k];
  }
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < facets.unit.size(); ++k) {
    const Wrench& n = facets.unit[k];
    const double s = n[0] * f[0] + n[1] * f[1] + n[2] * f[2];
    if (s < best) {
      best = s;
      if (facet) *facet = k;
    }
  }
  return best;
}

// Barycentric weights of the origin in the triangle of p (doubles); false if degenerate.
bool barycentric(const double* p, double* m) {
  const double d = (p[2] - p[0]) * (p[5] - p[1]) - (p[3] - p[1]) * (p[4] - p[0]);
  if (std::abs(d) < 1e-300) return false;
  m[0] = (p[2] * p[5] - p[3] * p[4]) / d;
  m[1] = (p[4] * p[1] - p[5] * p[0]) / d;
  m[2] = (p[0] * p[3] - p[1] * p[2]) / d;
  return true;
}

struct GlobalData {
  const SlackFacets* facets;
  const std::vector<std::array<double, 3>>* hull;
  double vx, vy, w;
};

double global_objective(unsigned, const double* z, double*, void* data) {
  const GlobalData& g = *static_cast<const GlobalData*>(data);
  std::array<double, 6> p;
  std::copy(z, z + 6, p.begin());
  std::array<double, 3> m;
  if (!barycentric(p.data(), m.data())) return 1e3;
  return candidate_slack(*g.facets, p, m, g.vx, g.vy, g.w);
}

// Constraints c(z) <= 0: -weights and the hull half-planes of each point.
void global_constraints(unsigned count, double* result, unsigned, const double* z, double*, void* data) {
  const GlobalData& g = *static_cast<const GlobalData*>(data);
  double m[3] = {-1, -1, -1};
  barycentric(z, m);
  unsigned k = 0;
  for (int i = 0; i < 3; ++i) result[k++] = -m[i];
  for (int i = 0; i < 3; ++i)
    for (const auto& h : *g.hull) result[k++] = -(h[0] * z[2 * i] + h[1] * z[2 * i + 1] + h[2]);
  (void)count;
}

Candidate global_search(const SupportRegion& region, const SlackFacets& facets, double vx, double vy, double w,
                        const Candidate& start, const ProbeOptions& options) {
  const std::vector<std::array<double, 3>> hull = hull_halfplanes(region);
  GlobalData data{&facets, &hull, vx, vy, w};
  double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
  for (const Vec2& p : region.vertices) {
    xlo = std::min(xlo, to_double(p.x));
    xhi = std::max(xhi, to_double(p.x));
    ylo = std::min(ylo, to_double(p.y));
    yhi = std::max(yhi, to_double(p.y));
  }
  nlopt::srand(options.seed);
  nlopt::opt opt(nlopt::GN_ISRES, 6);
  opt.set_lower_bounds({xlo, ylo, xlo, ylo, xlo, ylo});
  opt.set_upper_bounds({xhi, yhi, xhi, yhi, xhi, yhi});
  opt.set_min_objective(global_objective, &data);
  opt.add_inequality_mconstraint(global_constraints, &data, std::vector<double>(3 + 3 * hull.size(), 1e-12));
  opt.set_maxeval(options.global_evaluations);
  std::vector<double> z(start.p.begin(), start.p.end());
  double value = 0;
  try {
    opt.optimize(z, value);
  } catch (const std::exception&) {
    // NLopt reports roundoff-limited and forced stops as exceptions; z is the best
    // point it kept, and it is re-checked below like any candidate.
  }
  Candidate c;
  std::copy(z.begin(), z.end(), c.p.begin());
  if (!barycentric(c.p.data(), c.m.data())) return start;
  for (double mi : c.m)
    if (mi < -1e-12) return start;
  c.slack = candidate_slack(facets, c.p, c.m, vx, vy, w);
  c.source = "global";
  return c;
}

// Ipopt: minimise sum_i m_i h(p_i) over (p_1, p_2, p_3, m_1, m_2, m_3) subject to
// sum m = 1, sum m p = 0, m >= 0 and each p in the support's convex hull; exact
// gradient and Hessian (hyper-dual numbers).
class RefineNlp : public Ipopt::TNLP {
 public:
  RefineNlp(const Candidate& start, const Wrench& n, const std::vector<std::array<double, 3>>& hull, double vx,
            double vy, double w)
      : start_(start), n_(n), hull_(hull), vx_(vx), vy_(vy), w_(w) {
    best_ = start;
  }
  Candidate best_;
  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = 9;
    m = 3 + 3 * static_cast<Ipopt::Index>(hull_.size());
    nnz_jac = 3 + 6 + 6 + 3 * 2 * static_cast<Ipopt::Index>(hull_.size());
    nnz_h = 3 * 3 + 3 * 2;  // per point: xx, xy, yy; and (m_i, x_i), (m_i, y_i)
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index m, Ipopt::Number* gl,
                       Ipopt::Number* gu) override {
    for (int i = 0; i < 6; ++i) {
      xl[i] = -1e19;
      xu[i] = 1e19;
    }
    for (int i = 6; i < 9; ++i) {
      xl[i] = 0;
      xu[i] = 1e19;
    }
    gl[0] = gu[0] = 1;
    gl[1] = gu[1] = gl[2] = gu[2] = 0;
    for (Ipopt::Index k = 3; k < m; ++k) {
      gl[k] = 0;
      gu[k] = 1e19;
    }
    return true;
  }
  bool get_starting_point(Ipopt::Index, bool, Ipopt::Number* x, bool, Ipopt::Number*, Ipopt::Number*, Ipopt::Index,
                          bool, Ipopt::Number*) override {
    for (int i = 0; i < 6; ++i) x[i] = start_.p[i];
    for (int i = 0; i < 3; ++i) x[6 + i] = std::max(start_.m[i], 0.0);
    return true;
  }
  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = 0;
    for (int i = 0; i < 3; ++i) f += x[6 + i] * local(x, i).h;
    return true;
  }
  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* g) override {
    for (int i = 0; i < 3; ++i) {
      const Local l = local(x, i);
      g[2 * i] = x[6 + i] * l.gx;
      g[2 * i + 1] = x[6 + i] * l.gy;
      g[6 + i] = l.h;
    }
    return true;
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) override {
    g[0] = x[6] + x[7] + x[8];
    g[1] = x[6] * x[0] + x[7] * x[2] + x[8] * x[4];
    g[2] = x[6] * x[1] + x[7] * x[3] + x[8] * x[5];
    Ipopt::Index k = 3;
    for (int i = 0; i < 3; ++i)
      for (const auto& h : hull_) g[k++] = h[0] * x[2 * i] + h[1] * x[2 * i + 1] + h[2];
    return true;
  }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index, Ipopt::Index* rows,
                  Ipopt::Index* cols, Ipopt::Number* values) override {
    Ipopt::Index k = 0;
    auto put = [&](Ipopt::Index r, Ipopt::Index c, double v) {
      if (values == nullptr) {
        rows[k] = r;
        cols[k] = c;
      } else {
        values[k] = v;
      }
      ++k;
    };
    for (int i = 0; i < 3; ++i) put(0, 6 + i, 1);
    for (int i = 0; i < 3; ++i) {
      put(1, 6 + i, x ? x[2 * i] : 0);
      put(1, 2 * i, x ? x[6 + i] : 0);
    }
    for (int i = 0; i < 3; ++i) {
      put(2, 6 + i, x ? x[2 * i + 1] : 0);
      put(2, 2 * i + 1, x ? x[6 + i] : 0);
    }
    Ipopt::Index r = 3;
    for (int i = 0; i < 3; ++i)
      for (const auto& h : hull_) {
        put(r, 2 * i, h[0]);
        put(r, 2 * i + 1, h[1]);
        ++r;
      }
    return true;
  }
  bool eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number sigma, Ipopt::Index,
              const Ipopt::Number* lambda, bool, Ipopt::Index, Ipopt::Index* rows, Ipopt::Index* cols,
              Ipopt::Number* values) override {
    // Lower triangle. Objective: m_i * Hess h(p_i) and d2/(dm_i dp_i) = grad h(p_i);
    // constraints 1, 2: d2/(dm_i dx_i) = lambda1, d2/(dm_i dy_i) = lambda2.
    Ipopt::Index k = 0;
    for (int i = 0; i < 3; ++i) {
      const Ipopt::Index xi = 2 * i, yi = 2 * i + 1, mi = 6 + i;
      if (values == nullptr) {
        rows[k] = xi, cols[k] = xi, ++k;
        rows[k] = yi, cols[k] = xi, ++k;
        rows[k] = yi, cols[k] = yi, ++k;
        rows[k] = mi, cols[k] = xi, ++k;
        rows[k] = mi, cols[k] = yi, ++k;
      } else {
        const Local l = local(x, i);
        values[k++] = sigma * x[mi] * l.hxx;
        values[k++] = sigma * x[mi] * l.hxy;
        values[k++] = sigma * x[mi] * l.hyy;
        values[k++] = sigma * l.gx + lambda[1];
        values[k++] = sigma * l.gy + lambda[2];
      }
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                         Ipopt::Number, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    Candidate c;
    for (int i = 0; i < 6; ++i) c.p[i] = x[i];
    for (int i = 0; i < 3; ++i) c.m[i] = std::max(x[6 + i], 0.0);
    c.source = "refined";
    c.slack = std::numeric_limits<double>::infinity();
    best_ = c;
  }

 private:
  Local local(const Ipopt::Number* x, int i) const {
    return local_facet_value(x[2 * i], x[2 * i + 1], n_, vx_, vy_, w_);
  }
  Candidate start_;
  Wrench n_;
  const std::vector<std::array<double, 3>>& hull_;
  double vx_, vy_, w_;
};

Candidate refine(const SupportRegion& region, const SlackFacets& facets, double vx, double vy, double w,
                 const Candidate& start) {
  std::size_t facet = 0;
  candidate_slack(facets, start.p, start.m, vx, vy, w, &facet);
  const std::vector<std::array<double, 3>> hull = hull_halfplanes(region);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = quiet_ipopt(1e-12);
  Ipopt::SmartPtr<RefineNlp> nlp = new RefineNlp(start, facets.unit[facet], hull, vx, vy, w);
  app->OptimizeTNLP(nlp);
  Candidate c = nlp->best_;
  c.slack = candidate_slack(facets, c.p, c.m, vx, vy, w);
  c.source = "refined";
  return c;
}

// A double coordinate rounded to a multiple of 2^-bits, as an exact rational.
Rational dyadic(double v, int bits) { return Rational(std::ldexp(std::nearbyint(std::ldexp(v, bits)), -bits)); }

// Exact distributions near a double candidate: rounded points with exact origin
// weights, scaled towards the COF (which keeps the weights and moves points inward),
// and two-point forms for a collapsed third weight.
std::vector<std::vector<PointMass>> rationalise(const Candidate& c) {
  std::vector<std::vector<PointMass>> out;
  for (int bits : {40, 24}) {
    std::vector<Vec2> pts;
    for (int i = 0; i < 3; ++i) pts.push_back({dyadic(c.p[2 * i], bits), dyadic(c.p[2 * i + 1], bits)});
    for (const Rational& shrink : {Rational(1), Rational(1) - Rational(1) / Rational(1 << 20),
                                   Rational(1) - Rational(1) / Rational(1 << 10)}) {
      std::vector<Vec2> scaled;
      for (const Vec2& p : pts) scaled.push_back(shrink * p);
      if (auto m = origin_weights(scaled)) out.push_back(*m);
    }
    // Two points: keep the two heaviest; put the lighter one exactly on the opposite
    // ray of the heavier at a rounded distance ratio.
    int order[3] = {0, 1, 2};
    std::sort(order, order + 3, [&](int a, int b) { return c.m[a] > c.m[b]; });
    const int h = order[0], l = order[1];
    const double hx = c.p[2 * h], hy = c.p[2 * h + 1], lx = c.p[2 * l], ly = c.p[2 * l + 1];
    const double hn = std::hypot(hx, hy), ln = std::hypot(lx, ly);
    if (hn > 0 && ln > 0) {
      const Rational t = dyadic(ln / hn, bits);
      if (sign(t) > 0)
        for (const Rational& shrink : {Rational(1), Rational(1) - Rational(1) / Rational(1 << 20)}) {
          const Vec2 ph = shrink * pts[h];
          if (auto m = origin_weights({ph, -t * ph})) out.push_back(*m);
        }
    }
  }
  return out;
}

}  // namespace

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
    char verified[3] = {0, 0, 0};
    if (in_region != nullptr)
      for (std::size_t i = 0; i < masses.size() && i < 3; ++i)
        for (std::size_t k = 0; k < count; ++k)
          if ((*in_region)[idx[k]] != 0 && masses[i].at == sample_points[idx[k]]) verified[i] = 1;
    const WitnessCheck chk = check_witness_impl(region, facets, v, masses, masses.size() <= 3 ? verified : nullptr);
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
        if (!barycentric(tri, m) || m[0] < -1e-9 || m[1] < -1e-9 || m[2] < -1e-9) continue;
        std::array<double, 6> pp;
        std::copy(tri, tri + 6, pp.begin());
        repairs.push_back({candidate_slack(facets, pp, {m[0], m[1], m[2]}, vx, vy, w),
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
  Candidate lp;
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

  std::vector<Candidate> candidates;
  if (options.global_evaluations > 0) candidates.push_back(global_search(region, facets, vx, vy, w, lp, options));
  if (options.refine) {
    std::vector<Candidate> refined;
    refined.push_back(refine(region, facets, vx, vy, w, lp));
    for (const Candidate& c : candidates) refined.push_back(refine(region, facets, vx, vy, w, c));
    candidates.insert(candidates.end(), refined.begin(), refined.end());
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& a, const Candidate& b) { return a.slack < b.slack; });
  for (const Candidate& c : candidates) {
    if (!std::isfinite(c.slack)) continue;
    for (const std::vector<PointMass>& m : rationalise(c)) {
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
