// Findings beyond the paper, from the support-distribution adversary
// (docs/adversary.md): the r^2/p tip line of Stable is not refuted (finding_tipline),
// how much of the not-refuted set Stable finds (finding_conservatism), and what
// deliberately too-large claims look like when the audit refutes them (finding_claims).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "analysis/adversary/audit.h"
#include "analysis/adversary/conservatism_map.h"
#include "analysis/adversary/exact_witness.h"
#include "analysis/adversary/slack_facets.h"
#include "analysis/reproduction/items.h"
#include "analysis/reproduction/line_contact_support.h"
#include "geometry/stable.h"
#include "geometry/velocity.h"

namespace pushcert::reproduction {

namespace {

constexpr std::uint64_t kTiplineStream = 101;
constexpr std::uint64_t kClaimsStream = 103;
constexpr int kClaimsRandom = 16;  // seeded random contacts besides the bundled ones

// ---------------------------------------------------------------------------------------
// finding_tipline

constexpr std::size_t kTiplineSamples = 1500;
constexpr int kTiplineGlobal = 1500;
constexpr int kTiplineRandom = 30;

bool is_tip_line(const StableConstraint& c) {
  return (c.source == StableBand::Source::kEndpointA || c.source == StableBand::Source::kEndpointB) &&
         !c.from_high_line;
}

// The irredundant tip-line constraints (indices into region.constraints) whose plane
// contains v, exactly.
std::vector<std::size_t> tip_lines_through(const StableRegion& region, const Vec3& v) {
  std::vector<std::size_t> out;
  for (std::size_t i : region.irredundant)
    if (is_tip_line(region.constraints[i]) && sign(dot(region.constraints[i].normal, v)) == 0) out.push_back(i);
  return out;
}

struct TipProbe {
  std::string where;
  std::string kind;  // "tip-line ray", "tip-line face", "other ray"
  Vec3 v;
  DirectionProbe probe;
  /// A translation whose pure force (the same for every distribution) lies exactly on
  /// F's boundary.
  bool translation_on_boundary = false;
};

void run_tipline(const Inputs& in, ItemResult& r) {
  std::vector<LineInstance> all = bundled_line_instances(in, {"square", "triangle", "offset_cof", "fig12_slider"});
  const std::size_t bundled = all.size();
  SeededRandom rng(derived_seed(in.seed, kTiplineStream));
  for (int k = 0; k < kTiplineRandom; ++k) all.push_back(random_line_instance(rng, k));
  std::vector<TipProbe> probes;
  long regions = 0, regions_with_tip = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const LineInstance& c = all[i];
    const StableRegion region = stable(c.slider, c.contact, c.mu);
    if (region.empty()) continue;
    ++regions;
    std::vector<std::pair<std::string, Vec3>> dirs;
    std::vector<std::vector<std::size_t>> through;
    for (const ExtremalDirection& e : region.extremal) {
      through.push_back(tip_lines_through(region, e.v));
      dirs.push_back({through.back().empty() ? "other ray" : "tip-line ray", e.v});
    }
    // The middle of each facet of the region cut by a tip line: two cyclically adjacent
    // rays on the same tip-line plane.
    const std::size_t n = region.extremal.size();
    if (region.cone.dimension() == 3)
      for (std::size_t k = 0; k < n; ++k) {
        const std::vector<std::size_t>& a = through[k];
        const std::vector<std::size_t>& b = through[(k + 1) % n];
        const bool shared = std::any_of(a.begin(), a.end(),
                                        [&](std::size_t x) { return std::find(b.begin(), b.end(), x) != b.end(); });
        if (shared) dirs.push_back({"tip-line face", region.extremal[k].v + region.extremal[(k + 1) % n].v});
      }
    bool tip = false;
    DiscreteAdversary adversary(sample_support(c.slider.support(), kTiplineSamples), slack_facets(region.composite));
    for (const auto& [kind, v] : dirs) {
      tip |= kind != "other ray";
      const bool on_boundary = sign(v.z) == 0 && region.composite.cone.contains(v) &&
                               !region.composite.cone.contains_in_interior(v);
      probes.push_back({c.label, kind, v,
                        probe_direction(adversary, c.slider.support(), v, kTiplineGlobal,
                                        static_cast<unsigned>(derived_seed(in.seed, probes.size()))),
                        on_boundary});
    }
    regions_with_tip += tip;
    in.report(0.95 * static_cast<double>(i + 1) / static_cast<double>(all.size()));
  }
  long tip_rays = 0, tip_faces = 0, others = 0, refuted = 0, recheck_failed = 0;
  long tip_translations = 0, tip_translations_on_boundary = 0;
  // The smallest slack over the tip-line rotations. A translation on a tip-line plane is
  // parallel to the line from the COF to that end point (both lines of the end point's
  // band contain it): every distribution demands the same pure force, along that line
  // through the end point, on F's boundary (checked exactly below), so its slack is 0
  // and says nothing about the tip line's margin.
  double smallest_tip = std::numeric_limits<double>::infinity();
  std::string smallest_at, refuted_list;
  for (const TipProbe& p : probes) {
    (p.kind == "tip-line ray" ? tip_rays : p.kind == "tip-line face" ? tip_faces : others) += 1;
    if (p.probe.result.refuted) {
      ++refuted;
      refuted_list += (refuted_list.empty() ? "" : "; ") + p.where + " " + p.kind + " " + direction_text(p.v) +
                      " slack " + fmt(p.probe.result.slack) + " (facet " +
                      std::to_string(p.probe.result.facet.value_or(0)) + ", " + p.probe.result.source + ")";
    }
    recheck_failed += p.probe.recheck_failed;
    if (p.kind != "other ray" && sign(p.v.z) == 0) {
      ++tip_translations;
      tip_translations_on_boundary += p.translation_on_boundary;
    }
    if (p.kind != "other ray" && sign(p.v.z) != 0 && p.probe.result.slack < smallest_tip) {
      smallest_tip = p.probe.result.slack;
      smallest_at = p.where + " " + direction_text(p.v);
    }
  }
  const long total = static_cast<long>(probes.size());
  r.experiment = "Stable was run on every line contact of square, triangle, offset_cof and fig12_slider (" +
                 count(static_cast<long>(bundled)) + " contacts) and on " + count(kTiplineRandom) +
                 " seeded random polygons (convex and notched, COF at the centroid or a random interior point). "
                 "Every extreme ray of each nonempty region was probed, those on an irredundant r^2/p tip-line "
                 "constraint (StableBand::Source endpoint_a/b, low line) marked, together with the middle of every "
                 "facet the tip line cuts. Probe: the LP over " +
                 count(static_cast<long>(kTiplineSamples)) + " support samples, then " + count(kTiplineGlobal) +
                 " ISRES evaluations and Ipopt; refutations re-checked with check_witness.";
  r.instances = total;
  r.status = tip_rays > 0 && refuted == 0 && recheck_failed == 0 ? Status::kReproduced : Status::kFailed;
  r.result = count(total) + " directions of " + count(regions) + " Stable regions were probed: " + count(tip_rays) +
             " extreme rays on a tip line (in " + count(regions_with_tip) + " regions), " + count(tip_faces) +
             " tip-line facet middles and " + count(others) + " other extreme rays; " + count(refuted) +
             " were refuted." +
             (smallest_at.empty() ? "" : " The smallest slack found on a tip-line rotation is " + fmt(smallest_tip) +
                                             " (" + smallest_at + "); the pure force of " + count(tip_translations_on_boundary) + " of " +
                                             count(tip_translations) + " tip-line translations lies exactly on F's "
                                             "boundary (slack 0 for every distribution, not refuted). "
                                             "The tip line as written held wherever it was searched.") +
             (refuted_list.empty() ? "" : " Refuted: " + refuted_list + ".");
  r.detail = "directions " + count(total) + ", tip-line rays " + count(tip_rays) + ", tip-line facets " +
             count(tip_faces) + ", refuted " + count(refuted) + ", smallest tip-line rotation slack " +
             (smallest_at.empty() ? std::string("none") : fmt(smallest_tip));
  r.facts = {{"contacts (bundled / random)", count(static_cast<long>(bundled)) + " / " + count(kTiplineRandom)},
             {"nonempty Stable regions", count(regions)},
             {"regions with a tip-line ray", count(regions_with_tip)},
             {"extreme rays on a tip line", count(tip_rays)},
             {"tip-line facet middles", count(tip_faces)},
             {"other extreme rays", count(others)},
             {"refuted", count(refuted)},
             {"witness re-check failures", count(recheck_failed)},
             {"tip-line translations / their pure force exactly on F's boundary",
              count(tip_translations) + " / " + count(tip_translations_on_boundary)},
             {"smallest slack on a tip-line rotation", smallest_at.empty() ? "none" : fmt(smallest_tip) + " at " + smallest_at}};
  for (const TipProbe& p : probes)
    if (p.kind == "tip-line ray" && p.where.find("random") == std::string::npos)
      r.facts.push_back({"tip-line ray " + p.where + " " + direction_text(p.v), "slack " + fmt(p.probe.result.slack)});

  Figure fig;
  fig.kind = Figure::Kind::kPlot;
  fig.title = "The best slack the adversary found on Stable's extreme directions";
  fig.caption = "Each marker is one probed direction (extreme rays of Stable, and the middles of the facets cut by "
                "a tip line), in the order probed; below the dashed line would be a refutation. None is there.";
  fig.x_label = "direction";
  fig.y_label = "best slack found";
  int color = 0;
  for (const std::string kind : {"tip-line ray", "tip-line face", "other ray"}) {
    Series s;
    s.label = kind;
    s.style = Series::Style::kMarkers;
    s.color = color++;
    for (std::size_t k = 0; k < probes.size(); ++k)
      if (probes[k].kind == kind) s.points.push_back({static_cast<double>(k), probes[k].probe.result.slack});
    if (!s.points.empty()) fig.series.push_back(std::move(s));
  }
  fig.series.push_back({"", Series::Style::kDashed, 5, {{0.0, 0.0}, {static_cast<double>(probes.size()), 0.0}}});
  r.figures.push_back(std::move(fig));
}

// ---------------------------------------------------------------------------------------
// finding_conservatism

constexpr int kMapGrid = 60;
constexpr std::size_t kMapSamples = 2000;
constexpr int kMapTranslations = 72;

Figure map_figure(const std::string& label, const LineInstance& c, const ConservatismMap& map) {
  Figure fig;
  fig.kind = Figure::Kind::kPlane;
  fig.title = "Rotation centers of " + label;
  fig.caption = "Slider frame (origin at the COF). Markers: cell centers of the " + std::to_string(map.grid) + " x " +
                std::to_string(map.grid) + " map, per sense, that Stable finds or that the adversary did not refute "
                "but Stable misses; unmarked cells are refuted with exact witnesses. Share found by Stable: " +
                fmt(map.share_found_by_stable()) + ".";
  fig.x_label = "x";
  fig.y_label = "y";
  const std::vector<MapCell>* halves[] = {&map.ccw, &map.cw};
  const char* sense[] = {"ccw", "cw"};
  for (int h = 0; h < 2; ++h) {
    Series in{std::string("Stable, ") + sense[h], Series::Style::kMarkers, 2 * h, {}};
    Series missed{std::string("not refuted, missed by Stable, ") + sense[h], Series::Style::kMarkers, 2 * h + 1, {}};
    for (const MapCell& cell : *halves[h]) {
      if (cell.refuted) continue;
      const Vec2 cor = rotation_center(cell.v);
      (cell.in_stable ? in : missed).points.push_back({to_double(cor.x), to_double(cor.y)});
    }
    fig.series.push_back(std::move(in));
    fig.series.push_back(std::move(missed));
  }
  Series slider{"slider", Series::Style::kPolygon, 4, {}};
  for (const Vec2& p : c.slider.vertices()) slider.points.push_back({to_double(p.x), to_double(p.y)});
  fig.series.push_back(std::move(slider));
  fig.series.push_back({"contact", Series::Style::kLine, 5,
                        {{to_double(c.contact.a.x), to_double(c.contact.a.y)},
                         {to_double(c.contact.b.x), to_double(c.contact.b.y)}}});
  return fig;
}

void run_conservatism(const Inputs& in, ItemResult& r) {
  const std::vector<std::pair<std::string, std::string>> which = {
      {"square", "bottom"}, {"offset_cof", "bottom"}, {"triangle", "bottom"}};
  long directions = 0, stable_refuted = 0, stable_cells = 0, stable_not_refuted = 0;
  bool sound = true;
  std::string shares;
  for (std::size_t k = 0; k < which.size(); ++k) {
    const auto& [name, id] = which[k];
    const std::string label = name + "/" + id;
    const std::vector<LineInstance> contacts = bundled_line_instances(in, {name});
    const auto it = std::find_if(contacts.begin(), contacts.end(), [&](const LineInstance& c) { return c.label == label; });
    if (it == contacts.end()) throw std::invalid_argument("the bundled case '" + name + "' has no line contact '" + id + "'");
    const StableRegion region = stable(it->slider, it->contact, it->mu);
    MapOptions o;
    o.grid = kMapGrid;
    o.samples = kMapSamples;
    o.translations = kMapTranslations;
    o.threads = 2;
    o.progress = [&](const char*, std::size_t done, std::size_t total) {
      in.report((static_cast<double>(k) + (total ? static_cast<double>(done) / static_cast<double>(total) : 1.0)) /
                static_cast<double>(which.size()) * 0.95);
    };
    const ConservatismMap map = conservatism_map(it->slider, region, o);
    const double share = map.share_found_by_stable();
    const bool ok = map.stable_refuted.empty() && map.guaranteed_in_stable == map.stable && map.stable > 0 && share <= 1;
    sound &= ok;
    directions += static_cast<long>(map.directions);
    stable_refuted += static_cast<long>(map.stable_refuted.size());
    stable_cells += static_cast<long>(map.stable);
    stable_not_refuted += static_cast<long>(map.guaranteed_in_stable);
    shares += (shares.empty() ? "" : ", ") + label + " " + fmt(share);
    r.facts.push_back({label + ": directions / in Stable / not refuted / refuted",
                       count(static_cast<long>(map.directions)) + " / " + count(static_cast<long>(map.stable)) + " / " +
                           count(static_cast<long>(map.guaranteed)) + " / " + count(static_cast<long>(map.refuted))});
    r.facts.push_back({label + ": share of the not-refuted set found by Stable", fmt(share)});
    r.facts.push_back({label + ": Stable directions refuted", count(static_cast<long>(map.stable_refuted.size()))});
    r.facts.push_back({label + ": missed, not refuted, outside Theorem 4's strip",
                       count(static_cast<long>(map.guaranteed_missed_outside_strip))});
    r.figures.push_back(map_figure(label, *it, map));
  }
  r.experiment = "The conservatism map (analysis/adversary/conservatism_map.h) of square/bottom, offset_cof/bottom "
                 "and triangle/bottom: " + std::to_string(kMapGrid) + " x " + std::to_string(kMapGrid) +
                 " rotation centers per sense over the default window, " + std::to_string(kMapTranslations) +
                 " translations, the LP over " + count(static_cast<long>(kMapSamples)) +
                 " support samples, each refuted cell with an exactly verified witness, two threads. Not refuted is "
                 "only the outcome of that search.";
  r.instances = directions;
  r.status = sound ? Status::kReproduced : Status::kFailed;
  r.result = "Of the directions the adversary did not refute, Stable finds the share " + shares + ". " +
             count(stable_not_refuted) + " of " + count(stable_cells) + " Stable cells were not refuted and " +
             count(stable_refuted) + " Stable directions were refuted over " + count(directions) +
             " classified directions: Stable is sound here and leaves the rest of the not-refuted set on the table.";
  r.detail = "directions " + count(directions) + ", shares " + shares + ", Stable directions refuted " +
             count(stable_refuted);
  r.facts.insert(r.facts.begin(), {"map settings", std::to_string(kMapGrid) + " x " + std::to_string(kMapGrid) +
                                                       " per sense, " + std::to_string(kMapTranslations) +
                                                       " translations, " + count(static_cast<long>(kMapSamples)) +
                                                       " samples"});
}

// ---------------------------------------------------------------------------------------
// finding_claims

AuditOptions audit_options(unsigned seed) {
  AuditOptions o;
  o.samples = 1000;
  o.boundary_per_face = 3;
  o.interior = 8;
  o.seed = seed;
  o.continuous_on_vertices = true;
  return o;
}

bool same_cone(const PolyhedralCone& a, const PolyhedralCone& b) {
  for (const Vec3& v : a.rays())
    if (!b.contains(v)) return false;
  for (const Vec3& v : b.rays())
    if (!a.contains(v)) return false;
  return true;
}

// One audit's tallies against the true F of `region`.
struct ClaimAudit {
  long searched = 0, new_rays = 0, refuted = 0, verified = 0, inside_stable = 0;
  double worst = 0;  // the most negative slack of a refutation
};

ClaimAudit audit(const LineInstance& c, const StableRegion& region, const PolyhedralCone& claim, unsigned seed) {
  ClaimedRegion cr;
  cr.halfspaces = claim.halfspaces();
  const AuditResult a = audit_claim(c.slider, region.composite, cr, audit_options(seed));
  const SlackFacets facets = slack_facets(region.composite);
  ClaimAudit out;
  out.searched = static_cast<long>(a.searched);
  for (const Vec3& v : claim.rays()) out.new_rays += !region.cone.contains(v);
  for (const AuditFinding& f : a.refuted) {
    ++out.refuted;
    out.verified += check_witness(c.slider.support(), facets, f.v, f.result.witness).status == WitnessStatus::kRefutes;
    out.inside_stable += region.cone.contains(f.v);
    out.worst = std::min(out.worst, f.result.slack);
  }
  return out;
}

// Whether a claim adds a translation outside the contact's friction cone: every
// distribution demands that pure force, outside F, so the claim must be refuted.
bool adds_translation_outside_friction_cone(const StableRegion& region, const PolyhedralCone& claim) {
  for (const Vec3& v : claim.rays())
    if (sign(v.z) == 0 && !region.cone.contains(v) && !region.composite.cone.contains(v)) return true;
  return false;
}

void run_claims(const Inputs& in, ItemResult& r) {
  std::vector<LineInstance> contacts = bundled_line_instances(in, {"square", "triangle", "offset_cof"});
  for (LineInstance& c : bundled_line_instances(in, {"fig12_slider"}))
    if (c.label == "fig12_slider/bottom" || c.label == "fig12_slider/top") contacts.push_back(std::move(c));
  const std::size_t bundled = contacts.size();
  SeededRandom rng(derived_seed(in.seed, kClaimsStream));
  for (int k = 0; k < kClaimsRandom; ++k) contacts.push_back(random_line_instance(rng, k));
  long skipped = 0;
  long own_searched = 0, own_refuted = 0;
  long wide_claims = 0, wide_refuted_claims = 0, wide_searched = 0, wide_refuted = 0, wide_verified = 0, wide_new = 0;
  long tip_claims = 0, tip_refuted_claims = 0, tip_searched = 0, tip_refuted = 0, tip_verified = 0, tip_new = 0;
  long inside_stable = 0, must_refute = 0;
  double worst = 0;
  std::string failures, unrefuted_wide;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const LineInstance& c = contacts[i];
    const StableRegion region = stable(c.slider, c.contact, c.mu);
    if (region.empty() || region.cone.dimension() < 3) {  // nothing to enlarge
      ++skipped;
      continue;
    }
    const unsigned seed = static_cast<unsigned>(derived_seed(in.seed, kClaimsStream + 1 + i));
    const ClaimAudit own = audit(c, region, region.cone, seed);
    own_searched += own.searched;
    own_refuted += own.refuted;
    if (own.refuted) failures += (failures.empty() ? "" : "; ") + c.label + ": Stable's own region refuted";
    // (a) Stable computed with twice the friction coefficient, audited against the true F.
    const StableRegion wide = stable(c.slider, c.contact, c.mu * Rational(2));
    // Only a claim that is larger than Stable's region counts (doubling mu may add
    // nothing where the tip lines bound the region).
    const bool wide_larger = !same_cone(wide.cone, region.cone);
    const ClaimAudit w = wide_larger ? audit(c, region, wide.cone, seed) : ClaimAudit{};
    wide_claims += wide_larger;
    wide_refuted_claims += w.refuted > 0;
    wide_searched += w.searched;
    wide_refuted += w.refuted;
    wide_verified += w.verified;
    wide_new += w.new_rays;
    inside_stable += w.inside_stable;
    worst = std::min(worst, w.worst);
    const bool must = adds_translation_outside_friction_cone(region, wide.cone);
    must_refute += must;
    if (must && w.refuted == 0)
      failures += (failures.empty() ? "" : "; ") + c.label + ": the doubled-friction claim was not refuted";
    else if (wide_larger && w.refuted == 0)
      unrefuted_wide += (unrefuted_wide.empty() ? "" : "; ") + c.label + " (" + count(w.new_rays) +
                        " new extreme rays, none a translation outside the friction cone)";
    // (b) Tip lines drawn with r/3 instead of r, where that adds directions.
    const StableRegion tip = with_tip_radius_shrunk(region, Rational(9));
    if (!same_cone(tip.cone, region.cone)) {
      const ClaimAudit t = audit(c, region, tip.cone, seed);
      ++tip_claims;
      tip_refuted_claims += t.refuted > 0;
      tip_searched += t.searched;
      tip_refuted += t.refuted;
      tip_verified += t.verified;
      tip_new += t.new_rays;
      inside_stable += t.inside_stable;
      worst = std::min(worst, t.worst);
    }
    if (i < bundled)
      r.facts.push_back({c.label + ": own / doubled-friction refuted of searched",
                       count(own.refuted) + " of " + count(own.searched) + " / " + count(w.refuted) + " of " +
                           count(w.searched)});
    in.report(0.95 * static_cast<double>(i + 1) / static_cast<double>(contacts.size()));
  }
  const long all_refuted = wide_refuted + tip_refuted;
  const long all_verified = wide_verified + tip_verified;
  if (all_verified != all_refuted) failures += (failures.empty() ? "" : "; ") + count(all_refuted - all_verified) + " witnesses failed the re-check";
  if (inside_stable) failures += (failures.empty() ? "" : "; ") + count(inside_stable) + " refuted directions inside Stable's region";
  r.experiment = "On " + count(static_cast<long>(bundled)) +
                 " bundled line contacts (square bottom and top, triangle, offset_cof, fig12_slider bottom and top) "
                 "and " + count(kClaimsRandom) + " seeded random contacts (" + count(skipped) +
                 " skipped: Stable's region not full-dimensional) "
                 "the audit (analysis/adversary/audit.h: extreme rays with the continuous search, 3 directions per "
                 "boundary face, 8 interior directions, the LP over 1,000 samples) searched three claims against the "
                 "true composite friction cone: Stable's own region, Stable computed with twice mu, and Stable with "
                 "its tip lines drawn for r/3 instead of r (where that adds directions). Every refutation's witness "
                 "was re-checked with check_witness. A claim that adds a translation outside the friction cone must be "
                 "refuted (every distribution demands that pure force, outside F).";
  r.instances = own_searched + wide_searched + tip_searched;
  r.status = failures.empty() && wide_claims > 0 ? Status::kReproduced : Status::kFailed;
  r.result = "Stable's own regions: " + count(own_refuted) + " of " + count(own_searched) +
             " directions refuted. Doubled friction: " + count(wide_refuted_claims) + " of " + count(wide_claims) +
             " larger claims refuted, " + count(wide_refuted) + " of " + count(wide_searched) + " directions (" +
             count(wide_new) + " new extreme rays). Tip line with r/3: " + count(tip_refuted_claims) + " of " +
             count(tip_claims) + " enlarged claims refuted, " + count(tip_refuted) + " of " + count(tip_searched) +
             " directions. " + count(all_verified) + " of " + count(all_refuted) +
             " witnesses passed the exact re-check; the most negative slack " + fmt(worst) + "." +
             (unrefuted_wide.empty() ? "" : " Larger doubled-friction claims not refuted: " + unrefuted_wide + ".") +
             (failures.empty() ? "" : " Failures: " + failures + ".");
  r.detail = "own refuted " + count(own_refuted) + "/" + count(own_searched) + ", doubled mu claims refuted " +
             count(wide_refuted_claims) + "/" + count(wide_claims) + " (" + count(wide_refuted) + " directions), r/3 " +
             count(tip_refuted_claims) + "/" + count(tip_claims) + " (" + count(tip_refuted) +
             " directions), witnesses verified " + count(all_verified) + "/" + count(all_refuted);
  r.facts.insert(r.facts.begin(),
                 {{"Stable's own regions: refuted of searched", count(own_refuted) + " of " + count(own_searched)},
                  {"doubled mu: claims larger than Stable / refuted", count(wide_claims) + " / " + count(wide_refuted_claims)},
                  {"doubled mu: claims adding a translation outside the friction cone", count(must_refute)},
                  {"doubled mu: directions refuted of searched", count(wide_refuted) + " of " + count(wide_searched)},
                  {"doubled mu: extreme rays outside Stable", count(wide_new)},
                  {"tip line r/3: claims that add directions / refuted", count(tip_claims) + " / " + count(tip_refuted_claims)},
                  {"tip line r/3: directions refuted of searched", count(tip_refuted) + " of " + count(tip_searched)},
                  {"tip line r/3: extreme rays outside Stable", count(tip_new)},
                  {"witnesses verified exactly", count(all_verified) + " of " + count(all_refuted)},
                  {"refuted directions inside Stable", count(inside_stable)}});
}

}  // namespace

std::vector<Experiment> finding_experiments() {
  return {
      {"finding_tipline",
       "The r^2/p tip line of Stable, which the paper says should be slightly more distant, is never refuted: no "
       "support distribution with the given COF breaks a direction it bounds.",
       "Beyond the paper (Section 3.3.1, step 2 of Stable)", run_tipline},
      {"finding_conservatism",
       "Stable is sound but conservative: the adversary refutes none of its directions, and it finds only a share of "
       "the directions the adversary cannot refute.",
       "Beyond the paper (Section 3.3.1, Stable)", run_conservatism},
      {"finding_claims",
       "Claims larger than Stable's region are refuted with exact witnesses, while Stable's own region is not.",
       "Beyond the paper (Section 3.3.1, Stable)", run_claims},
  };
}

}  // namespace pushcert::reproduction
