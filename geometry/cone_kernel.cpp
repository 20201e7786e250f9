#include "geometry/cone_kernel.h"

#include <gmp.h>

namespace pushcert {

Bounded Bounded::From(const Rational& q) {
  if (pushcert::sign(q) == 0) return Exact(0.0);
  const double v = mpq_get_d(q.mpq());  // truncates: error below one ulp
  // Integers below 2^53 convert exactly.
  if (mpz_cmp_ui(mpq_denref(q.mpq()), 1) == 0 && mpz_sizeinbase(mpq_numref(q.mpq()), 2) <= 53) return Exact(v);
  return Bounded(v, std::fabs(v) * 0x1p-51 + DBL_MIN);
}

template <>
Rational from_rational<Rational>(const Rational& q) {
  return q;
}
template <>
double from_rational<double>(const Rational& q) {
  return to_double(q);
}
template <>
Bounded from_rational<Bounded>(const Rational& q) {
  return Bounded::From(q);
}

namespace {

// The kernel's innermost operations, inlined into the loops (GCC and Clang).
#define PUSHCERT_HOT inline __attribute__((always_inline))

template <class T>
PUSHCERT_HOT T dot2(const Vec2T<T>& a, const Vec2T<T>& b) {
  return a.x * b.x + a.y * b.y;
}
template <class T>
PUSHCERT_HOT Vec3T<T> cross3(const Vec3T<T>& a, const Vec3T<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T>
PUSHCERT_HOT T dot3(const Vec3T<T>& a, const Vec3T<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
// Sign of a . b: through T's arithmetic, or Bounded's dedicated predicate.
template <class T>
PUSHCERT_HOT int dot_sign(const Vec3T<T>& a, const Vec3T<T>& b) {
  return kernel_sign(dot3(a, b));
}
template <>
PUSHCERT_HOT int dot_sign<Bounded>(const Vec3T<Bounded>& a, const Vec3T<Bounded>& b) {
  const Bounded x[3] = {a.x, a.y, a.z}, y[3] = {b.x, b.y, b.z};
  return dot3_sign(x, y);
}
template <class T>
Vec3T<T> negate(const Vec3T<T>& a) {
  return {-a.x, -a.y, -a.z};
}

inline Rational kernel_min(const Rational& a, const Rational& b) { return a < b ? a : b; }
inline Rational kernel_max(const Rational& a, const Rational& b) { return a < b ? b : a; }
inline double kernel_min(double a, double b) { return a < b ? a : b; }
inline double kernel_max(double a, double b) { return a < b ? b : a; }
inline Bounded kernel_min(const Bounded& a, const Bounded& b) { return min(a, b); }
inline Bounded kernel_max(const Bounded& a, const Bounded& b) { return max(a, b); }

template <class T>
T exact_constant(long num, long den);
template <>
Rational exact_constant<Rational>(long num, long den) {
  return Rational(num, den);
}
template <>
double exact_constant<double>(long num, long den) {
  return static_cast<double>(num) / static_cast<double>(den);
}
template <>
Bounded exact_constant<Bounded>(long num, long den) {
  // Only used for 0 and 1/2, which are exact doubles.
  return Bounded::Exact(static_cast<double>(num) / static_cast<double>(den));
}

// Whether a vector is zero: 1 certainly nonzero, 0 certainly zero, kUncertainSign.
template <class T>
PUSHCERT_HOT int nonzero_status(const Vec3T<T>& v) {
  const int s[3] = {kernel_sign(v.x), kernel_sign(v.y), kernel_sign(v.z)};
  bool uncertain = false;
  for (int c : s) {
    if (c == 1 || c == -1) return 1;
    uncertain |= c == kUncertainSign;
  }
  return uncertain ? kUncertainSign : 0;
}

}  // namespace

template <class T>
std::array<BandT<T>, 4> stable_bands(const StableInputT<T>& in) {
  // Friction-cone edges right = n + mu J^T n, left = n - mu J^T n (geometry/contact.h).
  const Vec2T<T> t{in.mu * in.normal.y, -(in.mu * in.normal.x)};
  const Vec2T<T> right{in.normal.x + t.x, in.normal.y + t.y};
  const Vec2T<T> left{in.normal.x - t.x, in.normal.y - t.y};
  auto extent = [&](const Vec2T<T>& d, T* lo, T* hi) {
    const std::vector<Vec2T<T>>& s = *in.support;
    *lo = *hi = dot2(s.front(), d);
    for (std::size_t i = 1; i < s.size(); ++i) {
      const T x = dot2(s[i], d);
      *lo = kernel_min(*lo, x);
      *hi = kernel_max(*hi, x);
    }
  };
  std::array<BandT<T>, 4> bands;
  bands[0].d = right;
  extent(right, &bands[0].low, &bands[0].high);
  bands[0].ccw_on_high_side = false;
  bands[1].d = left;
  extent(left, &bands[1].low, &bands[1].high);
  bands[1].ccw_on_high_side = true;
  const T half = exact_constant<T>(1, 2);
  bands[2] = {in.a, -in.r2, half * dot2(in.a, in.a), true};
  bands[3] = {in.b, -in.r2, half * dot2(in.b, in.b), false};
  return bands;
}

template <class T>
std::array<Vec3T<T>, 2> band_halfspace_normals(const BandT<T>& band) {
  // psi(v) = d.y*vx - d.x*vy; "psi(v) - k*w >= 0" has the normal (d.y, -d.x, -k) and
  // "k*w - psi(v) >= 0" its negation.
  const Vec3T<T> low{band.d.y, -band.d.x, -band.low}, high{band.d.y, -band.d.x, -band.high};
  if (band.ccw_on_high_side) return {low, high};
  return {negate(low), negate(high)};
}

template <class T>
std::array<Vec3T<T>, 8> stable_halfspace_normals(const std::array<BandT<T>, 4>& bands) {
  std::array<Vec3T<T>, 8> n;
  for (std::size_t k = 0; k < 4; ++k) {
    const std::array<Vec3T<T>, 2> h = band_halfspace_normals(bands[k]);
    n[2 * k] = h[0];
    n[2 * k + 1] = h[1];
  }
  return n;
}

template <class T>
bool stable_cone_rays(const std::array<Vec3T<T>, 8>& a, std::vector<Vec3T<T>>* rays,
                      std::vector<RaySource>* sources) {
  const std::size_t start = rays->size(), start_sources = sources ? sources->size() : 0;
  for (std::size_t i = 0; i < 8; ++i) {
    for (std::size_t j = i + 1; j < 8; ++j) {
      Vec3T<T> u = cross3(a[i], a[j]);
      // The two half-spaces of one band share their psi part: their cross product
      // is (high - low) (d.x, d.y, 0), a translation.
      if (j == i + 1 && i % 2 == 0) u.z = exact_constant<T>(0, 1);
      bool pos = false, neg = false, uncertain = false;
      for (std::size_t k = 0; k < 8 && !(pos && neg); ++k) {
        if (k == i || k == j) continue;
        const int s = dot_sign(a[k], u);
        pos |= s == 1;
        neg |= s == -1;
        uncertain |= s == kUncertainSign;
      }
      if (pos && neg) continue;
      const int nz = nonzero_status(u);
      if (uncertain || nz == kUncertainSign) {
        rays->resize(start);
        if (sources) sources->resize(start_sources);
        return false;
      }
      if (nz == 0) continue;
      if (!neg) rays->push_back(u);
      if (!pos) rays->push_back(negate(u));
      if (sources && !neg) sources->push_back({i, j, false});
      if (sources && !pos) sources->push_back({i, j, true});
    }
  }
  return true;
}

template <class T>
SpanFacts span_facts(const std::vector<Vec3T<T>>& g, const ExactGenerators* exact,
                     const std::vector<GeneratorPlanes>* planes) {
  SpanFacts f;
  const std::size_t n = g.size();
  const bool refine = exact != nullptr;
  // Each sign is taken from T and, when T cannot decide it and exact generators are
  // given, recomputed from them in rationals. A facet candidate remembers its pair.
  struct Facet {
    std::size_t i, j;
    bool negated;
    Vec3T<T> u;
  };
  auto exact_cross = [&](std::size_t i, std::size_t j) { return cross3((*exact)(i), (*exact)(j)); };
  auto exact_facet = [&](const Facet& x) {
    const Vec3T<Rational> u = exact_cross(x.i, x.j);
    return x.negated ? negate(u) : u;
  };
  auto refined = [&](int s, auto&& exact_sign) { return (s == kUncertainSign && refine) ? exact_sign() : s; };
  auto cross_status = [&](std::size_t i, std::size_t j) {
    return refined(nonzero_status(cross3(g[i], g[j])), [&] { return nonzero_status(exact_cross(i, j)); });
  };
  auto on_common_plane = [&](std::size_t k, std::size_t i, std::size_t j) {
    if (!planes) return false;
    for (int p : (*planes)[k])
      if (p >= 0 && ((*planes)[i][0] == p || (*planes)[i][1] == p) && ((*planes)[j][0] == p || (*planes)[j][1] == p))
        return true;
    return false;
  };
  // sign of g_k . (g_i x g_j), with u = g_i x g_j in T
  auto det_sign = [&](std::size_t k, std::size_t i, std::size_t j, const Vec3T<T>& u) {
    if (on_common_plane(k, i, j)) return 0;
    return refined(dot_sign(g[k], u), [&] { return sign(dot3((*exact)(k), exact_cross(i, j))); });
  };

  // Prop. 2's pair: a rotation and a generator not parallel to it. If the first
  // rotation is parallel to every generator, so is every other rotation.
  std::size_t rot = n;
  bool z_uncertain = false;
  for (std::size_t i = 0; i < n && rot == n; ++i) {
    const int s = refined(kernel_sign(g[i].z), [&] { return sign((*exact)(i).z); });
    if (s == kUncertainSign) z_uncertain = true;
    else if (s != 0) rot = i;
  }
  if (rot == n) {
    if (z_uncertain) return f;  // undecided
  } else {
    f.has_rotation = true;
    bool uncertain = false;
    for (std::size_t o = 0; o < n && !f.rotation_pair; ++o) {
      if (o == rot) continue;
      const int nz = cross_status(rot, o);
      f.rotation_pair = nz == 1;
      uncertain |= nz == kUncertainSign;
    }
    if (!f.rotation_pair && uncertain) return f;
  }

  // Prop. 4: the lineality space L of cone(g) has dimension 3, or dimension 2 and is
  // not the plane w = 0. The facets of the dual cone are the feasible +-(g_i x g_j).
  bool rank3 = false, uncertain = false;
  std::vector<Facet> facets;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const Vec3T<T> u = cross3(g[i], g[j]);
      // A generator parallel to g_i gives no facet: decide that first, exactly if
      // need be (duplicate rays of two contacts are common).
      const int nz = refined(nonzero_status(u), [&] { return nonzero_status(exact_cross(i, j)); });
      if (nz == 0) continue;
      bool pos = false, neg = false, unsure = false;
      for (std::size_t k = 0; k < n && !(pos && neg); ++k) {
        if (k == i || k == j) continue;
        const int s = det_sign(k, i, j, u);
        pos |= s == 1;
        neg |= s == -1;
        unsure |= s == kUncertainSign;
      }
      rank3 |= pos || neg;
      if (pos && neg) continue;
      if (unsure || nz == kUncertainSign) {
        uncertain = true;
        continue;
      }
      if (!neg) facets.push_back({i, j, false, u});
      if (!pos) facets.push_back({i, j, true, negate(u)});
    }
  }
  if (rank3) {
    // Dual facets of rank >= 2 leave L at most a line, whatever the undecided pairs add.
    bool parallel = true, parallel_uncertain = false;
    for (std::size_t m = 1; m < facets.size() && parallel; ++m) {
      const int nz = refined(nonzero_status(cross3(facets[0].u, facets[m].u)),
                             [&] { return nonzero_status(cross3(exact_facet(facets[0]), exact_facet(facets[m]))); });
      if (nz == 1) parallel = false;
      parallel_uncertain |= nz == kUncertainSign;
    }
    if (!parallel) {
      f.decided = true;
      return f;
    }
    if (uncertain || parallel_uncertain) return f;
    if (facets.empty()) {
      f.spans_rotating_plane = true;  // cone(g) is all of R^3
    } else {
      const int sx = refined(kernel_sign(facets[0].u.x), [&] { return sign(exact_facet(facets[0]).x); });
      const int sy = refined(kernel_sign(facets[0].u.y), [&] { return sign(exact_facet(facets[0]).y); });
      if (sx == 1 || sx == -1 || sy == 1 || sy == -1) f.spans_rotating_plane = true;
      else if (sx == kUncertainSign || sy == kUncertainSign) return f;
    }
    f.decided = true;
    return f;
  }
  if (uncertain) return f;
  // Every triple is coplanar: rank <= 2. L is a plane only when g positively spans
  // its plane: every generator has generators strictly on both of its sides.
  std::size_t pi = n, pj = n;
  for (std::size_t i = 0; i < n && pi == n; ++i)
    for (std::size_t j = i + 1; j < n && pi == n; ++j) {
      const int nz = cross_status(i, j);
      if (nz == kUncertainSign) return f;
      if (nz == 1) pi = i, pj = j;
    }
  if (pi == n) {
    f.decided = true;  // rank <= 1: L is at most a line
    return f;
  }
  const Vec3T<T> p = cross3(g[pi], g[pj]);
  for (std::size_t i = 0; i < n; ++i) {
    bool pos = false, neg = false, unsure = false;
    for (std::size_t k = 0; k < n && !(pos && neg); ++k) {
      if (k == i) continue;
      const int s = refined(kernel_sign(dot3(p, cross3(g[i], g[k]))),
                            [&] { return sign(dot3(exact_cross(pi, pj), exact_cross(i, k))); });
      pos |= s == 1;
      neg |= s == -1;
      unsure |= s == kUncertainSign;
    }
    if (pos && neg) continue;
    if (unsure) return f;
    f.decided = true;  // g lies in a closed half-plane: L is at most a line
    return f;
  }
  const int sx = refined(kernel_sign(p.x), [&] { return sign(exact_cross(pi, pj).x); });
  const int sy = refined(kernel_sign(p.y), [&] { return sign(exact_cross(pi, pj).y); });
  if (sx == 1 || sx == -1 || sy == 1 || sy == -1) f.spans_rotating_plane = true;
  else if (sx == kUncertainSign || sy == kUncertainSign) return f;
  f.decided = true;
  return f;
}

#undef PUSHCERT_HOT

#define PUSHCERT_CONE_KERNEL(T)                                                               \
  template std::array<BandT<T>, 4> stable_bands<T>(const StableInputT<T>&);                   \
  template std::array<Vec3T<T>, 2> band_halfspace_normals<T>(const BandT<T>&);                \
  template std::array<Vec3T<T>, 8> stable_halfspace_normals<T>(const std::array<BandT<T>, 4>&); \
  template bool stable_cone_rays<T>(const std::array<Vec3T<T>, 8>&, std::vector<Vec3T<T>>*,             \
                                    std::vector<RaySource>*);                                    \
  template SpanFacts span_facts<T>(const std::vector<Vec3T<T>>&, const ExactGenerators*,                  \
                                   const std::vector<GeneratorPlanes>*);
PUSHCERT_CONE_KERNEL(Rational)
PUSHCERT_CONE_KERNEL(Bounded)
PUSHCERT_CONE_KERNEL(double)
#undef PUSHCERT_CONE_KERNEL

}  // namespace pushcert
