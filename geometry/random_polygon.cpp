#include "geometry/random_polygon.h"

#include <gmp.h>

#include <algorithm>
#include <stdexcept>

#include "geometry/polygon.h"

namespace pushcert {

namespace {

struct Step {
  long long x, y;
};

// Angular order of nonzero integer vectors from direction (1, 0) counterclockwise,
// exact in 64-bit integers (|components| <= 2*10^8, so products stay below 2^63).
int half(const Step& v) { return (v.y < 0 || (v.y == 0 && v.x < 0)) ? 1 : 0; }
bool angle_less(const Step& a, const Step& b) {
  if (half(a) != half(b)) return half(a) < half(b);
  return a.x * b.y - a.y * b.x > 0;
}

// n distinct integers in [0, span], sorted, by rejection (n is far below span).
std::vector<long long> distinct_sorted(SeededRandom& rng, int n, long long span) {
  std::vector<long long> values;
  while (static_cast<int>(values.size()) < n) {
    const long long v = rng.between(0, span);
    if (std::find(values.begin(), values.end(), v) == values.end()) values.push_back(v);
  }
  std::sort(values.begin(), values.end());
  return values;
}

// Valtr's chains: the sorted values split at random into two monotone chains from the
// minimum to the maximum; the steps along one and back along the other sum to zero.
std::vector<long long> chain_steps(SeededRandom& rng, int n, long long span) {
  const std::vector<long long> v = distinct_sorted(rng, n, span);
  std::vector<long long> steps;
  long long up = v.front(), down = v.front();
  for (int i = 1; i + 1 < n; ++i) {
    if (rng.below(2)) {
      steps.push_back(v[i] - up);
      up = v[i];
    } else {
      steps.push_back(down - v[i]);
      down = v[i];
    }
  }
  steps.push_back(v.back() - up);
  steps.push_back(down - v.back());
  return steps;
}

// Nearest integer (halves upwards), exact.
Rational round_to_integer(const Rational& q) {
  const Rational shifted = q + Rational(1, 2);
  mpz_t floor;
  mpz_init(floor);
  mpz_fdiv_q(floor, mpq_numref(shifted.mpq()), mpq_denref(shifted.mpq()));
  mpq_t out;
  mpq_init(out);
  mpq_set_z(out, floor);
  Rational r(out);
  mpq_clear(out);
  mpz_clear(floor);
  return r;
}

// Whether r lies in the open triangle (a, b, c), given counterclockwise.
bool strictly_inside(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& r) {
  return sign(cross(b - a, r - a)) > 0 && sign(cross(c - b, r - b)) > 0 && sign(cross(a - c, r - c)) > 0;
}

}  // namespace

std::vector<Vec2> random_convex_polygon(SeededRandom& rng, int n, long long range) {
  if (n < 3 || range < 2LL * n || range > 100000000LL)
    throw std::invalid_argument("random_convex_polygon: needs 3 <= n and 2n <= range <= 10^8");
  for (;;) {
    const std::vector<long long> xs = chain_steps(rng, n, 2 * range);
    std::vector<long long> ys = chain_steps(rng, n, 2 * range);
    for (int i = n - 1; i > 0; --i) std::swap(ys[i], ys[rng.below(static_cast<std::uint64_t>(i) + 1)]);
    std::vector<Step> steps;
    for (int i = 0; i < n; ++i) steps.push_back({xs[i], ys[i]});
    std::sort(steps.begin(), steps.end(), angle_less);
    bool parallel = false;  // two steps in one direction: a vertex with a straight angle
    for (int i = 0; i < n; ++i) {
      const Step &a = steps[i], &b = steps[(i + 1) % n];
      parallel = parallel || (a.x * b.y - a.y * b.x == 0 && a.x * b.x + a.y * b.y > 0);
    }
    if (parallel) continue;
    std::vector<Step> pts;
    long long x = 0, y = 0, xmin = 0, xmax = 0, ymin = 0, ymax = 0;
    for (const Step& s : steps) {
      pts.push_back({x, y});
      x += s.x;
      y += s.y;
      xmin = std::min(xmin, x), xmax = std::max(xmax, x), ymin = std::min(ymin, y), ymax = std::max(ymax, y);
    }
    // Centre the bounding box on the origin (integer shift; the box is at most 2*range wide).
    const long long cx = xmin + (xmax - xmin) / 2, cy = ymin + (ymax - ymin) / 2;
    std::vector<Vec2> out;
    for (const Step& p : pts) out.push_back({Rational(static_cast<long>(p.x - cx)), Rational(static_cast<long>(p.y - cy))});
    return out;
  }
}

NotchedPolygon cut_notches(SeededRandom& rng, const std::vector<Vec2>& convex, unsigned percent) {
  const std::size_t n = convex.size();
  if (n < 4) throw std::invalid_argument("cut_notches: needs a convex polygon of at least 4 vertices");
  for (std::size_t k = 0; k < n; ++k)
    if (sign(cross(convex[(k + 1) % n] - convex[k], convex[(k + 2) % n] - convex[(k + 1) % n])) <= 0)
      throw std::invalid_argument("cut_notches: the polygon is not strictly convex and counterclockwise");
  NotchedPolygon out;
  out.notched.assign(n, false);
  for (std::size_t k = 0; k < n; ++k) out.notched[k] = rng.percent(percent);
  if (percent > 0 && std::find(out.notched.begin(), out.notched.end(), true) == out.notched.end())
    out.notched[rng.below(n)] = true;
  const Vec2 o = Rational(1, 2) * (convex[0] + convex[n / 2]);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 &p = convex[k], &q = convex[(k + 1) % n];
    out.hull_vertex.push_back(out.vertices.size());
    out.vertices.push_back(p);
    if (!out.notched[k]) continue;
    ++out.notches;
    // Depth (towards o) and the positions along the edge, in tenths: one apex, or the
    // two corners of a flat-bottomed notch.
    const Rational depth(static_cast<int>(rng.between(2, 6)), 10);
    std::vector<Rational> along;
    if (rng.below(2)) {
      along.push_back(Rational(static_cast<int>(rng.between(3, 7)), 10));
    } else {
      const int s = static_cast<int>(rng.between(1, 4)), t = static_cast<int>(rng.between(6, 9));
      along = {Rational(s, 10), Rational(t, 10)};
    }
    std::vector<Vec2> exact, rounded;
    for (const Rational& s : along) {
      const Vec2 e = (Rational(1) - depth) * (p + s * (q - p)) + depth * o;
      exact.push_back(e);
      rounded.push_back({round_to_integer(e.x), round_to_integer(e.y)});
    }
    // The rounded notch is used when its vertices stay in the open triangle (p, q, o)
    // and keep their order along the edge (so the notch's own edges do not cross).
    bool ok = true;
    for (const Vec2& r : rounded) ok = ok && strictly_inside(p, q, o, r);
    if (rounded.size() == 2)
      ok = ok && check_simple_polygon({p, rounded[0], rounded[1], q}).defect == PolygonDefect::kNone;
    for (const Vec2& r : ok ? rounded : exact) out.vertices.push_back(r);
  }
  return out;
}

Vec2 random_interior_point(SeededRandom& rng, const std::vector<Vec2>& convex) {
  const std::size_t n = convex.size();
  if (n < 3) throw std::invalid_argument("random_interior_point: needs at least 3 vertices");
  const std::size_t a = rng.below(n);
  std::size_t b = rng.below(n - 1);
  b += b >= a;
  std::size_t c = rng.below(n - 2);
  for (std::size_t lo : {std::min(a, b), std::max(a, b)}) c += c >= lo;
  const int wa = static_cast<int>(rng.between(1, 18));
  const int wb = static_cast<int>(rng.between(1, 19 - wa));
  const int wc = 20 - wa - wb;
  return Rational(wa, 20) * convex[a] + Rational(wb, 20) * convex[b] + Rational(wc, 20) * convex[c];
}

}  // namespace pushcert
