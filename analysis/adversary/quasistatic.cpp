#include "analysis/adversary/quasistatic.h"

#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "analysis/adversary/exact_witness.h"
#include "analysis/adversary/root_sign.h"
#include "geometry/composite_friction_cone.h"
#include "geometry/velocity.h"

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

const char* to_string(ModeState s) {
  switch (s) {
    case ModeState::kConsistent: return "consistent";
    case ModeState::kInconsistent: return "inconsistent";
    case ModeState::kUndecided: return "undecided";
  }
  return "undecided";
}

namespace {

// Interval arithmetic with outward rounding: Interval_nt<false> needs the FPU rounding
// towards +inf, set by a Protect_FPU_rounding<true> guard around every use below.
using IA = CGAL::Interval_nt<false>;

IA hull(const IA& a, const IA& b) { return IA(std::min(a.inf(), b.inf()), std::max(a.sup(), b.sup())); }
bool certainly_positive(const IA& a) { return a.inf() > 0; }
bool certainly_negative(const IA& a) { return a.sup() < 0; }
bool contains_zero(const IA& a) { return a.inf() <= 0 && a.sup() >= 0; }

IA to_ia(const Rational& q) {
  const std::pair<double, double> p = CGAL::to_interval(q);
  return IA(p.first, p.second);
}

// The family v(t) = (1 - t) v_p + t d of one mode and linear functionals c_k of the
// wrench, prepared exactly: for each weighted mass, its velocity u(t) = u0 + t (u1 - u0)
// and the numerators N_k(t) = w c_k . (u, p x u) = N_k0 + t (N_k1 - N_k0) are affine in
// t, so c_k . f(v(t)) = sum_i N_ik(t) / |u_i(t)|. The exact coefficients are enclosed
// once (to_interval, outward). Each term is also bounded whatever the direction of the
// mass's force F (|F| <= w): c . (F, p x F) = (c_x - c_z p_y) F_x + (c_y + c_z p_x) F_y,
// so |term| <= w |(c_x - c_z p_y, c_y + c_z p_x)| =: B_k. That bound also covers every
// force a mass at the rotation center can exert (the disk of radius w).
class FamilyFunctionals {
 public:
  FamilyFunctionals(const std::vector<PointMass>& masses, const Vec3& v_p, const Vec3& d,
                    const std::vector<Vec3>& functionals)
      : k_(functionals.size()) {
    if (is_zero(v_p) || is_zero(d)) throw std::invalid_argument("certify_mode_family: zero v_p or d");
    for (const PointMass& pm : masses) {
      if (sign(pm.weight) < 0) throw std::invalid_argument("certify_mode_family: a negative weight");
      if (sign(pm.weight) == 0) continue;
      const Vec2 u0 = point_velocity(v_p, pm.at), u1 = point_velocity(d, pm.at);
      if (sign(u0.x) == 0 && sign(u0.y) == 0)
        throw std::invalid_argument("certify_mode_family: a mass at the pusher's rotation center (set-valued force)");
      Mass m;
      m.constant = sign(u1.x) == 0 && sign(u1.y) == 0;
      m.u0x = to_ia(u0.x);
      m.u0y = to_ia(u0.y);
      m.dux = to_ia(u1.x - u0.x);
      m.duy = to_ia(u1.y - u0.y);
      m.s0_exact = squared_length(u0);
      m.s0 = to_ia(m.s0_exact);
      for (const Vec3& c : functionals) {
        const auto num = [&](const Vec2& u) { return pm.weight * (c.x * u.x + c.y * u.y + c.z * cross(pm.at, u)); };
        const Rational n0 = num(u0);
        m.n0_exact.push_back(n0);
        m.n0.push_back(to_ia(n0));
        m.dn.push_back(to_ia(num(u1) - n0));
        const Vec2 w{c.x - c.z * pm.at.y, c.y + c.z * pm.at.x};
        m.b2.push_back(to_ia(pm.weight * pm.weight * squared_length(w)));
      }
      masses_.push_back(std::move(m));
    }
  }

  // Encloses c_k . f for every t in [lo, hi] (0 <= lo <= hi <= 1) and every wrench the
  // masses can demand at v(t): where a mass may be at the rotation center, its term is
  // enclosed by [-B_k, B_k], which holds for all of its admissible forces. A mass with
  // u1 = 0 has u(t) = (1 - t) u0: its constant term N_k0 / |u0| holds for t in [0, 1).
  // Returns whether every mass is certainly moving on [lo, hi] (then f is continuous
  // there and single-valued). Needs the rounding guard.
  bool enclose(double lo, double hi, IA* out) const {
    const IA tl(lo), th(hi);
    bool moving = true;
    for (std::size_t k = 0; k < k_; ++k) out[k] = IA(0);
    for (const Mass& m : masses_) {
      if (m.constant) {
        const IA r = CGAL::sqrt(m.s0);
        for (std::size_t k = 0; k < k_; ++k) out[k] += m.n0[k] / r;
        continue;
      }
      const IA ux = hull(m.u0x + tl * m.dux, m.u0x + th * m.dux);
      const IA uy = hull(m.u0y + tl * m.duy, m.u0y + th * m.duy);
      const IA s = CGAL::square(ux) + CGAL::square(uy);
      const bool certain = s.inf() > 0;
      moving &= certain;
      const IA r = certain ? CGAL::sqrt(s) : IA(1);
      for (std::size_t k = 0; k < k_; ++k) {
        const double b = CGAL::sqrt(m.b2[k]).sup();
        if (!certain) {
          out[k] += IA(-b, b);
          continue;
        }
        const IA q = hull(m.n0[k] + tl * m.dn[k], m.n0[k] + th * m.dn[k]) / r;
        out[k] += IA(std::max(q.inf(), -b), std::min(q.sup(), b));
      }
    }
    // An overflow (inf or NaN ends, e.g. from huge coordinates) claims nothing: the
    // enclosure becomes the whole line, which decides no sign.
    for (std::size_t k = 0; k < k_; ++k)
      if (!std::isfinite(out[k].inf()) || !std::isfinite(out[k].sup())) {
        out[k] = IA::largest();
        moving = false;
      }
    return moving;
  }

  // The exact sign of c_k . f(v_p) (at t = 0), by sign_of_root_sum; nullopt past its
  // precision cap. Needs no rounding guard (MPFR).
  std::optional<int> exact_sign_at_zero(std::size_t k) const {
    std::vector<Rational> a, s;
    for (const Mass& m : masses_) {
      a.push_back(m.n0_exact[k]);
      s.push_back(m.s0_exact);
    }
    return sign_of_root_sum(a, s);
  }

  // Encloses the derivative in t of c_k . f(v(t)) over [lo, hi], where every mass
  // certainly moves (false otherwise): per mass d/dt (N / |u|) = (N' s - N (u . u')) /
  // (s |u|) with s = |u|^2, N' = N_k1 - N_k0 and u' = u1 - u0 constant; zero for a mass
  // of constant direction. Needs the rounding guard.
  bool enclose_derivative(double lo, double hi, std::size_t k, IA* out) const {
    const IA tl(lo), th(hi);
    *out = IA(0);
    for (const Mass& m : masses_) {
      if (m.constant) continue;
      const IA ux = hull(m.u0x + tl * m.dux, m.u0x + th * m.dux);
      const IA uy = hull(m.u0y + tl * m.duy, m.u0y + th * m.duy);
      const IA s = CGAL::square(ux) + CGAL::square(uy);
      if (!(s.inf() > 0)) return false;
      const IA n = hull(m.n0[k] + tl * m.dn[k], m.n0[k] + th * m.dn[k]);
      *out += (m.dn[k] * s - n * (ux * m.dux + uy * m.duy)) / (s * CGAL::sqrt(s));
    }
    return std::isfinite(out->inf()) && std::isfinite(out->sup());
  }

 private:
  struct Mass {
    bool constant = false;
    IA u0x, u0y, dux, duy, s0;
    std::vector<IA> n0, dn, b2;
    Rational s0_exact;               // |u0|^2
    std::vector<Rational> n0_exact;  // N_k0
  };
  std::size_t k_;
  std::vector<Mass> masses_;
};

// A power of two 2^-e close to 1 / (the largest point speed of the masses under v), so
// that the scaled v_p and d of a family move the masses at comparable speeds: t then
// spreads the family's directions evenly instead of crowding them near t = 0 or 1.
// Exact (a dyadic rational); the directions of the family do not change.
Rational speed_scale(const std::vector<PointMass>& masses, const Vec3& v) {
  double top = 0;
  for (const PointMass& pm : masses) {
    if (sign(pm.weight) == 0) continue;
    const Vec2 u = point_velocity(v, pm.at);
    top = std::max({top, std::abs(to_double(u.x)), std::abs(to_double(u.y))});
  }
  if (!(top > 0) || !std::isfinite(top)) return Rational(1);
  const double scale = std::ldexp(1.0, -std::ilogb(top));
  return scale > 0 && std::isfinite(scale) ? Rational(scale) : Rational(1);
}

std::array<double, 3> unit_twist(const Vec3& v_p, const Vec3& d, double t) {
  std::array<double, 3> v{};
  const double a[3] = {to_double(v_p.x), to_double(v_p.y), to_double(v_p.z)};
  const double b[3] = {to_double(d.x), to_double(d.y), to_double(d.z)};
  for (int k = 0; k < 3; ++k) v[k] = (1 - t) * a[k] + t * b[k];
  const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (l > 0)
    for (double& x : v) x /= l;
  return v;
}

}  // namespace

ModeVerdict certify_mode_family(ContactMode mode, const std::vector<PointMass>& masses, const Vec3& v_p,
                                const Vec3& d, const Vec3& g1, const Vec3& g2, const CertifyOptions& options) {
  ModeVerdict out;
  out.mode = mode;
  const Vec3 n = cross(g1, g2);
  // h = f . n, alpha = det(f, g2, n) = f . (g2 x n), beta = det(g1, f, n) = f . (n x g1).
  if (is_zero(v_p) || is_zero(d)) throw std::invalid_argument("certify_mode_family: zero v_p or d");
  const Vec3 vp_s = speed_scale(masses, v_p) * v_p, d_s = speed_scale(masses, d) * d;
  const FamilyFunctionals fam(masses, vp_s, d_s, {n, cross(g2, n), cross(n, g1)});
  if (is_zero(n)) {
    out.detail = "degenerate wedge: g1 and g2 are parallel";
    return out;
  }
  std::optional<double> certified;  // a t of a certifying interval
  bool budget = false, narrow = false, at_cor = false;  // why intervals stayed open
  std::optional<double> open_at_zero;  // the end of an open interval [0, x], kept apart
  {
    CGAL::Protect_FPU_rounding<true> guard;
    IA e[3], pa[3], pb[3], pm[3];
    // The sign of h at the point t, if certain and f is single-valued there.
    const auto h_sign = [&](double t, IA* p) -> int {
      ++out.evaluations;
      if (!fam.enclose(t, t, p)) return 0;
      return certainly_positive(p[0]) ? 1 : certainly_negative(p[0]) ? -1 : 0;
    };
    struct Node {
      double lo, hi;
    };
    std::vector<Node> stack = {{0.0, 1.0}};
    while (!stack.empty()) {
      if (out.intervals >= options.max_intervals) {
        budget = true;
        break;
      }
      const Node I = stack.back();
      stack.pop_back();
      ++out.intervals;
      ++out.evaluations;
      const bool moving = fam.enclose(I.lo, I.hi, e);
      at_cor |= !moving;
      // No t in I, and no force of a mass at the rotation center, puts f in the wedge.
      if (!contains_zero(e[0]) || certainly_negative(e[1]) || certainly_negative(e[2])) continue;
      if (moving && certainly_positive(e[1]) && certainly_positive(e[2]) && I.lo > 0 && I.hi < 1) {
        // f is continuous on I (every |u_i| certainly positive): a certain sign change of
        // h between the ends puts a zero of h, where f is in the open wedge, inside I.
        const int sa = h_sign(I.lo, pa), sb = h_sign(I.hi, pb);
        if (sa != 0 && sb != 0 && sa != sb) {
          // Narrow the bracket (still inside I) for an informative twist.
          double lo = I.lo, hi = I.hi;
          for (int it = 0; it < 60; ++it) {
            const double mid = 0.5 * lo + 0.5 * hi;
            if (!(lo < mid && mid < hi)) break;
            const int sm = h_sign(mid, pm);
            if (sm == 0) break;
            (sm == sa ? lo : hi) = mid;
          }
          certified = 0.5 * lo + 0.5 * hi;
          break;
        }
      }
      const double mid = 0.5 * I.lo + 0.5 * I.hi;
      if (I.hi - I.lo <= options.min_width || !(I.lo < mid && mid < I.hi)) {
        if (I.lo == 0 && moving)
          open_at_zero = I.hi;
        else
          narrow = true;
        continue;
      }
      stack.push_back({mid, I.hi});
      stack.push_back({I.lo, mid});
    }
  }
  // The end t = 0 (sticking itself) where f(v_p) lies exactly on the wedge's plane: if
  // h(0) = 0 exactly and h' is certainly nonzero on [0, x], h is strictly monotone there,
  // so h != 0 on (0, x]: no consistent t in it.
  if (!certified && !budget && open_at_zero) {
    bool resolved = false;
    if (fam.exact_sign_at_zero(0) == std::optional<int>(0)) {
      CGAL::Protect_FPU_rounding<true> guard;
      IA dh;
      ++out.evaluations;
      resolved = fam.enclose_derivative(0.0, *open_at_zero, 0, &dh) && !contains_zero(dh);
    }
    if (!resolved) narrow = true;
  }
  if (certified) {
    out.state = ModeState::kConsistent;
    out.consistent = true;
    out.twist = unit_twist(vp_s, d_s, *certified);
  } else if (!budget && !narrow) {
    out.state = ModeState::kInconsistent;
  } else {
    out.detail = budget ? "the interval budget was exhausted" : "intervals at the width limit stayed open";
    if (at_cor) out.detail += " (a mass may be at the rotation center for some t)";
  }
  return out;
}

std::array<Enclosure, 3> enclose_wrench(const std::vector<PointMass>& masses, const Vec3& v_p, const Vec3& d,
                                        double t_lo, double t_hi) {
  if (!(0 <= t_lo && t_lo <= t_hi && t_hi <= 1))
    throw std::invalid_argument("enclose_wrench: need 0 <= t_lo <= t_hi <= 1");
  const FamilyFunctionals fam(masses, v_p, d, {Vec3{Rational(1), Rational(0), Rational(0)},
                                               Vec3{Rational(0), Rational(1), Rational(0)},
                                               Vec3{Rational(0), Rational(0), Rational(1)}});
  std::array<Enclosure, 3> out;
  CGAL::Protect_FPU_rounding<true> guard;
  IA e[3];
  fam.enclose(t_lo, t_hi, e);
  for (int k = 0; k < 3; ++k) out[k] = {e[k].inf(), e[k].sup()};
  return out;
}

Simulation simulate_line_push(const std::vector<PointMass>& masses, const LineContact& contact, const Rational& mu,
                              const Vec3& v_p, const CertifyOptions& options) {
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
  ModeVerdict stick;
  stick.mode = ContactMode::kSticking;
  const WitnessCheck chk = check_witness(region, facets, v_p, masses);
  if (chk.status == WitnessStatus::kAtRotationCenter)
    throw std::invalid_argument("simulate_line_push: a mass at the pusher's rotation center (set-valued force)");
  if (chk.status == WitnessStatus::kDoesNotRefute) {
    stick.state = ModeState::kConsistent;
    stick.consistent = true;
    stick.twist = unit_twist(v_p, v_p, 0);
  } else if (chk.status == WitnessStatus::kRefutes) {
    stick.state = ModeState::kInconsistent;
  } else {
    stick.detail = chk.detail;
  }
  sim.modes.push_back(stick);

  // The four other modes, certified: their exact directions and edge wrenches.
  const FrictionEdges e = friction_edges(contact.normal, mu);
  const Vec2 t = contact.b - contact.a;
  const Rational zero(0), one(1);
  struct Family {
    ContactMode mode;
    Vec3 dir, g1, g2;
  };
  const Family families[] = {
      {ContactMode::kSlidingRight, Vec3{t.x, t.y, zero}, wrench(contact.a, e.left), wrench(contact.b, e.left)},
      {ContactMode::kSlidingLeft, Vec3{-t.x, -t.y, zero}, wrench(contact.a, e.right), wrench(contact.b, e.right)},
      {ContactMode::kRotatingAboutA, Vec3{contact.a.y, -contact.a.x, one}, wrench(contact.a, e.right),
       wrench(contact.a, e.left)},
      {ContactMode::kRotatingAboutB, Vec3{-contact.b.y, contact.b.x, -one}, wrench(contact.b, e.right),
       wrench(contact.b, e.left)},
  };
  for (const Family& fam : families)
    sim.modes.push_back(certify_mode_family(fam.mode, masses, v_p, fam.dir, fam.g1, fam.g2, options));

  int consistent = 0, inconsistent = 0;
  for (const ModeVerdict& m : sim.modes) {
    consistent += m.state == ModeState::kConsistent;
    inconsistent += m.state == ModeState::kInconsistent;
  }
  if (consistent == 1 && inconsistent + 1 == static_cast<int>(sim.modes.size()))
    for (const ModeVerdict& m : sim.modes)
      if (m.consistent) sim.occurs = m.mode;
  return sim;
}

}  // namespace pushcert
