#include "geometry/wrench_pieces.h"

#include <stdexcept>

namespace pushcert {

namespace {

WrenchPiece make_piece(const Vec2& a, const Vec2& b, std::vector<Vec2> forces) {
  WrenchPiece piece{a, b, std::move(forces), {}};
  std::vector<Vec3> gens;
  for (const Vec2& p : (a == b ? std::vector<Vec2>{a} : std::vector<Vec2>{a, b}))
    for (const Vec2& f : piece.forces) gens.push_back(wrench(p, f));
  piece.cone.cone = PolyhedralCone::FromGenerators(gens);
  piece.cone.generators = std::move(gens);
  piece.cone.pure_force = classify_pure_force(piece.cone.cone);
  return piece;
}

std::vector<Vec2> friction_forces(const Vec2& normal, const Rational& mu) {
  const FrictionEdges e = friction_edges(normal, mu);
  return e.right == e.left ? std::vector<Vec2>{e.right} : std::vector<Vec2>{e.right, e.left};
}

}  // namespace

WrenchPiece point_piece(const Vec2& p, const Vec2& normal, const Rational& mu) {
  return make_piece(p, p, friction_forces(normal, mu));
}

WrenchPiece segment_piece(const Vec2& a, const Vec2& b, const Vec2& normal, const Rational& mu) {
  return make_piece(a, b, friction_forces(normal, mu));
}

WrenchPiece normal_range_piece(const Vec2& v, const Vec2& n1, const Vec2& n2) {
  if (sign(cross(n1, n2)) == 0 && sign(dot(n1, n2)) > 0) return make_piece(v, v, {n1});
  return make_piece(v, v, {n1, n2});
}

std::vector<WrenchPiece> boundary_pieces(const Slider& slider, const Rational& mu) {
  const std::vector<Vec2>& v = slider.vertices();
  const int n = static_cast<int>(v.size());
  std::vector<WrenchPiece> pieces;
  for (int k = 0; k < n; ++k)
    pieces.push_back(segment_piece(v[k], v[(k + 1) % n], slider.edge_inward_normal(k), mu));
  for (int k = 0; k < n; ++k)
    pieces.push_back(normal_range_piece(v[k], slider.edge_inward_normal((k + n - 1) % n), slider.edge_inward_normal(k)));
  return pieces;
}

std::pair<Vec2, Vec2> realize(const WrenchPiece& piece, const Vec3& w) {
  if (is_zero(w) || !piece.cone.cone.contains(w)) throw std::invalid_argument("realize: the wrench is not in the piece");
  const Vec2 f{w.x, w.y};
  if (piece.from == piece.to) return {piece.from, f};
  // (a + t (b - a)) x f = m  =>  t = (m - a x f) / ((b - a) x f); (b - a) x f != 0
  // because f points into the slider across the edge.
  const Vec2 d = piece.to - piece.from;
  const Rational t = (w.z - cross(piece.from, f)) / cross(d, f);
  return {piece.from + t * d, f};
}

}  // namespace pushcert
