#include "analysis/design/robustness.h"

#include <gmp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>

#include "geometry/cone_kernel.h"
#include "geometry/polygon.h"
#include "geometry/polyhedral_cone.h"

namespace pushcert {

namespace {

bool friction_source(StableBand::Source s) {
  return s == StableBand::Source::kFrictionRight || s == StableBand::Source::kFrictionLeft;
}

// The nominal region's constraints and the friction-band constraints of Stable at
// mu - delta (the bands alone: the end-point bands do not depend on mu).
std::vector<StableConstraint> friction_robust_constraints(const Case& c, const StableRegion& nominal,
                                                          const Rational& delta) {
  std::vector<StableConstraint> constraints = nominal.constraints;
  if (sign(delta) == 0) return constraints;
  for (const StableBand& band : stable_bands_for(c.slider, nominal.contact, c.mu - delta))
    if (friction_source(band.source))
      for (const StableConstraint& con : band_constraints(band)) constraints.push_back(con);
  return constraints;
}

}  // namespace

std::vector<ContactStable> robust_stable(const Case& c, const Rational& delta, const std::vector<std::size_t>* only) {
  if (sign(delta) < 0 || delta > c.mu)
    throw std::invalid_argument("robust_stable: the friction uncertainty must lie in [0, mu]");
  std::vector<ContactStable> out = only ? analyze_stable(c, *only) : analyze_stable(c);
  if (sign(delta) == 0) return out;
  for (ContactStable& cs : out)
    if (cs.region) set_constraints(&*cs.region, friction_robust_constraints(c, *cs.region, delta));
  return out;
}

Rational cof_square_limit(const Case& c) {
  const std::vector<Vec2> hull = convex_hull(c.slider.support().vertices);
  if (hull.size() < 3) return Rational(0);
  // Inward normal n of hull edge [a, b]: the square of half-width t around the COF (the
  // origin) stays inside while t (|n.x| + |n.y|) < -n . a.
  std::optional<Rational> limit;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Vec2& a = hull[i];
    const Vec2 n = perp(hull[(i + 1) % hull.size()] - a);
    const Rational w = (sign(n.x) < 0 ? -n.x : n.x) + (sign(n.y) < 0 ? -n.y : n.y);
    const Rational t = -dot(n, a) / w;
    if (!limit || t < *limit) limit = t;
  }
  return *limit;
}

namespace {

// What the COF-robust half-spaces need of the square of half-width eps around the
// nominal COF, the same for every contact: its corners e, max over the support of
// |x|^2 - 2 x . e at each corner, and a farthest support point from the nominal COF.
struct CofSquare {
  std::vector<Vec2> corners;
  std::vector<Rational> tip_max;  ///< per corner
  Vec2 far;
  Rational far2;                      ///< |far|^2
  std::vector<Rational> e2, far_dot_e;  ///< per corner: |e|^2 and far . e
  CofSquare(const Case& c, const Rational& eps) : corners{{eps, eps}, {-eps, eps}, {-eps, -eps}, {eps, -eps}} {
    const std::vector<Vec2>& support = c.slider.support().vertices;
    std::vector<Rational> sq;
    sq.reserve(support.size());
    for (const Vec2& x : support) sq.push_back(squared_length(x));
    std::size_t k_far = 0;
    for (std::size_t k = 1; k < support.size(); ++k)
      if (sq[k] > sq[k_far]) k_far = k;
    far = support[k_far];
    far2 = sq[k_far];
    for (const Vec2& e : corners) {
      e2.push_back(squared_length(e));
      far_dot_e.push_back(dot(far, e));
    }
    // The maximum of |x|^2 - 2 x . e over the support, per corner: the doubles pick
    // the candidates within twice their error bound of the largest value, and only
    // those are evaluated exactly (the exact maximum is among them).
    std::vector<double> sq_d, x_d, y_d;
    double scale = 0;
    for (std::size_t k = 0; k < support.size(); ++k) {
      sq_d.push_back(to_double(sq[k]));
      x_d.push_back(to_double(support[k].x));
      y_d.push_back(to_double(support[k].y));
    }
    std::vector<double> value(support.size());
    for (const Vec2& e : corners) {
      const double ex = to_double(e.x), ey = to_double(e.y);
      double best = -HUGE_VAL;
      scale = 0;
      for (std::size_t k = 0; k < support.size(); ++k) {
        value[k] = sq_d[k] - 2 * (x_d[k] * ex + y_d[k] * ey);
        best = std::max(best, value[k]);
        scale = std::max(scale, std::abs(sq_d[k]) + 2 * (std::abs(x_d[k] * ex) + std::abs(y_d[k] * ey)));
      }
      // Each value errs by a few units in the last place of `scale`; 1e-12 is ample.
      const double cut = best - 2e-12 * scale;
      const bool finite = std::isfinite(best) && scale > 1e-290 && scale < 1e290;  // else: all exact
      std::optional<Rational> m;
      for (std::size_t k = 0; k < support.size(); ++k) {
        if (finite && value[k] < cut) continue;
        const Rational t = sq[k] - Rational(2) * dot(support[k], e);
        if (!m || t > *m) m = t;
      }
      tip_max.push_back(*m);
    }
  }
};

// The COF-robust normals of one end-point band: end point p (nominal slider frame),
// s = +1 or -1 for its ccw side, and the square's corners e with |e|^2, the support's
// maximum of |x|^2 - 2 x . e, and far . e for a farthest support point at |far|^2.
// Calls emit(normal_x, normal_y, normal_w, bisector), two normals per corner, the
// bisector's first. One formula for the exact constraints (T = Rational) and for the
// COF margin's guess (T = double).
template <class T, class Corners, class Values, class Emit>
void cof_end_point_normals(const T& px, const T& py, const T& s, const Corners& corners, const Values& tip_max,
                           const Values& e2, const T& far2, const Values& far_dot_e, Emit&& emit) {
  const T two(2);
  const T half_p2 = (px * px + py * py) / two;
  std::vector<T> p_dot_e;
  for (std::size_t k = 0; k < corners.size(); ++k) p_dot_e.push_back(px * corners[k].x + py * corners[k].y);
  for (bool bisector : {true, false}) {
    // c(e) = -|p|^2/2 + |e|^2/2 (bisector) or max_S(|x|^2 - 2 x.e) + 2|e|^2 - p.e (tip);
    // c is convex in e, so its maximum over the square is at a corner.
    std::optional<T> high;
    for (std::size_t k = 0; k < corners.size(); ++k) {
      const T value = bisector ? -half_p2 + e2[k] / two : tip_max[k] + two * e2[k] - p_dot_e[k];
      if (!high || *high < value) high = value;
    }
    for (std::size_t k = 0; k < corners.size(); ++k) {
      const T dx = px - corners[k].x, dy = py - corners[k].y;
      // An affine minorant of c, and the maximum.
      const T minorant = bisector ? -half_p2 : far2 - two * far_dot_e[k] - p_dot_e[k];
      for (const T& w : {minorant, *high}) emit(s * dy, s * -dx, s * w, bisector);
    }
  }
}

// The nominal region's friction constraints (they do not depend on the COF) and, for
// each end-point band, two half-spaces per corner of the square.
std::vector<StableConstraint> cof_robust_constraints(const StableRegion& r, const CofSquare& square) {
  std::vector<StableConstraint> kept;
  for (const StableConstraint& k : r.constraints)
    if (friction_source(k.source)) kept.push_back(k);  // friction bands do not depend on the COF
  for (const StableBand& band : r.bands) {
    if (friction_source(band.source)) continue;
    cof_end_point_normals(band.normal.x, band.normal.y, band.ccw_on_high_side ? Rational(1) : Rational(-1),
                          square.corners, square.tip_max, square.e2, square.far2, square.far_dot_e,
                          [&](const Rational& x, const Rational& y, const Rational& w, bool bisector) {
                            kept.push_back({Vec3{x, y, w}, band.source, bisector});
                          });
  }
  return kept;
}

// The half-space normals that constraints(region) cuts out for each contact of the set.
template <class Constraints>
std::vector<std::vector<Vec3>> robust_normals(const std::vector<ContactStable>& nominal,
                                              const std::vector<std::size_t>& contacts, Constraints&& constraints) {
  std::vector<std::vector<Vec3>> out;
  for (std::size_t i : contacts) {
    std::vector<Vec3> normals;
    for (const StableConstraint& k : constraints(*nominal.at(i).region)) normals.push_back(k.normal);
    out.push_back(std::move(normals));
  }
  return out;
}

// Whether `property` holds for the set with the cones {v : n . v >= 0}, one per
// contact: only the cones' rays are computed, not the regions around them. Exact.
bool property_holds(const std::vector<std::vector<Vec3>>& normals, DesignProperty property) {
  std::vector<Vec3> directions;
  for (const std::vector<Vec3>& n : normals) {
    const PolyhedralCone cone = PolyhedralCone::FromHalfspaces(n);
    directions.insert(directions.end(), cone.rays().begin(), cone.rays().end());
  }
  const SetProperties p = direction_properties(std::move(directions));
  return property == DesignProperty::kControllable ? p.controllable : p.stlc;
}

// Whether `property` holds for the set's nominal regions: their cones' rays are at hand
// (property_holds of the regions' own constraints, without rebuilding the cones).
bool nominal_property_holds(const std::vector<ContactStable>& nominal, const std::vector<std::size_t>& contacts,
                            DesignProperty property) {
  std::vector<Vec3> directions;
  for (std::size_t i : contacts) {
    const std::vector<Vec3>& rays = nominal.at(i).region->cone.rays();
    directions.insert(directions.end(), rays.begin(), rays.end());
  }
  const SetProperties p = direction_properties(std::move(directions));
  return property == DesignProperty::kControllable ? p.controllable : p.stlc;
}

using V = Vec3T<double>;

// v / |v| with components below 1e-10 taken as zero (the exact rays' translations have
// w = 0); the zero vector for a zero or non-finite v.
V unit_or_zero(V v) {
  const double len = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  if (!(len > 0) || !std::isfinite(len)) return V{0, 0, 0};
  v = {v.x / len, v.y / len, v.z / len};
  for (double* c : {&v.x, &v.y, &v.z})
    if (std::abs(*c) < 1e-10) *c = 0;
  return v;
}

V cross_d(const V& a, const V& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double dot_d(const V& a, const V& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// The rays of unit normals n by pairs: the unit crosses of pairs that satisfy all of
// them within 1e-9, near-duplicates once.
std::vector<V> rays_by_pairs(const std::vector<V>& n) {
  std::vector<V> rays;
  for (std::size_t i = 0; i < n.size(); ++i)
    for (std::size_t j = i + 1; j < n.size(); ++j) {
      const V r = unit_or_zero(cross_d(n[i], n[j]));
      if (r.x == 0 && r.y == 0 && r.z == 0) continue;
      // +r is out when some normal has m . r < -1e-9, -r when some has m . r > 1e-9;
      // most pairs are out both ways after a few normals.
      bool plus = true, minus = true;
      for (std::size_t k = 0; k < n.size() && (plus || minus); ++k) {
        const double t = dot_d(n[k], r);
        if (t < -1e-9) plus = false;
        if (t > 1e-9) minus = false;
      }
      for (const double s : {1.0, -1.0}) {
        if (!(s > 0 ? plus : minus)) continue;
        const V d{s * r.x, s * r.y, s * r.z};
        bool known = false;
        for (std::size_t k = 0; k < rays.size() && !known; ++k) {
          const V& e = rays[k];
          known = std::abs(e.x - d.x) + std::abs(e.y - d.y) + std::abs(e.z - d.z) < 1e-9;
        }
        if (!known) rays.push_back(d);
      }
    }
  return rays;
}

// The same by clipping, O(k r) instead of O(k^3): the simplicial cone of three clearly
// independent normals, cut by every normal in turn (Sutherland-Hodgman on the sphere;
// values within 1e-9 of zero count as on the plane). Nothing when there are no such
// three normals or a cut leaves less than a 3-dimensional cone.
std::optional<std::vector<V>> rays_by_clipping(const std::vector<V>& n) {
  std::size_t i0 = n.size(), i1 = n.size(), i2 = n.size();
  for (std::size_t i = 0; i < n.size() && i0 == n.size(); ++i)
    if (n[i].x != 0 || n[i].y != 0 || n[i].z != 0) i0 = i;
  if (i0 == n.size()) return std::nullopt;
  for (std::size_t j = i0 + 1; j < n.size() && i1 == n.size(); ++j) {
    const V c = cross_d(n[i0], n[j]);
    if (dot_d(c, c) > 1e-12) i1 = j;
  }
  if (i1 == n.size()) return std::nullopt;
  const V c01 = cross_d(n[i0], n[i1]);
  double det = 0;
  for (std::size_t l = i1 + 1; l < n.size() && i2 == n.size(); ++l) {
    det = dot_d(n[l], c01);
    if (std::abs(det) > 1e-6) i2 = l;
  }
  if (i2 == n.size()) return std::nullopt;
  // With det(n0, n1, n2) > 0 the cone of the three is spanned by n1 x n2, n2 x n0 and
  // n0 x n1 (in cyclic order); negated when it is negative.
  const double s = det > 0 ? 1 : -1;
  std::vector<V> poly;
  for (const V& r : {cross_d(n[i1], n[i2]), cross_d(n[i2], n[i0]), c01})
    poly.push_back(unit_or_zero({s * r.x, s * r.y, s * r.z}));
  std::vector<V> next;
  std::vector<int> side;
  std::vector<double> value;
  for (const V& m : n) {
    side.assign(poly.size(), 0);
    value.assign(poly.size(), 0);
    bool pos = false, neg = false;
    for (std::size_t k = 0; k < poly.size(); ++k) {
      value[k] = dot_d(m, poly[k]);
      side[k] = value[k] > 1e-9 ? 1 : (value[k] < -1e-9 ? -1 : 0);
      pos |= side[k] == 1;
      neg |= side[k] == -1;
    }
    if (!neg) continue;
    if (!pos) return std::nullopt;  // the cone collapses onto m's plane
    next.clear();
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const std::size_t j = k + 1 == poly.size() ? 0 : k + 1;
      if (side[k] >= 0) next.push_back(poly[k]);
      if (side[k] * side[j] == -1) {
        const double wa = std::abs(value[k]), wb = std::abs(value[j]);
        next.push_back(unit_or_zero({wa * poly[j].x + wb * poly[k].x, wa * poly[j].y + wb * poly[k].y,
                                     wa * poly[j].z + wb * poly[k].z}));
      }
    }
    poly.swap(next);
    if (poly.size() < 3) return std::nullopt;
  }
  // Near-duplicates (a ray within 1e-9 of a cut) once, as by pairs.
  std::vector<V> rays;
  for (const V& d : poly) {
    bool known = d.x == 0 && d.y == 0 && d.z == 0;
    for (std::size_t k = 0; k < rays.size() && !known; ++k)
      known = std::abs(rays[k].x - d.x) + std::abs(rays[k].y - d.y) + std::abs(rays[k].z - d.z) < 1e-9;
    if (!known) rays.push_back(d);
  }
  return rays;
}

std::vector<V> unit_normals(const std::vector<V>& normals) {
  std::vector<V> n;
  n.reserve(normals.size());
  for (const V& k : normals) n.push_back(unit_or_zero(k));
  return n;
}

}  // namespace

std::vector<Vec3T<double>> approximate_cone_rays(const std::vector<Vec3T<double>>& normals, bool* by_clipping) {
  const std::vector<V> n = unit_normals(normals);
  std::optional<std::vector<V>> rays = rays_by_clipping(n);
  if (by_clipping) *by_clipping = rays.has_value();
  if (rays) return *rays;
  return rays_by_pairs(n);
}

std::vector<Vec3T<double>> approximate_cone_rays_by_pairs(const std::vector<Vec3T<double>>& normals) {
  return rays_by_pairs(unit_normals(normals));
}

namespace {

// The same judged in doubles: each cone's rays (approximate_cone_rays), then the span
// facts of those directions in doubles. A guess that steers the margins' search, never
// a verdict: every answer the search returns is decided exactly.
bool property_probably_holds(const std::vector<std::vector<Vec3T<double>>>& normals, DesignProperty property) {
  std::vector<V> directions;
  for (const std::vector<V>& cone : normals)
    for (const V& r : approximate_cone_rays(cone)) directions.push_back(r);
  if (directions.empty()) return false;
  const SpanFacts f = span_facts(directions);
  return property == DesignProperty::kControllable ? f.rotation_pair : f.spans_rotating_plane;
}

// cof_robust_constraints' normals for every contact of the set, computed in doubles
// from the nominal regions for squares of any half-width: the COF margin's guess,
// which would otherwise build every trial square's constraints exactly.
class CofNormalsInDoubles {
 public:
  CofNormalsInDoubles(const Case& c, const std::vector<ContactStable>& nominal, const std::vector<std::size_t>& contacts) {
    for (const Vec2& x : c.slider.support().vertices) {
      const double px = to_double(x.x), py = to_double(x.y);
      support_.push_back({px, py});
      const double q = px * px + py * py;
      if (q > far2_) {
        far2_ = q;
        far_ = {px, py};
      }
    }
    for (std::size_t i : contacts) {
      Contact k;
      const StableRegion& r = *nominal.at(i).region;
      for (const StableConstraint& con : r.constraints)
        if (friction_source(con.source)) k.friction.push_back({to_double(con.normal.x), to_double(con.normal.y), to_double(con.normal.z)});
      for (const StableBand& band : r.bands)
        if (!friction_source(band.source))
          k.ends.push_back({{to_double(band.normal.x), to_double(band.normal.y)}, band.ccw_on_high_side ? 1.0 : -1.0});
      contacts_.push_back(std::move(k));
    }
  }

  // The normals for the square of half-width eps, in the order of cof_robust_constraints.
  std::vector<std::vector<Vec3T<double>>> operator()(double eps) const {
    const std::array<Vec2T<double>, 4> corners{{{eps, eps}, {-eps, eps}, {-eps, -eps}, {eps, -eps}}};
    std::array<double, 4> tip_max, e2, far_dot_e;
    for (std::size_t k = 0; k < 4; ++k) {
      const Vec2T<double>& e = corners[k];
      double best = -HUGE_VAL;
      for (const Vec2T<double>& x : support_) best = std::max(best, x.x * x.x + x.y * x.y - 2 * (x.x * e.x + x.y * e.y));
      tip_max[k] = best;
      e2[k] = e.x * e.x + e.y * e.y;
      far_dot_e[k] = far_.x * e.x + far_.y * e.y;
    }
    std::vector<std::vector<Vec3T<double>>> out;
    for (const Contact& k : contacts_) {
      std::vector<Vec3T<double>> n = k.friction;
      for (const End& end : k.ends)
        cof_end_point_normals(end.p.x, end.p.y, end.s, corners, tip_max, e2, far2_, far_dot_e,
                              [&](double x, double y, double w, bool) { n.push_back({x, y, w}); });
      out.push_back(std::move(n));
    }
    return out;
  }

 private:
  struct End {
    Vec2T<double> p;
    double s;
  };
  struct Contact {
    std::vector<Vec3T<double>> friction;
    std::vector<End> ends;
  };
  std::vector<Vec2T<double>> support_;
  Vec2T<double> far_{0, 0};
  double far2_ = -1;
  std::vector<Contact> contacts_;
};

// friction_robust_constraints' normals for every contact of the set, in doubles, for
// any delta: the friction margin's guess. The friction bands at mu - delta come from
// the same kernel in doubles (geometry/cone_kernel.h).
class FrictionNormalsInDoubles {
 public:
  FrictionNormalsInDoubles(const Case& c, const std::vector<ContactStable>& nominal,
                           const std::vector<std::size_t>& contacts)
      : mu_(to_double(c.mu)) {
    for (const Vec2& x : c.slider.support().vertices) support_.push_back(from_rational<double>(x));
    for (std::size_t i : contacts) {
      const StableRegion& r = *nominal.at(i).region;
      Contact k;
      for (const StableConstraint& con : r.constraints) k.nominal.push_back(from_rational<double>(con.normal));
      k.in.support = &support_;
      k.in.r2 = to_double(r.r2);
      k.in.a = from_rational<double>(r.contact.a);
      k.in.b = from_rational<double>(r.contact.b);
      k.in.normal = from_rational<double>(r.contact.normal);
      contacts_.push_back(std::move(k));
    }
  }

  std::vector<std::vector<Vec3T<double>>> operator()(double delta) const {
    std::vector<std::vector<Vec3T<double>>> out;
    for (const Contact& k : contacts_) {
      std::vector<Vec3T<double>> n = k.nominal;
      if (delta != 0) {
        StableInputT<double> in = k.in;
        in.mu = mu_ - delta;
        const std::array<BandT<double>, 4> bands = stable_bands(in);
        for (std::size_t b = 0; b < 2; ++b)  // friction right and left
          for (const Vec3T<double>& h : band_halfspace_normals(bands[b])) n.push_back(h);
      }
      out.push_back(std::move(n));
    }
    return out;
  }

 private:
  struct Contact {
    std::vector<Vec3T<double>> nominal;
    StableInputT<double> in;
  };
  double mu_;
  std::vector<Vec2T<double>> support_;
  std::vector<Contact> contacts_;
};

// The largest k < 2^bits with holds(k) for a predicate that holds at 0 and is
// monotone (true up to some index, false beyond), as plain bisection finds it with
// `bits` exact evaluations. The bisection runs on `guess` instead, and only its
// answer is decided exactly: holds(k) and not holds(k + 1) (k + 1 = 2^bits needs no
// test) settle k by monotonicity. When the guess was wrong the exact bisection runs.
// Two exact evaluations instead of `bits` when the guess is right.
template <class Exact, class Guess>
std::uint64_t largest_holding(int bits, Exact&& holds, Guess&& guess) {
  const std::uint64_t end = std::uint64_t{1} << bits;
  std::uint64_t lo = 0, hi = end;
  while (hi - lo > 1) {
    const std::uint64_t mid = lo + (hi - lo) / 2;
    (guess(mid) ? lo : hi) = mid;
  }
  if ((lo == 0 || holds(lo)) && (lo + 1 == end || !holds(lo + 1))) return lo;
  lo = 0;
  hi = end;
  while (hi - lo > 1) {
    const std::uint64_t mid = lo + (hi - lo) / 2;
    (holds(mid) ? lo : hi) = mid;
  }
  return lo;
}

// Bits up to which largest_holding's indices fit; beyond, plain exact bisection.
constexpr int kGuidedBits = 62;

// x k / 2^bits for the search index k.
Rational grid_point(const Rational& x, std::uint64_t k, int bits) {
  Rational q(static_cast<unsigned long>(k));
  mpz_mul_2exp(mpq_denref(q.mpq()), mpq_denref(q.mpq()), static_cast<mp_bitcnt_t>(bits));
  mpq_canonicalize(q.mpq());
  return x * q;
}

// The set's contacts' regions, checked to be line contacts'.
const std::vector<ContactStable>& checked_regions(const Case& c, const std::vector<ContactStable>& stable,
                                                 const std::vector<std::size_t>& contacts) {
  for (std::size_t i : contacts)
    if (i >= stable.size() || !stable[i].region)
      throw std::invalid_argument("margin: contact '" + (i < c.contacts.size() ? c.contacts[i].id : std::to_string(i)) +
                                  "' is not a line contact");
  return stable;
}

}  // namespace

std::vector<ContactStable> robust_stable_cof(const Case& c, const Rational& eps,
                                             const std::vector<std::size_t>* only) {
  if (sign(eps) < 0) throw std::invalid_argument("robust_stable_cof: eps must be >= 0");
  if (sign(eps) > 0 && !(eps < cof_square_limit(c)))
    throw std::invalid_argument("robust_stable_cof: the COF square leaves the support region");
  std::vector<ContactStable> out = only ? analyze_stable(c, *only) : analyze_stable(c);
  if (sign(eps) == 0) return out;
  const CofSquare square(c, eps);
  for (ContactStable& cs : out)
    if (cs.region) set_constraints(&*cs.region, cof_robust_constraints(*cs.region, square));
  return out;
}

CofMargin cof_margin(const Case& c, const std::vector<std::size_t>& contacts, DesignProperty property, int bits) {
  return cof_margin(c, analyze_stable(c, contacts), contacts, property, bits);
}

CofMargin cof_margin(const Case& c, const std::vector<ContactStable>& stable, const std::vector<std::size_t>& contacts,
                     DesignProperty property, int bits) {
  const std::vector<ContactStable>& nominal = checked_regions(c, stable, contacts);
  auto normals = [&](const Rational& eps) {
    if (sign(eps) == 0) return robust_normals(nominal, contacts, [](const StableRegion& r) { return r.constraints; });
    const CofSquare square(c, eps);
    return robust_normals(nominal, contacts, [&](const StableRegion& r) { return cof_robust_constraints(r, square); });
  };
  auto holds = [&](const Rational& eps) { return property_holds(normals(eps), property); };
  if (!nominal_property_holds(nominal, contacts, property))
    throw std::invalid_argument("cof_margin: the property does not hold at the nominal COF");
  const Rational limit = cof_square_limit(c);
  // The robust set shrinks as the square grows, so the property is monotone in eps:
  // the margin is the largest eps = limit k / 2^bits where it holds, as bisection on
  // [0, limit] finds it.
  CofMargin m{Rational(0), limit};
  if (bits > 0 && bits <= kGuidedBits) {
    auto at = [&](std::uint64_t k) { return grid_point(limit, k, bits); };
    const CofNormalsInDoubles guess_normals(c, nominal, contacts);
    const std::uint64_t k = largest_holding(
        bits, [&](std::uint64_t j) { return holds(at(j)); },
        [&](std::uint64_t j) { return property_probably_holds(guess_normals(to_double(at(j))), property); });
    m.radius = at(k);
    m.upper = k + 1 == (std::uint64_t{1} << bits) ? limit : at(k + 1);
    return m;
  }
  for (int k = 0; k < bits; ++k) {
    const Rational mid = (m.radius + m.upper) / Rational(2);
    (holds(mid) ? m.radius : m.upper) = mid;
  }
  return m;
}

FrictionMargin friction_margin(const Case& c, const std::vector<std::size_t>& contacts, DesignProperty property,
                               int bits) {
  if (sign(c.mu) <= 0) throw std::invalid_argument("friction_margin: mu must be positive");
  return friction_margin(c, analyze_stable(c, contacts), contacts, property, bits);
}

FrictionMargin friction_margin(const Case& c, const std::vector<ContactStable>& stable,
                               const std::vector<std::size_t>& contacts, DesignProperty property, int bits) {
  if (sign(c.mu) <= 0) throw std::invalid_argument("friction_margin: mu must be positive");
  const std::vector<ContactStable>& nominal = checked_regions(c, stable, contacts);
  auto normals = [&](const Rational& delta) {
    return robust_normals(nominal, contacts,
                          [&](const StableRegion& r) { return friction_robust_constraints(c, r, delta); });
  };
  auto holds = [&](const Rational& delta) { return property_holds(normals(delta), property); };
  if (!nominal_property_holds(nominal, contacts, property))
    throw std::invalid_argument("friction_margin: the property does not hold at mu");
  // The robust set shrinks as delta grows, so the property is monotone in delta: the
  // margin is the largest delta = mu k / 2^bits where it holds (bisection's answer).
  FrictionMargin m{Rational(0), c.mu};
  if (holds(c.mu)) {
    m.delta = c.mu;
    return m;
  }
  if (bits > 0 && bits <= kGuidedBits) {
    auto at = [&](std::uint64_t k) { return grid_point(c.mu, k, bits); };
    const FrictionNormalsInDoubles guess_normals(c, nominal, contacts);
    const std::uint64_t k = largest_holding(
        bits, [&](std::uint64_t j) { return holds(at(j)); },
        [&](std::uint64_t j) { return property_probably_holds(guess_normals(to_double(at(j))), property); });
    m.delta = at(k);
    m.upper = k + 1 == (std::uint64_t{1} << bits) ? c.mu : at(k + 1);
    return m;
  }
  for (int k = 0; k < bits; ++k) {
    const Rational mid = (m.delta + m.upper) / Rational(2);
    (holds(mid) ? m.delta : m.upper) = mid;
  }
  return m;
}

}  // namespace pushcert
