#include "geometry/b_spline.h"

#include <cstddef>
#include <stdexcept>

namespace pushcert {

namespace {

// Inserts the knot t once (Boehm): knots[s] <= t < knots[s + 1] with degree <= s, or
// for t the domain's end the last such span.
void insert_knot(int p, const Rational& t, std::vector<Rational>* knots, std::vector<Vec3>* ctrl) {
  const std::size_t n = ctrl->size();
  std::size_t s = static_cast<std::size_t>(p);
  while (s + 1 < n && (*knots)[s + 1] <= t) ++s;
  std::vector<Vec3> q;
  q.reserve(n + 1);
  for (std::size_t i = 0; i <= n; ++i) {
    if (i + p <= s) {
      q.push_back((*ctrl)[i]);
    } else if (i > s) {
      q.push_back((*ctrl)[i - 1]);
    } else {
      const Rational alpha = (t - (*knots)[i]) / ((*knots)[i + p] - (*knots)[i]);
      q.push_back(alpha * (*ctrl)[i] + (Rational(1) - alpha) * (*ctrl)[i - 1]);
    }
  }
  knots->insert(knots->begin() + static_cast<std::ptrdiff_t>(s) + 1, t);
  *ctrl = std::move(q);
}

std::size_t multiplicity(const std::vector<Rational>& knots, const Rational& t) {
  std::size_t m = 0;
  for (const Rational& k : knots) m += k == t;
  return m;
}

}  // namespace

std::vector<BoundaryPiece> bezier_pieces(int degree, const std::vector<Rational>& knots_in,
                                         const std::vector<Vec2>& control, const std::vector<Rational>& weights,
                                         const std::string& source) {
  const std::size_t n = control.size();
  const std::size_t p = static_cast<std::size_t>(degree);
  if (degree < 1 || n < p + 1) throw std::invalid_argument(source + ": a spline of degree " + std::to_string(degree) +
                                                           " needs at least " + std::to_string(degree + 1) + " control points");
  if (knots_in.size() != n + p + 1)
    throw std::invalid_argument(source + ": " + std::to_string(knots_in.size()) + " knots for " + std::to_string(n) +
                                " control points of degree " + std::to_string(degree) + " (needs " +
                                std::to_string(n + p + 1) + ")");
  if (!weights.empty() && weights.size() != n)
    throw std::invalid_argument(source + ": " + std::to_string(weights.size()) + " weights for " + std::to_string(n) +
                                " control points");
  for (std::size_t i = 0; i + 1 < knots_in.size(); ++i)
    if (knots_in[i + 1] < knots_in[i]) throw std::invalid_argument(source + ": the knots decrease");
  const Rational lo = knots_in[p], hi = knots_in[n];
  if (!(lo < hi)) throw std::invalid_argument(source + ": the spline's domain is empty");
  std::vector<Vec3> ctrl;
  for (std::size_t i = 0; i < n; ++i) {
    const Rational w = weights.empty() ? Rational(1) : weights[i];
    if (sign(w) <= 0) throw std::invalid_argument(source + ": a spline's weights must be positive");
    ctrl.push_back(Vec3{w * control[i].x, w * control[i].y, w});
  }
  std::vector<Rational> knots = knots_in;
  // The distinct knots of the domain, each raised to multiplicity p (a knot repeated
  // more than p times inside the domain breaks the curve's continuity; it is kept).
  std::vector<Rational> distinct;
  for (const Rational& k : knots_in)
    if (lo <= k && k <= hi && (distinct.empty() || distinct.back() != k)) distinct.push_back(k);
  for (const Rational& t : distinct)
    while (multiplicity(knots, t) < p) insert_knot(static_cast<int>(p), t, &knots, &ctrl);
  // With every domain knot of multiplicity >= p, the span [knots[i], knots[i+1]] is the
  // Bezier curve of ctrl[i-p .. i].
  std::vector<BoundaryPiece> pieces;
  for (std::size_t i = p; i + 1 < knots.size() && i < ctrl.size(); ++i) {
    if (!(knots[i] < knots[i + 1]) || knots[i] < lo || hi < knots[i + 1]) continue;
    BoundaryPiece b;
    b.kind = BoundaryPiece::Kind::kBezier;
    b.source = source;
    for (std::size_t j = i - p; j <= i; ++j) {
      const Vec3& h = ctrl[j];
      b.control.push_back(Vec2{h.x / h.z, h.y / h.z});
      b.weights.push_back(h.z);
    }
    b.from = b.control.front();
    b.to = b.control.back();
    pieces.push_back(std::move(b));
  }
  return pieces;
}

}  // namespace pushcert
