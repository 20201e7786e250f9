#include "geometry/outward_flattening.h"

#include <gmp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "geometry/polygon.h"
#include "geometry/segment_distance.h"

namespace pushcert {

namespace {

constexpr double kPi = 3.14159265358979323846;
// The finest grid (2^-kMaxGridBits in the unit frame) on which vertices are placed.
constexpr int kMaxGridBits = 56;

// m / 2^k, exactly.
Rational dyadic(long long m, int k) {
  Rational r(m);
  mpq_div_2exp(r.mpq(), r.mpq(), static_cast<mp_bitcnt_t>(k));
  return r;
}

// x rounded to the grid 2^-k (x is a double of magnitude below 2^(62 - k)).
Rational on_grid(double x, int k) { return dyadic(std::llround(std::ldexp(x, k)), k); }

// The affine frame of a conic: x = c + a u + b v, the conic being a^2 + b^2 = 1.
struct ConicFrame {
  Vec2 c, u, v;
  Rational det;  // cross(u, v), nonzero
  Vec2 to_unit(const Vec2& x) const {
    const Vec2 d = x - c;
    return Vec2{cross(d, v) / det, cross(u, d) / det};
  }
  Vec2 from_unit(const Vec2& w) const { return c + w.x * u + w.y * v; }
};

// The exponent k of a tolerance 2^-k in the unit frame whose image is within `tol` in
// the drawing: 2^-2k (|u|^2 + |v|^2) <= tol^2 (the Frobenius norm bounds the map's).
int unit_tolerance_bits(const ConicFrame& f, const Rational& tol, const std::string& source) {
  const Rational scale2 = squared_length(f.u) + squared_length(f.v);
  const double estimate = to_double(tol) / std::sqrt(to_double(scale2));
  if (!std::isfinite(estimate) || !(estimate > 0))
    throw std::invalid_argument(source + ": the curve's size or the chord tolerance is out of range");
  int k = estimate >= 0.5 ? 1 : static_cast<int>(std::ceil(-std::log2(estimate)));
  const Rational tol2 = tol * tol;
  for (;; ++k) {
    if (k > kMaxGridBits - 8)
      throw std::invalid_argument(source + ": the chord tolerance is too small for the curve's size");
    const Rational t = dyadic(1, k);
    if (t * t * scale2 <= tol2) return k;
  }
}

std::vector<Vec2> conic_chain(const BoundaryPiece& piece, bool material_on_left, const Rational& tol) {
  ConicFrame f{piece.center, piece.u, piece.v, cross(piece.u, piece.v)};
  if (sign(f.det) == 0) throw std::invalid_argument(piece.source + ": a degenerate conic (its axes are parallel)");
  const double span = piece.t_to - piece.t_from;
  if (!(span > 0) || span > 2 * kPi + 1e-9)
    throw std::invalid_argument(piece.source + ": an arc's parameter range must be positive and at most a full turn");
  const bool full = piece.closed();
  // Traversed with t increasing, the curve turns left (its center on the left) when
  // the frame keeps orientation.
  const bool center_on_left = sign(f.det) > 0;
  const bool outside = center_on_left == material_on_left;

  const int k = unit_tolerance_bits(f, tol, piece.source);
  const Rational tau = dyadic(1, k);
  const double tau_d = std::ldexp(1.0, -k);
  const int grid = k + 6;  // vertices on a grid 64 times finer than the tolerance
  const double eps = tau_d / 4;
  const Rational one(1);
  const Vec2 s = f.to_unit(piece.from), e = f.to_unit(piece.to);
  const bool s_on = squared_length(s) == one, e_on = squared_length(e) == one;

  // Largest angular step: the chain's deviation stays below half the tolerance before
  // the margin eps and the rounding to the grid.
  const double step = outside ? 2 * std::acos(1 / (1 + tau_d / 2)) : 2 * std::acos(1 - tau_d / 2);
  std::size_t n = static_cast<std::size_t>(std::ceil(span / std::min(step, kPi / 2)));
  n = std::max<std::size_t>(n, full ? 4 : 1);
  for (int attempt = 0; attempt < 6; ++attempt, n *= 2) {
    const double dd = span / static_cast<double>(n);
    std::vector<Vec2> w;
    if (outside) {
      // Vertex j where the tangents at t_from + j dd and t_from + (j+1) dd meet, pushed
      // out by eps: every segment's line then passes at 1 + eps from the center.
      const double radius = (1 + eps) / std::cos(dd / 2);
      for (std::size_t j = 0; j < n; ++j) {
        const double t = piece.t_from + (static_cast<double>(j) + 0.5) * dd;
        w.push_back(Vec2{on_grid(radius * std::cos(t), grid), on_grid(radius * std::sin(t), grid)});
      }
    } else {
      for (std::size_t j = 1; j < n; ++j) {
        const double t = piece.t_from + static_cast<double>(j) * dd;
        w.push_back(Vec2{on_grid((1 - eps) * std::cos(t), grid), on_grid((1 - eps) * std::sin(t), grid)});
      }
    }
    if (outside && !w.empty()) {
      // The first and last vertices moved onto the tangents at exact end points, so a
      // straight segment that meets the arc tangentially continues along the chain's
      // first segment (a rounded corner's straight sides stay hull edges). The move is
      // along the end's radius, toward the curve, and keeps the vertex outside.
      auto onto_tangent = [&](const Vec2& p, const Vec2& at) { return p - (dot(p, at) - one) * at; };
      if (w.size() == 1 && s_on && e_on && sign(cross(s, e)) != 0) {
        // Where the two tangents p . s = 1 and p . e = 1 meet.
        const Rational det = cross(s, e);
        w[0] = Vec2{(e.y - s.y) / det, (s.x - e.x) / det};
      } else {
        if (s_on) w.front() = onto_tangent(w.front(), s);
        if (e_on) w.back() = onto_tangent(w.back(), e);
      }
    }
    bool ok = true;
    const Rational hi = (one + tau) * (one + tau), lo = (one - tau) * (one - tau);
    for (const Vec2& p : w) {
      const Rational r2 = squared_length(p);
      if (outside ? (r2 <= one || r2 > hi) : (r2 > one)) ok = false;
    }
    // The chain s, w..., e: each segment outside the open disk (outside) or no farther
    // than the tolerance from the circle (inside: min |p| >= 1 - tau).
    std::vector<Vec2> chain;
    chain.reserve(w.size() + 2);
    chain.push_back(s);
    chain.insert(chain.end(), w.begin(), w.end());
    chain.push_back(e);
    for (std::size_t j = 0; ok && j + 1 < chain.size(); ++j) {
      const bool at_s = j == 0, at_e = j + 2 == chain.size();
      if (outside && ((at_s && !s_on) || (at_e && !e_on))) continue;
      const Rational m = squared_distance_to_segment(Vec2{}, chain[j], chain[j + 1]);
      if (outside ? m < one : m < lo) ok = false;
    }
    if (!ok) continue;
    std::vector<Vec2> out;
    out.reserve(w.size());
    for (const Vec2& p : w) out.push_back(f.from_unit(p));
    return out;
  }
  throw std::invalid_argument(piece.source + ": the curve could not be flattened within the chord tolerance");
}

// A rational Bezier curve in homogeneous coordinates (w x, w y, w).
using Homogeneous = std::vector<Vec3>;

Vec2 project(const Vec3& h) { return Vec2{h.x / h.z, h.y / h.z}; }

// The two halves of the curve at parameter 1/2 (de Casteljau, exact).
void split_half(const Homogeneous& h, Homogeneous* left, Homogeneous* right) {
  Homogeneous work = h;
  const std::size_t d = h.size() - 1;
  left->assign(1, work.front());
  right->assign(1, work.back());
  const Rational half(1, 2);
  for (std::size_t level = 1; level <= d; ++level) {
    for (std::size_t i = 0; i + level <= d; ++i) work[i] = half * (work[i] + work[i + 1]);
    left->push_back(work.front());
    right->push_back(work[d - level]);
  }
  std::reverse(right->begin(), right->end());
}

// Appends the outward chain of the curve h (without its first point; with its last).
void bezier_chain(const Homogeneous& h, bool material_on_left, const Rational& half_tol2, int depth,
                  const std::string& source, std::vector<Vec2>* out) {
  std::vector<Vec2> p;
  p.reserve(h.size());
  for (const Vec3& x : h) p.push_back(project(x));
  const Vec2& a = p.front();
  const Vec2& b = p.back();
  bool flat = a != b;
  for (std::size_t i = 1; flat && i + 1 < p.size(); ++i)
    flat = squared_distance_to_segment(p[i], a, b) <= half_tol2;
  std::vector<Vec2> hull;
  std::size_t ia = 0, ib = 0;
  if (flat) {
    hull = convex_hull(p);
    ia = std::find(hull.begin(), hull.end(), a) - hull.begin();
    ib = std::find(hull.begin(), hull.end(), b) - hull.begin();
    flat = ia < hull.size() && ib < hull.size();
  }
  if (flat) {
    // The hull's boundary from a to b with the hull (so the curve) on the material side:
    // counterclockwise when the material is on the left, clockwise otherwise.
    const std::size_t m = hull.size();
    for (std::size_t i = ia;;) {
      i = material_on_left ? (i + 1) % m : (i + m - 1) % m;
      out->push_back(hull[i]);
      if (i == ib) break;
    }
    return;
  }
  if (depth > 48) throw std::invalid_argument(source + ": the curve could not be flattened within the chord tolerance");
  Homogeneous left, right;
  split_half(h, &left, &right);
  bezier_chain(left, material_on_left, half_tol2, depth + 1, source, out);
  bezier_chain(right, material_on_left, half_tol2, depth + 1, source, out);
}

std::vector<Vec2> bezier_outward(const BoundaryPiece& piece, bool material_on_left, const Rational& tol) {
  if (piece.control.size() < 2 || piece.weights.size() != piece.control.size())
    throw std::invalid_argument(piece.source + ": a curve needs at least two control points and one weight each");
  Homogeneous h;
  for (std::size_t i = 0; i < piece.control.size(); ++i) {
    const Rational& w = piece.weights[i];
    if (sign(w) <= 0) throw std::invalid_argument(piece.source + ": a curve's weights must be positive");
    h.push_back(Vec3{w * piece.control[i].x, w * piece.control[i].y, w});
  }
  // Flat within tol/2 of the chord: the chain, within tol/2 of the chord, is within tol
  // of the curve, which crosses every perpendicular of the chord inside that band.
  const Rational half_tol = tol / Rational(2);
  std::vector<Vec2> out;
  bezier_chain(h, material_on_left, half_tol * half_tol, 0, piece.source, &out);
  out.pop_back();  // the curve's last point, piece.to
  return out;
}

}  // namespace

std::vector<Vec2> outward_chain(const BoundaryPiece& piece, bool material_on_left, const Rational& chord_tolerance) {
  if (sign(chord_tolerance) <= 0)
    throw std::invalid_argument(piece.source + ": the chord tolerance must be positive");
  switch (piece.kind) {
    case BoundaryPiece::Kind::kSegment:
      return {};
    case BoundaryPiece::Kind::kConicArc:
      return conic_chain(piece, material_on_left, chord_tolerance);
    case BoundaryPiece::Kind::kBezier:
      return bezier_outward(piece, material_on_left, chord_tolerance);
  }
  return {};
}

}  // namespace pushcert
