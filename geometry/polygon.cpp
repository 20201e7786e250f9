#include "geometry/polygon.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <gmp.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <set>
#include <stdexcept>
#include <utility>

namespace pushcert {

namespace {

using Kernel = CGAL::Simple_cartesian<Rational>;
using Point = Kernel::Point_2;

Point to_cgal(const Vec2& p) { return Point(p.x, p.y); }

std::vector<Point> to_cgal(const std::vector<Vec2>& pts) {
  std::vector<Point> out;
  out.reserve(pts.size());
  for (const Vec2& p : pts) out.push_back(to_cgal(p));
  return out;
}

// The enclosure of a rational: for a numerator and denominator below 2^53 their
// correctly rounded quotient, within 2^-52 of its magnitude (what the sum with an exact
// zero adds as error); otherwise Bounded::From (GMP's conversion).
Bounded approximate(const Rational& q) {
  const mpz_srcptr num = mpq_numref(q.mpq()), den = mpq_denref(q.mpq());
  if (mpz_size(num) <= 1 && mpz_size(den) == 1) {
    const mp_limb_t n = mpz_getlimbn(num, 0), d = mpz_getlimbn(den, 0);
    if (n < (mp_limb_t{1} << 53) && d < (mp_limb_t{1} << 53)) {
      const double v = (mpz_sgn(num) < 0 ? -1.0 : 1.0) * static_cast<double>(n);
      if (d == 1) return Bounded::Exact(v);
      return Bounded::Exact(v / static_cast<double>(d)) + Bounded::Exact(0.0);
    }
  }
  return Bounded::From(q);
}

ApproxPoint approximate(const Vec2& p) { return {approximate(p.x), approximate(p.y)}; }

int exact_orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  return sign(cross(b - a, c - a));
}

// The sign of a Bounded value: -1, 0, +1, or Bounded::kUncertain.
int filtered_orientation(const ApproxPoint& a, const ApproxPoint& b, const ApproxPoint& c) {
  return ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)).sign();
}

// The sign of p - q: from the enclosures when they decide, else exactly.
int compare_coordinate(const Rational& p, const Bounded& pb, const Rational& q, const Bounded& qb) {
  const int s = (pb - qb).sign();
  if (s != Bounded::kUncertain) return s;
  const int c = mpq_cmp(p.mpq(), q.mpq());
  return (c > 0) - (c < 0);
}

// Lexicographic comparison (x, then y) of points i and j.
int compare_lex(const std::vector<Vec2>& v, const std::vector<ApproxPoint>& a, std::size_t i, std::size_t j) {
  const int cx = compare_coordinate(v[i].x, a[i].x, v[j].x, a[j].x);
  if (cx != 0) return cx;
  return compare_coordinate(v[i].y, a[i].y, v[j].y, a[j].y);
}

// Point indices in lexicographic order; equal points by index.
std::vector<std::size_t> lex_order(const std::vector<Vec2>& v, const std::vector<ApproxPoint>& a) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    const int c = compare_lex(v, a, i, j);
    return c < 0 || (c == 0 && i < j);
  });
  return order;
}

// The polygon's vertices with their enclosures; exact predicates on them by index.
struct IndexedPoints {
  const std::vector<Vec2>& v;
  std::vector<ApproxPoint> a;

  explicit IndexedPoints(const std::vector<Vec2>& points) : v(points), a(approximate_points(points)) {}
  int orient(std::size_t i, std::size_t j, std::size_t k) const {
    return orientation(v[i], v[j], v[k], a[i], a[j], a[k]);
  }
  // Whether point k lies on the closed segment [i, j].
  bool on_segment(std::size_t i, std::size_t j, std::size_t k) const {
    if (orient(i, j, k) != 0) return false;
    return sign(dot(v[k] - v[i], v[k] - v[j])) <= 0;
  }
  bool segments_meet(std::size_t a0, std::size_t b0, std::size_t c0, std::size_t d0) const {
    const int o1 = orient(a0, b0, c0), o2 = orient(a0, b0, d0);
    const int o3 = orient(c0, d0, a0), o4 = orient(c0, d0, b0);
    if (o1 * o2 < 0 && o3 * o4 < 0) return true;
    return (o1 == 0 && on_segment(a0, b0, c0)) || (o2 == 0 && on_segment(a0, b0, d0)) ||
           (o3 == 0 && on_segment(c0, d0, a0)) || (o4 == 0 && on_segment(c0, d0, b0));
  }
  // Whether polygon edges i < j (edge k joins vertices k and k+1 mod n) meet in a
  // way a simple polygon forbids: adjacent edges overlapping beyond their common
  // vertex, other edges sharing any point.
  bool edges_meet(std::size_t i, std::size_t j) const {
    const std::size_t n = v.size();
    const std::size_t a0 = i, b0 = (i + 1) % n, c0 = j, d0 = (j + 1) % n;
    const bool adjacent_next = (j == i + 1);
    const bool adjacent_prev = (i == 0 && j == n - 1);
    if (adjacent_next || adjacent_prev) {
      const std::size_t shared = adjacent_next ? b0 : a0;
      const std::size_t p = adjacent_next ? a0 : b0;  // far end of edge i
      const std::size_t q = adjacent_next ? d0 : c0;  // far end of edge j
      return orient(shared, p, q) == 0 && sign(dot(v[p] - v[shared], v[q] - v[shared])) > 0;
    }
    return segments_meet(a0, b0, c0, d0);
  }
};

// Shamos and Hoey's sweep over a polygon without repeated vertices, in lexicographic
// vertex order (a vertical line swept left to right, turned infinitesimally so that
// lower points on a vertical come first). The status holds the edges crossing the
// sweep line from bottom to top. Whenever two edges become neighbours in the status
// (an edge inserted at its left end, or the edge between two removed at its right
// end) the pair is tested exactly, and so is an edge about to be removed with its
// neighbours (an edge through the vertex where it ends). An edge inserted at a point
// of a status edge is found by the comparison itself (collinear). The first meeting
// pair ends the sweep: until the leftmost meeting point the status order is the
// geometric one, and the pairs meeting there are neighbours at or before it.
class SimplicitySweep {
 public:
  explicit SimplicitySweep(const IndexedPoints& pts, const std::vector<std::size_t>& order)
      : p_(pts), n_(pts.v.size()), rank_(n_), tree_(Below{this}), where_(n_, tree_.end()) {
    for (std::size_t r = 0; r < n_; ++r) rank_[order[r]] = r;
    for (std::size_t r = 0; r < n_ && !found_; ++r) event(order[r]);
  }
  // The meeting pair (first < second), if any.
  const std::optional<std::pair<std::size_t, std::size_t>>& found() const { return found_; }

 private:
  struct Below {
    SimplicitySweep* s;
    bool operator()(std::size_t a, std::size_t b) const { return s->below(a, b); }
  };
  using Tree = std::set<std::size_t, Below>;

  std::size_t left(std::size_t e) const {
    const std::size_t f = (e + 1) % n_;
    return rank_[e] < rank_[f] ? e : f;
  }
  std::size_t right(std::size_t e) const {
    const std::size_t f = (e + 1) % n_;
    return rank_[e] < rank_[f] ? f : e;
  }
  void test(std::size_t e, std::size_t f) {
    if (found_ || e == f) return;
    const std::size_t i = std::min(e, f), j = std::max(e, f);
    if (p_.edges_meet(i, j)) found_ = std::make_pair(i, j);
  }
  // Whether edge a lies below edge b where both cross the sweep line: the edge that
  // starts later is compared by its left end with the other's line (edges that start
  // together by their right ends). Collinear means the two meet (tested, and the
  // sweep stops after this event); the index then keeps the order strict.
  bool below(std::size_t a, std::size_t b) {
    if (a == b) return false;
    const std::size_t la = left(a), lb = left(b);
    int o;
    bool a_first;
    if (la == lb) {
      o = p_.orient(la, right(a), right(b));
      a_first = true;
    } else if (rank_[la] < rank_[lb]) {
      o = p_.orient(la, right(a), lb);
      a_first = true;
    } else {
      o = p_.orient(lb, right(b), la);
      a_first = false;
    }
    if (o == 0) {
      test(a, b);
      return a < b;
    }
    return a_first ? o > 0 : o < 0;
  }
  void remove(std::size_t e) {
    const Tree::iterator it = where_[e];
    const bool has_below = it != tree_.begin();
    const Tree::iterator next = std::next(it);
    const bool has_above = next != tree_.end();
    std::size_t lower = 0, upper = 0;
    if (has_below) test(e, lower = *std::prev(it));
    if (has_above) test(e, upper = *next);
    tree_.erase(it);
    where_[e] = tree_.end();
    if (has_below && has_above) test(lower, upper);
  }
  void insert(std::size_t e) {
    const Tree::iterator it = tree_.insert(e).first;
    where_[e] = it;
    if (it != tree_.begin()) test(e, *std::prev(it));
    const Tree::iterator next = std::next(it);
    if (next != tree_.end()) test(e, *next);
  }
  void event(std::size_t vertex) {
    const std::size_t incoming = (vertex + n_ - 1) % n_, outgoing = vertex;
    for (std::size_t e : {incoming, outgoing})
      if (right(e) == vertex && where_[e] != tree_.end()) remove(e);
    for (std::size_t e : {incoming, outgoing})
      if (!found_ && left(e) == vertex) insert(e);
  }

  const IndexedPoints& p_;
  std::size_t n_;
  std::vector<std::size_t> rank_;
  Tree tree_;
  std::vector<Tree::iterator> where_;
  std::optional<std::pair<std::size_t, std::size_t>> found_;
};

// Andrew's monotone chain over distinct points in lexicographic order: the lower hull
// left to right, then the upper hull right to left, each keeping only strict left
// turns. Indices, counterclockwise from the first point. O(n).
std::vector<std::size_t> hull_chain(const IndexedPoints& pts, const std::vector<std::size_t>& order) {
  if (order.size() <= 2) return order;
  std::vector<std::size_t> chain;
  chain.reserve(order.size() + 1);
  for (std::size_t i : order) {
    while (chain.size() >= 2 && pts.orient(chain[chain.size() - 2], chain.back(), i) <= 0) chain.pop_back();
    chain.push_back(i);
  }
  const std::size_t lower = chain.size();
  for (std::size_t r = order.size() - 1; r-- > 0;) {
    const std::size_t i = order[r];
    while (chain.size() > lower && pts.orient(chain[chain.size() - 2], chain.back(), i) <= 0) chain.pop_back();
    chain.push_back(i);
  }
  chain.pop_back();  // the first point again
  return chain;
}

// mpz_t with a destructor.
struct Z {
  mpz_t z;
  Z() { mpz_init(z); }
  ~Z() { mpz_clear(z); }
  Z(const Z&) = delete;
  Z& operator=(const Z&) = delete;
};

// The polygon's coordinates as integers over one common denominator D (the lcm of
// theirs): x = X / D. Sums of products then need no gcd per term.
class CommonDenominator {
 public:
  explicit CommonDenominator(const std::vector<Vec2>& v) : v_(v) {
    mpz_set_ui(d_.z, 1);
    for (const Vec2& p : v)
      for (const Rational* c : {&p.x, &p.y}) {
        const mpz_srcptr den = mpq_denref(c->mpq());
        if (!mpz_divisible_p(d_.z, den)) mpz_lcm(d_.z, d_.z, den);
      }
  }
  const mpz_t& d() const { return d_.z; }
  // X and Y of vertex i.
  void get(std::size_t i, mpz_t x, mpz_t y) const {
    scaled(v_[i].x, x);
    scaled(v_[i].y, y);
  }

 private:
  void scaled(const Rational& q, mpz_t out) const {
    mpz_divexact(out, d_.z, mpq_denref(q.mpq()));
    mpz_mul(out, out, mpq_numref(q.mpq()));
  }
  const std::vector<Vec2>& v_;
  Z d_;
};

Rational make_rational(const mpz_t num, const mpz_t den) {
  Rational q;
  mpz_set(mpq_numref(q.mpq()), num);
  mpz_set(mpq_denref(q.mpq()), den);
  mpq_canonicalize(q.mpq());
  return q;
}

// Twice the signed area times D^2 (A), and the centroid sums times D^3 (Sx, Sy).
void area_sums(const CommonDenominator& cd, std::size_t n, mpz_t a, mpz_t sx, mpz_t sy) {
  mpz_set_ui(a, 0);
  if (sx) mpz_set_ui(sx, 0);
  if (sy) mpz_set_ui(sy, 0);
  if (n == 0) return;
  Z x0, y0, x1, y1, c, t;
  cd.get(0, x0.z, y0.z);
  Z fx, fy;
  mpz_set(fx.z, x0.z);
  mpz_set(fy.z, y0.z);
  for (std::size_t i = 0; i < n; ++i) {
    if (i + 1 < n) {
      cd.get(i + 1, x1.z, y1.z);
    } else {
      mpz_set(x1.z, fx.z);
      mpz_set(y1.z, fy.z);
    }
    mpz_mul(c.z, x0.z, y1.z);
    mpz_submul(c.z, y0.z, x1.z);
    mpz_add(a, a, c.z);
    if (sx) {
      mpz_add(t.z, x0.z, x1.z);
      mpz_addmul(sx, t.z, c.z);
      mpz_add(t.z, y0.z, y1.z);
      mpz_addmul(sy, t.z, c.z);
    }
    mpz_swap(x0.z, x1.z);
    mpz_swap(y0.z, y1.z);
  }
}

}  // namespace

std::vector<ApproxPoint> approximate_points(const std::vector<Vec2>& points) {
  std::vector<ApproxPoint> out;
  out.reserve(points.size());
  for (const Vec2& p : points) out.push_back(approximate(p));
  return out;
}

int orientation(const Vec2& a, const Vec2& b, const Vec2& c, const ApproxPoint& aa,
                const ApproxPoint& ab, const ApproxPoint& ac) {
  const int s = filtered_orientation(aa, ab, ac);
  return s == Bounded::kUncertain ? exact_orientation(a, b, c) : s;
}

int orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  return orientation(a, b, c, approximate(a), approximate(b), approximate(c));
}

bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  if (orientation(a, b, p) != 0) return false;
  return sign(dot(p - a, p - b)) <= 0;
}

bool segments_meet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const std::vector<Vec2> v = {a, b, c, d};
  return IndexedPoints(v).segments_meet(0, 1, 2, 3);
}

std::string PolygonCheck::describe() const {
  switch (defect) {
    case PolygonDefect::kNone:
      return "a simple polygon";
    case PolygonDefect::kTooFewVertices:
      return "a polygon needs at least 3 vertices";
    case PolygonDefect::kRepeatedVertex:
      return "vertices " + std::to_string(first) + " and " + std::to_string(second) +
             " are the same point";
    case PolygonDefect::kCollinear:
      return "all vertices lie on one line (the polygon has zero area)";
    case PolygonDefect::kSelfIntersecting:
      return "the polygon is self-intersecting: edges " + std::to_string(first) + " and " +
             std::to_string(second) + " meet";
  }
  return "unknown polygon defect";
}

namespace {

PolygonCheck defect_found(PolygonDefect defect, int first = -1, int second = -1) {
  PolygonCheck c;
  c.defect = defect;
  c.first = first;
  c.second = second;
  return c;
}

}  // namespace

PolygonCheck check_simple_polygon(const std::vector<Vec2>& v) {
  const std::size_t n = v.size();
  if (n < 3) return defect_found(PolygonDefect::kTooFewVertices);
  const IndexedPoints pts(v);
  const std::vector<std::size_t> order = lex_order(v, pts.a);
  // Equal points are consecutive in `order`, by index within a run: the pair with the
  // smallest first index is a run's first two entries.
  std::optional<std::pair<std::size_t, std::size_t>> repeated;
  for (std::size_t r = 0; r + 1 < n; ++r) {
    if (compare_lex(v, pts.a, order[r], order[r + 1]) != 0) continue;
    if (!repeated || order[r] < repeated->first) repeated = std::make_pair(order[r], order[r + 1]);
    while (r + 1 < n && compare_lex(v, pts.a, order[r], order[r + 1]) == 0) ++r;
  }
  if (repeated)
    return defect_found(PolygonDefect::kRepeatedVertex, static_cast<int>(repeated->first),
                        static_cast<int>(repeated->second));
  bool all_collinear = true;
  for (std::size_t i = 2; i < n && all_collinear; ++i)
    if (pts.orient(0, 1, i) != 0) all_collinear = false;
  if (all_collinear) return defect_found(PolygonDefect::kCollinear);
  const SimplicitySweep sweep(pts, order);
  if (sweep.found())
    return defect_found(PolygonDefect::kSelfIntersecting, static_cast<int>(sweep.found()->first),
                        static_cast<int>(sweep.found()->second));
  // A simple polygon turns strictly at its lexicographically smallest vertex (its
  // neighbours lie right of it or above it, and are not collinear with it: the edges
  // would overlap), and that turn is the polygon's orientation.
  const std::size_t m = order[0];
  const int turn = pts.orient((m + n - 1) % n, m, (m + 1) % n);
  if (turn == 0) return defect_found(PolygonDefect::kCollinear);
  PolygonCheck ok;
  ok.orientation = turn;
  ok.hull = hull_chain(pts, order);
  return ok;
}

Rational twice_signed_area(const std::vector<Vec2>& v) {
  const CommonDenominator cd(v);
  Z a, d2;
  area_sums(cd, v.size(), a.z, nullptr, nullptr);
  mpz_mul(d2.z, cd.d(), cd.d());
  return make_rational(a.z, d2.z);
}

Vec2 area_centroid(const std::vector<Vec2>& v) {
  const CommonDenominator cd(v);
  Z a, sx, sy, den;
  area_sums(cd, v.size(), a.z, sx.z, sy.z);
  if (mpz_sgn(a.z) == 0) throw std::invalid_argument("area_centroid: the polygon has zero area");
  // x = X / D: twice the area is A / D^2 and the sums are Sx / D^3, so the centroid
  // sum / (3 * twice_area) is Sx / (3 D A).
  mpz_mul(den.z, cd.d(), a.z);
  mpz_mul_ui(den.z, den.z, 3);
  if (mpz_sgn(den.z) < 0) {
    mpz_neg(den.z, den.z);
    mpz_neg(sx.z, sx.z);
    mpz_neg(sy.z, sy.z);
  }
  return {make_rational(sx.z, den.z), make_rational(sy.z, den.z)};
}

std::vector<std::size_t> convex_hull_indices(const std::vector<Vec2>& points) {
  if (points.empty()) return {};
  const IndexedPoints pts(points);
  std::vector<std::size_t> order = lex_order(points, pts.a);
  order.erase(std::unique(order.begin(), order.end(),
                          [&](std::size_t i, std::size_t j) { return compare_lex(points, pts.a, i, j) == 0; }),
              order.end());
  return hull_chain(pts, order);
}

std::vector<Vec2> convex_hull(const std::vector<Vec2>& points) {
  const std::vector<std::size_t> chain = convex_hull_indices(points);
  std::vector<Vec2> hull;
  hull.reserve(chain.size());
  for (std::size_t i : chain) hull.push_back(points[i]);
  return hull;
}

namespace {

// The neighbouring doubles of a finite x towards -inf and +inf (std::nextafter
// without its call and its checks; infinities and NaN stay as they are).
double next_down(double x) {
  if (!std::isfinite(x)) return x;
  if (x == 0) return -DBL_TRUE_MIN;
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  bits += x > 0 ? -1 : 1;
  std::memcpy(&x, &bits, sizeof bits);
  return x;
}
double next_up(double x) { return -next_down(-x); }

}  // namespace

Extremes extreme_points(const std::vector<Vec2>& points, const std::vector<ApproxPoint>& approx,
                        const Vec2& d) {
  if (points.empty()) throw std::invalid_argument("extreme_points: no points");
  const std::size_t n = points.size();
  const ApproxPoint ad = approximate(d);
  // Enclosures [lo, hi] of d . p; the extreme values lie among the points whose
  // enclosure reaches the best certain bound. A point that alone reaches it is the
  // extreme without an exact comparison: any point attaining the extreme value reaches
  // the bound.
  std::vector<double> lo(n), hi(n);
  double max_lo = -HUGE_VAL, min_hi = HUGE_VAL;
  bool finite = true;
  for (std::size_t i = 0; i < n; ++i) {
    const Bounded b = ad.x * approx[i].x + ad.y * approx[i].y;
    // One ulp outwards covers the rounding of the two ends.
    lo[i] = next_down(b.value() - b.error());
    hi[i] = next_up(b.value() + b.error());
    if (!std::isfinite(lo[i]) || !std::isfinite(hi[i])) finite = false;
    max_lo = std::max(max_lo, lo[i]);
    min_hi = std::min(min_hi, hi[i]);
  }
  std::size_t min_candidates = 0, max_candidates = 0, only_min = 0, only_max = 0;
  for (std::size_t i = 0; i < n && finite; ++i) {
    if (lo[i] <= min_hi) ++min_candidates, only_min = i;
    if (hi[i] >= max_lo) ++max_candidates, only_max = i;
  }
  Extremes out;
  const bool min_known = finite && min_candidates == 1, max_known = finite && max_candidates == 1;
  if (min_known) out.min = only_min;
  if (max_known) out.max = only_max;
  if (min_known && max_known) return out;
  std::optional<Rational> best_min, best_max;
  for (std::size_t i = 0; i < n; ++i) {
    const bool may_be_min = !min_known && (!finite || lo[i] <= min_hi);
    const bool may_be_max = !max_known && (!finite || hi[i] >= max_lo);
    if (!may_be_min && !may_be_max) continue;
    const Rational value = dot(points[i], d);
    if (may_be_min && (!best_min || value < *best_min)) {
      best_min = value;
      out.min = i;
    }
    if (may_be_max && (!best_max || *best_max < value)) {
      best_max = value;
      out.max = i;
    }
  }
  return out;
}

std::size_t farthest_point(const std::vector<Vec2>& points, const std::vector<ApproxPoint>& approx) {
  if (points.empty()) throw std::invalid_argument("farthest_point: no points");
  const std::size_t n = points.size();
  std::vector<double> lo(n), hi(n);
  double max_lo = -HUGE_VAL;
  bool finite = true;
  for (std::size_t i = 0; i < n; ++i) {
    const Bounded b = approx[i].x * approx[i].x + approx[i].y * approx[i].y;
    lo[i] = next_down(b.value() - b.error());
    hi[i] = next_up(b.value() + b.error());
    if (!std::isfinite(lo[i]) || !std::isfinite(hi[i])) finite = false;
    max_lo = std::max(max_lo, lo[i]);
  }
  std::size_t best_index = 0;
  std::optional<Rational> best;
  for (std::size_t i = 0; i < n; ++i) {
    if (finite && hi[i] < max_lo) continue;
    const Rational value = squared_length(points[i]);
    if (!best || *best < value) {
      best = value;
      best_index = i;
    }
  }
  return best_index;
}

Location locate_in_polygon(const std::vector<Vec2>& vertices, const Vec2& p) {
  std::vector<Point> poly = to_cgal(vertices);
  switch (CGAL::bounded_side_2(poly.begin(), poly.end(), to_cgal(p), Kernel())) {
    case CGAL::ON_BOUNDED_SIDE:
      return Location::kInside;
    case CGAL::ON_BOUNDARY:
      return Location::kBoundary;
    default:
      return Location::kOutside;
  }
}

Location locate_in_hull(const std::vector<Vec2>& points, const std::vector<std::size_t>& hull, const Vec2& p) {
  const std::size_t h = hull.size();
  if (h == 1) return points[hull[0]] == p ? Location::kBoundary : Location::kOutside;
  if (h == 2) return on_segment(points[hull[0]], points[hull[1]], p) ? Location::kBoundary : Location::kOutside;
  const ApproxPoint ap = approximate(p);
  const ApproxPoint first = approximate(points[hull[0]]);
  ApproxPoint from = first;
  bool on_edge = false;
  for (std::size_t i = 0; i < h; ++i) {
    const std::size_t j = (i + 1) % h;
    const ApproxPoint to = j == 0 ? first : approximate(points[hull[j]]);
    const int o = orientation(points[hull[i]], points[hull[j]], p, from, to, ap);
    if (o < 0) return Location::kOutside;
    if (o == 0) on_edge = true;
    from = to;
  }
  return on_edge ? Location::kBoundary : Location::kInside;
}

Location locate_in_hull(const std::vector<Vec2>& hull, const Vec2& p) {
  std::vector<std::size_t> all(hull.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  return locate_in_hull(hull, all, p);
}

Location locate_in_convex_hull(const std::vector<Vec2>& points, const Vec2& p) {
  return locate_in_hull(convex_hull(points), p);
}

BoundingBox bounding_box(const std::vector<Vec2>& points) {
  if (points.empty()) throw std::invalid_argument("bounding_box: no points");
  BoundingBox b{points[0].x, points[0].x, points[0].y, points[0].y};
  for (const Vec2& p : points) {
    if (p.x < b.xlo) b.xlo = p.x;
    if (b.xhi < p.x) b.xhi = p.x;
    if (p.y < b.ylo) b.ylo = p.y;
    if (b.yhi < p.y) b.yhi = p.y;
  }
  return b;
}

}  // namespace pushcert
