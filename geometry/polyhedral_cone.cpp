#include "geometry/polyhedral_cone.h"

#include "geometry/approx_vec.h"

#include <gmp.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>
#include <stdexcept>

namespace pushcert {

namespace {

void sort_unique(std::vector<Vec3>* v) {
  std::sort(v->begin(), v->end(), lex_less);
  v->erase(std::unique(v->begin(), v->end()), v->end());
}

std::vector<Vec3> nonzero(const std::vector<Vec3>& in) {
  std::vector<Vec3> out;
  for (const Vec3& a : in)
    if (!is_zero(a)) out.push_back(a);
  return out;
}

// A filtered determinant sign (geometry/approx_vec.h), exact where the filter abstains.
using Approx = ApproxVec;
Approx approx(const Vec3& v) { return approx_vec(v); }

int det_sign(const Approx& a, const Approx& b, const Approx& c, const Vec3& ea, const Vec3& eb, const Vec3& ec) {
  const int s = filtered_det_sign(a, b, c);
  return s == kFilterUndecided ? sign(det(ea, eb, ec)) : s;
}

// The second stage: primitive integer forms below 2^41 give exact determinants in
// 128-bit integers (geometry/exact.h); larger ones go to GMP.
struct WideVec {
  Wide x, y, z;
  bool usable;
};

// The 128-bit form of an integer vector (a positive multiple of v when v has
// denominators: its primitive form), if its components are small enough.
WideVec wide(const Vec3& v) {
  Wide c[3] = {0, 0, 0};
  const bool usable = to_wide(is_integral(v) ? v : primitive(v), c);
  return WideVec{c[0], c[1], c[2], usable};
}

int wide_det_sign(const WideVec& a, const WideVec& b, const WideVec& c) {
  const Wide d = a.x * (b.y * c.z - b.z * c.y) + a.y * (b.z * c.x - b.x * c.z) + a.z * (b.x * c.y - b.y * c.x);
  return d > 0 ? 1 : (d < 0 ? -1 : 0);
}

}  // namespace

std::vector<Vec3> pairwise_feasible_crosses(const std::vector<Vec3>& a_in) {
  const std::vector<Vec3> a = nonzero(a_in);
  std::vector<Approx> d;
  std::vector<WideVec> w;
  std::vector<Vec3> integer;  // the primitive forms: their crosses are integer arithmetic
  for (const Vec3& v : a) {
    d.push_back(approx(v));
    integer.push_back(primitive(v));
    w.push_back(wide(integer.back()));
  }
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = i + 1; j < a.size(); ++j) {
      // The sign of a_k . (a_i x a_j) = det(a_k, a_i, a_j) for every k decides both
      // candidates +-(a_i x a_j) at once.
      bool any_pos = false, any_neg = false;
      for (std::size_t k = 0; k < a.size() && !(any_pos && any_neg); ++k) {
        if (k == i || k == j) continue;
        const int sgn = (w[k].usable && w[i].usable && w[j].usable) ? wide_det_sign(w[k], w[i], w[j])
                                                                      : det_sign(d[k], d[i], d[j], a[k], a[i], a[j]);
        any_pos |= sgn > 0;
        any_neg |= sgn < 0;
      }
      if (any_pos && any_neg) continue;
      const Vec3 u = primitive_cross(integer[i], integer[j]);
      if (is_zero(u)) continue;
      if (!any_neg) out.push_back(u);
      if (!any_pos) out.push_back(-u);
    }
  }
  sort_unique(&out);
  return out;
}

namespace {

// Extreme rays of { v : a . v >= 0 }, given that the normals have rank 3 (so the cone
// is pointed). A ray is extreme iff it is feasible and tight at two independent
// constraints, so every extreme ray is +-(a_i x a_j) for some pair.
std::vector<Vec3> rays_of_pointed(const std::vector<Vec3>& a) { return pairwise_feasible_crosses(a); }

// Above this many half-spaces the cone is built by clipping rather than by pairs.
constexpr std::size_t kPairwiseMost = 12;

// Extreme rays of { v : a . v >= 0 } for normals of rank 3, in O(k r) for k normals and
// r rays instead of O(k^3): a simplicial cone of three independent normals, cut by each
// normal in turn. The cone's rays are kept in cyclic order (a convex polygon on the
// sphere); a cut keeps the rays on the closed positive side and adds, on each edge
// whose ends lie strictly on opposite sides, the ray where the plane crosses it
// (Sutherland-Hodgman). Every ray kept is extreme, so the result is the set of extreme
// rays that the pairwise method finds; SetRays puts it in canonical order.
std::vector<Vec3> rays_by_clipping(const std::vector<Vec3>& a_in) {
  // The primitive forms cut out the same cone, and integer dot products are cheaper.
  std::vector<Vec3> a;
  a.reserve(a_in.size());
  for (const Vec3& n : a_in) a.push_back(primitive(n));
  // Three independent normals (rank 3 is a precondition).
  std::size_t i0 = 0, i1 = 0, i2 = 0;
  bool found = false;
  for (std::size_t j = 1; j < a.size() && !found; ++j) {
    if (parallel(a[0], a[j])) continue;
    const Approx a0 = approx(a[0]), aj = approx(a[j]);
    for (std::size_t l = j + 1; l < a.size() && !found; ++l)
      if (det_sign(a0, aj, approx(a[l]), a[0], a[j], a[l]) != 0) {
        i1 = j;
        i2 = l;
        found = true;
      }
  }
  if (!found) throw std::logic_error("rays_by_clipping: the normals do not have rank 3");
  std::vector<Vec3> poly = pairwise_feasible_crosses({a[i0], a[i1], a[i2]});  // 3 rays: any order is cyclic
  std::vector<Approx> poly_approx;
  for (const Vec3& r : poly) poly_approx.push_back(approx(r));
  std::vector<Approx> a_approx;
  for (const Vec3& n : a) a_approx.push_back(approx(n));
  auto on_plane = [&](std::size_t i, std::size_t k) {
    const int f = filtered_dot_sign(a_approx[i], poly_approx[k]);
    return f == kFilterUndecided && sign(dot(a[i], poly[k])) == 0;
  };
  // edge[k]: the index of a normal whose plane holds the edge from ray k to ray k + 1,
  // while the polygon has at least three rays (kUnknown after it degenerates). The
  // crossing on an edge is then the cross of two primitive normals, integers of half
  // the size of the combination of the two rays.
  constexpr std::size_t kUnknown = static_cast<std::size_t>(-1);
  std::vector<std::size_t> edge(poly.size(), kUnknown);
  for (std::size_t k = 0; k < poly.size(); ++k)
    for (std::size_t i : {i0, i1, i2})
      if (on_plane(i, k) && on_plane(i, (k + 1) % poly.size())) edge[k] = i;
  std::vector<int> side;
  std::vector<Vec3> next;
  std::vector<Approx> next_approx;
  std::vector<std::size_t> next_edge;
  for (std::size_t ni = 0; ni < a.size(); ++ni) {
    if (poly.empty()) break;
    const Vec3& n = a[ni];
    const Approx& an = a_approx[ni];
    side.resize(poly.size());
    bool any_negative = false;
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const int f = filtered_dot_sign(an, poly_approx[k]);
      side[k] = f == kFilterUndecided ? sign(dot(n, poly[k])) : f;
      any_negative |= side[k] < 0;
    }
    if (!any_negative) continue;
    next.clear();
    next_approx.clear();
    next_edge.clear();
    auto add = [&](const Vec3& r, const Approx& ar, std::size_t outgoing) {
      if (!next.empty() && next.back() == r) return;  // a 2-ray wedge meets its one edge twice
      next.push_back(r);
      next_approx.push_back(ar);
      next_edge.push_back(outgoing);
    };
    const std::size_t m = poly.size();
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t l = (k + 1) % m;
      // A kept ray on the plane whose successor is cut goes on along the plane.
      if (side[k] >= 0) add(poly[k], poly_approx[k], side[k] == 0 && side[l] < 0 ? ni : edge[k]);
      if (m > 1 && side[k] * side[l] < 0) {
        Vec3 x;
        if (m >= 3 && edge[k] != kUnknown) {
          // On both planes: +-(n x e), the sign that lies between ray k and ray l, i.e.
          // turns from ray k about e the way ray l does.
          const Vec3& e = a[edge[k]];
          x = primitive_cross(n, e);
          const Approx ax = approx(x);
          const int way_l = det_sign(a_approx[edge[k]], poly_approx[k], poly_approx[l], e, poly[k], poly[l]);
          const int way_x = det_sign(a_approx[edge[k]], poly_approx[k], ax, e, poly[k], x);
          if (way_x != way_l) x = -x;
        } else {
          // |n . r_k| r_l + |n . r_l| r_k: on the plane, strictly between the two.
          Rational dk = dot(n, poly[k]), dl = dot(n, poly[l]);
          if (sign(dk) < 0) dk = -dk;
          if (sign(dl) < 0) dl = -dl;
          x = primitive(dk * poly[l] + dl * poly[k]);
        }
        // Leaving the half-space the boundary follows the plane; entering, the edge.
        add(x, approx(x), side[k] > 0 ? ni : edge[k]);
      }
    }
    if (next.size() > 1 && next.front() == next.back()) {
      next.pop_back();
      next_approx.pop_back();
      next_edge.pop_back();
    }
    if (next.size() < 3) std::fill(next_edge.begin(), next_edge.end(), kUnknown);
    poly.swap(next);
    poly_approx.swap(next_approx);
    edge.swap(next_edge);
  }
  return poly;
}

// Any nonzero vector orthogonal to the nonzero vector r.
Vec3 some_orthogonal(const Vec3& r) {
  const Vec3 candidates[3] = {{Rational(1), Rational(0), Rational(0)},
                              {Rational(0), Rational(1), Rational(0)},
                              {Rational(0), Rational(0), Rational(1)}};
  for (const Vec3& e : candidates) {
    const Vec3 u = cross(r, e);
    if (!is_zero(u)) return u;
  }
  throw std::logic_error("some_orthogonal: zero vector");
}

}  // namespace

int rank(const std::vector<Vec3>& vectors) {
  const Vec3* first = nullptr;
  for (const Vec3& v : vectors)
    if (!is_zero(v)) {
      first = &v;
      break;
    }
  if (!first) return 0;
  const Vec3* second = nullptr;
  for (const Vec3& v : vectors)
    if (&v != first && !parallel(*first, v)) {
      second = &v;
      break;
    }
  if (!second) return 1;
  const Approx af = approx(*first), as = approx(*second);
  for (const Vec3& v : vectors)
    if (&v != first && &v != second && det_sign(af, as, approx(v), *first, *second, v) != 0) return 3;
  return 2;
}

PolyhedralCone PolyhedralCone::FromHalfspaces(const std::vector<Vec3>& normals) {
  const std::vector<Vec3> a = nonzero(normals);
  if (rank(a) < 3)
    throw std::invalid_argument("PolyhedralCone: the half-spaces contain a line (cone not pointed)");
  PolyhedralCone cone;
  cone.SetRays(a.size() > kPairwiseMost ? rays_by_clipping(a) : rays_of_pointed(a));
  return cone;
}

PolyhedralCone PolyhedralCone::FromGenerators(const std::vector<Vec3>& generators) {
  std::vector<Vec3> g = nonzero(generators);
  for (Vec3& v : g) v = primitive(v);
  sort_unique(&g);
  const int r = rank(g);
  PolyhedralCone cone;
  if (r == 0) return cone;
  if (r == 1) {
    if (g.size() > 1) throw std::invalid_argument("PolyhedralCone: generators contain a line");
    cone.SetRays(g);
    return cone;
  }
  if (r == 2) {
    // The plane normal p; a generator bounds the planar wedge when all others lie on
    // one side of it within the plane.
    Vec3 p;
    for (std::size_t i = 0; i < g.size() && is_zero(p); ++i)
      for (std::size_t j = i + 1; j < g.size() && is_zero(p); ++j) p = cross(g[i], g[j]);
    std::vector<Vec3> bounding;
    for (const Vec3& gi : g) {
      const Vec3 q = cross(p, gi);
      bool pos = true, neg = true;
      for (const Vec3& h : g) {
        const int s = sign(dot(q, h));
        if (s < 0) pos = false;
        if (s > 0) neg = false;
      }
      if (pos || neg) bounding.push_back(gi);
    }
    if (bounding.size() != 2 || bounding[0] == -bounding[1])
      throw std::invalid_argument("PolyhedralCone: generators contain a line");
    const Vec3& r1 = bounding[0];
    const Vec3& r2 = bounding[1];
    const Rational d = dot(cross(r1, r2), p);
    for (const Vec3& h : g) {
      if (sign(dot(cross(h, r2), p)) * sign(d) < 0 || sign(dot(cross(r1, h), p)) * sign(d) < 0)
        throw std::invalid_argument("PolyhedralCone: generators contain a line");
    }
    cone.SetRays(bounding);
    return cone;
  }
  // Rank 3: facets are planes through two generators with all generators on one side.
  const std::vector<Vec3> facets = pairwise_feasible_crosses(g);
  if (rank(facets) < 3) throw std::invalid_argument("PolyhedralCone: generators contain a line");
  // The extreme rays are generators (primitive and distinct here), and a generator is
  // extreme iff it lies on two independent facets: no crosses of the facets needed.
  std::vector<Approx> facet_approx;
  for (const Vec3& f : facets) facet_approx.push_back(approx(f));
  std::vector<Vec3> rays;
  for (const Vec3& v : g) {
    const Approx av = approx(v);
    std::vector<Vec3> tight;
    for (std::size_t k = 0; k < facets.size(); ++k) {
      const int f = filtered_dot_sign(facet_approx[k], av);
      if (f == kFilterUndecided && sign(dot(facets[k], v)) == 0) tight.push_back(facets[k]);
    }
    if (rank(tight) >= 2) rays.push_back(v);
  }
  cone.SetRays(std::move(rays));
  return cone;
}

void PolyhedralCone::SetRays(std::vector<Vec3> rays) {
  for (Vec3& r : rays) r = primitive(r);
  sort_unique(&rays);
  dimension_ = rank(rays);
  halfspaces_.clear();
  if (dimension_ == 3) {
    Vec3 s;  // interior point: the sum of the extreme rays
    for (const Vec3& r : rays) s = s + r;
    const Vec3 r0 = rays.front();  // lexicographically smallest
    // Half of the turn around s that a ray lies in, measured from r0: 0 for r0 itself,
    // 1 for angles in (0, pi), 2 for pi, 3 for (pi, 2pi).
    const Approx as = approx(s), a0 = approx(r0);
    // Each ray's doubles and half computed once, then the rays sorted by index.
    std::vector<Approx> ar;
    std::vector<int> half;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      ar.push_back(approx(rays[i]));
      if (i == 0) {
        half.push_back(0);  // r0 itself
        continue;
      }
      const int o = det_sign(as, a0, ar[i], s, r0, rays[i]);
      half.push_back(o > 0 ? 1 : (o == 0 ? 2 : 3));
    }
    std::vector<std::size_t> order(rays.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      if (half[a] != half[b]) return half[a] < half[b];
      return det_sign(as, ar[a], ar[b], s, rays[a], rays[b]) > 0;
    });
    std::vector<Vec3> sorted;
    sorted.reserve(rays.size());
    for (std::size_t i : order) sorted.push_back(std::move(rays[i]));
    rays = std::move(sorted);
    for (std::size_t i = 0; i < rays.size(); ++i)
      halfspaces_.push_back(primitive_cross(rays[i], rays[(i + 1) % rays.size()]));
  } else if (dimension_ == 2) {
    const Vec3 p = primitive(cross(rays[0], rays[1]));
    halfspaces_.push_back(p);
    halfspaces_.push_back(-p);
    Vec3 n1 = cross(p, rays[0]);
    if (sign(dot(n1, rays[1])) < 0) n1 = -n1;
    Vec3 n2 = cross(p, rays[1]);
    if (sign(dot(n2, rays[0])) < 0) n2 = -n2;
    halfspaces_.push_back(primitive(n1));
    halfspaces_.push_back(primitive(n2));
  } else if (dimension_ == 1) {
    const Vec3& r = rays[0];
    const Vec3 u1 = primitive(some_orthogonal(r));
    const Vec3 u2 = primitive(cross(r, u1));
    halfspaces_ = {u1, -u1, u2, -u2, r};
  } else {
    const Rational one(1), zero(0);
    halfspaces_ = {{one, zero, zero}, {zero, one, zero}, {zero, zero, one}, {-one, -one, -one}};
  }
  rays_ = std::move(rays);
}

bool PolyhedralCone::contains(const Vec3& v) const {
  for (const Vec3& n : halfspaces_)
    if (sign(dot(n, v)) < 0) return false;
  return true;
}

bool PolyhedralCone::contains_in_interior(const Vec3& v) const {
  if (dimension_ < 3) return false;
  for (const Vec3& n : halfspaces_)
    if (sign(dot(n, v)) <= 0) return false;
  return true;
}

namespace {

// For a full-dimensional cone with extreme rays `rays`: the irredundant half-spaces
// among `keep` are its facets, those tight at two independent extreme rays; of equal
// normals the first is kept. (The removal in irredundant_halfspaces gives the same
// result, more slowly.)
std::vector<std::size_t> facet_indices(const std::vector<Vec3>& normals, const std::vector<std::size_t>& keep,
                                       const std::vector<Vec3>& rays) {
  std::vector<std::size_t> facets;
  std::vector<Vec3> seen;
  for (std::size_t i : keep) {
    std::vector<Vec3> tight;
    for (const Vec3& r : rays)
      if (sign(dot(normals[i], r)) == 0) tight.push_back(r);
    if (rank(tight) < 2) continue;
    const Vec3 p = primitive(normals[i]);
    if (std::find(seen.begin(), seen.end(), p) != seen.end()) continue;
    seen.push_back(p);
    facets.push_back(i);
  }
  return facets;
}

}  // namespace

std::vector<std::size_t> irredundant_halfspaces(const std::vector<Vec3>& normals, const PolyhedralCone& cone) {
  if (cone.dimension() != 3) return irredundant_halfspaces(normals);
  // A normal of a 3-dimensional cone is tight at two independent rays iff its plane is
  // a facet's, and then its primitive form is that facet's normal: what facet_indices
  // finds, by lookup among the cone's facets.
  std::vector<std::size_t> facets;
  std::vector<bool> taken(cone.halfspaces().size(), false);
  for (std::size_t i = 0; i < normals.size(); ++i) {
    if (is_zero(normals[i])) continue;
    const Vec3 p = primitive(normals[i]);
    for (std::size_t f = 0; f < cone.halfspaces().size(); ++f)
      if (!taken[f] && cone.halfspaces()[f] == p) {
        taken[f] = true;
        facets.push_back(i);
        break;
      }
  }
  return facets;
}

namespace {

// The extreme rays of {v : a_i . v >= 0, i in a subset} for many subsets of one list of
// normals, as pairwise_feasible_crosses finds them for each subset: every determinant
// sign det(a_k, a_i, a_j) is computed once, and each pair's primitive cross once.
class SubsetRays {
 public:
  explicit SubsetRays(const std::vector<Vec3>& a) : n_(a.size()), sign_(n_ * n_ * n_, 0), cross_(n_ * n_) {
    std::vector<Approx> d;
    std::vector<WideVec> w;
    for (const Vec3& v : a) {
      d.push_back(approx(v));
      integer_.push_back(primitive(v));
      w.push_back(wide(integer_.back()));
    }
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t j = i + 1; j < n_; ++j)
        for (std::size_t k = 0; k < n_; ++k) {
          if (k == i || k == j) continue;
          sign_[(k * n_ + i) * n_ + j] = (w[k].usable && w[i].usable && w[j].usable)
                                             ? wide_det_sign(w[k], w[i], w[j])
                                             : det_sign(d[k], d[i], d[j], a[k], a[i], a[j]);
        }
  }

  // Rank 3 of the subset: some triple of it with a nonzero determinant.
  bool pointed(const std::vector<std::size_t>& idx) const {
    for (std::size_t x = 0; x < idx.size(); ++x)
      for (std::size_t y = x + 1; y < idx.size(); ++y)
        for (std::size_t z = 0; z < idx.size(); ++z)
          if (z != x && z != y && sign_[(idx[z] * n_ + idx[x]) * n_ + idx[y]] != 0) return true;
    return false;
  }

  // pairwise_feasible_crosses of the subset (idx ascending).
  std::vector<Vec3> rays(const std::vector<std::size_t>& idx) {
    std::vector<Vec3> out;
    for (std::size_t x = 0; x < idx.size(); ++x)
      for (std::size_t y = x + 1; y < idx.size(); ++y) {
        const std::size_t i = idx[x], j = idx[y];
        bool any_pos = false, any_neg = false;
        for (std::size_t z = 0; z < idx.size() && !(any_pos && any_neg); ++z) {
          const std::size_t k = idx[z];
          if (k == i || k == j) continue;
          const int sgn = sign_[(k * n_ + i) * n_ + j];
          any_pos |= sgn > 0;
          any_neg |= sgn < 0;
        }
        if (any_pos && any_neg) continue;
        std::optional<Vec3>& u = cross_[i * n_ + j];
        if (!u) u = primitive_cross(integer_[i], integer_[j]);
        if (is_zero(*u)) continue;
        if (!any_neg) out.push_back(*u);
        if (!any_pos) out.push_back(-*u);
      }
    sort_unique(&out);
    return out;
  }

 private:
  std::size_t n_;
  std::vector<Vec3> integer_;
  std::vector<signed char> sign_;
  std::vector<std::optional<Vec3>> cross_;
};

}  // namespace

std::vector<std::size_t> irredundant_halfspaces(const std::vector<Vec3>& normals) {
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < normals.size(); ++i)
    if (!is_zero(normals[i])) keep.push_back(i);
  // Positions in `nonzero` are positions in `keep`.
  std::vector<Vec3> nonzero_normals;
  for (std::size_t i : keep) nonzero_normals.push_back(normals[i]);
  SubsetRays subsets(nonzero_normals);
  std::vector<std::size_t> all(keep.size());
  for (std::size_t p = 0; p < all.size(); ++p) all[p] = p;
  if (!subsets.pointed(all)) throw std::invalid_argument("irredundant_halfspaces: the cone is not pointed");
  const std::vector<Vec3> target = subsets.rays(all);
  if (rank(target) == 3) return facet_indices(normals, keep, target);
  // Greedy removal from the last: a normal goes when the others cut out the same cone.
  std::vector<std::size_t> kept = all;
  for (std::size_t k = kept.size(); k-- > 0;) {
    std::vector<std::size_t> trial = kept;
    trial.erase(trial.begin() + static_cast<std::ptrdiff_t>(k));
    if (subsets.pointed(trial) && subsets.rays(trial) == target) kept = std::move(trial);
  }
  std::vector<std::size_t> out;
  for (std::size_t p : kept) out.push_back(keep[p]);
  return out;
}

}  // namespace pushcert

namespace pushcert {

namespace {

// Solves sum_k x_k * g[idx[k]] = t for the given (independent) support, by Cramer's
// rule in the span of the support; returns nullopt when t is not in that span or a
// coefficient is negative.
std::optional<std::vector<Rational>> solve_on_support(const std::vector<Vec3>& g,
                                                      const std::vector<std::size_t>& idx,
                                                      const Vec3& t) {
  std::vector<Rational> x(idx.size());
  if (idx.size() == 1) {
    const Vec3& u = g[idx[0]];
    if (is_zero(u) || !parallel(u, t)) return std::nullopt;
    x[0] = dot(u, t) / dot(u, u);
  } else if (idx.size() == 2) {
    const Vec3 &u = g[idx[0]], &w = g[idx[1]];
    const Vec3 n = cross(u, w);
    if (is_zero(n) || sign(dot(n, t)) != 0) return std::nullopt;
    const Rational d = dot(n, n);
    x[0] = dot(cross(t, w), n) / d;
    x[1] = dot(cross(u, t), n) / d;
  } else {
    const Vec3 &u = g[idx[0]], &w = g[idx[1]], &z = g[idx[2]];
    const Rational d = det(u, w, z);
    if (sign(d) == 0) return std::nullopt;
    x[0] = det(t, w, z) / d;
    x[1] = det(u, t, z) / d;
    x[2] = det(u, w, t) / d;
  }
  for (const Rational& c : x)
    if (sign(c) < 0) return std::nullopt;
  return x;
}


// The sign of (a x b) . (c x e) when the doubles decide it, else kFilterUndecided.
// Inputs are within 2^-52 relative of the exact vectors, and the degree-4 expression is
// evaluated in a few roundings, so the error is a few 2^-52 of the sum S of the
// magnitudes of its expanded terms; 1e-13 S is far beyond it. Components outside
// [1e-50, 1e50] (where products of four could underflow) leave it undecided.
int filtered_cross_dot_sign(const Approx& a, const Approx& b, const Approx& c, const Approx& e) {
  for (const Approx* v : {&a, &b, &c, &e})
    for (const double x : {v->x, v->y, v->z})
      if (x != 0 && !(std::abs(x) >= 1e-50 && std::abs(x) <= 1e50)) return kFilterUndecided;
  const double px = a.y * b.z - a.z * b.y, py = a.z * b.x - a.x * b.z, pz = a.x * b.y - a.y * b.x;
  const double qx = c.y * e.z - c.z * e.y, qy = c.z * e.x - c.x * e.z, qz = c.x * e.y - c.y * e.x;
  const double ax = std::abs(a.y * b.z) + std::abs(a.z * b.y), ay = std::abs(a.z * b.x) + std::abs(a.x * b.z),
               az = std::abs(a.x * b.y) + std::abs(a.y * b.x);
  const double cx = std::abs(c.y * e.z) + std::abs(c.z * e.y), cy = std::abs(c.z * e.x) + std::abs(c.x * e.z),
               cz = std::abs(c.x * e.y) + std::abs(c.y * e.x);
  const double d = px * qx + py * qy + pz * qz;
  const double bound = 1e-13 * (ax * cx + ay * cy + az * cz);
  if (d > bound) return 1;
  if (d < -bound) return -1;
  return kFilterUndecided;
}

}  // namespace

std::optional<std::vector<Rational>> conic_combination(const std::vector<Vec3>& generators,
                                                       const Vec3& target) {
  const std::size_t k = generators.size();
  std::vector<Rational> coefficients(k, Rational(0));
  if (is_zero(target)) return coefficients;
  auto fill = [&](const std::vector<std::size_t>& idx, const std::vector<Rational>& x) {
    for (std::size_t i = 0; i < idx.size(); ++i) coefficients[idx[i]] = x[i];
    return coefficients;
  };
  // The filter only rules supports out (where it proves a condition fails); every
  // support it keeps is solved exactly, so the answer is the exact search's.
  std::vector<Approx> a;
  for (const Vec3& g : generators) a.push_back(approx(g));
  const Approx at = approx(target);
  for (std::size_t i = 0; i < k; ++i) {
    if (surely_not_parallel(a[i], at)) continue;
    if (auto x = solve_on_support(generators, {i}, target)) return fill({i}, *x);
  }
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = i + 1; j < k; ++j) {
      const int s = filtered_det_sign(a[i], a[j], at);
      if (s == 1 || s == -1) continue;  // target off the plane of the pair
      // On the plane, the coefficients have the signs of (t x a_j) . (a_i x a_j) and
      // (a_i x t) . (a_i x a_j): a proven negative one rules the pair out.
      if (filtered_cross_dot_sign(at, a[j], a[i], a[j]) == -1 || filtered_cross_dot_sign(a[i], at, a[i], a[j]) == -1)
        continue;
      if (auto x = solve_on_support(generators, {i, j}, target)) return fill({i, j}, *x);
    }
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = i + 1; j < k; ++j)
      for (std::size_t l = j + 1; l < k; ++l) {
        const int d = filtered_det_sign(a[i], a[j], a[l]);
        if (d == 1 || d == -1) {
          const int s0 = filtered_det_sign(at, a[j], a[l]), s1 = filtered_det_sign(a[i], at, a[l]),
                    s2 = filtered_det_sign(a[i], a[j], at);
          if (s0 == -d || s1 == -d || s2 == -d) continue;  // a negative coefficient
        }
        if (auto x = solve_on_support(generators, {i, j, l}, target)) return fill({i, j, l}, *x);
      }
  return std::nullopt;
}

}  // namespace pushcert
