#include "analysis/adversary/continuous_search.h"

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpTNLP.hpp>
#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/adversary/quiet_ipopt.h"
#include "geometry/polygon.h"

namespace pushcert {

double three_point_slack(const SlackFacets& facets, const std::array<double, 6>& p, const std::array<double, 3>& m,
                         double vx, double vy, double w, std::size_t* facet) {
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

bool origin_barycentric(const double* p, double* m) {
  const double d = (p[2] - p[0]) * (p[5] - p[1]) - (p[3] - p[1]) * (p[4] - p[0]);
  if (std::abs(d) < 1e-300) return false;
  m[0] = (p[2] * p[5] - p[3] * p[4]) / d;
  m[1] = (p[4] * p[1] - p[5] * p[0]) / d;
  m[2] = (p[0] * p[3] - p[1] * p[2]) / d;
  return true;
}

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
  if (!origin_barycentric(p.data(), m.data())) return 1e3;
  return three_point_slack(*g.facets, p, m, g.vx, g.vy, g.w);
}

// Constraints c(z) <= 0: -weights and the hull half-planes of each point.
void global_constraints(unsigned count, double* result, unsigned, const double* z, double*, void* data) {
  const GlobalData& g = *static_cast<const GlobalData*>(data);
  double m[3] = {-1, -1, -1};
  origin_barycentric(z, m);
  unsigned k = 0;
  for (int i = 0; i < 3; ++i) result[k++] = -m[i];
  for (int i = 0; i < 3; ++i)
    for (const auto& h : *g.hull) result[k++] = -(h[0] * z[2 * i] + h[1] * z[2 * i + 1] + h[2]);
  (void)count;
}

// Ipopt: minimise sum_i m_i h(p_i) over (p_1, p_2, p_3, m_1, m_2, m_3) subject to
// sum m = 1, sum m p = 0, m >= 0 and each p in the support's convex hull; exact
// gradient and Hessian (hyper-dual numbers).
class RefineNlp : public Ipopt::TNLP {
 public:
  RefineNlp(const ThreePointCandidate& start, const Wrench& n, const std::vector<std::array<double, 3>>& hull, double vx,
            double vy, double w)
      : start_(start), n_(n), hull_(hull), vx_(vx), vy_(vy), w_(w) {
    best_ = start;
  }
  ThreePointCandidate best_;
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
    ThreePointCandidate c;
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
  ThreePointCandidate start_;
  Wrench n_;
  const std::vector<std::array<double, 3>>& hull_;
  double vx_, vy_, w_;
};

}  // namespace

ThreePointCandidate global_search(const SupportRegion& region, const SlackFacets& facets, double vx, double vy,
                                  double w, const ThreePointCandidate& start, int evaluations, unsigned seed) {
  const std::vector<std::array<double, 3>> hull = hull_halfplanes(region);
  GlobalData data{&facets, &hull, vx, vy, w};
  double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
  for (const Vec2& p : region.vertices) {
    xlo = std::min(xlo, to_double(p.x));
    xhi = std::max(xhi, to_double(p.x));
    ylo = std::min(ylo, to_double(p.y));
    yhi = std::max(yhi, to_double(p.y));
  }
  nlopt::srand(seed);
  nlopt::opt opt(nlopt::GN_ISRES, 6);
  opt.set_lower_bounds({xlo, ylo, xlo, ylo, xlo, ylo});
  opt.set_upper_bounds({xhi, yhi, xhi, yhi, xhi, yhi});
  opt.set_min_objective(global_objective, &data);
  opt.add_inequality_mconstraint(global_constraints, &data, std::vector<double>(3 + 3 * hull.size(), 1e-12));
  opt.set_maxeval(evaluations);
  std::vector<double> z(start.p.begin(), start.p.end());
  double value = 0;
  try {
    opt.optimize(z, value);
  } catch (const std::exception&) {
    // NLopt reports roundoff-limited and forced stops as exceptions; z is the best
    // point it kept, and it is re-checked below like any candidate.
  }
  ThreePointCandidate c;
  std::copy(z.begin(), z.end(), c.p.begin());
  if (!origin_barycentric(c.p.data(), c.m.data())) return start;
  for (double mi : c.m)
    if (mi < -1e-12) return start;
  c.slack = three_point_slack(facets, c.p, c.m, vx, vy, w);
  c.source = "global";
  return c;
}

ThreePointCandidate refine_candidate(const SupportRegion& region, const SlackFacets& facets, double vx, double vy,
                                     double w, const ThreePointCandidate& start) {
  std::size_t facet = 0;
  three_point_slack(facets, start.p, start.m, vx, vy, w, &facet);
  const std::vector<std::array<double, 3>> hull = hull_halfplanes(region);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = quiet_ipopt(1e-12);
  Ipopt::SmartPtr<RefineNlp> nlp = new RefineNlp(start, facets.unit[facet], hull, vx, vy, w);
  app->OptimizeTNLP(nlp);
  ThreePointCandidate c = nlp->best_;
  c.slack = three_point_slack(facets, c.p, c.m, vx, vy, w);
  c.source = "refined";
  return c;
}

}  // namespace pushcert
