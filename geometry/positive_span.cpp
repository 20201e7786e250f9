#include "geometry/positive_span.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Extreme_points_traits_adapter_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <utility>

#include "geometry/approx_vec.h"
#include "geometry/polyhedral_cone.h"

namespace pushcert {

namespace {

// Below this many distinct nonzero generators the pairwise method (O(m^3) sign
// evaluations, most of them in 128-bit integers) is faster than building a hull.
constexpr std::size_t kSmallSize = 12;

const Vec3 kSpin{Rational(0), Rational(0), Rational(1)};

using HullKernel = CGAL::Exact_predicates_exact_constructions_kernel;

HullKernel::FT hull_number(const Rational& q) {
  using Exact = HullKernel::FT::ET;  // the kernel's own exact rational type
  return HullKernel::FT(Exact(q.mpq()));
}

bool positive_multiple(const Vec3& a, const Vec3& b) { return is_zero(cross(a, b)) && sign(dot(a, b)) > 0; }

bool feasible(const Vec3& n, const std::vector<Vec3>& g) {
  return std::all_of(g.begin(), g.end(), [&](const Vec3& v) { return sign(dot(n, v)) >= 0; });
}

void sort_unique(std::vector<Vec3>* v) {
  std::sort(v->begin(), v->end(), lex_less);
  v->erase(std::unique(v->begin(), v->end()), v->end());
}

// -u as a conic combination of candidates (w, in the plane with normal p, like u): a
// single candidate that is a negative multiple of u if there is one (the first),
// else the two candidates closest to -u from either side. Throws std::logic_error if
// the candidates do not reach -u (they do when they positively span the plane).
std::vector<ConicTerm> planar_reversal(const Vec3& p, const Vec3& u,
                                       const std::vector<std::pair<std::size_t, Vec3>>& candidates) {
  const std::pair<std::size_t, Vec3>* left = nullptr;
  const std::pair<std::size_t, Vec3>* right = nullptr;
  for (const auto& c : candidates) {
    const int side = sign(det(p, u, c.second));
    if (side == 0) {
      if (sign(dot(u, c.second)) < 0)
        return {{c.first, -dot(u, c.second) / dot(c.second, c.second)}};
      continue;
    }
    // On the left, the best is the most counterclockwise; on the right the most clockwise.
    if (side > 0 && (!left || sign(det(p, left->second, c.second)) > 0)) left = &c;
    if (side < 0 && (!right || sign(det(p, c.second, right->second)) > 0)) right = &c;
  }
  if (!left || !right) throw std::logic_error("PositiveSpan: the directions do not reverse a generator");
  const Vec3 target = -u;
  const Rational d = det(p, left->second, right->second);
  const Rational beta = det(p, target, right->second) / d;
  const Rational gamma = det(p, left->second, target) / d;
  if (sign(d) == 0 || sign(beta) <= 0 || sign(gamma) <= 0)
    throw std::logic_error("PositiveSpan: the directions do not reverse a generator");
  return {{left->first, beta}, {right->first, gamma}};
}

}  // namespace

// The triangles of the convex hull of the distinct generators and the origin, each as
// three generator indices (kOrigin for the origin), counterclockwise seen from outside.
struct PositiveSpan::Hull {
  static constexpr std::size_t kOrigin = static_cast<std::size_t>(-1);
  std::vector<std::array<std::size_t, 3>> faces;
  std::vector<ApproxVec> approx;  ///< per generator, for the filter of the facet scan
};

PositiveSpan::PositiveSpan(std::vector<Vec3> generators) : g_(std::move(generators)) {
  rank_ = pushcert::rank(g_);
  if (rank_ < 3) {
    describe_low_rank();
  } else {
    std::vector<Vec3> distinct;
    for (const Vec3& v : g_)
      if (!is_zero(v)) distinct.push_back(primitive(v));
    sort_unique(&distinct);
    if (distinct.size() <= kSmallSize) describe_small();
    else describe_by_hull();
  }
}

PositiveSpan::~PositiveSpan() = default;
PositiveSpan::PositiveSpan(PositiveSpan&&) noexcept = default;
PositiveSpan& PositiveSpan::operator=(PositiveSpan&&) noexcept = default;

void PositiveSpan::describe_small() {
  // The facets of cone(G) are the planes through two generators with all generators
  // on one side (pairwise_feasible_crosses sorts and deduplicates them).
  dual_ = pairwise_feasible_crosses(g_);
  lineality_dimension_ = 3 - pushcert::rank(dual_);
}

void PositiveSpan::describe_by_hull() {
  // One point per distinct direction (its primitive form, the first generator that
  // has it), and the origin.
  std::vector<std::pair<Vec3, std::size_t>> keyed;
  for (std::size_t i = 0; i < g_.size(); ++i)
    if (!is_zero(g_[i])) keyed.push_back({primitive(g_[i]), i});
  std::stable_sort(keyed.begin(), keyed.end(),
                   [](const auto& a, const auto& b) { return lex_less(a.first, b.first); });
  std::vector<HullKernel::Point_3> points;
  std::vector<std::size_t> owner;  // generator index of each point
  for (std::size_t k = 0; k < keyed.size(); ++k) {
    if (k > 0 && keyed[k].first == keyed[k - 1].first) continue;
    const Vec3& v = keyed[k].first;
    points.emplace_back(hull_number(v.x), hull_number(v.y), hull_number(v.z));
    owner.push_back(keyed[k].second);
  }
  points.emplace_back(HullKernel::FT(0), HullKernel::FT(0), HullKernel::FT(0));
  owner.push_back(Hull::kOrigin);

  std::vector<std::size_t> ids(points.size());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = i;
  using Mesh = CGAL::Surface_mesh<std::size_t>;
  Mesh mesh;
  CGAL::convex_hull_3(ids.begin(), ids.end(), mesh,
                      CGAL::make_extreme_points_traits_adapter(CGAL::make_property_map(points)));

  hull_ = std::make_unique<Hull>();
  for (const Vec3& v : g_) hull_->approx.push_back(approx_vec(v));
  for (Mesh::Face_index f : mesh.faces()) {
    std::array<std::size_t, 3> tri{};
    std::size_t k = 0;
    for (Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if (k == 3) throw std::logic_error("PositiveSpan: a hull face is not a triangle");
      tri[k++] = owner[mesh.point(v)];
    }
    if (k != 3) throw std::logic_error("PositiveSpan: a hull face is not a triangle");
    hull_->faces.push_back(tri);
  }

  // Facets of the hull through the origin are the facets of cone(G); their inward
  // normals generate K*.
  auto at = [&](std::size_t i) { return i == Hull::kOrigin ? Vec3{} : g_[i]; };
  for (const auto& tri : hull_->faces) {
    const Vec3 p = at(tri[0]), q = at(tri[1]), r = at(tri[2]);
    const bool through_origin =
        tri[0] == Hull::kOrigin || tri[1] == Hull::kOrigin || tri[2] == Hull::kOrigin || sign(det(p, q, r)) == 0;
    if (!through_origin) continue;
    const Vec3 outward = cross(q - p, r - p);
    if (is_zero(outward)) throw std::logic_error("PositiveSpan: a degenerate hull face");
    dual_.push_back(primitive(-outward));
  }
  sort_unique(&dual_);
  lineality_dimension_ = 3 - pushcert::rank(dual_);
}

void PositiveSpan::describe_low_rank() {
  // The same vectors, in the same order, as the pairwise method of the verdicts has
  // always used for these cases, so that certificates do not depend on the method.
  std::vector<Vec3> extra;
  if (rank_ == 0) {
    const Rational one(1), zero(0);
    extra = {{one, zero, zero}, {-one, zero, zero}, {zero, one, zero}, {zero, -one, zero}, kSpin, -kSpin};
    dual_ = extra;
    lineality_dimension_ = 0;
    return;
  }
  std::size_t first = 0;
  while (is_zero(g_[first])) ++first;
  const Vec3& u = g_[first];
  if (rank_ == 1) {
    Vec3 e = cross(u, kSpin);
    if (is_zero(e)) e = cross(u, Vec3{Rational(1), Rational(0), Rational(0)});
    const Vec3 f = cross(u, e);
    extra = {e, -e, f, -f};
    if (feasible(u, g_)) extra.push_back(u);
    for (const Vec3& n : extra) {
      const Vec3 pn = primitive(n);
      if (std::find(dual_.begin(), dual_.end(), pn) == dual_.end()) dual_.push_back(pn);
    }
    lineality_dimension_ = 3 - pushcert::rank(dual_);
    return;
  }
  // Rank 2: the plane's normal p (first nonzero cross of a generator pair, in pair
  // order), both signs, sorted; then the in-plane normals -+(p x v) that bound the
  // generators, in generator order. Those exist only when the generators leave a gap of
  // at least a half turn, and then belong to the generators at the gap's ends.
  Vec3 p;
  for (std::size_t i = 0; i < g_.size() && is_zero(p); ++i)
    for (std::size_t j = i + 1; j < g_.size() && is_zero(p); ++j) p = cross(g_[i], g_[j]);
  dual_ = {primitive(p), primitive(-p)};
  sort_unique(&dual_);

  // Angular order around p, from u.
  std::vector<Vec3> dirs;
  for (const Vec3& v : g_)
    if (!is_zero(v)) dirs.push_back(v);
  auto cls = [&](const Vec3& v) {
    const int s = sign(det(p, u, v));
    if (s > 0) return 1;
    if (s < 0) return 3;
    return sign(dot(u, v)) > 0 ? 0 : 2;
  };
  std::stable_sort(dirs.begin(), dirs.end(), [&](const Vec3& a, const Vec3& b) {
    const int ca = cls(a), cb = cls(b);
    if (ca != cb) return ca < cb;
    return (ca == 1 || ca == 3) && sign(det(p, a, b)) > 0;
  });
  std::vector<Vec3> ends;  // generators at the ends of a gap of at least a half turn
  if (std::all_of(dirs.begin(), dirs.end(), [&](const Vec3& x) { return positive_multiple(u, x); })) {
    ends = {u, u};  // one direction: the gap is the whole turn
  } else {
    for (std::size_t k = 0; k < dirs.size() && ends.empty(); ++k) {
      const Vec3& a = dirs[k];
      const Vec3& b = dirs[(k + 1) % dirs.size()];
      if (positive_multiple(a, b) || sign(det(p, a, b)) > 0) continue;
      ends = {a, b};
    }
  }
  if (!ends.empty()) {
    for (const Vec3& v : g_) {
      if (is_zero(v)) continue;
      if (!positive_multiple(v, ends[0]) && !positive_multiple(v, ends[1])) continue;
      for (const Vec3& n : {cross(p, v), -cross(p, v)}) {
        const Vec3 pn = primitive(n);
        if (std::find(dual_.begin(), dual_.end(), pn) != dual_.end()) continue;
        if (feasible(pn, g_)) dual_.push_back(pn);
      }
    }
  }
  lineality_dimension_ = 3 - pushcert::rank(dual_);
}

bool PositiveSpan::lineality_contains(const Vec3& v) const {
  if (lineality_dimension_ == 3) return true;
  if (lineality_dimension_ == 0) return is_zero(v);
  return std::all_of(dual_.begin(), dual_.end(), [&](const Vec3& n) { return sign(dot(n, v)) == 0; });
}

bool PositiveSpan::contains_rotating_plane() const {
  if (lineality_dimension_ == 3) return true;
  if (lineality_dimension_ < 2) return false;
  // L = n^perp for the dual's one direction n; it is the plane w = 0 iff n is +-e_w.
  const Vec3& n = dual_.front();
  return !(sign(n.x) == 0 && sign(n.y) == 0);
}

std::vector<ConicTerm> PositiveSpan::reversal(std::size_t t) const {
  // In generator order: where a hull face's vertex cycle starts is the hull's business
  // (it can differ from one process to the next), the combination is not.
  std::vector<ConicTerm> terms = reversal_terms(t);
  std::sort(terms.begin(), terms.end(), [](const ConicTerm& p, const ConicTerm& q) { return p.index < q.index; });
  return terms;
}

std::vector<ConicTerm> PositiveSpan::reversal_terms(std::size_t t) const {
  if (t >= g_.size() || is_zero(g_[t]) || lineality_dimension_ < 2 || !lineality_contains(g_[t]))
    throw std::invalid_argument("PositiveSpan::reversal: the generator is not a nonzero direction in the lineality space");
  const Vec3& u = g_[t];
  if (lineality_dimension_ == 2) {
    // In the plane L with normal n, among the generators in L.
    const Vec3& n = dual_.front();
    std::vector<std::pair<std::size_t, Vec3>> in_plane;
    for (std::size_t i = 0; i < g_.size(); ++i)
      if (i != t && !is_zero(g_[i]) && sign(dot(n, g_[i])) == 0) in_plane.push_back({i, g_[i]});
    return planar_reversal(n, u, in_plane);
  }
  // L = R^3. An opposite generator first (the filter rules out most candidates).
  const ApproxVec au = approx_vec(u);
  for (std::size_t i = 0; i < g_.size(); ++i) {
    if (hull_ && surely_not_parallel(au, hull_->approx[i])) continue;
    if (!is_zero(g_[i]) && is_zero(cross(u, g_[i])) && sign(dot(u, g_[i])) < 0)
      return {{i, -dot(u, g_[i]) / dot(g_[i], g_[i])}};
  }
  if (!hull_) {
    const std::optional<std::vector<Rational>> c = conic_combination(g_, -u);
    if (!c) throw std::logic_error("PositiveSpan: a direction of a positively spanning set is not reversed");
    std::vector<ConicTerm> terms;
    for (std::size_t i = 0; i < c->size(); ++i)
      if (sign((*c)[i]) > 0) terms.push_back({i, (*c)[i]});
    return terms;
  }
  // The ray through -u leaves the hull (which has the origin inside) through a facet.
  const Vec3 d = -u;
  const ApproxVec ad = approx_vec(d);
  for (const auto& tri : hull_->faces) {
    // The filter rules out most facets: a certain sign of the facet's determinant and
    // a certain opposite sign of one of the three that replace a vertex by d.
    const ApproxVec &fa = hull_->approx[tri[0]], &fb = hull_->approx[tri[1]], &fc = hull_->approx[tri[2]];
    const int fs = filtered_det_sign(fa, fb, fc);
    if (fs != kFilterUndecided) {
      const int f1 = filtered_det_sign(ad, fb, fc), f2 = filtered_det_sign(fa, ad, fc), f3 = filtered_det_sign(fa, fb, ad);
      if (f1 == -fs || f2 == -fs || f3 == -fs) continue;
    }
    const Vec3 &a = g_[tri[0]], &b = g_[tri[1]], &c = g_[tri[2]];
    const Rational den = det(a, b, c);
    const int s = sign(den);
    if (s == 0) continue;
    const Rational x = det(d, b, c), y = det(a, d, c), z = det(a, b, d);
    if (sign(x) * s < 0 || sign(y) * s < 0 || sign(z) * s < 0) continue;
    std::vector<ConicTerm> terms;
    const std::array<const Rational*, 3> num{&x, &y, &z};
    for (int k = 0; k < 3; ++k)
      if (sign(*num[k]) != 0) terms.push_back({tri[k], *num[k] / den});
    return terms;
  }
  throw std::logic_error("PositiveSpan: no hull facet meets the reversed direction");
}

std::vector<ConicTerm> PositiveSpan::reversal_modulo(std::size_t t, std::size_t a, Rational* lambda) const {
  if (lineality_dimension_ != 3)
    throw std::invalid_argument("PositiveSpan::reversal_modulo: the directions do not positively span R^3");
  if (t >= g_.size() || a >= g_.size() || is_zero(cross(g_[t], g_[a])))
    throw std::invalid_argument("PositiveSpan::reversal_modulo: needs two nonzero, non-parallel generators");
  const Vec3& axis = g_[a];
  // The quotient by the line of g_a, represented in the plane g_a^perp by v -> g_a x v.
  std::vector<std::pair<std::size_t, Vec3>> projected;
  for (std::size_t i = 0; i < g_.size(); ++i) {
    if (i == t || is_zero(g_[i])) continue;
    const Vec3 w = cross(axis, g_[i]);
    if (!is_zero(w)) projected.push_back({i, w});
  }
  std::vector<ConicTerm> terms = planar_reversal(axis, cross(axis, g_[t]), projected);
  Vec3 residual = -g_[t];
  for (const ConicTerm& term : terms) residual = residual - term.coefficient * g_[term.index];
  *lambda = dot(residual, axis) / dot(axis, axis);
  if (residual != *lambda * axis) throw std::logic_error("PositiveSpan: a quotient reversal left a residual");
  return terms;
}

}  // namespace pushcert
