#include "analysis/reproduction/line_contact_support.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/adversary/exact_witness.h"
#include "analysis/reproduction/items.h"
#include "geometry/composite_friction_cone.h"
#include "geometry/random_polygon.h"
#include "geometry/stable.h"
#include "geometry/velocity.h"

namespace pushcert::reproduction {

std::vector<LineInstance> bundled_line_instances(const Inputs& in, const std::vector<std::string>& cases) {
  std::vector<LineInstance> out;
  for (const std::string& name : cases) {
    const Case& c = in.find_case(name);
    for (const ContactSpec& spec : c.contacts)
      if (spec.type == ContactSpec::Type::kLine) out.push_back({name + "/" + spec.id, c.slider, spec.line, c.mu});
  }
  return out;
}

LineInstance random_line_instance(SeededRandom& rng, int index) {
  const int n = 3 + static_cast<int>(rng.below(6));
  const std::vector<Vec2> convex = random_convex_polygon(rng, n, 24);
  // Every third polygon is notched: a non-convex slider with the same hull. Its
  // contacts are whole hull edges, so that both ends touch the slider.
  const bool notched = n >= 4 && index % 3 == 2;
  const std::vector<Vec2> poly = notched ? cut_notches(rng, convex, 40).vertices : convex;
  std::optional<Vec2> cof;
  if (rng.percent(50)) cof = random_interior_point(rng, convex);
  Slider slider(poly, cof, std::nullopt);
  const std::size_t h = slider.hull_indices().size();
  const std::size_t e = rng.below(h);
  const Vec2 p = slider.hull_vertex(e), q = slider.hull_vertex((e + 1) % h);
  Vec2 from = p, to = q;
  std::string label = "random " + std::to_string(index) + "/e" + std::to_string(e);
  if (!notched && rng.percent(50)) {
    long t0 = rng.between(0, 12), t1 = rng.between(0, 12);
    if (t0 == t1) t1 = t0 == 12 ? 0 : t0 + 1;
    from = p + Rational(t0) / Rational(12) * (q - p);
    to = p + Rational(t1) / Rational(12) * (q - p);
    label += " part";
  }
  const Rational mus[] = {Rational(1) / Rational(4), Rational(1) / Rational(2), Rational(1), Rational(3) / Rational(2)};
  const Rational mu = mus[rng.below(4)];
  return {label, slider, make_line_contact(from, to, perp(q - p)), mu};
}

std::vector<PointMass> random_origin_distribution(SeededRandom& rng, const SupportSample& sample) {
  std::vector<PointMass> out;
  int parts = 0;
  for (int tries = 0; tries < 2000 && parts < 3; ++tries) {
    const auto m = origin_weights({sample.points[rng.below(sample.size())], sample.points[rng.below(sample.size())],
                                   sample.points[rng.below(sample.size())]});
    if (!m) continue;
    const Rational c(static_cast<long>(rng.between(1, 9)));
    for (const PointMass& pm : *m) out.push_back({pm.at, c * pm.weight});
    ++parts;
  }
  return out;
}

Vec3 random_inner_direction(SeededRandom& rng, const std::vector<Vec3>& rays) {
  Vec3 v;
  for (const Vec3& r : rays) v = v + Rational(static_cast<long>(rng.between(1, 20))) * r;
  return v;
}

bool mass_at_rotation_center(const std::vector<PointMass>& masses, const Vec3& v) {
  for (const PointMass& pm : masses)
    if (sign(pm.weight) > 0 && sign(squared_length(point_velocity(v, pm.at))) == 0) return true;
  return false;
}

DirectionProbe probe_direction(DiscreteAdversary& adversary, const SupportRegion& region, const Vec3& v,
                               int global_evaluations, unsigned seed) {
  ProbeOptions o;
  o.samples = adversary.sample().size();
  o.global_evaluations = 0;
  o.refine = false;
  o.seed = seed;
  DirectionProbe out;
  out.result = probe(adversary, region, v, o);
  if (!out.result.refuted && global_evaluations > 0) {
    o.global_evaluations = global_evaluations;
    o.refine = true;
    out.result = probe(adversary, region, v, o);
    out.searched_continuously = true;
  }
  if (out.result.refuted) {
    // probe verified the witness already; the second, independent call of the exact
    // check is cheap (three masses) and guards the record against a defect in probe.
    const WitnessCheck c = check_witness(region, adversary.facets(), v, out.result.witness);
    out.refuted_exactly = c.status == WitnessStatus::kRefutes;
    out.recheck_failed = !out.refuted_exactly;
  }
  return out;
}

const char* to_string(StickingVerdict v) {
  switch (v) {
    case StickingVerdict::kStickingOnly: return "sticking_only";
    case StickingVerdict::kUndecided: return "undecided";
    case StickingVerdict::kContradicted: return "contradicted";
  }
  return "undecided";
}

Theorem4Check theorem4_check(const std::vector<PointMass>& masses, const LineContact& contact, const Rational& mu,
                             const Vec3& v) {
  Theorem4Check out;
  out.simulation = simulate_line_push(masses, contact, mu, v);
  bool contradicted = false, undecided = false;
  for (const ModeVerdict& m : out.simulation.modes) {
    const bool sticking = m.mode == ContactMode::kSticking;
    const ModeState expected = sticking ? ModeState::kConsistent : ModeState::kInconsistent;
    if (m.state == expected) continue;
    if (m.state == ModeState::kUndecided) undecided = true;
    else contradicted = true;  // sticking inconsistent, or another mode certified consistent
    if (!out.detail.empty()) out.detail += "; ";
    out.detail += std::string(pushcert::to_string(m.mode)) + " " + pushcert::to_string(m.state);
    if (!m.detail.empty()) out.detail += " (" + m.detail + ")";
  }
  const bool sticks = out.simulation.occurs && *out.simulation.occurs == ContactMode::kSticking;
  if (contradicted) out.verdict = StickingVerdict::kContradicted;
  else if (undecided || !sticks) out.verdict = StickingVerdict::kUndecided;
  else out.verdict = StickingVerdict::kStickingOnly;
  return out;
}

Vec3 dyadic_direction(const std::array<double, 3>& v) {
  double m = 0;
  for (double c : v) {
    if (!std::isfinite(c)) throw std::invalid_argument("dyadic_direction: a component is not finite");
    m = std::max(m, std::abs(c));
  }
  if (m == 0) throw std::invalid_argument("dyadic_direction: the direction is zero");
  const long den = 1L << 20;
  auto q = [&](double c) { return Rational(static_cast<long>(std::llround(c / m * den))) / Rational(den); };
  return Vec3{q(v[0]), q(v[1]), q(v[2])};
}

std::string direction_text(const Vec3& v) {
  return "(" + pushcert::to_string(v.x) + ", " + pushcert::to_string(v.y) + ", " + pushcert::to_string(v.z) + ")";
}
}  // namespace pushcert::reproduction
