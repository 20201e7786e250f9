#include "geometry/boundary_piece.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace pushcert {

BoundaryPiece segment_piece(const Vec2& from, const Vec2& to, std::string source) {
  BoundaryPiece p;
  p.kind = BoundaryPiece::Kind::kSegment;
  p.source = std::move(source);
  p.from = from;
  p.to = to;
  return p;
}

BoundaryPiece circle_piece(const Vec2& center, const Rational& radius, std::string source) {
  if (sign(radius) <= 0) throw std::invalid_argument(source + ": the radius must be positive");
  BoundaryPiece p;
  p.kind = BoundaryPiece::Kind::kConicArc;
  p.source = std::move(source);
  p.center = center;
  p.u = Vec2{radius, Rational(0)};
  p.v = Vec2{Rational(0), radius};
  p.t_from = 0;
  p.t_to = 2 * 3.14159265358979323846;
  p.from = p.to = center + p.u;
  p.exact_ends = true;
  return p;
}

BoundaryPiece bulge_arc_piece(const Vec2& from, const Vec2& to, const Rational& bulge, std::string source) {
  // With chord d and b = tan(theta / 4), the center lies (1 - b^2) / (4 b) |d| to the left
  // of the chord's midpoint, the radius being |d| (1 + b^2) / (4 |b|).
  const Vec2 d = to - from;
  BoundaryPiece p;
  p.kind = BoundaryPiece::Kind::kConicArc;
  p.source = std::move(source);
  p.center = Rational(1, 2) * (from + to) + ((Rational(1) - bulge * bulge) / (Rational(4) * bulge)) * perp(d);
  p.u = from - p.center;
  p.v = sign(bulge) > 0 ? perp(p.u) : -perp(p.u);
  p.t_from = 0;
  p.t_to = 4 * std::atan(std::fabs(to_double(bulge)));
  p.from = from;
  p.to = to;
  p.exact_ends = true;
  return p;
}

BoundaryPiece reversed(const BoundaryPiece& piece) {
  BoundaryPiece r = piece;
  std::swap(r.from, r.to);
  if (piece.kind == BoundaryPiece::Kind::kConicArc) {
    // E(t) = c + cos t u + sin t v at t = -s is c + cos s u + sin s (-v): s runs from
    // -t_to to -t_from as t runs back.
    r.v = -piece.v;
    r.t_from = -piece.t_to;
    r.t_to = -piece.t_from;
  } else if (piece.kind == BoundaryPiece::Kind::kBezier) {
    std::reverse(r.control.begin(), r.control.end());
    std::reverse(r.weights.begin(), r.weights.end());
  }
  return r;
}

}  // namespace pushcert
