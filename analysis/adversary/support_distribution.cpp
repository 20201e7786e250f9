#include "analysis/adversary/support_distribution.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <utility>

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpTNLP.hpp>

#include "analysis/adversary/quiet_ipopt.h"
#include "geometry/polygon.h"
#include "geometry/triangulation.h"

namespace pushcert {

Vec2 center_of_friction(const std::vector<PointMass>& masses) {
  Rational total(0);
  Vec2 moment;
  for (const PointMass& pm : masses) {
    total += pm.weight;
    moment = moment + pm.weight * pm.at;
  }
  if (sign(total) <= 0) throw std::invalid_argument("center_of_friction: total weight must be positive");
  return Vec2{moment.x / total, moment.y / total};
}

Wrench unit_mass_wrench(double px, double py, double vx, double vy, double w) {
  const double ux = vx - w * py, uy = vy + w * px;
  const double len = std::sqrt(ux * ux + uy * uy);
  if (len == 0) return {0, 0, 0};
  const double ex = ux / len, ey = uy / len;
  return {ex, ey, px * ey - py * ex};
}

Wrench pusher_wrench(const std::vector<PointMass>& masses, const Vec3& v) {
  const double vx = to_double(v.x), vy = to_double(v.y), w = to_double(v.z);
  Wrench f{0, 0, 0};
  for (const PointMass& pm : masses) {
    const Wrench g = unit_mass_wrench(to_double(pm.at.x), to_double(pm.at.y), vx, vy, w);
    const double m = to_double(pm.weight);
    for (int k = 0; k < 3; ++k) f[k] += m * g[k];
  }
  return f;
}

std::vector<PointMass> pressure_masses(const std::vector<PressureCell>& cells, int k) {
  if (k < 1) throw std::invalid_argument("pressure_masses: k must be at least 1");
  std::vector<PointMass> out;
  for (const PressureCell& cell : cells) {
    if (sign(cell.pressure) < 0) throw std::invalid_argument("pressure_masses: negative pressure");
    // Triangles: a fan of the hull for a convex cell, an exact triangulation otherwise.
    // (A simple polygon whose vertices are all hull vertices is convex; the simplicity
    // check also rejects a self-intersecting cell whose vertices are in convex
    // position, such as a bow tie.)
    if (check_simple_polygon(cell.polygon).defect != PolygonDefect::kNone)
      throw std::invalid_argument("pressure_masses: a cell is not a simple polygon of nonzero area");
    std::vector<Triangle> triangles;
    const std::vector<Vec2> hull = convex_hull(cell.polygon);
    if (hull.size() == cell.polygon.size()) {
      for (std::size_t t = 1; t + 1 < hull.size(); ++t) triangles.push_back({hull[0], hull[t], hull[t + 1]});
    } else {
      triangles = triangulate_polygon(cell.polygon);
    }
    if (sign(cell.pressure) == 0) continue;
    for (const Triangle& tri : triangles) {
      const Vec2 &A = tri[0], &B = tri[1], &C = tri[2];
      const Rational area = cross(B - A, C - A) / Rational(2);  // > 0: counterclockwise
      const Vec2 e1 = (Rational(1) / Rational(k)) * (B - A), e2 = (Rational(1) / Rational(k)) * (C - A);
      const Rational m = cell.pressure * area / Rational(k * k);
      // Small triangles: "up" (i, j), (i+1, j), (i, j+1) for i + j <= k - 1 and "down"
      // (i+1, j), (i+1, j+1), (i, j+1) for i + j <= k - 2; centroids at thirds.
      for (int i = 0; i < k; ++i)
        for (int j = 0; i + j < k; ++j) {
          out.push_back({A + (Rational(3 * i + 1) / Rational(3)) * e1 + (Rational(3 * j + 1) / Rational(3)) * e2, m});
          if (i + j <= k - 2)
            out.push_back(
                {A + (Rational(3 * i + 2) / Rational(3)) * e1 + (Rational(3 * j + 2) / Rational(3)) * e2, m});
        }
    }
  }
  return out;
}

std::vector<PointMass> centered(const std::vector<PointMass>& masses) {
  const Vec2 c = center_of_friction(masses);
  std::vector<PointMass> out = masses;
  for (PointMass& pm : out) pm.at = pm.at - c;
  return out;
}

namespace {

// Ipopt: min sum_i m_i sqrt(|u_i(v)|^2 + eps^2) s.t. f . v = 1.
class PowerNlp : public Ipopt::TNLP {
 public:
  PowerNlp(const std::vector<PointMass>& masses, const Wrench& f) : f_(f) {
    for (const PointMass& pm : masses) {
      x_.push_back(to_double(pm.at.x));
      y_.push_back(to_double(pm.at.y));
      m_.push_back(to_double(pm.weight));
    }
  }
  std::array<double, 3> v{};
  bool ok = false;
  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = 3;
    m = 1;
    nnz_jac = 3;
    nnz_h = 6;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index, Ipopt::Number* gl,
                       Ipopt::Number* gu) override {
    for (int i = 0; i < 3; ++i) {
      xl[i] = -1e19;
      xu[i] = 1e19;
    }
    gl[0] = gu[0] = 1;
    return true;
  }
  bool get_starting_point(Ipopt::Index, bool, Ipopt::Number* x, bool, Ipopt::Number*, Ipopt::Number*, Ipopt::Index,
                          bool, Ipopt::Number*) override {
    const double n2 = f_[0] * f_[0] + f_[1] * f_[1] + f_[2] * f_[2];
    for (int i = 0; i < 3; ++i) x[i] = f_[i] / n2;  // f . x = 1
    return true;
  }
  bool eval_f(Ipopt::Index, const Ipopt::Number* v, bool, Ipopt::Number& P) override {
    P = 0;
    for (std::size_t i = 0; i < x_.size(); ++i) {
      const double ux = v[0] - v[2] * y_[i], uy = v[1] + v[2] * x_[i];
      P += m_[i] * std::sqrt(ux * ux + uy * uy + kEps2);
    }
    return true;
  }
  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* v, bool, Ipopt::Number* g) override {
    g[0] = g[1] = g[2] = 0;
    for (std::size_t i = 0; i < x_.size(); ++i) {
      const double ux = v[0] - v[2] * y_[i], uy = v[1] + v[2] * x_[i];
      const double l = std::sqrt(ux * ux + uy * uy + kEps2);
      const double ex = ux / l, ey = uy / l;
      g[0] += m_[i] * ex;
      g[1] += m_[i] * ey;
      g[2] += m_[i] * (x_[i] * ey - y_[i] * ex);
    }
    return true;
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number* v, bool, Ipopt::Index, Ipopt::Number* g) override {
    g[0] = f_[0] * v[0] + f_[1] * v[1] + f_[2] * v[2];
    return true;
  }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index, Ipopt::Index* rows,
                  Ipopt::Index* cols, Ipopt::Number* values) override {
    for (int i = 0; i < 3; ++i) {
      if (values == nullptr) {
        rows[i] = 0;
        cols[i] = i;
      } else {
        values[i] = f_[i];
      }
    }
    return true;
  }
  bool eval_h(Ipopt::Index, const Ipopt::Number* v, bool, Ipopt::Number sigma, Ipopt::Index, const Ipopt::Number*,
              bool, Ipopt::Index, Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) override {
    // Hessian of sqrt(|u|^2 + eps^2) in v: J^T (I/l - u u^T / l^3) J with J = [[1, 0, -y], [0, 1, x]].
    static const int r[6] = {0, 1, 1, 2, 2, 2}, c[6] = {0, 0, 1, 0, 1, 2};
    if (values == nullptr) {
      for (int k = 0; k < 6; ++k) {
        rows[k] = r[k];
        cols[k] = c[k];
      }
      return true;
    }
    double H[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    for (std::size_t i = 0; i < x_.size(); ++i) {
      const double ux = v[0] - v[2] * y_[i], uy = v[1] + v[2] * x_[i];
      const double l = std::sqrt(ux * ux + uy * uy + kEps2);
      const double a = (1 - ux * ux / (l * l)) / l, b = -ux * uy / (l * l * l), d = (1 - uy * uy / (l * l)) / l;
      const double J[2][3] = {{1, 0, -y_[i]}, {0, 1, x_[i]}};
      const double M[2][2] = {{a, b}, {b, d}};
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q <= p; ++q) {
          double s = 0;
          for (int e = 0; e < 2; ++e)
            for (int g = 0; g < 2; ++g) s += J[e][p] * M[e][g] * J[g][q];
          H[p][q] += m_[i] * s;
        }
    }
    for (int k = 0; k < 6; ++k) values[k] = sigma * H[r[k]][c[k]];
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                         Ipopt::Number, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    v = {x[0], x[1], x[2]};
    ok = status == Ipopt::SUCCESS;
  }

 private:
  static constexpr double kEps2 = 1e-24;
  Wrench f_;
  std::vector<double> x_, y_, m_;
};

}  // namespace

MotionForWrench motion_for_wrench(const std::vector<PointMass>& masses, const Wrench& f) {
  if (f[0] == 0 && f[1] == 0 && f[2] == 0) throw std::invalid_argument("motion_for_wrench: zero wrench");
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = quiet_ipopt(1e-12);
  Ipopt::SmartPtr<PowerNlp> nlp = new PowerNlp(masses, f);
  app->OptimizeTNLP(nlp);
  MotionForWrench out;
  const double len = std::sqrt(nlp->v[0] * nlp->v[0] + nlp->v[1] * nlp->v[1] + nlp->v[2] * nlp->v[2]);
  for (int i = 0; i < 3; ++i) out.v[i] = nlp->v[i] / len;
  out.converged = nlp->ok;
  out.rotation = std::abs(out.v[2]) > 1e-12;
  if (out.rotation) out.cor = {-out.v[1] / out.v[2], out.v[0] / out.v[2]};
  // Re-check: the wrench this motion demands, against f.
  Wrench g{0, 0, 0};
  for (const PointMass& pm : masses) {
    const Wrench u = unit_mass_wrench(to_double(pm.at.x), to_double(pm.at.y), out.v[0], out.v[1], out.v[2]);
    for (int k = 0; k < 3; ++k) g[k] += to_double(pm.weight) * u[k];
  }
  const double dotp = g[0] * f[0] + g[1] * f[1] + g[2] * f[2];
  const double ng = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  const double nf = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  out.angle_error = std::acos(std::max(-1.0, std::min(1.0, dotp / (ng * nf))));
  return out;
}

namespace {

struct LexLess {
  bool operator()(const Vec2& a, const Vec2& b) const {
    if (a.x != b.x) return a.x < b.x;
    return a.y < b.y;
  }
};

}  // namespace

SupportSample sample_support(const SupportRegion& region, std::size_t target) {
  std::set<Vec2, LexLess> chosen;
  const std::vector<Vec2>& vs = region.vertices;
  for (const Vec2& p : vs) chosen.insert(p);
  if (region.kind == SupportRegion::Kind::kPolygon && !vs.empty() && target > vs.size()) {
    const BoundingBox bb = bounding_box(vs);
    const Rational &xlo = bb.xlo, &xhi = bb.xhi, &ylo = bb.ylo, &yhi = bb.yhi;
    double area = std::abs(to_double(twice_signed_area(vs))) / 2;
    for (const std::vector<Vec2>& h : region.holes) area -= std::abs(to_double(twice_signed_area(h))) / 2;
    const double box = to_double((xhi - xlo) * (yhi - ylo));
    // Interior grid: about 85% of the target; edge points: the rest.
    const double interior = 0.85 * static_cast<double>(target);
    const long k = std::max<long>(2, std::lround(std::sqrt(interior * box / std::max(area, 1e-300))));
    for (long i = 0; i <= k; ++i) {
      const Rational x = xlo + Rational(i) * (xhi - xlo) / Rational(k);
      for (long j = 0; j <= k; ++j) {
        const Vec2 p{x, ylo + Rational(j) * (yhi - ylo) / Rational(k)};
        if (in_support_region(region, p)) chosen.insert(p);
      }
    }
    // Points along the boundary: the outline's edges and the holes' (which belong to the
    // region), by length.
    std::vector<const std::vector<Vec2>*> rings{&vs};
    for (const std::vector<Vec2>& h : region.holes) rings.push_back(&h);
    double perimeter = 0;
    for (const std::vector<Vec2>* r : rings)
      for (std::size_t i = 0; i < r->size(); ++i) {
        const Vec2 d = (*r)[(i + 1) % r->size()] - (*r)[i];
        perimeter += std::sqrt(to_double(squared_length(d)));
      }
    const double edge_points = 0.15 * static_cast<double>(target);
    for (const std::vector<Vec2>* r : rings)
      for (std::size_t i = 0; i < r->size(); ++i) {
        const Vec2& a = (*r)[i];
        const Vec2& b = (*r)[(i + 1) % r->size()];
        if (r != &vs) chosen.insert(a);
        const double len = std::sqrt(to_double(squared_length(b - a)));
        const long pieces = std::max<long>(1, std::lround(edge_points * len / perimeter));
        for (long t = 1; t < pieces; ++t) chosen.insert(a + (Rational(t) / Rational(pieces)) * (b - a));
      }
  }
  SupportSample s;
  s.points.assign(chosen.begin(), chosen.end());
  s.x.reserve(s.points.size());
  s.y.reserve(s.points.size());
  for (const Vec2& p : s.points) {
    s.x.push_back(to_double(p.x));
    s.y.push_back(to_double(p.y));
  }
  return s;
}

}  // namespace pushcert
