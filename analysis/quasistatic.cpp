#include "analysis/quasistatic.h"

#include <cmath>
#include <stdexcept>

#include "analysis/adversary.h"
#include "geometry/composite_friction_cone.h"

namespace pushcert {

const char* to_string(ContactMode m) {
  switch (m) {
    case ContactMode::kSticking: return "sticking";
    case ContactMode::kSlidingRight: return "sliding_right";
    case ContactMode::kSlidingLeft: return "sliding_left";
    case ContactMode::kRotatingAboutA: return "rotating_about_a";
    case ContactMode::kRotatingAboutB: return "rotating_about_b";
  }
  return "sticking";
}

namespace {

using D3 = std::array<double, 3>;

D3 wrench_of(const std::vector<PointMass>& masses, const D3& v) {
  D3 f{0, 0, 0};
  for (const PointMass& pm : masses) {
    const Wrench g = unit_mass_wrench(to_double(pm.at.x), to_double(pm.at.y), v[0], v[1], v[2]);
    for (int k = 0; k < 3; ++k) f[k] += to_double(pm.weight) * g[k];
  }
  return f;
}

double det3(const D3& a, const D3& b, const D3& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}

D3 unit(const Vec3& v) {
  const D3 d{to_double(v.x), to_double(v.y), to_double(v.z)};
  const double l = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  return {d[0] / l, d[1] / l, d[2] / l};
}

// Whether f is in the wedge spanned by g1, g2 (f in their plane, up to rounding):
// f = alpha g1 + beta g2 with alpha, beta >= -tol (least squares in the plane).
bool in_wedge(const D3& f, const D3& g1, const D3& g2) {
  const double a11 = g1[0] * g1[0] + g1[1] * g1[1] + g1[2] * g1[2];
  const double a12 = g1[0] * g2[0] + g1[1] * g2[1] + g1[2] * g2[2];
  const double a22 = g2[0] * g2[0] + g2[1] * g2[1] + g2[2] * g2[2];
  const double b1 = f[0] * g1[0] + f[1] * g1[1] + f[2] * g1[2];
  const double b2 = f[0] * g2[0] + f[1] * g2[1] + f[2] * g2[2];
  const double det = a11 * a22 - a12 * a12;
  if (std::abs(det) < 1e-300) return false;
  const double alpha = (b1 * a22 - b2 * a12) / det, beta = (a11 * b2 - a12 * b1) / det;
  const double nf = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  // residual off the plane
  D3 r;
  for (int k = 0; k < 3; ++k) r[k] = f[k] - alpha * g1[k] - beta * g2[k];
  const double res = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  return alpha >= -1e-9 * nf && beta >= -1e-9 * nf && res <= 1e-7 * nf;
}

// The family v(theta) = cos(theta) v_p + sin(theta) dir, theta in (0, pi/2): is there a
// theta with f(v(theta)) in the wedge (g1, g2)? Scans the plane determinant for sign
// changes, bisects, checks the wedge.
std::optional<D3> search_family(const std::vector<PointMass>& masses, const D3& vp, const D3& dir, const D3& g1,
                                const D3& g2) {
  auto twist = [&](double th) {
    D3 v;
    for (int k = 0; k < 3; ++k) v[k] = std::cos(th) * vp[k] + std::sin(th) * dir[k];
    return v;
  };
  auto h = [&](double th) { return det3(wrench_of(masses, twist(th)), g1, g2); };
  const int steps = 1500;
  const double lo = 1e-6, hi = M_PI / 2;  // theta = 0 is sticking itself
  double t0 = lo, h0 = h(t0);
  for (int i = 1; i <= steps; ++i) {
    const double t1 = lo + (hi - lo) * i / steps, h1 = h(t1);
    if (h0 == 0 || (h0 < 0) != (h1 < 0)) {
      double a = t0, b = t1, ha = h0;
      for (int it = 0; it < 80 && ha != 0; ++it) {
        const double m = 0.5 * (a + b), hm = h(m);
        if ((hm < 0) == (ha < 0)) {
          a = m;
          ha = hm;
        } else {
          b = m;
        }
      }
      const D3 v = twist(0.5 * (a + b));
      if (in_wedge(wrench_of(masses, v), g1, g2)) {
        const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        return D3{v[0] / l, v[1] / l, v[2] / l};
      }
    }
    t0 = t1;
    h0 = h1;
  }
  return std::nullopt;
}

}  // namespace

Simulation simulate_line_push(const std::vector<PointMass>& masses, const LineContact& contact, const Rational& mu,
                              const Vec3& v_p) {
  if (is_zero(v_p)) throw std::invalid_argument("simulate_line_push: zero pusher twist");
  const Vec2 c = center_of_friction(masses);
  if (sign(c.x) != 0 || sign(c.y) != 0)
    throw std::invalid_argument("simulate_line_push: the masses' center of friction is not the origin");
  const CompositeFrictionCone F = composite_friction_cone(contact, mu);
  const SlackFacets facets = slack_facets(F);
  SupportRegion region;
  region.kind = SupportRegion::Kind::kPoints;
  for (const PointMass& pm : masses) region.vertices.push_back(pm.at);
  Simulation sim;

  // Sticking, exactly.
  ModeVerdict stick{ContactMode::kSticking};
  const WitnessCheck chk = check_witness(region, facets, v_p, masses);
  stick.consistent = chk.status == WitnessStatus::kDoesNotRefute;
  if (chk.status == WitnessStatus::kAtRotationCenter)
    throw std::invalid_argument("simulate_line_push: a mass at the pusher's rotation center (set-valued force)");
  if (stick.consistent) stick.twist = unit(v_p);
  sim.modes.push_back(stick);

  const FrictionEdges e = friction_edges(contact.normal, mu);
  const auto G = [](const Vec2& p, const Vec2& d) { return unit(wrench(p, d)); };
  const D3 vp = unit(v_p);
  const Vec2 t = contact.b - contact.a;
  const Rational tl2 = squared_length(t);
  // Scale the family directions like v_p (unit) so theta spreads evenly.
  const D3 right = unit(Vec3{t.x, t.y, Rational(0)});
  const D3 left{-right[0], -right[1], -right[2]};
  const D3 about_a = unit(Vec3{contact.a.y, -contact.a.x, Rational(1)});
  const D3 about_b_neg = unit(Vec3{-contact.b.y, contact.b.x, Rational(-1)});
  (void)tl2;
  struct Family {
    ContactMode mode;
    D3 dir, g1, g2;
  };
  const Family families[] = {
      {ContactMode::kSlidingRight, right, G(contact.a, e.left), G(contact.b, e.left)},
      {ContactMode::kSlidingLeft, left, G(contact.a, e.right), G(contact.b, e.right)},
      {ContactMode::kRotatingAboutA, about_a, G(contact.a, e.right), G(contact.a, e.left)},
      {ContactMode::kRotatingAboutB, about_b_neg, G(contact.b, e.right), G(contact.b, e.left)},
  };
  for (const Family& fam : families) {
    ModeVerdict m{fam.mode};
    if (const std::optional<D3> v = search_family(masses, vp, fam.dir, fam.g1, fam.g2)) {
      m.consistent = true;
      m.twist = *v;
    }
    sim.modes.push_back(m);
  }
  int count = 0;
  for (const ModeVerdict& m : sim.modes) count += m.consistent;
  if (count == 1)
    for (const ModeVerdict& m : sim.modes)
      if (m.consistent) sim.occurs = m.mode;
  return sim;
}

}  // namespace pushcert
