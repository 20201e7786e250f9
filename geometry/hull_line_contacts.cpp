#include "geometry/hull_line_contacts.h"

#include "geometry/polygon.h"

namespace pushcert {

std::vector<HullLineContact> hull_line_contacts(const std::vector<Vec2>& outline, const std::vector<bool>& straight,
                                                const Rational& chord_tolerance) {
  std::vector<HullLineContact> contacts;
  const std::size_t n = outline.size();
  const std::vector<std::size_t> hull = convex_hull_indices(outline);
  const Rational tol2 = chord_tolerance * chord_tolerance;
  for (std::size_t k = 0; k < hull.size(); ++k) {
    const std::size_t ia = hull[k], ib = hull[(k + 1) % hull.size()];
    const Vec2& a = outline[ia];
    const Vec2& b = outline[ib];
    const std::size_t len = (ib + n - ia) % n;  // outline edges from a to b
    bool along = true, has_straight = false;
    for (std::size_t j = 1; j < len && along; ++j) along = orientation(a, b, outline[(ia + j) % n]) == 0;
    for (std::size_t j = 0; j < len; ++j) has_straight = has_straight || straight[(ia + j) % n];
    if (along) {
      // Runs of straight edges along the hull edge.
      for (std::size_t j = 0; j < len;) {
        if (!straight[(ia + j) % n]) {
          ++j;
          continue;
        }
        std::size_t r = j;
        while (r < len && straight[(ia + r) % n]) ++r;
        HullLineContact c{outline[(ia + j) % n], outline[(ia + r) % n], std::nullopt};
        if (r == j + 1) c.edge = (ia + j) % n;
        contacts.push_back(c);
        j = r;
      }
      continue;
    }
    bool deep = has_straight;
    const Vec2 d = b - a;
    const Rational limit = tol2 * squared_length(d);
    for (std::size_t j = 1; j < len && !deep; ++j) {
      const Rational c = cross(d, outline[(ia + j) % n] - a);
      deep = c * c > limit;
    }
    if (deep) contacts.push_back(HullLineContact{a, b, std::nullopt});
  }
  return contacts;
}

}  // namespace pushcert
