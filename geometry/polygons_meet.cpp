#include "geometry/polygons_meet.h"

#include <algorithm>


namespace pushcert {

bool boxes_meet(const BoundingBox& a, const BoundingBox& b) {
  return !(a.xhi < b.xlo || b.xhi < a.xlo || a.yhi < b.ylo || b.yhi < a.ylo);
}

namespace {

std::vector<std::size_t> edges_in(const std::vector<Vec2>& p, const BoundingBox& box) {
  std::vector<std::size_t> list;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& s = p[i];
    const Vec2& t = p[(i + 1) % n];
    const BoundingBox e{std::min(s.x, t.x), std::max(s.x, t.x), std::min(s.y, t.y), std::max(s.y, t.y)};
    if (boxes_meet(e, box)) list.push_back(i);
  }
  return list;
}

}  // namespace

std::optional<std::pair<std::size_t, std::size_t>> polygons_meet(const std::vector<Vec2>& a,
                                                                 const std::vector<Vec2>& b) {
  if (a.empty() || b.empty()) return std::nullopt;
  const BoundingBox ba = bounding_box(a), bb = bounding_box(b);
  if (!boxes_meet(ba, bb)) return std::nullopt;
  const std::vector<std::size_t> ea = edges_in(a, bb), eb = edges_in(b, ba);
  const std::size_t na = a.size(), nb = b.size();
  for (std::size_t i : ea)
    for (std::size_t j : eb)
      if (segments_meet(a[i], a[(i + 1) % na], b[j], b[(j + 1) % nb])) return std::make_pair(i, j);
  return std::nullopt;
}

}  // namespace pushcert
