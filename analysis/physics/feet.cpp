#include "analysis/physics/feet.h"

#include <map>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

#include "analysis/adversary/exact_witness.h"
#include "geometry/polygon.h"

namespace pushcert {

namespace {

bool in_support(const SupportRegion& region, const Vec2& p) {
  if (region.kind == SupportRegion::Kind::kPolygon) return locate_in_polygon(region.vertices, p) != Location::kOutside;
  for (const Vec2& q : region.vertices)
    if (q == p) return true;
  return false;
}

// A local generator's draws, independent of the standard library's distributions
// (whose algorithms differ between implementations), so feet are the same everywhere.
class Draws {
 public:
  explicit Draws(std::uint64_t seed) : g_(seed) {}
  // An integer in [0, 2^bits).
  std::uint64_t bits(int bits) { return g_() >> (64 - bits); }
  // A dyadic rational in [lo, hi].
  Rational between(const Rational& lo, const Rational& hi) {
    constexpr int kBits = 20;
    return lo + (hi - lo) * Rational(static_cast<long>(bits(kBits))) / Rational(1L << kBits);
  }
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(g_() % n); }

 private:
  std::mt19937_64 g_;
};

// Each draw of a group is retried at most this often before the support is declared
// unable to hold the group (a support whose triangles around the COF are rare).
constexpr int kMaxTries = 100000;

std::optional<std::vector<PointMass>> polygon_group(const SupportRegion& region, const BoundingBox& box,
                                                    std::size_t size, Draws& draws) {
  for (int t = 0; t < kMaxTries; ++t) {
    std::vector<Vec2> pts;
    if (size == 1) {
      pts.push_back(Vec2{});
    } else {
      const Vec2 p{draws.between(box.xlo, box.xhi), draws.between(box.ylo, box.yhi)};
      if (!in_support(region, p)) continue;
      pts.push_back(p);
      if (size == 2) {
        // The second point on the opposite ray through the COF, at a random ratio.
        const Rational ratio = draws.between(Rational(1, 8), Rational(1));
        pts.push_back(-(ratio * p));
      } else {
        // Each point redrawn until it lies in the support: on a thin polygon, whose box
        // is mostly outside it, three independent draws would rarely all land inside.
        for (int k = 0; k < 2 && t < kMaxTries; ++t) {
          const Vec2 q{draws.between(box.xlo, box.xhi), draws.between(box.ylo, box.yhi)};
          if (!in_support(region, q)) continue;
          pts.push_back(q);
          ++k;
        }
        if (pts.size() < 3) break;
      }
    }
    bool inside = true;
    for (const Vec2& p : pts) inside = inside && in_support(region, p);
    if (!inside) continue;
    std::optional<std::vector<PointMass>> w = origin_weights(pts);
    if (w && w->size() == size) return w;
  }
  return std::nullopt;
}

std::optional<std::vector<PointMass>> point_set_group(const SupportRegion& region, std::size_t size, Draws& draws) {
  if (region.vertices.size() < size) return std::nullopt;
  const std::vector<Vec2>& legs = region.vertices;
  for (int t = 0; t < kMaxTries; ++t) {
    std::vector<Vec2> pts;
    for (std::size_t k = 0; k < size; ++k) pts.push_back(legs[draws.below(legs.size())]);
    // A triangle with the COF on an edge (legs of a symmetric table) gives that edge's
    // two feet: origin_weights leaves out the zero weight.
    if (std::optional<std::vector<PointMass>> w = origin_weights(pts)) return w;
  }
  return std::nullopt;
}

}  // namespace

void validate_feet(const Slider& slider, const std::vector<PointMass>& feet) {
  if (feet.empty()) throw std::invalid_argument("feet: no feet (at least one is needed)");
  if (feet.size() > kMaxFeet)
    throw std::invalid_argument("feet: " + std::to_string(feet.size()) + " feet, more than the " +
                                std::to_string(kMaxFeet) + " a simulation takes");
  if (slider.circle()) throw std::invalid_argument("feet: the slider is a disk; the engine needs a polygon slider");
  Rational total(0);
  Vec2 moment;
  for (std::size_t i = 0; i < feet.size(); ++i) {
    const PointMass& f = feet[i];
    const std::string name = "feet[" + std::to_string(i) + "]";
    if (sign(f.weight) <= 0) throw std::invalid_argument(name + ": weight " + to_string(f.weight) + " is not positive");
    if (!in_support(slider.support(), f.at))
      throw std::invalid_argument(name + ": the point (" + to_string(f.at.x) + ", " + to_string(f.at.y) +
                                  ") of the slider frame is outside the support region");
    total += f.weight;
    moment = moment + f.weight * f.at;
  }
  if (sign(moment.x) != 0 || sign(moment.y) != 0) {
    const Vec2 mean{moment.x / total, moment.y / total};
    throw std::invalid_argument("feet: the weighted mean of the feet is (" + to_string(mean.x) + ", " +
                                to_string(mean.y) + ") in the slider frame, not the center of friction (0, 0)");
  }
}

std::vector<PointMass> random_feet(const Slider& slider, std::size_t count, std::uint64_t seed) {
  if (count < 1 || count > kMaxFeet)
    throw std::invalid_argument("random feet: count " + std::to_string(count) + " is not in 1.." +
                                std::to_string(kMaxFeet));
  if (slider.circle()) throw std::invalid_argument("random feet: the slider is a disk; the engine needs a polygon");
  const SupportRegion& region = slider.support();
  const BoundingBox box = bounding_box(region.vertices);
  Draws draws(seed);
  std::vector<std::size_t> sizes(count / 3, 3);
  if (count % 3 != 0) sizes.push_back(count % 3);
  // Support points rarely lie on a line through the COF, or at it: triangles only.
  if (region.kind == SupportRegion::Kind::kPoints) sizes.assign((count + 2) / 3, 3);
  std::vector<std::vector<PointMass>> groups;
  std::vector<Rational> mix;
  Rational mix_total(0);
  for (std::size_t size : sizes) {
    std::optional<std::vector<PointMass>> g = region.kind == SupportRegion::Kind::kPolygon
                                                  ? polygon_group(region, box, size, draws)
                                                  : point_set_group(region, size, draws);
    if (!g)
      throw std::invalid_argument("random feet: no " + std::to_string(size) +
                                  " support points around the center of friction were found");
    groups.push_back(std::move(*g));
    mix.push_back(Rational(1) + Rational(static_cast<long>(draws.bits(16))) / Rational(1L << 16));
    mix_total += mix.back();
  }
  // Feet drawn twice at one point (possible on a point-set support) become one foot.
  std::map<std::pair<Rational, Rational>, std::size_t> at;
  std::vector<PointMass> out;
  for (std::size_t j = 0; j < groups.size(); ++j) {
    for (const PointMass& m : groups[j]) {
      const Rational w = mix[j] / mix_total * m.weight;
      const auto [it, added] = at.emplace(std::make_pair(m.at.x, m.at.y), out.size());
      if (added)
        out.push_back({m.at, w});
      else
        out[it->second].weight += w;
    }
  }
  return out;
}

}  // namespace pushcert
