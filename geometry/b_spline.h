#pragma once
// Rational B-spline curves (NURBS) as the Bezier pieces they are made of, exactly.

#include <string>
#include <vector>

#include "geometry/boundary_piece.h"
#include "geometry/exact.h"

namespace pushcert {

/// The Bezier pieces (BoundaryPiece::Kind::kBezier, in parameter order, each named
/// `source`) of the B-spline of the given degree (>= 1), nondecreasing `knots`
/// (control.size() + degree + 1 of them), control points and positive weights (empty:
/// all 1), over its domain [knots[degree], knots[control.size()]]. Exact: Boehm's knot
/// insertion in homogeneous coordinates until every knot of the domain has
/// multiplicity `degree`, so the pieces' end points are exact points of the curve and
/// consecutive pieces share them. Throws std::invalid_argument naming `source` when the
/// sizes do not fit, the knots decrease, a weight is not positive or the domain is
/// empty. O(k d^2) for k pieces of degree d.
std::vector<BoundaryPiece> bezier_pieces(int degree, const std::vector<Rational>& knots,
                                         const std::vector<Vec2>& control, const std::vector<Rational>& weights,
                                         const std::string& source);

}  // namespace pushcert
