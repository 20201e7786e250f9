#include "analysis/adversary/exact_witness.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/adversary/root_sign.h"
#include "geometry/bounded.h"
#include "geometry/polygon.h"
#include "geometry/velocity.h"

namespace pushcert {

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

// A double coordinate rounded to a multiple of 2^-bits, as an exact rational.
Rational dyadic(double v, int bits) { return Rational(std::ldexp(std::nearbyint(std::ldexp(v, bits)), -bits)); }

// Inside or on the support polygon and in none of its holes, or one of the support
// points: exact.
bool in_support(const SupportRegion& region, const Vec2& p) { return in_support_region(region, p); }

// check_witness; verified[i] != 0 says that masses[i].at was already found in the
// support region by in_support (so the test is not repeated). verified may be null.
WitnessCheck check_witness_flags(const SupportRegion& region, const SlackFacets& facets, const Vec3& v,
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
  return check_witness_flags(region, facets, v, masses, nullptr);
}

WitnessCheck check_witness(const SupportRegion& region, const SlackFacets& facets, const Vec3& v,
                           const std::vector<PointMass>& masses, const std::vector<char>& known_inside) {
  if (is_zero(v)) throw std::invalid_argument("check_witness: zero velocity");
  if (known_inside.size() != masses.size())
    throw std::invalid_argument("check_witness: known_inside does not match the masses");
  return check_witness_flags(region, facets, v, masses, known_inside.data());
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

std::vector<std::vector<PointMass>> exact_distributions_near(const std::array<double, 6>& p,
                                                             const std::array<double, 3>& m) {
  std::vector<std::vector<PointMass>> out;
  for (int bits : {40, 24}) {
    std::vector<Vec2> pts;
    for (int i = 0; i < 3; ++i) pts.push_back({dyadic(p[2 * i], bits), dyadic(p[2 * i + 1], bits)});
    for (const Rational& shrink : {Rational(1), Rational(1) - Rational(1) / Rational(1 << 20),
                                   Rational(1) - Rational(1) / Rational(1 << 10)}) {
      std::vector<Vec2> scaled;
      for (const Vec2& q : pts) scaled.push_back(shrink * q);
      if (auto masses = origin_weights(scaled)) out.push_back(*masses);
    }
    // Two points: keep the two heaviest; put the lighter one exactly on the opposite
    // ray of the heavier at a rounded distance ratio.
    int order[3] = {0, 1, 2};
    std::sort(order, order + 3, [&](int a, int b) { return m[a] > m[b]; });
    const int h = order[0], l = order[1];
    const double hx = p[2 * h], hy = p[2 * h + 1], lx = p[2 * l], ly = p[2 * l + 1];
    const double hn = std::hypot(hx, hy), ln = std::hypot(lx, ly);
    if (hn > 0 && ln > 0) {
      const Rational t = dyadic(ln / hn, bits);
      if (sign(t) > 0)
        for (const Rational& shrink : {Rational(1), Rational(1) - Rational(1) / Rational(1 << 20)}) {
          const Vec2 ph = shrink * pts[h];
          if (auto masses = origin_weights({ph, -t * ph})) out.push_back(*masses);
        }
    }
  }
  return out;
}

}  // namespace pushcert
