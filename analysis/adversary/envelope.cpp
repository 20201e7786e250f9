#include "analysis/adversary/envelope.h"

#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <utility>

#include "analysis/adversary/kernels.h"
#include "analysis/adversary/origin_lp.h"
#include "analysis/adversary/slack_facets.h"
#include "analysis/adversary/support_distribution.h"
#include "geometry/polygon.h"
#include "geometry/velocity.h"

namespace pushcert {

const char* to_string(EnvelopeFailure failure) {
  switch (failure) {
    case EnvelopeFailure::kNone: return "none";
    case EnvelopeFailure::kTranslation: return "translation";
    case EnvelopeFailure::kLpNotPositive: return "lp_not_positive";
    case EnvelopeFailure::kCoverTooDeep: return "cover_too_deep";
    case EnvelopeFailure::kDipPersists: return "dip_persists";
  }
  return "?";
}

bool cof_radius_holds(const EnvelopeCertificate& cert, const Rational& radius) {
  if (sign(radius) < 0) return false;
  const Rational r2 = radius * radius;
  for (const EnvelopeFacet& f : cert.facets)
    if (sign(f.alpha) < 0 || f.alpha * f.alpha < r2 * squared_length(f.beta)) return false;
  return true;
}

bool outside_theorem4_strip(const Slider& slider, const StableRegion& region, const Vec3& v) {
  const int s = sign(v.z);
  if (s == 0) return false;
  const Vec2 t = region.contact.b - region.contact.a;
  const Rational tc = dot(t, rotation_center(v));
  return s > 0 ? tc < slider.slider_min(t) : slider.slider_max(t) < tc;
}

namespace {

// Interval arithmetic with outward rounding: Interval_nt<false> needs the FPU rounding
// towards +inf, set by a Protect_FPU_rounding<true> guard around every use below.
// Rationals are converted to intervals outside the guards (CGAL::to_interval).
using IA = CGAL::Interval_nt<false>;

// Classes of the boxes of the root square's quadtree against the closed support
// polygon, decided exactly once per contact down to kClassDepth levels.
enum : unsigned char { kOutside = 0, kInside = 1, kBoundary = 2 };
constexpr int kClassDepth = 10;

struct ClassNode {
  unsigned char cls = kBoundary;
  int child = -1;  // index of the first of four children (kBoundary above kClassDepth)
};

struct Box {
  Rational x0, y0, x1, y1;
};

bool in_box(const Box& B, const Vec2& p) { return B.x0 <= p.x && p.x <= B.x1 && B.y0 <= p.y && p.y <= B.y1; }

// A box with dyadic corners, exact in doubles (the root square's quadtree).
struct DyadicBox {
  double x0, y0, x1, y1;
  Box exact() const { return Box{Rational(x0), Rational(y0), Rational(x1), Rational(y1)}; }
};

// A support vertex as intervals, converted once.
struct VertexInterval {
  CGAL::Interval_nt<true> x, y;
};

// Whether the closed segment ab meets the closed box, decided in intervals where it is
// certain: by the separating axes of a segment and a box (x, y and the segment's
// normal), they meet exactly when their x ranges, their y ranges and the segment's line
// and the box overlap (closed). Nothing when the intervals do not decide.
std::optional<bool> segment_meets_box_filtered(const VertexInterval& a, const VertexInterval& b, const DyadicBox& B) {
  using I = CGAL::Interval_nt<true>;
  const I lox = CGAL::min(a.x, b.x), hix = CGAL::max(a.x, b.x), loy = CGAL::min(a.y, b.y), hiy = CGAL::max(a.y, b.y);
  if (hix.sup() < B.x0 || lox.inf() > B.x1 || hiy.sup() < B.y0 || loy.inf() > B.y1) return false;
  const bool ranges_meet = hix.inf() >= B.x0 && lox.sup() <= B.x1 && hiy.inf() >= B.y0 && loy.sup() <= B.y1;
  const I dx = b.x - a.x, dy = b.y - a.y;
  int pos = 0, neg = 0, unsure = 0;
  for (const double px : {B.x0, B.x1})
    for (const double py : {B.y0, B.y1}) {
      const I f = dx * (I(py) - a.y) - dy * (I(px) - a.x);
      if (f.inf() > 0) ++pos;
      else if (f.sup() < 0) ++neg;
      else if (f.inf() < 0 || f.sup() > 0) ++unsure;  // not certainly 0: undecided
    }
  if (pos == 4 || neg == 4) return false;
  // Every corner's side is known (a certain 0 is on the line): the line meets the box.
  if (unsure == 0 && ranges_meet) return true;
  if (ranges_meet && pos > 0 && neg > 0) return true;
  return std::nullopt;
}

// Whether (x, y) lies inside the polygon, by crossings of the ray to +x counted in
// intervals (the half-open rule); nothing when an interval does not decide. Meant for
// points away from the boundary (the centers of boxes that no edge meets).
std::optional<bool> inside_filtered(const std::vector<VertexInterval>& v, double x, double y) {
  using I = CGAL::Interval_nt<true>;
  bool inside = false;
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i) {
    const VertexInterval& a = v[i];
    const VertexInterval& b = v[(i + 1) % n];
    // a.y > y and b.y > y, each certain or not.
    auto above = [y](const I& t) -> std::optional<bool> {
      if (t.inf() > y) return true;
      if (t.sup() <= y) return false;
      return std::nullopt;
    };
    const std::optional<bool> ua = above(a.y), ub = above(b.y);
    if (!ua || !ub) return std::nullopt;
    if (*ua == *ub) continue;
    const I cross = a.x + (I(y) - a.y) * (b.x - a.x) / (b.y - a.y);
    if (cross.inf() > x) inside = !inside;
    else if (!(cross.sup() < x)) return std::nullopt;
  }
  return inside;
}

// Whether the closed segment ab meets the closed box.
bool segment_meets_box(const Vec2& a, const Vec2& b, const Box& B) {
  if (in_box(B, a) || in_box(B, b)) return true;
  if (std::max(a.x, b.x) < B.x0 || std::min(a.x, b.x) > B.x1 || std::max(a.y, b.y) < B.y0 ||
      std::min(a.y, b.y) > B.y1)
    return false;
  const Vec2 p00{B.x0, B.y0}, p10{B.x1, B.y0}, p01{B.x0, B.y1}, p11{B.x1, B.y1};
  return segments_meet(a, b, p00, p10) || segments_meet(a, b, p10, p11) || segments_meet(a, b, p11, p01) ||
         segments_meet(a, b, p01, p00);
}

}  // namespace

struct EnvelopeCertifier::Impl {
  const Slider& slider;
  const StableRegion& region;
  EnvelopeOptions opt;
  bool points = false;                 // a support region of points (legs)
  std::vector<Vec2> support;           // polygon vertices or the points
  SlackFacets facets;
  std::vector<double> norm;            // |n_k|
  std::vector<std::pair<double, double>> n_iv;  // n_k's components as intervals, 3 per facet
  Rational x0, y0, side;
  double dx0 = 0, dy0 = 0, dside = 0;
  std::shared_ptr<const std::vector<ClassNode>> cls_;  // shared by the certifiers of one support
  // The LP's columns: the base sample and the dips added for the current direction.
  std::vector<double> wx, wy, gx, gy, gm, rbuf;
  std::size_t base = 0;
  std::array<std::size_t, 3> initial{};
  std::vector<std::array<std::size_t, 3>> warm;
  std::size_t boxes = 0;
  // Per direction and facet, in the guard.
  struct Facet {
    IA a, px, py, r, K, P, bnorm;
    IA b0, b1;  // b = s (n1 + n2 c_x, n2 c_y - n0)
    double bx = 0, by = 0;  // beta (exact doubles)
    double al = 0;          // alpha (an exact double, >= 0)
  };

  Impl(const Slider& s, const StableRegion& reg, const EnvelopeOptions& o) : slider(s), region(reg), opt(o) {
    const SupportRegion& sr = slider.support();
    points = sr.kind == SupportRegion::Kind::kPoints;
    support = sr.vertices;
    facets = slack_facets(region.composite);
    for (const Vec3& n : facets.normals) {
      const double a = to_double(n.x), b = to_double(n.y), c = to_double(n.z);
      norm.push_back(std::sqrt(a * a + b * b + c * c));
      n_iv.push_back(CGAL::to_interval(n.x));
      n_iv.push_back(CGAL::to_interval(n.y));
      n_iv.push_back(CGAL::to_interval(n.z));
    }
    const std::shared_ptr<const Setup> setup = shared_setup(sr);
    x0 = setup->x0;
    y0 = setup->y0;
    side = setup->side;
    dx0 = setup->dx0;
    dy0 = setup->dy0;
    dside = setup->dside;
    cls_ = setup->cls;
    wx = setup->wx;
    wy = setup->wy;
    base = wx.size();
    initial = setup->initial;
    warm.assign(facets.normals.size(), initial);
  }

  // What a certifier needs of the support region alone (the root square, its classified
  // boxes, the LP's base sample): the same for every contact of a slider and every
  // friction coefficient, so it is computed once and shared, read-only, by the
  // certifiers of one support (a few recent supports are kept).
  struct Setup {
    SupportRegion region;
    std::size_t samples = 0;
    Rational x0, y0, side;
    double dx0 = 0, dy0 = 0, dside = 0;
    std::shared_ptr<const std::vector<ClassNode>> cls;
    std::vector<double> wx, wy;
    std::array<std::size_t, 3> initial{};
  };

  std::shared_ptr<const Setup> shared_setup(const SupportRegion& sr) {
    static std::mutex mutex;
    static std::vector<std::shared_ptr<const Setup>> recent;
    auto same = [&](const Setup& s) {
      return s.samples == opt.lp_samples && s.region.kind == sr.kind && s.region.vertices == sr.vertices &&
             s.region.holes == sr.holes;
    };
    {
      const std::lock_guard<std::mutex> lock(mutex);
      for (const auto& s : recent)
        if (same(*s)) return s;
    }
    auto s = std::make_shared<Setup>();
    s->region = sr;
    s->samples = opt.lp_samples;
    root_square();
    s->x0 = x0;
    s->y0 = y0;
    s->side = side;
    s->dx0 = dx0;
    s->dy0 = dy0;
    s->dside = dside;
    auto tree = std::make_shared<std::vector<ClassNode>>();
    if (!points) {
      tree->emplace_back();
      std::vector<std::size_t> edges(support.size());
      for (std::size_t i = 0; i < edges.size(); ++i) edges[i] = i;
      std::vector<VertexInterval> iv;
      for (const Vec2& p : support)
        iv.push_back({CGAL::Interval_nt<true>(CGAL::to_interval(p.x)), CGAL::Interval_nt<true>(CGAL::to_interval(p.y))});
      classify(*tree, 0, DyadicBox{dx0, dy0, dx0 + dside, dy0 + dside}, edges, iv, 0);
    }
    s->cls = std::move(tree);
    SupportSample sample = sample_support(sr, opt.lp_samples);
    s->wx = std::move(sample.x);
    s->wy = std::move(sample.y);
    s->initial = OriginLp(s->wx, s->wy).initial_basis();
    const std::lock_guard<std::mutex> lock(mutex);
    for (const auto& r : recent)
      if (same(*r)) return r;
    recent.insert(recent.begin(), s);
    if (recent.size() > 4) recent.pop_back();
    return s;
  }

  // The smallest dyadic square [x0, x0 + side]^2 on a grid of side/64 holding the support.
  void root_square() {
    double xlo = std::numeric_limits<double>::infinity(), ylo = xlo, xhi = -xlo, yhi = -xlo;
    for (const Vec2& p : support) {
      const auto ix = CGAL::to_interval(p.x), iy = CGAL::to_interval(p.y);
      xlo = std::min(xlo, ix.first);
      xhi = std::max(xhi, ix.second);
      ylo = std::min(ylo, iy.first);
      yhi = std::max(yhi, iy.second);
    }
    const double extent = std::max({xhi - xlo, yhi - ylo, 1e-300});
    double s = std::exp2(std::ceil(std::log2(extent)));
    for (;;) {
      const double q = s / 64;
      const double ax = std::floor(xlo / q) * q, ay = std::floor(ylo / q) * q;
      bool holds = true;
      const Rational rx(ax), ry(ay), rs(s);
      for (const Vec2& p : support)
        holds = holds && rx <= p.x && p.x <= rx + rs && ry <= p.y && p.y <= ry + rs;
      if (holds) {
        x0 = rx;
        y0 = ry;
        side = rs;
        dx0 = ax;
        dy0 = ay;
        dside = s;
        return;
      }
      s *= 2;
    }
  }

  // Classifies node `at` (box B, the support edges that met its parent) exactly: in
  // intervals where they decide, in rationals otherwise. The boxes are dyadic squares of
  // the root square, exact in doubles.
  void classify(std::vector<ClassNode>& cls, std::size_t at, const DyadicBox& B,
                const std::vector<std::size_t>& parent_edges, const std::vector<VertexInterval>& iv, int depth) {
    std::vector<std::size_t> edges;
    const std::size_t n = support.size();
    for (std::size_t i : parent_edges) {
      std::optional<bool> meets = segment_meets_box_filtered(iv[i], iv[(i + 1) % n], B);
      if (!meets) meets = segment_meets_box(support[i], support[(i + 1) % n], B.exact());
      if (*meets) edges.push_back(i);
    }
    if (edges.empty()) {
      const double mx = 0.5 * (B.x0 + B.x1), my = 0.5 * (B.y0 + B.y1);
      std::optional<bool> inside = inside_filtered(iv, mx, my);
      if (!inside) inside = locate_in_polygon(support, Vec2{Rational(mx), Rational(my)}) != Location::kOutside;
      cls[at].cls = *inside ? kInside : kOutside;
      return;
    }
    cls[at].cls = kBoundary;
    if (depth == kClassDepth) return;
    const int first = static_cast<int>(cls.size());
    cls[at].child = first;
    cls.resize(cls.size() + 4);
    const double xm = 0.5 * (B.x0 + B.x1), ym = 0.5 * (B.y0 + B.y1);
    const DyadicBox kids[4] = {{B.x0, B.y0, xm, ym}, {xm, B.y0, B.x1, ym}, {B.x0, ym, xm, B.y1}, {xm, ym, B.x1, B.y1}};
    for (int q = 0; q < 4; ++q) classify(cls, static_cast<std::size_t>(first + q), kids[q], edges, iv, depth + 1);
  }

  // Whether (x, y) lies in the support polygon, in doubles: where to add a dip to the
  // LP, a proposal only.
  bool roughly_inside(double x, double y) const {
    bool inside = false;
    const std::size_t n = support.size();
    for (std::size_t i = 0; i < n; ++i) {
      const double ax = to_double(support[i].x), ay = to_double(support[i].y);
      const double bx = to_double(support[(i + 1) % n].x), by = to_double(support[(i + 1) % n].y);
      if ((ay > y) != (by > y) && x < ax + (y - ay) * (bx - ax) / (by - ay)) inside = !inside;
    }
    return inside;
  }

  // The facet value minus the affine bound at (x, y), in doubles (dip detection only).
  double h_double(std::size_t k, double bx, double by, double x, double y, double vx, double vy, double w) const {
    double g0, g1, g2;
    kernels::unit_wrenches(&x, &y, 1, vx, vy, w, &g0, &g1, &g2);
    const double n0 = 0.5 * (n_iv[3 * k].first + n_iv[3 * k].second);
    const double n1 = 0.5 * (n_iv[3 * k + 1].first + n_iv[3 * k + 1].second);
    const double n2 = 0.5 * (n_iv[3 * k + 2].first + n_iv[3 * k + 2].second);
    return n0 * g0 + n1 * g1 + n2 * g2 - bx * x - by * y;
  }

  // Lower bound of min over t in [t0, t1] of a t^2 + p t (in the guard).
  static IA quad_min(const IA& a, const IA& p, double t0, double t1) {
    const IA T0(t0), T1(t1);
    const IA q0 = (a * T0 + p) * T0, q1 = (a * T1 + p) * T1;
    double lo = std::min(q0.inf(), q1.inf());
    if (a.sup() > 0) {
      if (a.inf() > 0) {
        const IA ts = -p / (IA(2) * a);
        if (ts.sup() >= t0 && ts.inf() <= t1) lo = std::min(lo, (-(CGAL::square(p)) / (IA(4) * a)).inf());
      } else {
        // The sign of a is not known: bound a t^2 and p t over the interval apart.
        const IA t(t0, t1);
        lo = std::min(lo, (a * CGAL::square(t) + p * t).inf());
      }
    }
    return IA(lo);
  }

  // Whether h >= 0 on the box [bx0, bx0 + w] x [by0, by0 + w] (in the guard).
  bool box_holds(const Facet& f, const IA& cx, const IA& cy, double bx0, double by0, double w) {
    ++boxes;
    const double bx1 = bx0 + w, by1 = by0 + w;  // exact: dyadic boxes of a dyadic root
    const IA dxl = IA(bx0) - cx, dxh = IA(bx1) - cx, dyl = IA(by0) - cy, dyh = IA(by1) - cy;
    // Distances from c to the box: nearest (0 when c may be inside) and farthest corner.
    const bool in_x = !(dxl.inf() > 0) && !(dxh.sup() < 0);
    const bool in_y = !(dyl.inf() > 0) && !(dyh.sup() < 0);
    const IA mx = in_x ? IA(0) : (dxl.inf() > 0 ? dxl : -dxh);
    const IA my = in_y ? IA(0) : (dyl.inf() > 0 ? dyl : -dyh);
    const IA Mx = IA(std::max(CGAL::abs(dxl).sup(), CGAL::abs(dxh).sup()));
    const IA My = IA(std::max(CGAL::abs(dyl).sup(), CGAL::abs(dyh).sup()));
    const IA rmax = CGAL::sqrt(CGAL::square(Mx) + CGAL::square(My));
    // Anywhere: h >= K - R P - |b|.
    if ((f.K - rmax * f.P - f.bnorm).inf() >= 0) return true;
    if (in_x && in_y) return false;
    const IA rmin = CGAL::sqrt(CGAL::square(mx) + CGAL::square(my));
    if (!(rmin.inf() > 0)) return false;
    // Away from c: h >= N_min / rho - A_max.
    const IA nmin = quad_min(f.a, f.px, bx0, bx1) + quad_min(f.a, f.py, by0, by1) + f.r;
    const IA amax = IA(f.bx) * IA(f.bx >= 0 ? bx1 : bx0) + IA(f.by) * IA(f.by >= 0 ? by1 : by0);
    const IA lo(nmin.inf());
    const IA q = lo.inf() >= 0 ? lo / IA(rmax.sup()) : lo / IA(rmin.inf());
    if ((q - IA(f.al) - amax).inf() >= 0) return true;
    // Taylor about the center p: h(x) >= h(p) - |h_x(p)| hw - |h_y(p)| hw - M hw^2 with
    // hw the half-width and M >= |n2| / rho + 2 |b| / rho^2, the Hessian norm of the
    // facet value at distance rho >= rho_min from c.
    const double hw = w / 2;
    const IA pcx = IA(bx0 + hw) - cx, pcy = IA(by0 + hw) - cy;
    const IA rho = CGAL::sqrt(CGAL::square(pcx) + CGAL::square(pcy));
    if (!(rho.inf() > 0)) return false;
    const IA ex = pcx / rho, ey = pcy / rho;
    const IA be = f.b0 * ex + f.b1 * ey;
    const IA hp = f.a * rho + be - IA(f.al) - IA(f.bx) * IA(bx0 + hw) - IA(f.by) * IA(by0 + hw);
    const IA gx = f.a * ex + (f.b0 - be * ex) / rho - IA(f.bx);
    const IA gy = f.a * ey + (f.b1 - be * ey) / rho - IA(f.by);
    const IA r0(rmin.inf());
    const IA M = CGAL::abs(f.a) / r0 + IA(2) * f.bnorm / CGAL::square(r0);
    const IA H(hw);
    return (hp - IA(CGAL::abs(gx).sup()) * H - IA(CGAL::abs(gy).sup()) * H - M * CGAL::square(H)).inf() >= 0;
  }

  struct CoverResult {
    bool ok = false;
    bool dip = false;
    double dip_x = 0, dip_y = 0;
  };

  // The cover of facet f as a preorder tree; on failure, a dip if one was seen.
  CoverResult cover(std::size_t k, const Facet& f, const IA& cx, const IA& cy, const double vd[3], std::string* tree) {
    CoverResult out;
    std::size_t budget = opt.box_budget;
    tree->clear();
    // Explicit recursion: (box, depth, class node or -1 below the classified levels,
    // class of that region).
    struct Item {
      double x, y, w;
      int depth;
      int node;
      unsigned char cls;
    };
    const std::vector<ClassNode>& cls = *cls_;
    std::vector<Item> stack;
    stack.push_back({dx0, dy0, dside, 0, 0, cls.empty() ? static_cast<unsigned char>(kBoundary) : cls[0].cls});
    while (!stack.empty()) {
      const Item it = stack.back();
      stack.pop_back();
      if (it.cls == kOutside) {
        tree->push_back('0');
        continue;
      }
      if (budget == 0) return out;
      --budget;
      if (box_holds(f, cx, cy, it.x, it.y, it.w)) {
        tree->push_back('0');
        continue;
      }
      // A dip: the affine bound is above the facet value at the box's center, in S.
      const double mx = it.x + it.w / 2, my = it.y + it.w / 2;
      {
        CGAL::Protect_FPU_rounding<true> nearest(CGAL_FE_TONEAREST);  // plain doubles for the estimate
        const bool inside = it.cls == kInside || roughly_inside(mx, my);
        if (inside && h_double(k, f.bx, f.by, mx, my, vd[0], vd[1], vd[2]) < 0) {
          out.dip = true;
          out.dip_x = mx;
          out.dip_y = my;
          return out;
        }
      }
      if (it.depth == opt.max_depth) return out;
      tree->push_back('1');
      const double h = it.w / 2;
      const Item kids[4] = {{it.x, it.y, h, it.depth + 1, -1, kBoundary},
                            {it.x + h, it.y, h, it.depth + 1, -1, kBoundary},
                            {it.x, it.y + h, h, it.depth + 1, -1, kBoundary},
                            {it.x + h, it.y + h, h, it.depth + 1, -1, kBoundary}};
      // Pushed in reverse so that the children come off the stack in tree order.
      for (int q = 3; q >= 0; --q) {
        Item kid = kids[q];
        if (it.node >= 0 && cls[static_cast<std::size_t>(it.node)].child >= 0) {
          kid.node = cls[static_cast<std::size_t>(it.node)].child + q;
          kid.cls = cls[static_cast<std::size_t>(kid.node)].cls;
          if (kid.cls != kBoundary) kid.node = -1;
        } else {
          kid.cls = it.cls;  // inside stays inside; boundary stays boundary
          kid.node = -1;
        }
        stack.push_back(kid);
      }
    }
    out.ok = true;
    return out;
  }

  // The bound at each support point (legs), in the guard.
  bool points_hold(const Facet& f, const Vec2& c, const IA& cx, const IA& cy,
                   const std::vector<std::pair<std::pair<double, double>, std::pair<double, double>>>& pts) {
    for (std::size_t i = 0; i < pts.size(); ++i) {
      ++boxes;
      if (support[i] == c) {
        if ((f.K - f.bnorm).inf() < 0) return false;
        continue;
      }
      const IA x(pts[i].first), y(pts[i].second);
      const IA n = f.a * (CGAL::square(x) + CGAL::square(y)) + f.px * x + f.py * y + f.r;
      const IA rho = CGAL::sqrt(CGAL::square(x - cx) + CGAL::square(y - cy));
      if (!(rho.inf() > 0)) return false;
      if ((n / rho - IA(f.al) - IA(f.bx) * x - IA(f.by) * y).inf() < 0) return false;
    }
    return true;
  }

  std::optional<EnvelopeCertificate> certify(const Vec3& v, EnvelopeFailure* failure) {
    auto fail = [&](EnvelopeFailure why) -> std::optional<EnvelopeCertificate> {
      if (failure) *failure = why;
      return std::nullopt;
    };
    const int s = sign(v.z);
    if (s == 0) return fail(EnvelopeFailure::kTranslation);
    const Vec2 c = rotation_center(v);
    const auto cxp = CGAL::to_interval(c.x), cyp = CGAL::to_interval(c.y);
    // The twist for the double wrenches: v / |w| keeps it finite.
    const Rational aw = s > 0 ? v.z : -v.z;
    const double vd[3] = {to_double(v.x / aw), to_double(v.y / aw), static_cast<double>(s)};
    std::vector<std::pair<std::pair<double, double>, std::pair<double, double>>> pts;
    if (points)
      for (const Vec2& p : support) pts.push_back({CGAL::to_interval(p.x), CGAL::to_interval(p.y)});
    // Columns: the base sample (dips of the last direction are dropped).
    wx.resize(base);
    wy.resize(base);
    gx.resize(base);
    gy.resize(base);
    gm.resize(base);
    kernels::unit_wrenches(wx.data(), wy.data(), base, vd[0], vd[1], vd[2], gx.data(), gy.data(), gm.data());
    EnvelopeCertificate cert;
    cert.v = v;
    cert.x0 = x0;
    cert.y0 = y0;
    cert.side = side;
    for (std::size_t k = 0; k < facets.normals.size(); ++k) {
      EnvelopeFacet ef;
      ef.normal = facets.normals[k];
      bool done = false;
      for (int round = 0; round < opt.lp_rounds && !done; ++round) {
        rbuf.resize(wx.size());
        bool cut = false;
        const UnitWrenchCosts costs{gx.data(), gy.data(), gm.data(), facets.unit[k]};
        std::array<std::size_t, 3> start = warm[k];
        OriginLpResult lp = solve_origin_lp(wx.data(), wy.data(), wx.size(), costs, start,
                                            std::numeric_limits<double>::infinity(), rbuf.data(), &cut);
        if (!lp.optimal && start != initial)
          lp = solve_origin_lp(wx.data(), wy.data(), wx.size(), costs, initial,
                               std::numeric_limits<double>::infinity(), rbuf.data(), &cut);
        if (!lp.optimal || !(lp.value > 1e-12)) return fail(EnvelopeFailure::kLpNotPositive);
        bool base_only = true;
        for (std::size_t b : lp.basis) base_only = base_only && b < base;
        if (base_only) warm[k] = lp.basis;
        // beta for the exact normal, rounded to 30 significant bits (an exact double).
        auto round30 = [](double x) {
          if (x == 0 || !std::isfinite(x)) return 0.0;
          int e;
          std::frexp(x, &e);
          const double q = std::ldexp(1.0, e - 30);
          return std::nearbyint(x / q) * q;
        };
        Facet f;
        f.bx = round30(lp.dual[1] * norm[k]);
        f.by = round30(lp.dual[2] * norm[k]);
        // alpha: a share of the LP's margin (for the exact normal), rounded down to 30
        // bits; the cover proves whatever is chosen, so the rounding decides nothing.
        if (opt.alpha_share > 0) {
          const double a = opt.alpha_share * lp.value * norm[k];
          if (a > 0 && std::isfinite(a)) {
            int e;
            std::frexp(a, &e);
            const double q = std::ldexp(1.0, e - 30);
            f.al = std::floor(a / q) * q;
          }
        }
        CoverResult res;
        {
          CGAL::Protect_FPU_rounding<true> guard;
          const IA n0(n_iv[3 * k]), n1(n_iv[3 * k + 1]), n2(n_iv[3 * k + 2]);
          const IA cx(cxp), cy(cyp), S(static_cast<double>(s));
          f.a = S * n2;
          f.px = S * (n1 - n2 * cx);
          f.py = S * (-n0 - n2 * cy);
          f.r = S * (n0 * cy - n1 * cx);
          f.K = -IA(f.al) - (IA(f.bx) * cx + IA(f.by) * cy);
          f.P = CGAL::abs(n2) + IA(std::fabs(f.bx)) + IA(std::fabs(f.by));
          f.b0 = S * (n1 + n2 * cx);
          f.b1 = S * (n2 * cy - n0);
          f.bnorm = CGAL::sqrt(CGAL::square(n1 + n2 * cx) + CGAL::square(n2 * cy - n0));
          if (points) {
            res.ok = points_hold(f, c, cx, cy, pts);
            ef.tree = "0";
          } else {
            res = cover(k, f, cx, cy, vd, &ef.tree);
          }
        }
        if (res.ok) {
          ef.beta = Vec2{Rational(f.bx), Rational(f.by)};
          ef.alpha = Rational(f.al);
          ef.leaves = static_cast<std::size_t>(std::count(ef.tree.begin(), ef.tree.end(), '0'));
          done = true;
        } else if (res.dip) {
          // The dip joins the LP's columns, for this facet's next round and the others.
          wx.push_back(res.dip_x);
          wy.push_back(res.dip_y);
          gx.push_back(0);
          gy.push_back(0);
          gm.push_back(0);
          kernels::unit_wrenches(&wx.back(), &wy.back(), 1, vd[0], vd[1], vd[2], &gx.back(), &gy.back(), &gm.back());
        } else {
          return fail(EnvelopeFailure::kCoverTooDeep);
        }
      }
      if (!done) return fail(EnvelopeFailure::kDipPersists);
      cert.facets.push_back(std::move(ef));
    }
    if (failure) *failure = EnvelopeFailure::kNone;
    return cert;
  }
};

EnvelopeCertifier::EnvelopeCertifier(const Slider& slider, const StableRegion& region, const EnvelopeOptions& options)
    : impl_(std::make_unique<Impl>(slider, region, options)) {}
EnvelopeCertifier::~EnvelopeCertifier() = default;

std::optional<EnvelopeCertificate> EnvelopeCertifier::certify(const Vec3& v, EnvelopeFailure* failure) {
  return impl_->certify(v, failure);
}
EnvelopeCertifier::EnvelopeCertifier(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

std::unique_ptr<EnvelopeCertifier> EnvelopeCertifier::clone() const {
  auto impl = std::make_unique<Impl>(*impl_);
  impl->boxes = 0;
  std::unique_ptr<EnvelopeCertifier> c(new EnvelopeCertifier(std::move(impl)));
  c->restart();
  return c;
}

void EnvelopeCertifier::set_alpha_share(double share) { impl_->opt.alpha_share = share; }

void EnvelopeCertifier::restart() { impl_->warm.assign(impl_->facets.normals.size(), impl_->initial); }
const Rational& EnvelopeCertifier::x0() const { return impl_->x0; }
const Rational& EnvelopeCertifier::y0() const { return impl_->y0; }
const Rational& EnvelopeCertifier::side() const { return impl_->side; }
std::size_t EnvelopeCertifier::boxes_bounded() const { return impl_->boxes; }

}  // namespace pushcert
