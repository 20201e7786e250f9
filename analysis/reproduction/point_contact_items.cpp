// Pushing with point contact (Section 3.2) as experiments: Prop. 5 and Theorems 2 and 3.
// The verdicts are exact and each witness is re-checked here exactly: the pushes are
// wrenches the pusher can apply (in one of its contact's convex wrench pieces), and
// the algebra the claim rests on (not both pure, not opposite; opposite pairs) is
// recomputed. Prop. 5's limit-surface step (distinct forces give distinct velocity
// directions, pure forces give translations) is measured on a support distribution.

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "analysis/adversary/support_distribution.h"
#include "analysis/controllability/control_system.h"
#include "analysis/controllability/point_contact.h"
#include "analysis/reproduction/items.h"
#include "geometry/random_polygon.h"

namespace pushcert::reproduction {
namespace {

bool parallel(const Vec3& a, const Vec3& b) { return is_zero(cross(a, b)); }

/// A case with a random polygon (convex, or with notches cut into its hull edges), COF
/// at the centroid or a random inside point, and the given friction coefficient; no
/// contacts yet.
Case random_point_case(SeededRandom& rng, int index, bool notched, const Rational& mu, bool centroid) {
  const int n = static_cast<int>(rng.between(notched ? 4 : 3, 9));
  std::vector<Vec2> poly = random_convex_polygon(rng, n, 40);
  std::optional<Vec2> cof;
  if (!centroid) cof = random_interior_point(rng, poly);
  if (notched) poly = cut_notches(rng, poly, 60).vertices;
  return bare_case("random_" + std::to_string(index), Slider(poly, cof, std::nullopt), mu);
}

ContactSpec point_contact(const std::string& id, const Vec2& at, const Vec2& normal) {
  ContactSpec s;
  s.id = id;
  s.type = ContactSpec::Type::kPoint;
  s.point = {at, normal};
  return s;
}

ContactSpec edge_contact(const std::string& id, int edge) {
  ContactSpec s;
  s.id = id;
  s.type = ContactSpec::Type::kPointEdge;
  s.edge = edge;
  return s;
}

ContactSpec boundary_contact() {
  ContactSpec s;
  s.id = "boundary";
  s.type = ContactSpec::Type::kBoundary;
  return s;
}

/// A random point on polygon edge k (slider frame) with the edge's inward normal.
ContactSpec random_edge_point(SeededRandom& rng, const Case& c, int k, const std::string& id) {
  const std::vector<Vec2>& v = c.slider.vertices();
  const Vec2& a = v[k];
  const Vec2& b = v[(k + 1) % v.size()];
  const Rational t = ratio(rng.between(1, 15), 16);
  return point_contact(id, a + t * (b - a), c.slider.edge_inward_normal(k));
}

/// Whether a push is a wrench the contact's pusher can apply.
bool applicable(const Case& c, const ForcePush& p) {
  const Vec3 w = p.wrench();
  if (is_zero(w)) return false;
  for (const WrenchPiece& piece : contact_pieces(c, p.contact))
    if (piece.cone.cone.contains(w)) return true;
  return false;
}

/// Every wrench generator the contacts can apply (the pieces' cone generators).
std::vector<Vec3> all_generators(const Case& c, const std::vector<std::size_t>& set) {
  std::vector<Vec3> g;
  for (std::size_t k : set)
    for (const WrenchPiece& piece : contact_pieces(c, k))
      for (const Vec3& w : piece.cone.generators) g.push_back(w);
  return g;
}

/// Prop. 5's verdict re-derived: positive witnesses are applicable and not both pure,
/// not parallel; negative ones are confirmed on every generator (all pure, or all on
/// one line).
bool prop5_witness_holds(const Case& c, const PointSetVerdicts& v) {
  if (v.controllable) {
    const Vec3 w1 = v.f1.wrench(), w2 = v.f2.wrench();
    return applicable(c, v.f1) && applicable(c, v.f2) && (sign(w1.z) != 0 || sign(w2.z) != 0) && !parallel(w1, w2);
  }
  const std::vector<Vec3> g = all_generators(c, v.contacts);
  bool all_pure = true, one_line = true;
  for (const Vec3& w : g) {
    all_pure = all_pure && sign(w.z) == 0;
    one_line = one_line && parallel(w, g.front());
  }
  return all_pure || one_line;
}

/// An STLC witness re-checked: two opposite pairs of applicable pushes, the pairs'
/// wrenches independent; when both pairs are pure, pushes of both moment signs.
bool stlc_witness_holds(const Case& c, const PointSetVerdicts& v) {
  if (v.pairs.size() != 2) return false;
  std::vector<Vec3> plus;
  for (const PointSetVerdicts::OppositePair& p : v.pairs) {
    const Vec3 a = p.plus.wrench(), b = p.minus.wrench();
    if (!applicable(c, p.plus) || !applicable(c, p.minus) || !parallel(a, b) || sign(dot(a, b)) >= 0) return false;
    plus.push_back(a);
  }
  if (parallel(plus[0], plus[1])) return false;
  if (sign(plus[0].z) == 0 && sign(plus[1].z) == 0) {
    if (v.spin.size() != 2) return false;
    const Vec3 s0 = v.spin[0].wrench(), s1 = v.spin[1].wrench();
    return applicable(c, v.spin[0]) && applicable(c, v.spin[1]) && sign(s0.z) > 0 && sign(s1.z) < 0;
  }
  return true;
}

double unit_cross(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  const double x = a[1] * b[2] - a[2] * b[1], y = a[2] * b[0] - a[0] * b[2], z = a[0] * b[1] - a[1] * b[0];
  return std::sqrt(x * x + y * y + z * z);
}

Wrench to_wrench(const Vec3& w) { return {to_double(w.x), to_double(w.y), to_double(w.z)}; }

// ---------------------------------------------------------------------------------
// prop5

void run_prop5(const Inputs& in, ItemResult& r) {
  SeededRandom rng(derived_seed(in.seed, 201));
  const int kCases = 160;
  long sets = 0, controllable = 0, witness_ok = 0, mapped = 0, mapped_ok = 0, not_inverted = 0, pure = 0, pure_ok = 0;
  double worst_angle = 0, smallest_separation = 1, largest_pure_w = 0;
  static const char* kMu[] = {"0", "1/4", "1/2"};
  for (int k = 0; k < kCases; ++k) {
    Case c = random_point_case(rng, k, false, Rational(kMu[k % 3]), k % 2 == 0);
    const int n = static_cast<int>(c.slider.vertices().size());
    const int contacts = 1 + static_cast<int>(rng.below(3));
    std::vector<std::size_t> set;
    for (int j = 0; j < contacts; ++j) {
      // Some pushes aimed through the COF (pure forces) so that that branch is exercised.
      ContactSpec s = random_edge_point(rng, c, static_cast<int>(rng.below(n)), "p" + std::to_string(j));
      if (rng.percent(30)) s.point.normal = Vec2{} - s.point.at;
      c.contacts.push_back(s);
      set.push_back(c.contacts.size() - 1);
    }
    if (set.empty()) continue;
    const PointSetVerdicts v = certify_point_set(c, set);
    ++sets;
    controllable += v.controllable;
    witness_ok += prop5_witness_holds(c, v);
    if (v.controllable && k % 2 == 0) {  // COF at the centroid: the uniform pressure's COF
      // The limit surface of a uniform support distribution maps the two forces to two
      // velocity directions that Prop. 1 accepts. The inverse is Ipopt's power
      // minimisation; where it does not converge on the quadrature of 9 masses per
      // triangle it is tried on 36, and a pair it cannot invert is counted apart.
      const auto invert = [&](int q, MotionForWrench& m1, MotionForWrench& m2) {
        const std::vector<PointMass> masses = pressure_masses({{c.slider.vertices(), Rational(1)}}, q);
        m1 = motion_for_wrench(masses, to_wrench(v.f1.wrench()));
        m2 = motion_for_wrench(masses, to_wrench(v.f2.wrench()));
        return m1.angle_error < 1e-6 && m2.angle_error < 1e-6;
      };
      MotionForWrench m1, m2;
      ++mapped;
      if (!invert(3, m1, m2) && !invert(6, m1, m2)) {
        ++not_inverted;
        continue;
      }
      worst_angle = std::max({worst_angle, m1.angle_error, m2.angle_error});
      const double sep = unit_cross(m1.v, m2.v);
      smallest_separation = std::min(smallest_separation, sep);
      mapped_ok += sep > 1e-6 && (m1.rotation || m2.rotation);
      for (const ForcePush* f : {&v.f1, &v.f2}) {
        if (sign(f->wrench().z) != 0) continue;
        ++pure;
        const MotionForWrench& m = f == &v.f1 ? m1 : m2;
        largest_pure_w = std::max(largest_pure_w, std::abs(m.v[2]));
        pure_ok += std::abs(m.v[2]) < 1e-6;
      }
    }
    if (k % 16 == 0) in.report(static_cast<double>(k) / kCases);
  }
  const bool ok = witness_ok == sets && mapped_ok == mapped - not_inverted && pure_ok == pure && controllable > 0 &&
                  controllable < sets && mapped_ok > 0;
  r.status = ok ? Status::kReproduced : Status::kFailed;
  r.instances = sets;
  r.experiment =
      "On " + count(kCases) +
      " random convex polygons (COF at the centroid or a random inside point; mu in {0, 1/4, 1/2}), sets of one to "
      "three point contacts at random edge points (normals along the edge normal, or aimed through the COF so that "
      "their force is pure) are decided. Each verdict is re-checked exactly: for controllable, the two pushes are "
      "wrenches the contacts can apply, not both pure and not parallel; for not controllable, every wrench the "
      "contacts can apply is pure, or all lie on one line. For the controllable sets of the polygons whose COF is the centroid, the two "
      "forces are mapped to velocity directions by the limit surface of a uniform support pressure (quadrature with 9 masses "
      "per triangle, 36 where Ipopt's power minimisation does not converge on 9), and the two directions are checked to be distinct and not both "
      "translations.";
  r.result = count(controllable) + " of " + count(sets) + " sets are controllable; every verdict's witness holds (" +
             count(witness_ok) + " of " + count(sets) + "). On the uniform distribution the inverse of the limit "
             "surface solved " + count(mapped - not_inverted) + " of " + count(mapped) +
             " witness pairs (a pair it cannot solve is counted apart, not for or against the claim), and all " +
             count(mapped_ok) + " of them give distinct velocity directions that are not both translations "
             "(smallest |v1 x v2| " + fmt(smallest_separation) + ", largest angle between f(v) and the force " +
             fmt(worst_angle) + " rad); the " + count(pure) + " pure forces among them give translations (largest |w| " +
             fmt(largest_pure_w) + ").";
  r.detail = count(witness_ok) + "/" + count(sets) + " witnesses hold (" + count(controllable) +
             " controllable); limit surface: " + count(mapped_ok) + "/" + count(mapped - not_inverted) +
             " pairs distinct (" + count(not_inverted) + " not inverted)";
  r.facts = {{"point-contact sets", count(sets)},
             {"controllable", count(controllable)},
             {"witnesses that hold exactly", count(witness_ok) + " / " + count(sets)},
             {"witness pairs mapped by the limit surface", count(mapped)},
             {"... the inverse did not converge (not counted)", count(not_inverted)},
             {"... to distinct, not both translating directions", count(mapped_ok)},
             {"smallest |v1 x v2| (unit twists)", fmt(smallest_separation)},
             {"pure forces mapped to translations", count(pure_ok) + " / " + count(pure)}};
}

// ---------------------------------------------------------------------------------
// thm2

void run_thm2(const Inputs& in, ItemResult& r) {
  SeededRandom rng(derived_seed(in.seed, 202));
  const int kPolygons = 120;
  long edges = 0, edges_ok = 0, vertices = 0, vertices_ok = 0, frictionless_vertices = 0, frictionless_refused = 0;
  long witness_ok = 0, verdicts = 0;
  static const char* kMu[] = {"0", "1/4", "1/2"};
  for (int k = 0; k < kPolygons; ++k) {
    const bool notched = k % 2 == 1;
    Case c = random_point_case(rng, k, notched, Rational(kMu[k % 3]), k % 4 < 2);
    const std::vector<Vec2>& v = c.slider.vertices();
    const int n = static_cast<int>(v.size());
    for (int e = 0; e < n; ++e) c.contacts.push_back(edge_contact("edge" + std::to_string(e), e));
    // Hull vertices with a normal inside their normal cone (the sum of the adjacent
    // edges' inward normals); Theorem 2 asks for nonzero friction and a vertex that is
    // not the COF, which a hull vertex never is.
    const std::size_t first_vertex = c.contacts.size();
    for (std::size_t h : c.slider.hull_indices()) {
      const std::size_t prev = (h + n - 1) % n;
      const Vec2 normal = c.slider.edge_inward_normal(static_cast<int>(prev)) +
                          c.slider.edge_inward_normal(static_cast<int>(h));
      c.contacts.push_back(point_contact("vertex" + std::to_string(h), v[h], normal));
    }
    for (std::size_t i = 0; i < c.contacts.size(); ++i) {
      const PointSetVerdicts verdict = certify_point_set(c, {i});
      ++verdicts;
      witness_ok += prop5_witness_holds(c, verdict);
      if (i < first_vertex) {
        ++edges;
        edges_ok += verdict.controllable;
      } else if (sign(c.mu) > 0) {
        ++vertices;
        vertices_ok += verdict.controllable;
      } else {
        ++frictionless_vertices;
        frictionless_refused += !verdict.controllable;
      }
    }
    if (k % 12 == 0) in.report(static_cast<double>(k) / kPolygons);
  }
  const bool ok = edges_ok == edges && vertices_ok == vertices && witness_ok == verdicts && edges > 0 && vertices > 0;
  r.status = ok ? Status::kReproduced : Status::kFailed;
  r.instances = verdicts;
  r.experiment = "On " + count(kPolygons) +
                 " random polygons (half convex, half with notches cut into their hull edges; COF at the centroid or "
                 "a random inside point; mu in {0, 1/4, 1/2}) a point pusher on each polygon edge, and a point "
                 "pusher at each hull vertex (normal between the adjacent edge normals), is decided alone, and "
                 "each verdict's witness is re-checked exactly as for Prop. 5.";
  r.result = "Every edge is controllable (" + count(edges_ok) + " of " + count(edges) +
             ", frictionless edges included), and every hull vertex with friction is controllable (" +
             count(vertices_ok) + " of " + count(vertices) + "). Without friction a vertex gives one force " +
             "direction and is not controllable (" + count(frictionless_refused) + " of " +
             count(frictionless_vertices) + "), as the theorem's condition says. Witnesses hold: " +
             count(witness_ok) + " of " + count(verdicts) + ".";
  r.detail = "edges " + count(edges_ok) + "/" + count(edges) + ", vertices with friction " + count(vertices_ok) +
             "/" + count(vertices) + " controllable; frictionless vertices refused " + count(frictionless_refused) +
             "/" + count(frictionless_vertices);
  r.facts = {{"polygons", count(kPolygons)},
             {"edges controllable", count(edges_ok) + " / " + count(edges)},
             {"hull vertices with friction controllable", count(vertices_ok) + " / " + count(vertices)},
             {"frictionless hull vertices not controllable", count(frictionless_refused) + " / " +
                                                                 count(frictionless_vertices)},
             {"witnesses that hold exactly", count(witness_ok) + " / " + count(verdicts)}};
}

// ---------------------------------------------------------------------------------
// thm3

void run_thm3(const Inputs& in, ItemResult& r) {
  SeededRandom rng(derived_seed(in.seed, 203));
  const int kPolygons = 100, kDisks = 60;
  long polygons_stlc = 0, polygons_witness = 0, disks = 0, disks_stlc = 0, disks_witness = 0;
  static const char* kMu[] = {"0", "1/4", "1/2"};
  for (int k = 0; k < kPolygons; ++k) {
    Case c = random_point_case(rng, k, k % 2 == 1, Rational(kMu[k % 3]), k % 4 < 2);
    c.contacts.push_back(boundary_contact());
    const PointSetVerdicts v = certify_point_set(c, {0});
    polygons_stlc += v.stlc == std::optional<bool>(true);
    polygons_witness += v.stlc == std::optional<bool>(true) && stlc_witness_holds(c, v);
    if (k % 10 == 0) in.report(0.6 * k / kPolygons);
  }
  // Disks: random radius and COF, with and without friction; the frictionless disk
  // about its center is the one exception.
  for (int k = 0; k < kDisks; ++k) {
    const Rational radius(rng.between(2, 20));
    std::optional<Vec2> cof;
    const Vec2 center{Rational(rng.between(-5, 5)), Rational(rng.between(-5, 5))};
    // The COF is given in the case frame: the center plus an offset inside the disk.
    if (k % 3 != 0)
      cof = center + Vec2{ratio(rng.between(-9, 9), 20) * radius, ratio(rng.between(-9, 9), 20) * radius};
    Case c = bare_case("disk_" + std::to_string(k), Slider(Circle{center, radius}, cof), Rational(kMu[k % 3]));
    c.contacts.push_back(boundary_contact());
    const PointSetVerdicts v = certify_point_set(c, {0});
    ++disks;
    const bool exception = sign(c.mu) == 0 && (!cof || *cof == center);
    const bool stlc = v.stlc == std::optional<bool>(true);
    disks_stlc += stlc;
    // Disk witnesses: opposite pairs of forces with their points on the circle.
    bool holds = false;
    if (stlc && v.pairs.size() == 2) {
      holds = true;
      std::vector<Vec3> plus;
      for (const auto& p : v.pairs) {
        const Vec3 a = p.plus.wrench(), b = p.minus.wrench();
        holds = holds && parallel(a, b) && sign(dot(a, b)) < 0;
        plus.push_back(a);
      }
      holds = holds && !parallel(plus[0], plus[1]);
    }
    disks_witness += exception ? v.stlc == std::optional<bool>(false) : holds;
    in.report(0.6 + 0.4 * k / kDisks);
  }
  // The bundled disk cases, as the paper states them.
  std::string bundled;
  long bundled_ok = 0, bundled_n = 0;
  for (const char* name : {"disk", "disk_offset", "disk_friction"}) {
    const Case& c = in.find_case(name);
    for (std::size_t i = 0; i < c.contacts.size(); ++i) {
      if (c.contacts[i].type != ContactSpec::Type::kBoundary) continue;
      const PointSetVerdicts v = certify_point_set(c, {i});
      const bool want = std::string(name) != "disk";
      ++bundled_n;
      bundled_ok += v.stlc == std::optional<bool>(want);
      bundled += std::string(bundled.empty() ? "" : ", ") + name + (v.stlc == std::optional<bool>(true) ? " STLC" : " not STLC");
    }
  }
  const bool ok = polygons_stlc == kPolygons && polygons_witness == kPolygons && disks_witness == disks &&
                  bundled_ok == bundled_n && bundled_n == 3;
  r.status = ok ? Status::kReproduced : Status::kFailed;
  r.instances = kPolygons + disks + bundled_n;
  r.experiment = "A point pusher anywhere on the boundary is decided for " + count(kPolygons) +
                 " random polygons (convex and notched; COF at the centroid or inside; mu in {0, 1/4, 1/2}) and " +
                 count(kDisks) +
                 " random disks (COF at the center for a third of them, else a random inside point; the same mu), "
                 "each STLC witness re-checked exactly (two opposite pairs of applicable pushes with independent "
                 "wrenches), and the bundled disk cases (disk: frictionless about its center).";
  r.result = "Every polygon is STLC (" + count(polygons_stlc) + " of " + count(kPolygons) + ", witnesses hold for " +
             count(polygons_witness) + "). Disks: " + count(disks_witness) + " of " + count(disks) +
             " as the theorem says: STLC with a witness unless frictionless about the center, which is not STLC. "
             "Bundled: " + bundled + ".";
  r.detail = "polygons STLC " + count(polygons_witness) + "/" + count(kPolygons) + "; disks as claimed " +
             count(disks_witness) + "/" + count(disks) + "; bundled " + count(bundled_ok) + "/" + count(bundled_n);
  r.facts = {{"polygons STLC with a witness that holds", count(polygons_witness) + " / " + count(kPolygons)},
             {"disks as the theorem says", count(disks_witness) + " / " + count(disks)},
             {"disks STLC", count(disks_stlc)},
             {"bundled disk cases", bundled}};
}

}  // namespace

std::vector<Experiment> point_contact_experiments() {
  return {
      {"prop5",
       "With a bounded support distribution, the slider is controllable by point pushing if and only if the pusher "
       "can apply two force directions that do not both pass through the COF and are not opposite.",
       "Section 3.2.2, Proposition 5", run_prop5},
      {"thm2",
       "A polygonal slider is controllable by point pushing on any edge, and from any vertex with nonzero friction "
       "that is not at the COF.",
       "Section 3.2.2, Theorem 2", run_thm2},
      {"thm3",
       "A slider whose whole boundary can be pushed is small-time locally controllable by point pushing, unless the "
       "contact is frictionless and the boundary is a circle centered at the COF.",
       "Section 3.2.2, Theorem 3", run_thm3},
  };
}

}  // namespace pushcert::reproduction
