// pushcert-check: certificates of kind "certified_region" (docs/certificates.md,
// "Certified regions"). A list of velocity directions of one line contact, each claimed
// stable for every support distribution with the case's COF: either inside Stable's
// region (the eight band half-spaces, recomputed here) or with an envelope certificate,
// checked in rationals only:
//
//   - Theorem 4: the rotation center c lies outside the strip that holds the slider, on
//     the side of the rotation's sense;
//   - every facet of the contact's composite friction cone F (derived here from its four
//     generators) has a listed normal that is a positive multiple of it;
//   - per listed facet n: alpha >= 0 and h(x) = n . g(x) - alpha - beta . x >= 0 on the
//     support region S, where g(x) is the unit-mass wrench of the support point x (any
//     friction direction at x = c). With the COF at the origin, every distribution then
//     has n . f(v) >= alpha >= 0.
//
// h >= 0 on a polygon S is proven on the leaves of a quadtree of a root square containing
// S: a leaf either misses the closed polygon or passes one of two lower bounds of h. Each
// comparison of a rational with rationals times square roots is decided by squaring.
//
// Reading comes first and is complete (malformed: 2), then the claims are checked
// (refuted: 3), as for the other kinds.

#include "region_check.h"

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace check {
namespace {

// Spec limits on the quadtrees: levels below the root, and leaves in one certificate.
constexpr int kMaxTreeDepth = 40;
constexpr std::size_t kMaxLeaves = 2000000;

// ---------------------------------------------------------------- strict reading

std::string key_path(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }
std::string index_path(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

const Json& expect_type(const Json& j, Json::Type t, const std::string& path) {
  if (j.type != t) malformed(path + ": expected " + describe(t) + ", got " + describe(j.type));
  return j;
}

// The object at `path`, with only the listed members.
const Json& object_with(const Json& j, const std::string& path, std::initializer_list<const char*> allowed) {
  expect_type(j, Json::Type::kObject, path.empty() ? "(certificate)" : path);
  for (const auto& m : j.members) {
    bool known = false;
    for (const char* k : allowed) known = known || m.first == k;
    if (!known) malformed(key_path(path, m.first) + ": unknown field");
  }
  return j;
}

const Json& member(const Json& obj, const std::string& key, const std::string& path) {
  const Json* j = obj.find(key);
  if (!j) malformed(key_path(path, key) + ": required field is missing");
  return *j;
}

std::string text_of(const Json& obj, const std::string& key, const std::string& path) {
  return expect_type(member(obj, key, path), Json::Type::kString, key_path(path, key)).text;
}

// Numbers are strings holding exact rationals.
Q number_of(const Json& j, const std::string& path) {
  expect_type(j, Json::Type::kString, path);
  return exact_number(j.text, path);
}

std::vector<Q> numbers_of(const Json& j, const std::string& path, std::size_t count) {
  expect_type(j, Json::Type::kArray, path);
  if (j.items.size() != count) malformed(path + ": expected " + std::to_string(count) + " numbers");
  std::vector<Q> out;
  for (std::size_t i = 0; i < count; ++i) out.push_back(number_of(j.items[i], index_path(path, i)));
  return out;
}

// ---------------------------------------------------------------- quadtrees

// One box of a quadtree of the root square: at `depth` levels below the root, the
// (i, j)-th of the 2^depth x 2^depth grid (i along x, j along y; both below 2^40).
struct Cell {
  int depth;
  std::uint64_t i, j;
};

// Walks the preorder string `tree` ('1' a split into (low x, low y), (high x, low y),
// (low x, high y), (high x, high y), '0' a leaf), calling leaf(cell, number) for each
// leaf in order. Malformed for any character other than '0' and '1', a string that ends
// before its tree does or goes on after it, or a split below kMaxTreeDepth levels.
template <class Leaf>
void walk_tree(const std::string& tree, const std::string& path, Leaf leaf) {
  std::vector<Cell> stack{{0, 0, 0}};
  std::size_t pos = 0, leaves = 0;
  while (!stack.empty()) {
    const Cell cell = stack.back();
    stack.pop_back();
    if (pos == tree.size()) malformed(path + ": the tree ends early (a split without its four children)");
    const char ch = tree[pos++];
    if (ch == '0') {
      leaf(cell, leaves++);
    } else if (ch == '1') {
      if (cell.depth == kMaxTreeDepth)
        malformed(path + ": the tree is deeper than " + std::to_string(kMaxTreeDepth) + " levels (character " +
                  std::to_string(pos - 1) + ")");
      const int d = cell.depth + 1;
      const std::uint64_t i = 2 * cell.i, j = 2 * cell.j;
      stack.push_back({d, i + 1, j + 1});  // popped last
      stack.push_back({d, i, j + 1});
      stack.push_back({d, i + 1, j});
      stack.push_back({d, i, j});  // popped first
    } else {
      malformed(path + ": character " + std::to_string(pos - 1) + " is not '0' or '1'");
    }
  }
  if (pos != tree.size())
    malformed(path + ": characters after the end of the tree (from character " + std::to_string(pos) + ")");
}

// ---------------------------------------------------------------- the document

struct Facet {
  std::string path;
  Vec3 n;
  Q alpha;
  Vec2 beta;
  std::string tree;
};

struct Entry {
  std::string path;
  Vec3 v;
  std::string kind;  // ccw, cw, translation
  bool has_cor = false;
  Vec2 cor;
  bool envelope = false;  // source "envelope", else "stable"
  Q x0, y0, side;         // envelope: the root square
  std::vector<Facet> facets;
};

Entry read_entry(const Json& j, const std::string& path, bool points_support, std::size_t* leaves) {
  expect_type(j, Json::Type::kObject, path);
  Entry e;
  e.path = path;
  const std::string source = text_of(j, "source", path);
  if (source != "stable" && source != "envelope")
    malformed(key_path(path, "source") + ": expected \"stable\" or \"envelope\"");
  e.envelope = source == "envelope";
  if (e.envelope) object_with(j, path, {"v", "kind", "cor", "source", "envelope"});
  else object_with(j, path, {"v", "kind", "cor", "source"});
  const std::vector<Q> v = numbers_of(member(j, "v", path), key_path(path, "v"), 3);
  e.v = {v[0], v[1], v[2]};
  e.kind = text_of(j, "kind", path);
  if (e.kind != "ccw" && e.kind != "cw" && e.kind != "translation")
    malformed(key_path(path, "kind") + ": expected \"ccw\", \"cw\" or \"translation\"");
  const Json& cor = member(j, "cor", path);
  if (cor.type != Json::Type::kNull) {
    if (cor.type != Json::Type::kArray)
      malformed(key_path(path, "cor") + ": expected null or an array, got " + describe(cor.type));
    const std::vector<Q> p = numbers_of(cor, key_path(path, "cor"), 2);
    e.has_cor = true;
    e.cor = {p[0], p[1]};
  }
  if (!e.envelope) return e;

  const std::string epath = key_path(path, "envelope");
  const Json& env = object_with(member(j, "envelope", path), epath, {"root", "facets"});
  const std::vector<Q> root = numbers_of(member(env, "root", epath), key_path(epath, "root"), 3);
  e.x0 = root[0];
  e.y0 = root[1];
  e.side = root[2];
  if (sgn(e.side) <= 0) malformed(key_path(epath, "root") + ": the side of the root square must be positive");
  const std::string fpath = key_path(epath, "facets");
  const Json& facets = expect_type(member(env, "facets", epath), Json::Type::kArray, fpath);
  for (std::size_t k = 0; k < facets.items.size(); ++k) {
    const std::string p = index_path(fpath, k);
    const Json& f = object_with(facets.items[k], p, {"normal", "alpha", "beta", "tree"});
    Facet facet;
    facet.path = p;
    const std::vector<Q> n = numbers_of(member(f, "normal", p), key_path(p, "normal"), 3);
    facet.n = {n[0], n[1], n[2]};
    facet.alpha = number_of(member(f, "alpha", p), key_path(p, "alpha"));
    const std::vector<Q> beta = numbers_of(member(f, "beta", p), key_path(p, "beta"), 2);
    facet.beta = {beta[0], beta[1]};
    facet.tree = text_of(f, "tree", p);
    const std::string tpath = key_path(p, "tree");
    if (points_support && facet.tree != "0")
      malformed(tpath + ": a support region of points takes the tree \"0\" (the bound is checked at each point)");
    walk_tree(facet.tree, tpath, [&](const Cell&, std::size_t) {
      if (++*leaves > kMaxLeaves)
        malformed(tpath + ": more than " + std::to_string(kMaxLeaves) + " leaves in the certificate");
    });
    e.facets.push_back(std::move(facet));
  }
  return e;
}

// ---------------------------------------------------------------- exact comparisons

// n >= a sqrt(r), r >= 0.
bool at_least_times_root(const Q& n, const Q& a, const Q& r) {
  if (sgn(a) <= 0) {
    if (sgn(n) >= 0) return true;
    return n * n <= a * a * r;  // |n| <= |a| sqrt(r)
  }
  return sgn(n) >= 0 && n * n >= a * a * r;
}

// k - p sqrt(r) - sqrt(q) >= 0 for p, r, q >= 0: k >= 0 and, squared,
// k^2 - p^2 r - q >= 2 p sqrt(r q), squared again.
bool minus_two_roots_nonnegative(const Q& k, const Q& p, const Q& r, const Q& q) {
  if (sgn(k) < 0) return false;
  const Q e = k * k - p * p * r - q;
  if (sgn(e) < 0) return false;
  return e * e >= 4 * p * p * r * q;
}

// Rational bounds lo <= sqrt(q) <= hi for q > 0, about 64 bits apart in relative terms:
// q = n/d, s = floor(sqrt(n d 4^k)), sqrt(q) in [s, s + 1] / (d 2^k).
void sqrt_bounds(const Q& q, Q& lo, Q& hi) {
  const mpz_class n = q.get_num(), d = q.get_den();
  const mpz_class nd = n * d;
  const long bits = static_cast<long>(mpz_sizeinbase(nd.get_mpz_t(), 2));
  const unsigned long k = bits >= 130 ? 0 : static_cast<unsigned long>((131 - bits) / 2);
  mpz_class scaled = nd << (2 * k), root;
  mpz_sqrt(root.get_mpz_t(), scaled.get_mpz_t());
  const mpz_class den = d << k;
  lo = Q(root, den);
  hi = Q(mpz_class(root + 1), den);
  lo.canonicalize();
  hi.canonicalize();
}

// ---------------------------------------------------------------- one facet's bound

// Whether the closed box meets the closed support polygon: an edge meets the box, or
// (no edge does) the box's center lies in the polygon. An edge meets the box exactly
// when their bounding boxes overlap and the box's corners are not all strictly on one
// side of the edge's line (separating axes). Equivalent to docs/certificates.md's test:
// no support vertex in B (each vertex ends an edge), no edge meeting a side of B, B's
// center not in the polygon.
class SupportPolygon {
 public:
  explicit SupportPolygon(const std::vector<Vec2>& p) : p_(p) {
    lo_ = hi_ = p_.front();
    for (const Vec2& q : p_) {
      if (q.x < lo_.x) lo_.x = q.x;
      if (q.y < lo_.y) lo_.y = q.y;
      if (q.x > hi_.x) hi_.x = q.x;
      if (q.y > hi_.y) hi_.y = q.y;
    }
  }

  bool meets(const Q& xlo, const Q& xhi, const Q& ylo, const Q& yhi) {
    if (hi_.x < xlo || lo_.x > xhi || hi_.y < ylo || lo_.y > yhi) return false;
    const std::size_t m = p_.size();
    for (std::size_t k = 0; k < m; ++k)
      if (edge_meets(p_[k], p_[(k + 1) % m], xlo, xhi, ylo, yhi)) return true;
    cx_ = xlo + xhi;
    cx_ /= 2;
    cy_ = ylo + yhi;
    cy_ /= 2;
    return contains(cx_, cy_);
  }

 private:
  const std::vector<Vec2>& p_;
  Vec2 lo_, hi_;
  Q cx_, cy_, t1_, t2_, t3_;

  // sign((b - a) x (q - a)) for q = (qx, qy).
  int side(const Vec2& a, const Vec2& b, const Q& qx, const Q& qy) {
    t1_ = b.x - a.x;
    t2_ = qy - a.y;
    t1_ *= t2_;
    t2_ = b.y - a.y;
    t3_ = qx - a.x;
    t2_ *= t3_;
    t1_ -= t2_;
    return sgn(t1_);
  }

  bool edge_meets(const Vec2& a, const Vec2& b, const Q& xlo, const Q& xhi, const Q& ylo, const Q& yhi) {
    if ((a.x < xlo && b.x < xlo) || (a.x > xhi && b.x > xhi) || (a.y < ylo && b.y < ylo) || (a.y > yhi && b.y > yhi))
      return false;
    const int s1 = side(a, b, xlo, ylo), s2 = side(a, b, xhi, ylo), s3 = side(a, b, xlo, yhi), s4 = side(a, b, xhi, yhi);
    const bool all_left = s1 > 0 && s2 > 0 && s3 > 0 && s4 > 0;
    const bool all_right = s1 < 0 && s2 < 0 && s3 < 0 && s4 < 0;
    return !all_left && !all_right;
  }

  // The closed polygon contains (qx, qy): on an edge, or an odd number of crossings of
  // the ray to +x (the half-open rule on the edges' y ranges).
  bool contains(const Q& qx, const Q& qy) {
    bool inside = false;
    const std::size_t m = p_.size();
    for (std::size_t k = 0; k < m; ++k) {
      const Vec2 &a = p_[k], &b = p_[(k + 1) % m];
      const int s = side(a, b, qx, qy);
      if (s == 0 && !(qx < a.x && qx < b.x) && !(qx > a.x && qx > b.x) && !(qy < a.y && qy < b.y) &&
          !(qy > a.y && qy > b.y))
        return true;
      const bool a_above = a.y > qy, b_above = b.y > qy;
      if (a_above == b_above) continue;
      // The edge crosses the line y = qy right of the point exactly when the point is on
      // the edge's left for an upward edge (on its right for a downward one).
      if (b_above ? s > 0 : s < 0) inside = !inside;
    }
    return inside;
  }
};

// The bound of one facet n with (alpha, beta) for the direction with rotation center c
// and sense s: h(x) = n . g(x) - alpha - beta . x, with n . g(x) = N(x) / |x - c|,
// N(x) = s n2 |x - c|^2 + b . (x - c), b = s (n1 + n2 c_x, n2 c_y - n0); at x = c every
// value in [-|b|, |b|].
class FacetBound {
 public:
  FacetBound(const Facet& f, const Vec2& c, int s) : f_(f), c_(c) {
    a_ = f.n[2];
    if (s < 0) a_ = -a_;
    bx_ = f.n[1] + f.n[2] * c.x;
    by_ = f.n[2] * c.y - f.n[0];
    if (s < 0) {
      bx_ = -bx_;
      by_ = -by_;
    }
    b2_ = bx_ * bx_ + by_ * by_;
    k_ = -f.alpha - f.beta.x * c.x - f.beta.y * c.y;
    p_ = abs(f.n[2]) + abs(f.beta.x) + abs(f.beta.y);
    if (sgn(a_) > 0) {  // the vertices of the convex parabolas a t^2 + b t
      vx_ = -bx_ / (2 * a_);
      vy_ = -by_ / (2 * a_);
      mx_ = -bx_ * bx_ / (4 * a_);
      my_ = -by_ * by_ / (4 * a_);
    }
  }

  // h >= 0 at the support point p.
  bool holds_at(const Vec2& p) {
    if (p.x == c_.x && p.y == c_.y) return at_least_times_root(k_, Q(1), b2_);  // K - |b| >= 0
    const Q dx = p.x - c_.x, dy = p.y - c_.y;
    const Q r2 = dx * dx + dy * dy;
    const Q n = a_ * r2 + bx_ * dx + by_ * dy;
    return at_least_times_root(n, f_.alpha + f_.beta.x * p.x + f_.beta.y * p.y, r2);
  }

  // h >= 0 on the closed box, by the "anywhere" bound or, when c is not in it, by the
  // "away from the rotation center" bound.
  bool holds_on(const Q& xlo, const Q& xhi, const Q& ylo, const Q& yhi) {
    // Offsets of the box's sides from c.
    lx_ = xlo - c_.x;
    hx_ = xhi - c_.x;
    ly_ = ylo - c_.y;
    hy_ = yhi - c_.y;
    // rho_max^2 = R_B^2: the farthest corner.
    t1_ = lx_ * lx_;
    t2_ = hx_ * hx_;
    far2_ = t1_ > t2_ ? t1_ : t2_;
    t1_ = ly_ * ly_;
    t2_ = hy_ * hy_;
    far2_ += t1_ > t2_ ? t1_ : t2_;
    const bool c_inside = sgn(lx_) <= 0 && sgn(hx_) >= 0 && sgn(ly_) <= 0 && sgn(hy_) >= 0;
    if (!c_inside && away(xlo, xhi, ylo, yhi)) return true;
    if (minus_two_roots_nonnegative(k_, p_, far2_, b2_)) return true;  // anywhere
    return !c_inside && taylor(xlo, xhi, ylo, yhi);
  }

 private:
  const Facet& f_;
  const Vec2& c_;
  Q a_, bx_, by_, b2_, k_, p_, vx_, vy_, mx_, my_;
  Q lx_, hx_, ly_, hy_, far2_, near2_, nmin_, amax_, t1_, t2_, t3_;

  // min of a t^2 + b t over [lo, hi], into out.
  void parabola_min(const Q& b, const Q& vertex, const Q& vertex_value, const Q& lo, const Q& hi, Q& out) {
    if (sgn(a_) > 0 && lo <= vertex && vertex <= hi) {
      out = vertex_value;
      return;
    }
    // At the ends: t (a t + b).
    t1_ = a_ * lo;
    t1_ += b;
    t1_ *= lo;
    t2_ = a_ * hi;
    t2_ += b;
    t2_ *= hi;
    out = t1_ < t2_ ? t1_ : t2_;
  }

  // Taylor about the box's center p (c not in the box): h(x) >= h(p) - |h_x(p)| wx -
  // |h_y(p)| wy - (M/2)(wx^2 + wy^2), with (wx, wy) the half-widths and M = |a| / rho_min
  // + 2 |b| / rho_min^2 bounding the Hessian norm of the facet value at distance at least
  // rho_min (the distance from c to the box). With d = p - c and rho = |d|:
  // h(p) = N(p) / rho - alpha - beta . p and h_x(p) = G_x / rho^3 - beta_x,
  // G_x = d_x (a rho^2 - b . d) + b_x rho^2 (likewise y). The square roots are bounded
  // by sqrt_bounds, every other step is exact.
  bool taylor(const Q& xlo, const Q& xhi, const Q& ylo, const Q& yhi) {
    const Q wx = (xhi - xlo) / 2, wy = (yhi - ylo) / 2;
    const Q px = xlo + wx, py = ylo + wy;
    const Q dx = px - c_.x, dy = py - c_.y;
    const Q r2 = dx * dx + dy * dy;
    Q rlo, rhi;
    sqrt_bounds(r2, rlo, rhi);
    const Q bd = bx_ * dx + by_ * dy;
    const Q n = a_ * r2 + bd;
    Q lower = sgn(n) >= 0 ? Q(n / rhi) : Q(n / rlo);  // N(p) / rho, from below
    lower -= f_.alpha + f_.beta.x * px + f_.beta.y * py;
    const Q r3lo = rlo * rlo * rlo, r3hi = rhi * rhi * rhi;
    const Q common = a_ * r2 - bd;
    // |G / rho^3 - beta_c| from above.
    auto slope = [&](const Q& d, const Q& b, const Q& beta) {
      const Q g = d * common + b * r2;
      const Q one = sgn(g) >= 0 ? Q(g / r3hi) : Q(g / r3lo), other = sgn(g) >= 0 ? Q(g / r3lo) : Q(g / r3hi);
      const Q e1 = abs(Q(one - beta)), e2 = abs(Q(other - beta));
      return e1 > e2 ? e1 : e2;
    };
    lower -= slope(dx, bx_, f_.beta.x) * wx + slope(dy, by_, f_.beta.y) * wy;
    if (sgn(lower) < 0) return false;
    // rho_min from below, |b| from above.
    Q near2 = 0;
    if (sgn(lx_) > 0) near2 += lx_ * lx_;
    else if (sgn(hx_) < 0) near2 += hx_ * hx_;
    if (sgn(ly_) > 0) near2 += ly_ * ly_;
    else if (sgn(hy_) < 0) near2 += hy_ * hy_;
    Q nlo, nhi, blo, bhi;
    sqrt_bounds(near2, nlo, nhi);
    if (sgn(b2_) > 0) sqrt_bounds(b2_, blo, bhi);
    else bhi = 0;
    const Q m = abs(a_) / nlo + 2 * bhi / (nlo * nlo);
    lower -= m / 2 * (wx * wx + wy * wy);
    return sgn(lower) >= 0;
  }

  bool away(const Q& xlo, const Q& xhi, const Q& ylo, const Q& yhi) {
    // N_min: N is a t^2 + bx t in t = x - c_x plus a u^2 + by u in u = y - c_y.
    parabola_min(bx_, vx_, mx_, lx_, hx_, nmin_);
    parabola_min(by_, vy_, my_, ly_, hy_, t3_);
    nmin_ += t3_;
    // A_max = alpha + max beta_x x + max beta_y y over the box.
    t1_ = f_.beta.x * xlo;
    t2_ = f_.beta.x * xhi;
    amax_ = t1_ > t2_ ? t1_ : t2_;
    t1_ = f_.beta.y * ylo;
    t2_ = f_.beta.y * yhi;
    amax_ += t1_ > t2_ ? t1_ : t2_;
    amax_ += f_.alpha;
    if (sgn(nmin_) >= 0) return at_least_times_root(nmin_, amax_, far2_);
    // rho_min^2: the distance from c to the box (c is not in it, so it is positive).
    near2_ = 0;
    if (sgn(lx_) > 0) near2_ += lx_ * lx_;
    else if (sgn(hx_) < 0) near2_ += hx_ * hx_;
    if (sgn(ly_) > 0) near2_ += ly_ * ly_;
    else if (sgn(hy_) < 0) near2_ += hy_ * hy_;
    return at_least_times_root(nmin_, amax_, near2_);
  }
};

std::string interval(const Q& lo, const Q& hi) { return "[" + str(lo) + ", " + str(hi) + "]"; }

// ---------------------------------------------------------------- the facets of F

Vec3 cross3(const Vec3& a, const Vec3& b) {
  return {Q(a[1] * b[2] - a[2] * b[1]), Q(a[2] * b[0] - a[0] * b[2]), Q(a[0] * b[1] - a[1] * b[0])};
}
Q dot3(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
bool zero3(const Vec3& a) { return sgn(a[0]) == 0 && sgn(a[1]) == 0 && sgn(a[2]) == 0; }

// The inward facet normals of F = cone(generators), as docs/certificates.md derives them:
// generators spanning R^3, every nonzero g_i x g_j with all generators on its
// nonnegative side; spanning a plane with normal m, m and -m and the in-plane normals
// m x g_i, g_i x m with all generators on their nonnegative side.
std::vector<Vec3> facets_of_cone(const std::vector<Vec3>& g) {
  auto supports = [&](const Vec3& m) {
    if (zero3(m)) return false;
    for (const Vec3& x : g)
      if (sgn(dot3(m, x)) < 0) return false;
    return true;
  };
  // Kept as primitive integer vectors (a positive multiple), each once.
  std::vector<Vec3> out;
  auto keep = [&](const Vec3& m) {
    const Vec3 p = primitive(m);
    for (const Vec3& q : out)
      if (q[0] == p[0] && q[1] == p[1] && q[2] == p[2]) return;
    out.push_back(p);
  };
  bool spans_space = false;
  Vec3 plane{Q(0), Q(0), Q(0)};
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::size_t j = 0; j < g.size(); ++j) {
      if (i == j) continue;
      const Vec3 m = cross3(g[i], g[j]);
      if (zero3(m)) continue;
      plane = m;
      for (const Vec3& x : g) spans_space = spans_space || sgn(dot3(m, x)) != 0;
    }
  if (spans_space) {
    for (std::size_t i = 0; i < g.size(); ++i)
      for (std::size_t j = 0; j < g.size(); ++j)
        if (i != j) {
          const Vec3 m = cross3(g[i], g[j]);
          if (supports(m)) keep(m);
        }
    return out;
  }
  // A plane (mu = 0; the two ends are distinct, so the generators are not all parallel).
  keep(plane);
  keep({Q(-plane[0]), Q(-plane[1]), Q(-plane[2])});
  for (const Vec3& x : g)
    for (const Vec3& m : {cross3(plane, x), cross3(x, plane)})
      if (supports(m)) keep(m);
  return out;
}

bool positive_multiple(const Vec3& listed, const Vec3& facet) {
  return zero3(cross3(listed, facet)) && sgn(dot3(listed, facet)) > 0;
}

// ---------------------------------------------------------------- the checks

class RegionVerifier {
 public:
  RegionVerifier(const Case& c, const LineGeometry& g) : case_(c), g_(g) {
    // F's generators (d, p x d): the friction-cone edges d = n +- mu perp_cw(n) at the ends.
    const Vec2 t{c.mu * g.n.y, -(c.mu * g.n.x)};
    for (const Vec2& d : {Vec2{g.n.x + t.x, g.n.y + t.y}, Vec2{g.n.x - t.x, g.n.y - t.y}})
      for (const Vec2& p : {g.a, g.b}) generators_.push_back({d.x, d.y, Q(p.x * d.y - p.y * d.x)});
    facets_ = facets_of_cone(generators_);
    // Theorem 4's strip: t . x over the slider's vertices (slider frame), t = b - a.
    strip_t_ = {g.b.x - g.a.x, g.b.y - g.a.y};
    for (std::size_t i = 0; i < c.vertices.size(); ++i) {
      const Q tx = strip_t_.x * (c.vertices[i].x - c.cof.x) + strip_t_.y * (c.vertices[i].y - c.cof.y);
      if (i == 0 || tx < strip_min_) strip_min_ = tx;
      if (i == 0 || tx > strip_max_) strip_max_ = tx;
    }
  }

  void check(const Entry& e) {
    const std::string& here = e.path;  // "directions[i]", or the region's path in a set certificate
    const Vec3& v = e.v;
    if (zero3(v)) refuted(here + ": the direction is zero");
    const int s = sgn(v[2]);
    const char* kind = s > 0 ? "ccw" : s < 0 ? "cw" : "translation";
    if (e.kind != kind) refuted(here + ": kind is \"" + e.kind + "\", but w = " + str(v[2]) + " makes it " + kind);
    Vec2 c;
    if (s == 0) {
      if (e.has_cor) refuted(here + ": cor must be null for a translation, not " + str(e.cor));
    } else {
      c = {Q(-v[1] / v[2]), Q(v[0] / v[2])};
      if (!e.has_cor) refuted(here + ": cor is null, but the rotation center is " + str(c));
      if (!(e.cor.x == c.x && e.cor.y == c.y))
        refuted(here + ": cor is " + str(e.cor) + ", but the rotation center (-vy/w, vx/w) is " + str(c));
    }
    if (!e.envelope) {
      for (std::size_t k = 0; k < 8; ++k)
        if (sgn(dot3(g_.halfspaces[k], v)) < 0)
          refuted(here + ": source stable, but " + str(v) + " violates " + kLabels[k] + " " + str(g_.halfspaces[k]) +
                  " of Stable");
      return;
    }
    if (s == 0) refuted(here + ": an envelope certificate is for a rotation (w != 0), not a translation");
    // Theorem 4: c outside the strip that holds the slider, on the side of the sense.
    const Q tc = strip_t_.x * c.x + strip_t_.y * c.y;
    if (s > 0 && !(tc < strip_min_))
      refuted(here + ": the rotation center " + str(c) + " is not outside Theorem 4's strip on the ccw side: t . c = " +
              str(tc) + " is not < " + str(strip_min_) + " (t = b - a = " + str(strip_t_) + ")");
    if (s < 0 && !(tc > strip_max_))
      refuted(here + ": the rotation center " + str(c) + " is not outside Theorem 4's strip on the cw side: t . c = " +
              str(tc) + " is not > " + str(strip_max_) + " (t = b - a = " + str(strip_t_) + ")");
    // Every facet of F has a certificate.
    for (const Vec3& m : facets_) {
      bool found = false;
      for (const Facet& f : e.facets) found = found || positive_multiple(f.n, m);
      if (!found)
        refuted(here + ": the facet " + str(m) + " of F has no certificate (no listed normal is a positive multiple of it)");
    }
    // The root square contains the support region.
    const Q x1 = e.x0 + e.side, y1 = e.y0 + e.side;
    for (const Vec2& p : case_.support)
      if (p.x < e.x0 || p.x > x1 || p.y < e.y0 || p.y > y1)
        refuted(here + ": the root square " + interval(e.x0, x1) + " x " + interval(e.y0, y1) +
                " does not contain the support point " + str(p));
    // The sides of the boxes, by depth: side / 2^depth.
    width_.assign(kMaxTreeDepth + 1, e.side);
    for (int d = 1; d <= kMaxTreeDepth; ++d) mpq_div_2exp(width_[d].get_mpq_t(), width_[d - 1].get_mpq_t(), 1);
    for (std::size_t k = 0; k < e.facets.size(); ++k) facet(e, e.facets[k], c, s, here + ": facets[" + std::to_string(k) + "]");
  }

 private:
  const Case& case_;
  const LineGeometry& g_;
  std::vector<Vec3> generators_, facets_;
  Vec2 strip_t_;
  Q strip_min_, strip_max_;
  std::vector<Q> width_;  // the current direction's box sides by depth

  void facet(const Entry& e, const Facet& f, const Vec2& c, int s, const std::string& here_k) {
    const std::string here = here_k + " (normal " + str(f.n) + ")";
    if (sgn(f.alpha) < 0) refuted(here + ": alpha = " + str(f.alpha) + " is negative");
    FacetBound bound(f, c, s);
    if (case_.support_kind == Case::Support::kPoints) {
      for (const Vec2& p : case_.support)
        if (!bound.holds_at(p)) refuted(here + ": the bound fails at the support point " + str(p));
      return;
    }
    SupportPolygon polygon(case_.support);
    Q xlo, xhi, ylo, yhi;
    walk_tree(f.tree, here, [&](const Cell& cell, std::size_t number) {
      const Q& w = width_[cell.depth];
      xlo = w * static_cast<unsigned long>(cell.i);
      xlo += e.x0;
      xhi = xlo + w;
      ylo = w * static_cast<unsigned long>(cell.j);
      ylo += e.y0;
      yhi = ylo + w;
      if (bound.holds_on(xlo, xhi, ylo, yhi)) return;
      if (!polygon.meets(xlo, xhi, ylo, yhi)) return;
      refuted(here + ": leaf " + std::to_string(number) + ", the box " + interval(xlo, xhi) + " x " + interval(ylo, yhi) +
              ", meets the support region and neither bound proves h >= 0 on it");
    });
  }
};

}  // namespace

namespace {

// An unambiguous text of a JSON value: every string and number literal length-prefixed,
// so that two values have the same text only when they are the same value written the
// same way.
void memo_text(const Json& j, std::string* out) {
  auto counted = [out](char tag, const std::string& s) {
    *out += tag;
    *out += std::to_string(s.size());
    *out += ':';
    *out += s;
  };
  switch (j.type) {
    case Json::Type::kNull: *out += 'n'; break;
    case Json::Type::kBool: *out += j.boolean ? 't' : 'f'; break;
    case Json::Type::kNumber: counted('#', j.text); break;
    case Json::Type::kString: counted('s', j.text); break;
    case Json::Type::kArray:
      *out += '[';
      for (const Json& item : j.items) memo_text(item, out);
      *out += ']';
      break;
    case Json::Type::kObject:
      *out += '{';
      for (const auto& m : j.members) {
        counted('k', m.first);
        memo_text(m.second, out);
      }
      *out += '}';
      break;
  }
}

}  // namespace

std::vector<Vec3> check_region_directions(const Json& directions, const std::string& path, const Case& c,
                                          const CaseContact& contact, RegionMemo* memo) {
  std::string key;
  if (memo) {
    key = std::to_string(contact.id.size()) + ":" + contact.id;
    memo_text(directions, &key);
    const auto it = memo->find(key);
    if (it != memo->end()) return it->second;
  }
  const bool points = c.support_kind == Case::Support::kPoints;
  const Json& dirs = expect_type(directions, Json::Type::kArray, path);
  std::vector<Entry> entries;
  std::size_t leaves = 0;
  for (std::size_t i = 0; i < dirs.items.size(); ++i)
    entries.push_back(read_entry(dirs.items[i], index_path(path, i), points, &leaves));
  const LineGeometry g = line_geometry(c, contact);  // refutes a contact off the hull
  RegionVerifier verifier(c, g);
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    verifier.check(entries[i]);
    out.push_back(entries[i].v);
  }
  if (memo) memo->emplace(std::move(key), out);
  return out;
}

int check_certified_region(const Json& root, const Case& c, std::ostream& out) {
  object_with(root, "", {"format", "kind", "case", "case_fingerprint", "contact", "directions", "counts", "grid",
                         "samples"});
  const std::string id = text_of(root, "contact", "");
  const CaseContact* contact = c.find(id);
  if (!contact) malformed("contact: \"" + id + "\" is not a contact of the case");
  if (!contact->is_line()) malformed("contact: \"" + id + "\" is not a line contact");
  const bool points = c.support_kind == Case::Support::kPoints;
  const Json& dirs = expect_type(member(root, "directions", ""), Json::Type::kArray, "directions");
  std::vector<Entry> entries;
  std::size_t leaves = 0, envelopes = 0;
  for (std::size_t i = 0; i < dirs.items.size(); ++i) {
    entries.push_back(read_entry(dirs.items[i], index_path("directions", i), points, &leaves));
    envelopes += entries.back().envelope ? 1 : 0;
  }

  const LineGeometry g = line_geometry(c, *contact);  // refutes a contact off the hull
  RegionVerifier verifier(c, g);
  for (std::size_t i = 0; i < entries.size(); ++i) verifier.check(entries[i]);
  out << "pushcert-check: certified region established for " << c.name << " contact " << id << ": " << entries.size()
      << (entries.size() == 1 ? " direction (" : " directions (") << entries.size() - envelopes << " stable, "
      << envelopes << " envelope)\n";
  return kOk;
}

}  // namespace check
