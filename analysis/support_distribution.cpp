#include "analysis/support_distribution.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <utility>

#include "geometry/polygon.h"

namespace pushcert {

Vec2 center_of_friction(const std::vector<PointMass>& masses) {
  Rational total(0);
  Vec2 moment;
  for (const PointMass& pm : masses) {
    total += pm.weight;
    moment = moment + pm.weight * pm.at;
  }
  if (sign(total) <= 0) throw std::invalid_argument("center_of_friction: total weight must be positive");
  return Vec2{moment.x / total, moment.y / total};
}

Wrench unit_mass_wrench(double px, double py, double vx, double vy, double w) {
  const double ux = vx - w * py, uy = vy + w * px;
  const double len = std::sqrt(ux * ux + uy * uy);
  if (len == 0) return {0, 0, 0};
  const double ex = ux / len, ey = uy / len;
  return {ex, ey, px * ey - py * ex};
}

Wrench pusher_wrench(const std::vector<PointMass>& masses, const Vec3& v) {
  const double vx = to_double(v.x), vy = to_double(v.y), w = to_double(v.z);
  Wrench f{0, 0, 0};
  for (const PointMass& pm : masses) {
    const Wrench g = unit_mass_wrench(to_double(pm.at.x), to_double(pm.at.y), vx, vy, w);
    const double m = to_double(pm.weight);
    for (int k = 0; k < 3; ++k) f[k] += m * g[k];
  }
  return f;
}

namespace {

struct LexLess {
  bool operator()(const Vec2& a, const Vec2& b) const {
    if (a.x != b.x) return a.x < b.x;
    return a.y < b.y;
  }
};

}  // namespace

SupportSample sample_support(const SupportRegion& region, std::size_t target) {
  std::set<Vec2, LexLess> chosen;
  const std::vector<Vec2>& vs = region.vertices;
  for (const Vec2& p : vs) chosen.insert(p);
  if (region.kind == SupportRegion::Kind::kPolygon && !vs.empty() && target > vs.size()) {
    Rational xlo = vs[0].x, xhi = vs[0].x, ylo = vs[0].y, yhi = vs[0].y;
    for (const Vec2& p : vs) {
      xlo = std::min(xlo, p.x);
      xhi = std::max(xhi, p.x);
      ylo = std::min(ylo, p.y);
      yhi = std::max(yhi, p.y);
    }
    const double area = std::abs(to_double(twice_signed_area(vs))) / 2;
    const double box = to_double((xhi - xlo) * (yhi - ylo));
    // Interior grid: about 85% of the target; edge points: the rest.
    const double interior = 0.85 * static_cast<double>(target);
    const long k = std::max<long>(2, std::lround(std::sqrt(interior * box / std::max(area, 1e-300))));
    for (long i = 0; i <= k; ++i) {
      const Rational x = xlo + Rational(i) * (xhi - xlo) / Rational(k);
      for (long j = 0; j <= k; ++j) {
        const Vec2 p{x, ylo + Rational(j) * (yhi - ylo) / Rational(k)};
        if (locate_in_polygon(vs, p) != Location::kOutside) chosen.insert(p);
      }
    }
    double perimeter = 0;
    for (std::size_t i = 0; i < vs.size(); ++i) {
      const Vec2 d = vs[(i + 1) % vs.size()] - vs[i];
      perimeter += std::sqrt(to_double(squared_length(d)));
    }
    const double edge_points = 0.15 * static_cast<double>(target);
    for (std::size_t i = 0; i < vs.size(); ++i) {
      const Vec2& a = vs[i];
      const Vec2& b = vs[(i + 1) % vs.size()];
      const double len = std::sqrt(to_double(squared_length(b - a)));
      const long pieces = std::max<long>(1, std::lround(edge_points * len / perimeter));
      for (long t = 1; t < pieces; ++t) chosen.insert(a + (Rational(t) / Rational(pieces)) * (b - a));
    }
  }
  SupportSample s;
  s.points.assign(chosen.begin(), chosen.end());
  s.x.reserve(s.points.size());
  s.y.reserve(s.points.size());
  for (const Vec2& p : s.points) {
    s.x.push_back(to_double(p.x));
    s.y.push_back(to_double(p.y));
  }
  return s;
}

}  // namespace pushcert
