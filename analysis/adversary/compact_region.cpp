#include "analysis/adversary/compact_region.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace pushcert {

namespace {

using D3 = std::array<double, 3>;
using D2 = std::array<double, 2>;

D3 unit(const Vec3& v) {
  D3 d{to_double(v.x), to_double(v.y), to_double(v.z)};
  const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (n > 0)
    for (double& x : d) x /= n;
  return d;
}

D3 cross3(const D3& a, const D3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

double dot3(const D3& a, const D3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The facet normals (inward) of the conic hull of unit generators: the cross products of
// pairs with every generator on one side. Empty for fewer than two independent ones.
std::vector<D3> facets(const std::vector<D3>& g) {
  constexpr double kTol = 1e-12;
  std::vector<D3> out;
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::size_t j = i + 1; j < g.size(); ++j) {
      D3 n = cross3(g[i], g[j]);
      const double len = std::sqrt(dot3(n, n));
      if (len < 1e-12) continue;
      for (double& x : n) x /= len;
      bool pos = true, neg = true;
      for (const D3& h : g) {
        const double d = dot3(n, h);
        pos = pos && d >= -kTol;
        neg = neg && d <= kTol;
      }
      if (pos) out.push_back(n);
      if (neg) out.push_back({-n[0], -n[1], -n[2]});
    }
  return out;
}

// Clips a convex polygon by a*x + b*y + d >= 0 (Sutherland-Hodgman).
std::vector<D2> clip(const std::vector<D2>& p, double a, double b, double d) {
  std::vector<D2> out;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const D2& u = p[i];
    const D2& w = p[(i + 1) % n];
    const double fu = a * u[0] + b * u[1] + d, fw = a * w[0] + b * w[1] + d;
    if (fu >= 0) out.push_back(u);
    if ((fu >= 0) != (fw >= 0)) {
      const double t = fu / (fu - fw);
      out.push_back({u[0] + t * (w[0] - u[0]), u[1] + t * (w[1] - u[1])});
    }
  }
  return out;
}

double area(const std::vector<D2>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const D2& u = p[i];
    const D2& w = p[(i + 1) % p.size()];
    a += u[0] * w[1] - u[1] * w[0];
  }
  return std::abs(a) / 2;
}

struct Window {
  double x0, y0, s;
};

double section_area_of(const std::vector<D3>& g, const Window& w) {
  const std::vector<D3> n = facets(g);
  if (n.empty()) return 0;
  double total = 0;
  for (const double s : {1.0, -1.0}) {
    // The center c gives v = (s c_y, -s c_x, s); n . v >= 0 is a half-plane in c.
    std::vector<D2> p{{w.x0, w.y0}, {w.x0 + w.s, w.y0}, {w.x0 + w.s, w.y0 + w.s}, {w.x0, w.y0 + w.s}};
    for (const D3& f : n) {
      p = clip(p, -s * f[1], s * f[0], s * f[2]);
      if (p.size() < 3) break;
    }
    if (p.size() >= 3) total += area(p);
  }
  return total;
}

Window window_of(const MapWindow& w) { return {to_double(w.xmin), to_double(w.ymin), to_double(w.side)}; }

}  // namespace

double section_area(const std::vector<Vec3>& generators, const MapWindow& window) {
  std::vector<D3> g;
  for (const Vec3& v : generators) g.push_back(unit(v));
  return section_area_of(g, window_of(window));
}

CompactChoice choose_extreme_directions(const std::vector<Vec3>& stable, const std::vector<Vec3>& candidates,
                                        const MapWindow& window, std::size_t max_directions) {
  const Window w = window_of(window);
  std::vector<D3> base;
  for (const Vec3& v : stable) base.push_back(unit(v));
  std::vector<D3> cand;
  for (const Vec3& v : candidates) cand.push_back(unit(v));
  auto value = [&](const std::vector<std::size_t>& pick) {
    std::vector<D3> g = base;
    for (std::size_t i : pick) g.push_back(cand[i]);
    return section_area_of(g, w);
  };
  CompactChoice out;
  std::vector<std::size_t> all(cand.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  out.area_all = value(all);
  const std::size_t room =
      max_directions == 0 ? cand.size() : (max_directions > stable.size() ? max_directions - stable.size() : 0);
  if (room >= cand.size()) {
    out.chosen = all;
    out.area_chosen = out.area_all;
    return out;
  }
  // A gain below this share of the whole area is no gain (rounding).
  const double eps = 1e-12 * std::max(out.area_all, 1e-300);
  std::vector<std::size_t> pick;
  std::vector<char> in(cand.size(), 0);
  double current = value(pick);
  // Greedy: the candidate that adds the most area, the first of equals.
  while (pick.size() < room) {
    std::size_t best = cand.size();
    double best_value = current;
    for (std::size_t i = 0; i < cand.size(); ++i) {
      if (in[i]) continue;
      pick.push_back(i);
      const double v = value(pick);
      pick.pop_back();
      if (v > best_value + eps) {
        best_value = v;
        best = i;
      }
    }
    if (best == cand.size() && current <= 0) {
      // Fewer than three independent generators have no area: the candidate farthest in
      // angle from those chosen (and Stable's rays) starts the cone.
      double best_far = 2;
      for (std::size_t i = 0; i < cand.size(); ++i) {
        if (in[i]) continue;
        double nearest = -1;
        for (const D3& b : base) nearest = std::max(nearest, dot3(b, cand[i]));
        for (std::size_t j : pick) nearest = std::max(nearest, dot3(cand[j], cand[i]));
        if (nearest < best_far) {
          best_far = nearest;
          best = i;
        }
      }
      if (best != cand.size()) {
        pick.push_back(best);
        in[best] = 1;
        best_value = value(pick);
      }
    }
    if (best == cand.size()) break;
    if (in[best]) {
      current = best_value;
      continue;
    }
    pick.push_back(best);
    in[best] = 1;
    current = best_value;
  }
  // Swaps: replace a chosen candidate by an unchosen one while the area grows (each
  // accepted swap grows it by more than eps, so this ends).
  for (bool improved = true; improved;) {
    improved = false;
    for (std::size_t k = 0; k < pick.size() && !improved; ++k)
      for (std::size_t i = 0; i < cand.size() && !improved; ++i) {
        if (in[i]) continue;
        const std::size_t old = pick[k];
        pick[k] = i;
        const double v = value(pick);
        if (v > current + eps) {
          in[old] = 0;
          in[i] = 1;
          current = v;
          improved = true;
        } else {
          pick[k] = old;
        }
      }
  }
  std::sort(pick.begin(), pick.end());
  out.chosen = pick;
  out.area_chosen = current;
  return out;
}

}  // namespace pushcert
