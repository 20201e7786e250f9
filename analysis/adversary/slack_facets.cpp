#include "analysis/adversary/slack_facets.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace pushcert {

SlackFacets slack_facets(const CompositeFrictionCone& F) {
  SlackFacets out;
  for (const Vec3& n : F.cone.halfspaces()) {
    const double a = to_double(n.x), b = to_double(n.y), c = to_double(n.z);
    const double len = std::sqrt(a * a + b * b + c * c);
    out.normals.push_back(n);
    out.unit.push_back({a / len, b / len, c / len});
  }
  if (out.normals.empty()) throw std::invalid_argument("slack_facets: the composite friction cone is {0}");
  return out;
}

double slack_of(const SlackFacets& facets, const Wrench& f) {
  double best = std::numeric_limits<double>::infinity();
  for (const Wrench& n : facets.unit) best = std::min(best, n[0] * f[0] + n[1] * f[1] + n[2] * f[2]);
  return best;
}

}  // namespace pushcert
