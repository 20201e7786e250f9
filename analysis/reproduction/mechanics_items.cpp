// prop6 and thm4: what the support distribution decides for a line contact (Section
// 3.3.1), tested from the adversary's side (analysis/adversary/): Proposition 6 by
// refuting, with exact witnesses, every direction tried on contacts without a pure
// force; Theorem 4 by simulating Stable's directions for sampled distributions and
// certifying sticking the only consistent modelled mode.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>

#include "analysis/adversary/exact_witness.h"
#include "analysis/adversary/slack_facets.h"
#include "analysis/reproduction/items.h"
#include "analysis/reproduction/line_contact_support.h"
#include "geometry/composite_friction_cone.h"
#include "geometry/random_polygon.h"
#include "geometry/stable.h"
#include "geometry/velocity.h"

namespace pushcert::reproduction {


namespace {

// Streams of the seeded generators (derived_seed(in.seed, stream)).
constexpr std::uint64_t kProp6Stream = 61;
constexpr std::uint64_t kThm4Stream = 41;
constexpr int kThm4Random = 150;  // random polygons besides the bundled cases

// The adversary's settings for prop6: the LP over this many support samples, then,
// for a direction the LP does not refute, this many ISRES evaluations and Ipopt.
constexpr std::size_t kProp6Samples = 1500;
constexpr int kProp6Global = 2000;
// Directions per contact: over the velocity sphere, and F's images (its generators and
// this many random positive combinations of them).
constexpr int kProp6Sphere = 32;
constexpr int kProp6Combinations = 6;
constexpr int kProp6Generated = 20;  // generated contacts without a pure force

// A distribution whose limit surface proposes the directions F can produce: uniform
// pressure over the support polygon (equal weights on legs), moved to its own COF when
// that is not the origin. Doubles from here on; the directions are made exact.
std::vector<PointMass> proposal_distribution(const Slider& slider) {
  const SupportRegion& s = slider.support();
  std::vector<PointMass> masses;
  if (s.kind == SupportRegion::Kind::kPolygon) {
    masses = pressure_masses({{s.vertices, Rational(1)}}, 3);
  } else {
    for (const Vec2& p : s.vertices) masses.push_back({p, Rational(1)});
  }
  return center_of_friction(masses) == Vec2{} ? masses : centered(masses);
}

// A short contact near one end of a hull edge of a seeded random convex polygon, COF at
// its centroid, small mu: drawn until its composite friction cone has no pure force.
std::optional<LineInstance> short_contact_without_pure_force(SeededRandom& rng, int index) {
  for (int tries = 0; tries < 200; ++tries) {
    const int n = 3 + static_cast<int>(rng.below(6));
    Slider slider(random_convex_polygon(rng, n, 24), std::nullopt, std::nullopt);
    const std::size_t h = slider.hull_indices().size();
    const std::size_t e = rng.below(h);
    const Vec2 p = slider.hull_vertex(e), q = slider.hull_vertex((e + 1) % h);
    const Rational len = Rational(static_cast<long>(rng.between(1, 3))) / Rational(10);  // 1/10 .. 3/10 of the edge
    const bool at_start = rng.percent(50);
    const Vec2 from = at_start ? p : q + len * (p - q);
    const Vec2 to = at_start ? p + len * (q - p) : q;
    const Rational mu = Rational(static_cast<long>(rng.between(1, 3))) / Rational(20);  // 1/20 .. 3/20
    const LineContact c = make_line_contact(from, to, perp(q - p));
    if (line_contact_pure_force(c, mu) != PureForce::kNone) continue;
    return LineInstance{"generated " + std::to_string(index) + "/e" + std::to_string(e) +
                            (at_start ? " start " : " end ") + pushcert::to_string(len) + " mu " +
                            pushcert::to_string(mu),
                        slider, c, mu};
  }
  return std::nullopt;
}

// Directions spread over the velocity sphere: a Fibonacci lattice of `n` points of the
// unit sphere, w scaled by 1/R (R the slider's radius) so that the rotation centers
// spread over the slider's scale instead of crowding at its COF.
std::vector<std::array<double, 3>> sphere_directions(int n, double radius) {
  std::vector<std::array<double, 3>> out;
  const double golden = M_PI * (3 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1 - (2.0 * i + 1) / n;
    const double rho = std::sqrt(std::max(0.0, 1 - z * z));
    out.push_back({rho * std::cos(golden * i), rho * std::sin(golden * i), z / radius});
  }
  return out;
}

struct TriedDirection {
  std::string contact;
  std::string kind;  // "F image", "sphere", "about COF", "Stable"
  Vec3 v;
  DirectionProbe probe;
};

void run_prop6(const Inputs& in, ItemResult& r) {
  std::vector<LineInstance> contacts = bundled_line_instances(in, {"no_pure_force"});
  const std::size_t bundled = contacts.size();
  SeededRandom rng(derived_seed(in.seed, kProp6Stream));
  for (int k = 0; k < kProp6Generated; ++k)
    if (auto c = short_contact_without_pure_force(rng, k)) contacts.push_back(std::move(*c));
  const std::size_t generated = contacts.size() - bundled;

  std::vector<TriedDirection> tried;
  std::vector<std::string> with_pure_force, nonempty_stable;
  long unusable_images = 0;
  for (std::size_t ci = 0; ci < contacts.size(); ++ci) {
    const LineInstance& c = contacts[ci];
    const StableRegion region = stable(c.slider, c.contact, c.mu);
    const CompositeFrictionCone& F = region.composite;
    if (F.pure_force != PureForce::kNone)
      with_pure_force.push_back(c.label + " (" + pushcert::to_string(F.pure_force) + ")");
    if (!region.empty()) nonempty_stable.push_back(c.label);

    std::vector<std::pair<std::string, Vec3>> dirs;
    // What F can produce: the limit surface of the proposal distribution maps F's
    // generators and random positive combinations of them to directions for which
    // sticking is consistent for that distribution.
    const std::vector<PointMass> proposal = proposal_distribution(c.slider);
    std::vector<Vec3> wrenches = F.generators;
    for (int k = 0; k < kProp6Combinations; ++k) wrenches.push_back(random_inner_direction(rng, F.generators));
    for (const Vec3& f : wrenches) {
      const MotionForWrench m = motion_for_wrench(proposal, {to_double(f.x), to_double(f.y), to_double(f.z)});
      // A failed minimisation proposes nothing (the direction would be arbitrary).
      const bool usable = std::all_of(m.v.begin(), m.v.end(), [](double x) { return std::isfinite(x); }) &&
                          std::any_of(m.v.begin(), m.v.end(), [](double x) { return x != 0; });
      if (usable) dirs.push_back({"F image", dyadic_direction(m.v)});
      else ++unusable_images;
    }
    for (const auto& d : sphere_directions(kProp6Sphere, std::sqrt(to_double(c.slider.r2())))) dirs.push_back({"sphere", dyadic_direction(d)});
    // The proof's special case: rotation about the COF (a symmetric distribution demands
    // a pure moment, which no line contact applies).
    dirs.push_back({"about COF", Vec3{Rational(0), Rational(0), Rational(1)}});
    dirs.push_back({"about COF", Vec3{Rational(0), Rational(0), Rational(-1)}});
    for (const ExtremalDirection& e : region.extremal) dirs.push_back({"Stable", e.v});

    DiscreteAdversary adversary(sample_support(c.slider.support(), kProp6Samples), slack_facets(F));
    for (const auto& [kind, v] : dirs) {
      tried.push_back({c.label, kind, v,
                       probe_direction(adversary, c.slider.support(), v, kProp6Global,
                                       static_cast<unsigned>(derived_seed(in.seed, tried.size())))});
    }
    in.report(0.95 * static_cast<double>(ci + 1) / static_cast<double>(contacts.size()));
  }

  long refuted = 0, by_lp = 0, by_search = 0, recheck_failed = 0;
  double closest = -1e300;  // the refutation slack closest to 0
  std::string closest_at;
  std::vector<const TriedDirection*> not_refuted;
  for (const TriedDirection& t : tried) {
    if (t.probe.refuted_exactly) {
      ++refuted;
      (t.probe.searched_continuously ? by_search : by_lp) += 1;
      if (t.probe.result.slack > closest) {
        closest = t.probe.result.slack;
        closest_at = t.contact + " " + direction_text(t.v);
      }
    } else {
      not_refuted.push_back(&t);
    }
    recheck_failed += t.probe.recheck_failed;
  }
  const long total = static_cast<long>(tried.size());
  const long n_not = static_cast<long>(not_refuted.size());

  r.experiment = "On the bundled case no_pure_force (" + count(static_cast<long>(bundled)) +
                 " contact) and " + count(static_cast<long>(generated)) +
                 " seeded short contacts near one end of a hull edge of random convex polygons (COF at the "
                 "centroid, mu 1/20 to 3/20, drawn until the composite friction cone has pure-force class none), "
                 "the adversary probed, per contact: the directions that F's generators and " + count(kProp6Combinations) +
                 " random positive combinations produce through the limit surface of a uniform pressure, " +
                 count(kProp6Sphere) + " directions spread over the velocity sphere, the two rotations about the "
                 "COF, and Stable's extreme rays. Probe: the LP over " +
                 count(static_cast<long>(kProp6Samples)) + " support samples, then " + count(kProp6Global) +
                 " ISRES evaluations and Ipopt where the LP did not refute; each witness re-checked with "
                 "check_witness.";
  r.instances = total;
  std::string missed;
  for (std::size_t k = 0; k < not_refuted.size() && k < 8; ++k) {
    const TriedDirection& t = *not_refuted[k];
    missed += (k ? "; " : "") + t.contact + " " + t.kind + " " + direction_text(t.v) + " best slack " +
              fmt(t.probe.result.slack) + (t.probe.recheck_failed ? " (witness re-check failed)" : "");
  }
  const bool ok = total > 0 && n_not == 0 && recheck_failed == 0 && with_pure_force.empty() && nonempty_stable.empty();
  r.status = ok ? Status::kReproduced : Status::kFailed;
  r.result = count(refuted) + " of " + count(total) + " directions on " + count(static_cast<long>(contacts.size())) +
             " contacts (" + count(static_cast<long>(contacts.size() - with_pure_force.size())) +
             " without a pure force in F) were refuted with exact witnesses (" + count(by_lp) + " by the LP, " +
             count(by_search) + " after the continuous search); " + count(n_not) + " not refuted. " +
             (nonempty_stable.empty() ? "Stable's region was empty on every contact."
                                      : "Stable found directions on " + count(static_cast<long>(nonempty_stable.size())) +
                                            " contacts.") +
             (closest_at.empty() ? "" : " The refutation closest to sticking has slack " + fmt(closest) + " (" +
                                            closest_at + ").") +
             (missed.empty() ? "" : " Not refuted: " + missed + ".") +
             (with_pure_force.empty() ? "" : " Contacts with a pure force: " + [&] {
               std::string s;
               for (const std::string& w : with_pure_force) s += (s.empty() ? "" : ", ") + w;
               return s;
             }() + ".");
  r.detail = "contacts " + count(static_cast<long>(contacts.size())) + ", directions " + count(total) + ", refuted " +
             count(refuted) + ", not refuted " + count(n_not) + ", witness re-check failures " + count(recheck_failed) +
             ", Stable nonempty on " + count(static_cast<long>(nonempty_stable.size()));
  r.facts = {{"contacts (bundled / generated)", count(static_cast<long>(bundled)) + " / " + count(static_cast<long>(generated))},
             {"contacts with a pure force in F", count(static_cast<long>(with_pure_force.size()))},
             {"contacts where Stable finds directions", count(static_cast<long>(nonempty_stable.size()))},
             {"directions tried", count(total)},
             {"refuted, exact witness", count(refuted)},
             {"refuted by the LP alone", count(by_lp)},
             {"refuted after the continuous search", count(by_search)},
             {"not refuted", count(n_not)},
             {"witness re-check failures", count(recheck_failed)},
             {"F images not proposed (limit-surface minimisation failed)", count(unusable_images)},
             {"refutation slack closest to 0", closest_at.empty() ? "none" : fmt(closest)},
             {"probe settings", count(static_cast<long>(kProp6Samples)) + " samples; " + count(kProp6Global) +
                                    " ISRES evaluations and Ipopt where the LP did not refute"}};
  for (const std::string kind : {"F image", "sphere", "about COF", "Stable"}) {
    long n = 0, nr = 0;
    for (const TriedDirection& t : tried)
      if (t.kind == kind) ++n, nr += t.probe.refuted_exactly;
    r.facts.push_back({"directions: " + kind + " (refuted / tried)", count(nr) + " / " + count(n)});
  }

  Figure fig;
  fig.kind = Figure::Kind::kPlot;
  fig.title = "The best slack of every tried direction";
  fig.caption = "Each marker is one tried direction of a contact without a pure force: the smallest slack of f(v) "
                "against F that the adversary found (negative: refuted, with an exact witness). Directions in the "
                "order tried, contact after contact; the dashed line is slack 0.";
  fig.x_label = "direction";
  fig.y_label = "best slack found";
  int color = 0;
  for (const std::string kind : {"F image", "sphere", "about COF", "Stable"}) {
    Series s;
    s.label = kind;
    s.style = Series::Style::kMarkers;
    s.color = color++;
    for (std::size_t k = 0; k < tried.size(); ++k)
      if (tried[k].kind == kind) s.points.push_back({static_cast<double>(k), tried[k].probe.result.slack});
    if (!s.points.empty()) fig.series.push_back(std::move(s));
  }
  fig.series.push_back({"", Series::Style::kDashed, 5, {{0.0, 0.0}, {static_cast<double>(tried.size()), 0.0}}});
  r.figures.push_back(std::move(fig));
}

// Theorem 4 on one instance: its tallies.
struct Thm4Tally {
  long simulations = 0, sticking_only = 0, undecided = 0, contradicted = 0;
  long other_inconsistent = 0, other_undecided = 0;
  long intervals = 0, evaluations = 0;
  long skipped_at_cor = 0;
  std::vector<std::string> undecided_cases, contradicted_cases;
};

void simulate_instance(const LineInstance& c, const StableRegion& region, SeededRandom& rng, bool with_pressure,
                       Thm4Tally* t) {
  const SupportSample sample = sample_support(c.slider.support(), 80);
  std::vector<std::vector<PointMass>> distributions = {random_origin_distribution(rng, sample),
                                                       random_origin_distribution(rng, sample)};
  // A bounded distribution too: uniform pressure by quadrature, when its COF is the
  // slider frame's origin exactly (the COF at the area centroid).
  if (with_pressure && c.slider.support().kind == SupportRegion::Kind::kPolygon) {
    std::vector<PointMass> p = pressure_masses({{c.slider.support().vertices, Rational(1)}}, 3);
    if (center_of_friction(p) == Vec2{}) distributions.push_back(std::move(p));
  }
  for (const std::vector<PointMass>& masses : distributions) {
    if (masses.empty()) continue;
    for (int d = 0; d < 2; ++d) {
      const Vec3 v = random_inner_direction(rng, region.cone.rays());
      if (mass_at_rotation_center(masses, v)) {
        ++t->skipped_at_cor;
        continue;
      }
      const Theorem4Check check = theorem4_check(masses, c.contact, c.mu, v);
      ++t->simulations;
      for (const ModeVerdict& m : check.simulation.modes) {
        if (m.mode == ContactMode::kSticking) continue;
        t->intervals += m.intervals;
        t->evaluations += m.evaluations;
        t->other_inconsistent += m.state == ModeState::kInconsistent;
        t->other_undecided += m.state == ModeState::kUndecided;
      }
      const std::string where = c.label + " " + direction_text(v) + " with " + count(static_cast<long>(masses.size())) +
                                " masses: " + check.detail;
      switch (check.verdict) {
        case StickingVerdict::kStickingOnly: ++t->sticking_only; break;
        case StickingVerdict::kUndecided:
          ++t->undecided;
          t->undecided_cases.push_back(where);
          break;
        case StickingVerdict::kContradicted:
          ++t->contradicted;
          t->contradicted_cases.push_back(where);
          break;
      }
    }
  }
}

void run_thm4(const Inputs& in, ItemResult& r) {
  std::vector<LineInstance> bundled = bundled_line_instances(in, {"square", "triangle", "offset_cof", "fig12_slider"});
  SeededRandom rng(derived_seed(in.seed, kThm4Stream));
  std::vector<LineInstance> all = bundled;
  for (int k = 0; k < kThm4Random; ++k) all.push_back(random_line_instance(rng, k));
  Thm4Tally t;
  long regions = 0, skipped_empty = 0, skipped_strip = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const LineInstance& c = all[i];
    const StableRegion region = stable(c.slider, c.contact, c.mu);
    if (region.empty() || region.cone.dimension() < 3) {
      ++skipped_empty;
      continue;
    }
    if (!region.outside_theorem4_strip) {
      ++skipped_strip;
      continue;
    }
    ++regions;
    simulate_instance(c, region, rng, i < bundled.size(), &t);
    in.report(0.95 * static_cast<double>(i + 1) / static_cast<double>(all.size()));
  }
  auto list = [](const std::vector<std::string>& v, std::size_t at_most) {
    std::string s;
    for (std::size_t k = 0; k < v.size() && k < at_most; ++k) s += (k ? " | " : "") + v[k];
    if (v.size() > at_most) s += " | ... (" + count(static_cast<long>(v.size() - at_most)) + " more)";
    return s;
  };
  r.experiment = "Stable was run on every line contact of the bundled cases square, triangle, offset_cof and "
                 "fig12_slider (" + count(static_cast<long>(bundled.size())) + " contacts) and on " + count(kThm4Random) +
                 " seeded random polygons (convex and notched, COF at the centroid or a random interior point, whole "
                 "edges and sub-segments, mu 1/4 to 3/2). For each full-dimensional region, two random distributions "
                 "of exact point masses with their COF exactly at the origin (mixtures of sample triangles around "
                 "it; on the bundled cases also the uniform pressure by quadrature when its COF is the origin) were "
                 "pushed with two random interior directions of the region each, and simulate_line_push decided "
                 "sticking exactly and certified the four other modelled modes.";
  r.instances = t.simulations;
  const bool ok = t.simulations > 0 && t.contradicted == 0;
  r.status = ok ? Status::kReproduced : Status::kFailed;
  r.result = "In " + count(t.sticking_only) + " of " + count(t.simulations) + " simulations on " + count(regions) +
             " Stable regions sticking was exactly consistent and all four other modes certified inconsistent (" +
             count(t.other_inconsistent) + " modes, " + count(t.intervals) + " t-intervals); " + count(t.undecided) +
             " simulations had an undecided mode (" + count(t.other_undecided) + " modes) and " +
             count(t.contradicted) + " contradicted the theorem." +
             (t.undecided_cases.empty() ? "" : " Undecided: " + list(t.undecided_cases, 5) + ".") +
             (t.contradicted_cases.empty() ? "" : " Contradictions: " + list(t.contradicted_cases, 10) + ".");
  r.detail = "simulations " + count(t.simulations) + ", sticking the only consistent mode " + count(t.sticking_only) +
             ", undecided " + count(t.undecided) + ", contradicted " + count(t.contradicted) + ", regions " +
             count(regions);
  r.facts = {{"contacts (bundled / random)", count(static_cast<long>(bundled.size())) + " / " + count(kThm4Random)},
             {"Stable regions simulated", count(regions)},
             {"contacts skipped: region empty or not full-dimensional", count(skipped_empty)},
             {"contacts skipped: region not outside Theorem 4's strip", count(skipped_strip)},
             {"directions skipped: a mass at the rotation center", count(t.skipped_at_cor)},
             {"simulations", count(t.simulations)},
             {"sticking the only consistent mode (certified)", count(t.sticking_only)},
             {"simulations with an undecided mode", count(t.undecided)},
             {"simulations contradicting Theorem 4", count(t.contradicted)},
             {"other modes certified inconsistent", count(t.other_inconsistent)},
             {"other modes undecided", count(t.other_undecided)},
             {"t-intervals / interval evaluations", count(t.intervals) + " / " + count(t.evaluations)}};
  if (!t.undecided_cases.empty()) r.facts.push_back({"undecided simulations", list(t.undecided_cases, 10)});
  if (!t.contradicted_cases.empty()) r.facts.push_back({"contradictions", list(t.contradicted_cases, 20)});
}

}  // namespace

std::vector<Experiment> line_contact_mechanics_experiments() {
  return {
      {"prop6",
       "A line contact whose composite friction cone contains no force through the center of friction guarantees "
       "no velocity direction: without more knowledge of the support distribution, every direction is refuted by "
       "some distribution with that COF.",
       "Section 3.3.1, Proposition 6", run_prop6},
      {"thm4",
       "The directions Stable finds are stable pushes: for every bounded support distribution with the given COF, "
       "sticking is the only consistent contact mode.",
       "Section 3.3.1, Theorem 4", run_thm4},
  };
}

}  // namespace pushcert::reproduction
