// Controllability by Stable's pushes (Section 3.3.2) as experiments: Theorems 5, 6 and
// 7. Each theorem is a sufficient condition on the composite friction cones; the
// experiments evaluate the condition exactly, decide the set directly (the positive
// span of Stable's directions, with its witness re-checked here) and count where the
// condition holds and where the verdict goes further than the theorem.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "analysis/controllability/control_system.h"
#include "analysis/controllability/controllability.h"
#include "analysis/reproduction/items.h"
#include "analysis/stable_analysis.h"
#include "geometry/random_polygon.h"

namespace pushcert::reproduction {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// The controllability witness re-checked: two directions of the set's Stable cones
/// with det(X1, X2, [X1, X2]) != 0.
bool pair_witness_holds(const std::vector<ContactStable>& stable, const SetVerdicts& v) {
  const ControllabilityWitness& w = v.controllability;
  return v.controllable && w.kind == ControllabilityWitness::Kind::kPair && in_stable_cone(stable[w.v1.contact], w.v1.v) &&
         in_stable_cone(stable[w.v2.contact], w.v2.v) && sign(accessibility_determinant(w.v1.v, w.v2.v)) != 0;
}

/// A random polygon (convex, or notched with the same hull), COF at the centroid or a
/// random inside point, every hull edge a line contact.
Case random_hull_case(SeededRandom& rng, int index, bool notched, const Rational& mu) {
  const int n = static_cast<int>(rng.between(notched ? 4 : 3, 10));
  std::vector<Vec2> poly = random_convex_polygon(rng, n, 50);
  std::optional<Vec2> cof;
  if (rng.percent(60)) cof = random_interior_point(rng, poly);
  if (notched) poly = cut_notches(rng, poly, 50).vertices;
  return hull_edge_case("random_" + std::to_string(index), poly, cof, mu);
}

Series polygon_series(const Slider& s, int color) {
  Series p{"slider", Series::Style::kPolygon, color, {}};
  for (const Vec2& v : s.vertices()) p.points.push_back({to_double(v.x), to_double(v.y)});
  return p;
}

Series segment_series(const LineContact& l, const std::string& label, int color) {
  return {label, Series::Style::kBold, color, {{to_double(l.a.x), to_double(l.a.y)}, {to_double(l.b.x), to_double(l.b.y)}}};
}

// ---------------------------------------------------------------------------------
// thm5

void run_thm5(const Inputs& in, ItemResult& r) {
  SeededRandom rng(derived_seed(in.seed, 301));
  const int kCases = 200;
  long contacts = 0, interior = 0, interior_ok = 0, listed = 0, other_controllable = 0, other = 0;
  static const char* kMu[] = {"1/10", "1/4", "1/2", "1"};
  for (int k = 0; k < kCases; ++k) {
    const Case c = random_hull_case(rng, k, k % 2 == 1, Rational(kMu[k % 4]));
    const std::vector<ContactStable> stable = analyze_stable(c);
    for (std::size_t i = 0; i < c.contacts.size(); ++i) {
      const SetVerdicts v = certify_set(c, stable, {i});
      ++contacts;
      const bool condition = stable[i].pure_force == PureForce::kInterior;
      const bool named = std::find(v.theorems.theorem5_contacts.begin(), v.theorems.theorem5_contacts.end(), i) !=
                         v.theorems.theorem5_contacts.end();
      listed += named == condition;
      if (condition) {
        ++interior;
        interior_ok += pair_witness_holds(stable, v);
      } else {
        ++other;
        other_controllable += v.controllable;
      }
    }
    if (k % 20 == 0) in.report(static_cast<double>(k) / kCases);
  }
  // The paper's three cases of a pure force in F, on the bundled square contacts.
  std::string bundled;
  long bundled_ok = 0;
  for (const char* name : {"square", "single_pure_force", "no_pure_force"}) {
    const Case& c = in.find_case(name);
    const std::vector<ContactStable> stable = analyze_stable(c);
    const SetVerdicts v = certify_set(c, stable, {0});
    const bool want = stable[0].pure_force == PureForce::kInterior;
    bundled_ok += !want || pair_witness_holds(stable, v);
    bundled += std::string(bundled.empty() ? "" : "; ") + name + " " + c.contacts[0].id + ": pure force " +
               to_string(stable[0].pure_force) + ", " + (v.controllable ? "controllable" : "not controllable");
  }
  const bool ok = interior_ok == interior && listed == contacts && bundled_ok == 3 && interior > 0;
  r.status = ok ? Status::kReproduced : Status::kFailed;
  r.instances = contacts + 3;
  r.experiment = "On " + count(kCases) +
                 " random polygons (convex and notched; COF at the centroid or a random inside point; mu in {1/10, "
                 "1/4, 1/2, 1}) every hull edge is a line contact. For each contact the theorem's condition (a pure "
                 "force in the interior of F) is decided exactly, and the contact alone is certified with Stable's "
                 "directions; the controllability witness (two directions of its Stable cone, det(X1, X2, [X1, X2]) "
                 "!= 0) is re-checked. The bundled square cases give the paper's three classes of pure force.";
  r.result = count(interior) + " of " + count(contacts) + " contacts have an interior pure force, and every one of "
             "them is controllable alone by Stable's pushes with a witness that holds (" + count(interior_ok) +
             "). The verdict's list of Theorem 5 contacts matches the condition on " + count(listed) + " of " +
             count(contacts) + ". Of the " + count(other) + " other contacts, " + count(other_controllable) +
             " are controllable by Stable's pushes (with a pure force only on F's boundary Stable finds at most one "
             "translation, and with none it finds nothing). Bundled: " + bundled + ".";
  r.detail = count(interior_ok) + "/" + count(interior) + " contacts with an interior pure force controllable; " +
             count(other_controllable) + "/" + count(other) + " others controllable";
  r.facts = {{"line contacts", count(contacts)},
             {"with a pure force in the interior of F", count(interior)},
             {"... controllable with a witness that holds", count(interior_ok)},
             {"Theorem 5 list = condition", count(listed) + " / " + count(contacts)},
             {"other contacts controllable by Stable's pushes", count(other_controllable) + " / " + count(other)},
             {"bundled", bundled}};
}

// ---------------------------------------------------------------------------------
// thm6

void run_thm6(const Inputs& in, ItemResult& r) {
  SeededRandom rng(derived_seed(in.seed, 302));
  const int kCases = 300;
  long polygons = 0, with_edge = 0, edges = 0, edges_ok = 0, frictionless = 0, frictionless_empty = 0;
  static const char* kMu[] = {"1/100", "1/10", "1/4", "1/2", "1"};
  for (int k = 0; k < kCases; ++k) {
    const bool zero = k % 6 == 5;
    const Case c = random_hull_case(rng, k, k % 2 == 1, Rational(zero ? "0" : kMu[k % 5]));
    const std::vector<std::size_t> found = theorem6_edges(c.slider, c.mu);
    if (zero) {
      ++frictionless;
      frictionless_empty += found.empty();
      continue;
    }
    ++polygons;
    with_edge += !found.empty();
    const std::vector<ContactStable> stable = analyze_stable(c);
    for (std::size_t e : found) {
      ++edges;
      // hull_edge_case's contacts are the hull edges in hull order, as theorem6_edges.
      edges_ok += e < c.contacts.size() && pair_witness_holds(stable, certify_set(c, stable, {e}));
    }
    if (k % 30 == 0) in.report(static_cast<double>(k) / kCases);
  }
  const bool ok = with_edge == polygons && edges_ok == edges && polygons > 0;
  r.status = ok ? Status::kReproduced : Status::kFailed;
  r.instances = polygons + frictionless;
  r.experiment = "For " + count(polygons) +
                 " random polygons (convex and notched; COF at the centroid or a random inside point, never a hull "
                 "vertex; mu from 1/100 to 1) the hull edges whose composite friction cone has an interior pure force "
                 "are listed (whole edges as contacts: a sufficiently long pusher), and each listed edge is certified "
                 "alone with a witness re-checked exactly. For " + count(frictionless) +
                 " frictionless polygons the list is computed too: the theorem asks for friction.";
  r.result = "Every polygon with friction has at least one such edge (" + count(with_edge) + " of " +
             count(polygons) + "), " + fmt(static_cast<double>(edges) / std::max(1L, polygons)) +
             " on average, and every listed edge is controllable by Stable's pushes (" + count(edges_ok) + " of " +
             count(edges) + "). Without friction the list is empty for " + count(frictionless_empty) + " of " +
             count(frictionless) + " polygons (without friction F is a flat cone: it has no interior).";
  r.detail = count(with_edge) + "/" + count(polygons) + " polygons have a controllable edge; " + count(edges_ok) +
             "/" + count(edges) + " listed edges certified";
  r.facts = {{"polygons with friction", count(polygons)},
             {"with at least one qualifying edge", count(with_edge) + " / " + count(polygons)},
             {"qualifying edges certified controllable", count(edges_ok) + " / " + count(edges)},
             {"frictionless polygons with no qualifying edge", count(frictionless_empty) + " / " + count(frictionless)}};
}

// ---------------------------------------------------------------------------------
// thm7

/// A centrally symmetric, nearly regular 2k-gon of circumradius 1000: vertices rounded
/// to multiples of 1/1000, and p_{j+k} = -p_j exactly so that opposite edges are exactly
/// parallel.
std::vector<Vec2> symmetric_polygon(int k) {
  std::vector<Vec2> v(2 * k);
  for (int j = 0; j < k; ++j) {
    const double a = kPi * j / k;
    v[j] = {ratio(std::lround(1e6 * std::cos(a)), 1000), ratio(std::lround(1e6 * std::sin(a)), 1000)};
    v[j + k] = -v[j];
  }
  return v;
}

/// The opposite hull-edge pairs (i, i + h/2) of a centrally symmetric polygon, and
/// whether Theorem 7 and the direct verdict call them STLC.
struct OppositeResult {
  long pairs = 0, theorem7 = 0, stlc = 0, witnesses = 0, contradictions = 0;
  int best = -1;  // a pair that satisfies Theorem 7, if any
};

OppositeResult opposite_pairs(const Case& c) {
  const std::vector<ContactStable> stable = analyze_stable(c);
  OppositeResult out;
  const std::size_t h = c.contacts.size();
  for (std::size_t i = 0; i < h / 2; ++i) {
    const SetVerdicts v = certify_set(c, stable, {i, i + h / 2});
    ++out.pairs;
    out.theorem7 += v.theorems.theorem7;
    out.stlc += v.stlc;
    out.witnesses += (v.stlc && stlc_witness_holds(stable, v.stlc_witness));
    out.contradictions += v.theorems.theorem7 && !v.stlc;
    if (v.theorems.theorem7 && (v.stlc && stlc_witness_holds(stable, v.stlc_witness)) && out.best < 0) out.best = static_cast<int>(i);
  }
  return out;
}

void run_thm7(const Inputs& in, ItemResult& r) {
  SeededRandom rng(derived_seed(in.seed, 303));
  long sliders = 0, stlc_sliders = 0, contradictions = 0, pairs = 0, theorem7_pairs = 0;
  Figure f;
  f.kind = Figure::Kind::kPlane;
  f.title = "Opposite edges that make a 12-gon STLC";
  f.caption = "A nearly regular 12-gon with a random COF (dot): the opposite edges drawn thick have pure forces "
              "inside their composite friction cones that positively span the plane of pure forces (Theorem 7).";
  f.x_label = "x";
  f.y_label = "y";
  static const char* kMu[] = {"1/20", "1/4", "1/2", "1"};
  const int kRectangles = 60;
  for (int t = 0; t < kRectangles; ++t) {
    const Rational w(rng.between(1, 40)), h(rng.between(1, 40));
    const std::vector<Vec2> rect{{-w, -h}, {w, -h}, {w, h}, {-w, h}};
    const Case c = hull_edge_case("rectangle", rect, random_interior_point(rng, rect), Rational(kMu[t % 4]));
    const OppositeResult o = opposite_pairs(c);
    ++sliders;
    stlc_sliders += o.best >= 0;
    contradictions += o.contradictions;
    pairs += o.pairs;
    theorem7_pairs += o.theorem7;
  }
  in.report(0.2);
  long polygons = 0;
  for (int k = 2; k <= 50; ++k) {
    for (int t = 0; t < 2; ++t) {
      const std::vector<Vec2> poly = symmetric_polygon(k);
      const Case c = hull_edge_case("regular", poly, random_interior_point(rng, poly), Rational(kMu[(k + t) % 4]));
      const OppositeResult o = opposite_pairs(c);
      ++sliders;
      ++polygons;
      stlc_sliders += o.best >= 0;
      contradictions += o.contradictions;
      pairs += o.pairs;
      theorem7_pairs += o.theorem7;
      if (k == 6 && t == 0 && o.best >= 0) {
        f.series.push_back(polygon_series(c.slider, 7));
        const std::size_t i = static_cast<std::size_t>(o.best);
        f.series.push_back(segment_series(c.contacts[i].line, "opposite edges", 0));
        f.series.push_back(segment_series(c.contacts[i + c.contacts.size() / 2].line, "", 0));
        f.series.push_back({"COF", Series::Style::kMarkers, 3, {{0, 0}}});
      }
    }
    in.report(0.2 + 0.75 * (k - 1) / 50.0);
  }
  // Fig. 12's slider at mu = 1/2: the bottom and top edges together.
  const Case& fig12 = in.find_case("fig12_slider");
  std::size_t bottom = 0, top = 0;
  for (std::size_t i = 0; i < fig12.contacts.size(); ++i) {
    if (fig12.contacts[i].id == "bottom") bottom = i;
    if (fig12.contacts[i].id == "top") top = i;
  }
  const std::vector<ContactStable> stable = analyze_stable(fig12);
  const SetVerdicts v12 = certify_set(fig12, stable, {std::min(bottom, top), std::max(bottom, top)});
  const bool fig12_ok = v12.theorems.theorem7 && (v12.stlc && stlc_witness_holds(stable, v12.stlc_witness));
  const bool ok = stlc_sliders == sliders && contradictions == 0 && fig12_ok;
  r.status = ok ? Status::kReproduced : Status::kFailed;
  r.instances = sliders + 1;
  r.experiment = "For " + count(kRectangles) + " random rectangles and " + count(polygons) +
                 " nearly regular 2k-gons (k = 2 to 50, two each; vertices rounded to 1/1000 with opposite edges "
                 "exactly parallel), each with a random COF strictly inside and mu in {1/20, 1/4, 1/2, 1}, every "
                 "pair of opposite edges is certified together: Theorem 7's condition on the interior pure forces, "
                 "and the direct STLC verdict with its witness re-checked exactly. Then the bottom and top edges of "
                 "Fig. 12's slider at mu = 1/2.";
  r.result = "Every slider has a pair of opposite edges that satisfies Theorem 7 and is STLC with a witness that "
             "holds (" + count(stlc_sliders) + " of " + count(sliders) + "). Over all " + count(pairs) +
             " opposite pairs, " + count(theorem7_pairs) + " satisfy the condition and " + count(contradictions) +
             " of those are not STLC. Fig. 12's slider: bottom and top are " +
             (fig12_ok ? "STLC by Theorem 7." : "NOT certified STLC by Theorem 7.");
  r.detail = count(stlc_sliders) + "/" + count(sliders) + " sliders STLC with two opposite edges; Fig. 12 " +
             (fig12_ok ? "STLC" : "not STLC");
  r.facts = {{"rectangles", count(kRectangles)},
             {"nearly regular 2k-gons (k = 2..50)", count(polygons)},
             {"sliders STLC with a pair of opposite edges", count(stlc_sliders) + " / " + count(sliders)},
             {"opposite pairs satisfying Theorem 7", count(theorem7_pairs) + " / " + count(pairs)},
             {"... of them not STLC", count(contradictions)},
             {"Fig. 12's bottom and top at mu = 1/2", fig12_ok ? "STLC (Theorem 7)" : "not STLC"}};
  if (!f.series.empty()) r.figures.push_back(f);
}

}  // namespace

std::vector<Experiment> stable_controllability_experiments() {
  return {
      {"thm5",
       "A line contact whose composite friction cone has a pure force in its interior makes the slider controllable "
       "by the stable pushes Stable finds.",
       "Section 3.3.2, Theorem 5", run_thm5},
      {"thm6",
       "For a polygonal slider whose COF is not a hull vertex, with friction at the contacts, some hull edge makes "
       "the slider controllable by Stable's pushes.",
       "Section 3.3.2, Theorem 6", run_thm6},
      {"thm7",
       "If the pure forces interior to the contacts' composite friction cones positively span the plane of pure "
       "forces, the slider is small-time locally controllable by Stable's pushes (rectangles and regular 2k-gons "
       "with two opposite edges; Fig. 12).",
       "Section 3.3.2, Theorem 7", run_thm7},
  };
}

}  // namespace pushcert::reproduction
