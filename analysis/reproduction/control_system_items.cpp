// The control system of Section 2 as experiments: Props. 1 to 4, Theorem 1 and the two
// corollaries. Directions and configurations are exact where the claim is exact (the
// Lie bracket, its determinant, the positive spans); paths are integrated in closed
// form in doubles, and their error is measured.

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/controllability/control_system.h"
#include "analysis/controllability/controllability.h"
#include "analysis/controllability/steering.h"
#include "analysis/pose.h"
#include "analysis/reproduction/items.h"
#include "analysis/stable_analysis.h"
#include "geometry/positive_span.h"
#include "geometry/random_polygon.h"
#include "geometry/velocity.h"

namespace pushcert::reproduction {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 random_direction(SeededRandom& rng, long long range) {
  for (;;) {
    Vec3 v{Rational(rng.between(-range, range)), Rational(rng.between(-range, range)),
           Rational(rng.between(-range, range))};
    if (!is_zero(v)) return v;
  }
}

Vec3 random_rotation(SeededRandom& rng, long long range) {
  for (;;) {
    Vec3 v = random_direction(rng, range);
    if (sign(v.z) != 0) return v;
  }
}

Vec3 random_translation(SeededRandom& rng, long long range) {
  for (;;) {
    Vec3 v{Rational(rng.between(-range, range)), Rational(rng.between(-range, range)), Rational(0)};
    if (!is_zero(v)) return v;
  }
}

bool parallel(const Vec3& a, const Vec3& b) { return is_zero(cross(a, b)); }

/// An orientation with rational cosine and sine: t = tan(theta / 2) rational.
struct Orientation {
  Rational c, s;
  double theta = 0;
};

Orientation random_orientation(SeededRandom& rng) {
  const Rational t = ratio(rng.between(-60, 60), rng.between(1, 40));
  const Rational d = 1 + t * t;
  return {(1 - t * t) / d, 2 * t / d, 2 * std::atan(to_double(t))};
}

Pose random_pose(SeededRandom& rng, double range) {
  return {uniform(rng, -range, range), uniform(rng, -range, range), uniform(rng, -kPi, kPi)};
}

double norm3(double x, double y, double z) { return std::sqrt(x * x + y * y + z * z); }

/// The Lie bracket measured from flows: follow X1, X2, -X1, -X2 for time h each; the
/// displacement is h^2 [X1, X2] + O(h^3). Richardson's extrapolation from h and h/2
/// removes the O(h) term of the quotient.
std::array<double, 3> flow_quotient(const Vec3& v1, const Vec3& v2, double theta, double h) {
  const Pose q{0.25, -0.5, theta};
  Pose a = integrate(q, v1, h);
  a = integrate(a, v2, h);
  a = integrate(a, -v1, h);
  a = integrate(a, -v2, h);
  return {(a.x - q.x) / (h * h), (a.y - q.y) / (h * h), wrapped_angle(a.theta - q.theta) / (h * h)};
}

std::array<double, 3> flow_bracket(const Vec3& v1, const Vec3& v2, double theta, double h) {
  const std::array<double, 3> g1 = flow_quotient(v1, v2, theta, h);
  const std::array<double, 3> g2 = flow_quotient(v1, v2, theta, h / 2);
  return {2 * g2[0] - g1[0], 2 * g2[1] - g1[1], 2 * g2[2] - g1[2]};
}

double bracket_error(const std::array<double, 3>& numeric, const Vec3& exact) {
  const double ex = to_double(exact.x), ey = to_double(exact.y), ez = to_double(exact.z);
  return norm3(numeric[0] - ex, numeric[1] - ey, numeric[2] - ez) / std::max(1.0, norm3(ex, ey, ez));
}

/// Prop. 1's condition on a finite set, straight from the Lie Algebra Rank Condition:
/// some pair has det(X1, X2, [X1, X2]) != 0.
bool some_pair_accessible(const std::vector<Vec3>& set) {
  for (std::size_t i = 0; i < set.size(); ++i)
    for (std::size_t j = i + 1; j < set.size(); ++j)
      if (sign(accessibility_determinant(set[i], set[j])) != 0) return true;
  return false;
}

/// A random finite direction set of `n` directions, with translations, reversals and
/// repeated rays mixed in so that every branch of the conditions is exercised.
std::vector<Vec3> random_direction_set(SeededRandom& rng, std::size_t n, bool translations_only) {
  std::vector<Vec3> set;
  while (set.size() < n) {
    const unsigned kind = static_cast<unsigned>(rng.below(10));
    if (translations_only || kind < 3) {
      set.push_back(random_translation(rng, 4));
    } else if (!set.empty() && kind == 3) {
      set.push_back(Rational(-rng.between(1, 3)) * set[rng.below(set.size())]);
    } else if (!set.empty() && kind == 4) {
      set.push_back(Rational(rng.between(1, 3)) * set[rng.below(set.size())]);
    } else {
      set.push_back(random_direction(rng, 4));
    }
  }
  return set;
}

/// A random polygon case: 3 to 8 hull edges as line contacts, COF inside, mu from a
/// small list (0 included, where Stable often finds translations only).
Case random_case(SeededRandom& rng, int index) {
  const int n = static_cast<int>(rng.between(3, 8));
  const std::vector<Vec2> poly = random_convex_polygon(rng, n, 40);
  std::optional<Vec2> cof;
  if (rng.percent(50)) cof = random_interior_point(rng, poly);
  static const char* kMu[] = {"0", "1/4", "1/2", "1"};
  return hull_edge_case("random_" + std::to_string(index), poly, cof, Rational(kMu[rng.below(4)]));
}

std::vector<std::size_t> random_contact_set(SeededRandom& rng, std::size_t contacts, std::size_t max_size) {
  std::vector<std::size_t> all(contacts);
  for (std::size_t k = 0; k < contacts; ++k) all[k] = k;
  for (std::size_t k = contacts; k > 1; --k) std::swap(all[k - 1], all[rng.below(k)]);
  const std::size_t size = 1 + rng.below(std::min(contacts, max_size));
  all.resize(size);
  std::sort(all.begin(), all.end());
  return all;
}

/// The extreme rays of the contacts' Stable cones: the generators of the set's
/// direction cone (Prop. 3).
std::vector<Vec3> set_generators(const std::vector<ContactStable>& stable, const std::vector<std::size_t>& set) {
  std::vector<Vec3> g;
  for (std::size_t k : set)
    if (stable[k].region)
      for (const ExtremalDirection& e : stable[k].region->extremal) g.push_back(e.v);
  return g;
}

/// The slider origin's path under a plan, sampled along each push (for figures).
std::vector<std::array<double, 2>> plan_trace(const Pose& start, const std::vector<PushSegment>& plan) {
  std::vector<std::array<double, 2>> pts{{start.x, start.y}};
  Pose q = start;
  for (const PushSegment& seg : plan) {
    for (int k = 1; k <= 24; ++k) {
      const Pose p = integrate(q, seg.v, seg.t * k / 24);
      pts.push_back({p.x, p.y});
    }
    q = integrate(q, seg.v, seg.t);
  }
  return pts;
}

/// A small arrow-like marker set for a pose: its position and a point ahead of it.
Series pose_marker(const Pose& q, const std::string& label, int color) {
  Series s;
  s.label = label;
  s.style = Series::Style::kLine;
  s.color = color;
  s.points = {{q.x, q.y}, {q.x + 0.8 * std::cos(q.theta), q.y + 0.8 * std::sin(q.theta)}};
  return s;
}

// ---------------------------------------------------------------------------------
// prop1

void run_prop1(const Inputs& in, ItemResult& r) {
  SeededRandom rng(derived_seed(in.seed, 101));
  const int kPairs = 400, kSets = 3000;
  long det_equal = 0, det_condition = 0, pairs = 0;
  double worst = 0;
  for (int k = 0; k < kPairs; ++k) {
    // One pair in five is two translations or two parallel directions: the
    // determinant must vanish exactly there.
    Vec3 v1 = random_direction(rng, 5), v2 = random_direction(rng, 5);
    if (k % 5 == 1) {
      v1 = random_translation(rng, 5);
      v2 = random_translation(rng, 5);
    } else if (k % 5 == 2) {
      v2 = Rational(rng.between(-3, 3) == 0 ? 2 : -3) * v1;
    }
    const Orientation o = random_orientation(rng);
    const Vec3 bracket = lie_bracket(v1, v2, o.c, o.s);
    const Rational d = det(vector_field(v1, o.c, o.s), vector_field(v2, o.c, o.s), bracket);
    const Rational a = v2.z * v1.x - v1.z * v2.x, b = v2.z * v1.y - v1.z * v2.y;
    det_equal += d == a * a + b * b && d == accessibility_determinant(v1, v2);
    const bool expect_nonzero = !(sign(v1.z) == 0 && sign(v2.z) == 0) && !parallel(v1, v2);
    det_condition += (sign(d) != 0) == expect_nonzero;
    worst = std::max(worst, bracket_error(flow_bracket(v1, v2, o.theta, 1e-3), bracket));
    ++pairs;
    if (k % 50 == 0) in.report(0.5 * k / kPairs);
  }
  long agree = 0, accessible = 0;
  for (int k = 0; k < kSets; ++k) {
    const std::size_t n = 1 + rng.below(5);
    const std::vector<Vec3> set = random_direction_set(rng, n, k % 7 == 0);
    const bool larc = some_pair_accessible(set);
    accessible += larc;
    agree += direction_properties(set).controllable == larc;
    if (k % 300 == 0) in.report(0.5 + 0.5 * k / kSets);
  }
  const bool ok = det_equal == pairs && det_condition == pairs && worst < 1e-5 && agree == kSets;
  r.status = ok ? Status::kReproduced : Status::kFailed;
  r.instances = pairs + kSets;
  r.experiment =
      "For " + count(pairs) +
      " random pairs of integer directions (one in five two translations, one in five parallel) at random "
      "orientations with rational cosine and sine, the closed-form bracket of Section 2.3 is compared with the "
      "bracket measured from flows (follow X1, X2, -X1, -X2 for time h = 1e-3 in closed form; Richardson's "
      "extrapolation from h and h/2), and det(X1, X2, [X1, X2]) is computed exactly from the vector fields. Then " +
      count(kSets) +
      " random direction sets of 1 to 5 directions (translations, reversed and repeated rays mixed in) are decided "
      "by the toolkit's positive-span verdict and by the Lie Algebra Rank Condition over all pairs.";
  r.result = "The measured bracket agrees with the closed form to a relative error of at most " + fmt(worst) +
             "; the exact determinant equals (w2 v1x - w1 v2x)^2 + (w2 v1y - w1 v2y)^2 on " + count(det_equal) +
             " of " + count(pairs) + " pairs and vanishes exactly when both are translations or they are parallel on " +
             count(det_condition) + " of " + count(pairs) + ". The set verdicts agree on " + count(agree) + " of " +
             count(kSets) + " sets (" + count(accessible) + " accessible).";
  r.detail = "bracket error <= " + fmt(worst) + "; determinant exact on " + count(det_equal) + "/" + count(pairs) +
             "; sets agree " + count(agree) + "/" + count(kSets);
  r.facts = {{"pairs", count(pairs)},
             {"largest relative error of the measured bracket", fmt(worst)},
             {"determinant equal to the closed form (exact)", count(det_equal) + " / " + count(pairs)},
             {"determinant zero exactly when both translate or parallel", count(det_condition) + " / " + count(pairs)},
             {"direction sets", count(kSets)},
             {"set verdict = rank condition over pairs", count(agree) + " / " + count(kSets)}};

  // The flow measurement's convergence on one pair: the raw quotient is O(h), the
  // extrapolation O(h^2) until rounding (about 1e-16 / h^2) takes over.
  Figure f;
  f.kind = Figure::Kind::kPlot;
  f.title = "Measured bracket against the closed form";
  f.caption = "Error of the bracket measured from the flows of v1 = (1, 2, 1), v2 = (-2, 1, 3) at theta = 0.6, "
              "against the flow time h: the raw quotient (slope 1) and Richardson's extrapolation (slope 2).";
  f.x_label = "flow time h";
  f.y_label = "relative error";
  f.log_x = f.log_y = true;
  const Vec3 a{1, 2, 1}, b{-2, 1, 3};
  const Orientation o{Rational(3, 5), Rational(4, 5), std::atan2(0.8, 0.6)};
  const Vec3 exact = lie_bracket(a, b, o.c, o.s);
  Series raw{"quotient", Series::Style::kLine, 0, {}}, rich{"extrapolated", Series::Style::kLine, 1, {}};
  for (int e = 1; e <= 16; ++e) {
    const double h = std::pow(2.0, -e);
    raw.points.push_back({h, std::max(1e-17, bracket_error(flow_quotient(a, b, o.theta, h), exact))});
    rich.points.push_back({h, std::max(1e-17, bracket_error(flow_bracket(a, b, o.theta, h), exact))});
  }
  f.series = {raw, rich};
  r.figures.push_back(f);
}

// ---------------------------------------------------------------------------------
// prop2

struct SteerStats {
  long plans = 0;
  double worst = 0;
  long segments = 0;
};

void steer_and_measure(const Vec3& v1, const Vec3& v2, const Pose& start, const Pose& goal, SteerStats& st) {
  const std::vector<PushSegment> plan = steer(v1, v2, start, goal);
  st.worst = std::max(st.worst, pose_error(integrate(start, plan), goal));
  st.segments += static_cast<long>(plan.size());
  ++st.plans;
}

/// The time for which v turns the slider by the signed angle a (mod 2 pi), forward.
double turn_time(const Vec3& v, double a) {
  const double w = to_double(v.z);
  double t = std::fmod(w > 0 ? a : -a, 2 * kPi);
  if (t < 0) t += 2 * kPi;
  return t / std::abs(w);
}

/// Fig. 5's loci: turning by the signed angle a about the first direction's rotation
/// center R1 and then about the second's R2 until the heading is back translates the
/// slider origin by d(a) = u - R(a) u, u = R1 - R2 (heading 0): a point of the circle of
/// radius |u| about u (the reverse order gives the circle about -u). Returns the
/// integrated end point and adds the relative distance from that circle, and the
/// heading left over, to the running maxima.
std::array<double, 2> locus_point(const Vec3& first, const Vec3& second, double a, double& worst_radius,
                                  double& worst_heading) {
  Pose p = integrate(Pose{0, 0, 0}, first, turn_time(first, a));
  p = integrate(p, second, turn_time(second, -a));
  const Vec2 c1 = rotation_center(first), c2 = rotation_center(second);
  const double ux = to_double(c1.x) - to_double(c2.x), uy = to_double(c1.y) - to_double(c2.y);
  const double radius = std::hypot(ux, uy);
  worst_radius = std::max(worst_radius, std::abs(std::hypot(p.x - ux, p.y - uy) - radius) / radius);
  worst_heading = std::max(worst_heading, std::abs(wrapped_angle(p.theta)));
  return {p.x, p.y};
}

void run_prop2(const Inputs& in, ItemResult& r) {
  SeededRandom rng(derived_seed(in.seed, 102));
  const int kPerKind = 300;
  const char* kKinds[] = {"a rotation and a translation (Fig. 4)", "two rotations of opposite senses (Fig. 5)",
                          "two rotations of the same sense (Fig. 5)"};
  const char* kLabels[] = {"rotation and translation", "opposite senses", "same sense"};
  SteerStats stats[3];
  long refused = 0, refusals = 0;
  Figure f;
  f.kind = Figure::Kind::kPlane;
  f.title = "Constructive paths of Prop. 2";
  f.caption = "The slider origin's path for one random goal with each kind of pair: rotate, translate, rotate with a "
              "rotation and a translation (Fig. 4); translations on the circles of Fig. 5 and a final rotation with "
              "two rotations. Short strokes give the start and goal headings.";
  f.x_label = "x";
  f.y_label = "y";
  for (int kind = 0; kind < 3; ++kind) {
    for (int k = 0; k < kPerKind; ++k) {
      Vec3 v1 = random_rotation(rng, 4), v2;
      if (kind == 0) {
        v2 = random_translation(rng, 4);
      } else {
        do {
          v2 = random_rotation(rng, 4);
          if ((sign(v2.z) == sign(v1.z)) != (kind == 2)) v2 = -v2;
        } while (parallel(v1, v2));
      }
      const Pose start = random_pose(rng, 5), goal = random_pose(rng, 5);
      steer_and_measure(v1, v2, start, goal, stats[kind]);
      if (k == 0) {
        Series path{kLabels[kind], Series::Style::kLine, kind, plan_trace(start, steer(v1, v2, start, goal))};
        f.series.push_back(path);
        f.series.push_back(pose_marker(start, "", kind));
        f.series.push_back(pose_marker(goal, "", kind));
      }
    }
    in.report((kind + 1) / 4.0);
  }
  // The other half of the claim: without such a pair there is no plan. Two
  // translations never turn the slider; two parallel directions keep it on one curve.
  for (int k = 0; k < 200; ++k) {
    const Vec3 v1 = k % 2 ? random_translation(rng, 4) : random_rotation(rng, 4);
    const Vec3 v2 = k % 2 ? random_translation(rng, 4) : Rational(-rng.between(1, 3)) * v1;
    ++refusals;
    try {
      steer(v1, v2, random_pose(rng, 5), random_pose(rng, 5));
    } catch (const std::invalid_argument&) {
      ++refused;
    }
  }
  // Fig. 5's circles, for random pairs of rotations in both orders.
  const int kLocusPairs = 200, kAngles = 64;
  double locus_radius = 0, locus_heading = 0;
  for (int k = 0; k < kLocusPairs; ++k) {
    Vec3 v1 = random_rotation(rng, 4), v2;
    do v2 = random_rotation(rng, 4);
    while (parallel(v1, v2));
    for (int j = 0; j < kAngles; ++j) {
      const double a = 2 * kPi * (j + 0.5) / kAngles;
      locus_point(v1, v2, a, locus_radius, locus_heading);
      locus_point(v2, v1, a, locus_radius, locus_heading);
    }
  }
  Figure loci;
  loci.kind = Figure::Kind::kPlane;
  loci.title = "Fig. 5: where one control change translates the slider";
  loci.caption = "Rotation centers R1 = (1, 1) (ccw) and R2 = (-1, 0) (cw), slider frame at the origin (black). Each dot "
                 "is the integrated end point of turning about R1 by an angle and then about R2 until the heading is "
                 "back (blue), or the reverse order (orange): the two circles of radius |R1 - R2| of Fig. 5.";
  loci.x_label = "x";
  loci.y_label = "y";
  {
    const Vec3 a = rotation_about({1, 1}, Rational(1)), b = rotation_about({-1, 0}, Rational(-1));
    Series one{"R1 then R2", Series::Style::kMarkers, 0, {}}, two{"R2 then R1", Series::Style::kMarkers, 1, {}};
    double unused_r = 0, unused_h = 0;
    for (int j = 0; j < 48; ++j) {
      const double t = 2 * kPi * (j + 0.5) / 48;
      one.points.push_back(locus_point(a, b, t, unused_r, unused_h));
      two.points.push_back(locus_point(b, a, t, unused_r, unused_h));
    }
    loci.series = {one, two, {"R1, R2", Series::Style::kMarkers, 3, {{1, 1}, {-1, 0}}},
                   {"origin", Series::Style::kMarkers, 8, {{0, 0}}}};
  }
  double worst = 0;
  long plans = 0;
  for (const SteerStats& s : stats) {
    worst = std::max(worst, s.worst);
    plans += s.plans;
  }
  const bool ok = worst < 1e-8 && refused == refusals && locus_radius < 1e-9 && locus_heading < 1e-9;
  r.status = ok ? Status::kReproduced : Status::kFailed;
  r.instances = plans + refusals + 2L * kLocusPairs * kAngles;
  r.experiment = "For " + count(kPerKind) +
                 " random start and goal poses (positions in [-5, 5]^2, any heading) per kind of pair — " +
                 kKinds[0] + ", " + kKinds[1] + ", " + kKinds[2] +
                 " — the constructive proof's push sequence (pushcert steer) is computed and integrated in closed "
                 "form, and its final pose compared with the goal. For 200 pairs without Prop. 2's condition (two "
                 "translations, or a direction and its reverse) the construction must refuse. Fig. 5's loci: for " +
                 count(kLocusPairs) + " random pairs of rotations, in both orders, " + count(kAngles) +
                 " turning angles each, the integrated end point of one control change is compared with the circle "
                 "of radius |R1 - R2| about R1 - R2.";
  r.result = "Every plan lands on its goal: the largest final pose error is " + fmt(worst) + " (" +
             fmt(stats[0].worst) + ", " + fmt(stats[1].worst) + ", " + fmt(stats[2].worst) +
             " by kind), with " + fmt(static_cast<double>(stats[0].segments + stats[1].segments + stats[2].segments) /
                                      plans) +
             " pushes per plan on average. The construction refused " + count(refused) + " of " + count(refusals) +
             " pairs that do not satisfy the condition. The end points of one control change lie on Fig. 5's circles to a "
             "relative error of " + fmt(locus_radius) + ", with the heading back to within " + fmt(locus_heading) +
             " rad.";
  r.detail = count(plans) + " plans, largest goal error " + fmt(worst) + "; " + count(refused) + "/" +
             count(refusals) + " non-accessible pairs refused; Fig. 5's circles to " + fmt(locus_radius);
  r.facts = {{"plans", count(plans)},
             {"largest goal error, rotation and translation", fmt(stats[0].worst)},
             {"largest goal error, opposite senses", fmt(stats[1].worst)},
             {"largest goal error, same sense", fmt(stats[2].worst)},
             {"pairs without the condition refused", count(refused) + " / " + count(refusals)},
             {"Fig. 5: one control change, points measured", count(2L * kLocusPairs * kAngles)},
             {"... largest relative distance from the circle", fmt(locus_radius)},
             {"... largest heading left over (rad)", fmt(locus_heading)}};
  r.figures.push_back(f);
  r.figures.push_back(loci);
}

// ---------------------------------------------------------------------------------
// cor1

void run_cor1(const Inputs& in, ItemResult& r) {
  SeededRandom rng(derived_seed(in.seed, 103));
  // One control (a direction, and its positive multiples) is never enough.
  const int kSingles = 500;
  long singles_refused = 0;
  for (int k = 0; k < kSingles; ++k) {
    const Vec3 v = random_direction(rng, 6);
    singles_refused += !direction_properties({v, Rational(rng.between(1, 4)) * v}).controllable;
  }
  // From any controllable set, two directions suffice: the controllability witness is
  // a pair from the contacts' Stable cones, and steering with that pair alone reaches
  // random goals.
  const int kCases = 120;
  long sets = 0, controllable = 0, pair_checked = 0;
  double worst = 0;
  for (int k = 0; k < kCases; ++k) {
    const Case c = random_case(rng, k);
    const std::vector<ContactStable> stable = analyze_stable(c);
    for (int t = 0; t < 4; ++t) {
      const std::vector<std::size_t> set = random_contact_set(rng, c.contacts.size(), 3);
      const SetVerdicts v = certify_set(c, stable, set);
      ++sets;
      if (!v.controllable) continue;
      ++controllable;
      const SetDirection& a = v.controllability.v1;
      const SetDirection& b = v.controllability.v2;
      const bool ok = v.controllability.kind == ControllabilityWitness::Kind::kPair &&
                      in_stable_cone(stable[a.contact], a.v) && in_stable_cone(stable[b.contact], b.v) &&
                      sign(accessibility_determinant(a.v, b.v)) != 0;
      if (!ok) continue;
      const Pose start = random_pose(rng, 5), goal = random_pose(rng, 5);
      const double e = pose_error(integrate(start, steer(a.v, b.v, start, goal)), goal);
      worst = std::max(worst, e);
      ++pair_checked;
    }
    if (k % 10 == 0) in.report(static_cast<double>(k) / kCases);
  }
  const bool ok = singles_refused == kSingles && pair_checked == controllable && controllable > 0 && worst < 1e-8;
  r.status = ok ? Status::kReproduced : Status::kFailed;
  r.instances = kSingles + sets;
  r.experiment = count(kSingles) +
                 " random single controls (a direction with a positive multiple of it) are decided; then on " +
                 count(kCases) +
                 " random convex polygons (3 to 8 hull edges as line contacts, COF at the centroid or a random inside "
                 "point, mu in {0, 1/4, 1/2, 1}) random sets of up to three contacts are certified, and for each "
                 "controllable one the two directions of its witness are checked exactly (each in its contact's "
                 "Stable cone, det(X1, X2, [X1, X2]) != 0) and then used alone to steer between random poses.";
  r.result = "No single control is controllable (" + count(singles_refused) + " of " + count(kSingles) +
             " refused). Of " + count(sets) + " contact sets, " + count(controllable) +
             " are controllable; every one of them is controllable with the two witness directions alone (" +
             count(pair_checked) + " checked exactly), and steering with that pair reached each goal to within " +
             fmt(worst) + ".";
  r.detail = count(singles_refused) + "/" + count(kSingles) + " single controls refused; " + count(pair_checked) +
             "/" + count(controllable) + " controllable sets steered with two directions (error <= " + fmt(worst) +
             ")";
  r.facts = {{"single controls refused", count(singles_refused) + " / " + count(kSingles)},
             {"contact sets", count(sets)},
             {"controllable sets", count(controllable)},
             {"witness pair checked exactly and steered", count(pair_checked) + " / " + count(controllable)},
             {"largest goal error with the pair", fmt(worst)}};
}

// ---------------------------------------------------------------------------------
// prop3

/// Final pose of chattering between v1 and v2 with weights lam, 1 - lam and period h
/// over total time T, against following lam v1 + (1 - lam) v2 for T.
double chatter_error(const Vec3& v1, const Vec3& v2, const Rational& lam, double period, double total) {
  const Vec3 v = lam * v1 + (1 - lam) * v2;
  const Pose start{0, 0, 0.3};
  const Pose direct = integrate(start, v, total);
  const long cycles = std::lround(total / period);
  const double l = to_double(lam);
  Pose q = start;
  for (long k = 0; k < cycles; ++k) {
    q = integrate(q, v1, l * period);
    q = integrate(q, v2, (1 - l) * period);
  }
  return pose_error(q, direct);
}

double fitted_slope(const std::vector<std::array<double, 2>>& pts) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(pts.size());
  for (const auto& p : pts) {
    const double x = std::log10(p[0]), y = std::log10(p[1]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

void run_prop3(const Inputs& in, ItemResult& r) {
  SeededRandom rng(derived_seed(in.seed, 104));
  const int kPairs = 60;
  const double kTotal = 2;
  std::vector<double> slopes;
  double worst_final = 0;
  Figure f;
  f.kind = Figure::Kind::kPlot;
  f.title = "Chattering error against the switching period";
  f.caption = "Final pose error of chattering between two directions against the path of the interior direction "
              "they average to, for six random pairs; the dashed line has slope 1.";
  f.x_label = "switching period h";
  f.y_label = "final pose error";
  f.log_x = f.log_y = true;
  for (int k = 0; k < kPairs; ++k) {
    Vec3 v1 = random_rotation(rng, 3), v2;
    do v2 = k % 3 == 0 ? random_translation(rng, 3) : random_rotation(rng, 3);
    while (parallel(v1, v2));
    const Rational lam = ratio(rng.between(1, 9), 10);
    Series s{"", Series::Style::kLine, k % 6, {}};
    for (int e = 2; e <= 10; ++e) {
      const double h = std::pow(2.0, -e);
      s.points.push_back({h, std::max(1e-300, chatter_error(v1, v2, lam, h, kTotal))});
    }
    slopes.push_back(fitted_slope(s.points));
    worst_final = std::max(worst_final, s.points.back()[1]);
    if (k < 6) f.series.push_back(s);
    if (k % 6 == 0) in.report(static_cast<double>(k) / kPairs);
  }
  Series ref{"slope 1", Series::Style::kDashed, 7, {{0.25, 0.25}, {1.0 / 1024, 1.0 / 1024}}};
  f.series.push_back(ref);
  std::vector<double> sorted = slopes;
  std::sort(sorted.begin(), sorted.end());
  const double lo = sorted.front(), hi = sorted.back(), median = sorted[sorted.size() / 2];
  const bool ok = lo > 0.8 && hi < 1.2 && worst_final < 0.05;
  r.status = ok ? Status::kReproduced : Status::kFailed;
  r.instances = kPairs;
  r.experiment = "For " + count(kPairs) +
                 " random pairs of non-parallel directions (rotations, and a rotation with a translation) and a "
                 "random interior direction v = lam v1 + (1 - lam) v2 (lam in {0.1, ..., 0.9}), the path following v "
                 "for time 2 is compared with chattering: v1 for lam h, v2 for (1 - lam) h, repeated, with switching "
                 "periods h = 1/4 down to 1/1024. The error is the final pose error; its rate is the slope of a "
                 "least-squares line through log error against log h.";
  r.result = "The chattering path converges to the interior direction's path as the period shrinks, at the rate "
             "h^1: fitted slopes from " + fixed(lo, 3) + " to " + fixed(hi, 3) + " (median " + fixed(median, 3) +
             "), and the error at h = 1/1024 is at most " + fmt(worst_final) + ".";
  r.detail = "rate h^" + fixed(median, 3) + " (slopes " + fixed(lo, 3) + " to " + fixed(hi, 3) + "), error at h = 1/1024 <= " +
             fmt(worst_final);
  r.facts = {{"pairs", count(kPairs)},
             {"fitted rate, median", fixed(median, 3)},
             {"fitted rate, range", fixed(lo, 3) + " to " + fixed(hi, 3)},
             {"largest final error at h = 1/1024", fmt(worst_final)}};
  r.figures.push_back(f);
}

// ---------------------------------------------------------------------------------
// thm1

/// Direction sets by family: general random ones, sets spanning a random plane
/// (rotating or w = 0) with or without one more direction, and half-space sets.
std::vector<Vec3> thm1_set(SeededRandom& rng, int family) {
  if (family == 0) return random_direction_set(rng, 2 + rng.below(5), false);
  Vec3 a = random_direction(rng, 4), b;
  do b = random_direction(rng, 4);
  while (parallel(a, b));
  if (family == 2) {  // the w = 0 plane
    a = random_translation(rng, 4);
    do b = random_translation(rng, 4);
    while (parallel(a, b));
  }
  // a, b, -(a + b) positively span the plane; a random extra in-plane direction too.
  std::vector<Vec3> set{a, b, -(a + b)};
  if (rng.percent(50)) set.push_back(Rational(rng.between(-3, 3)) * a + Rational(rng.between(-3, 3)) * b);
  if (is_zero(set.back())) set.pop_back();
  if (family == 3) {  // one side of the plane: a closed half-space
    Vec3 n = cross(a, b);
    set.push_back(n + Rational(rng.between(-2, 2)) * a);
  }
  if (family == 4) set.pop_back();  // one generator fewer: maybe only a wedge of the plane
  return set;
}

void run_thm1(const Inputs& in, ItemResult& r) {
  SeededRandom rng(derived_seed(in.seed, 105));
  const int kSets = 2500;
  long agree = 0, interior = 0, outside = 0, boundary = 0, boundary_stlc = 0, stlc = 0;
  for (int k = 0; k < kSets; ++k) {
    const std::vector<Vec3> set = thm1_set(rng, k % 5);
    const Orientation o = random_orientation(rng);
    std::vector<Vec3> fields;
    for (const Vec3& v : set) fields.push_back(vector_field(v, o.c, o.s));
    const PositiveSpan span(fields);
    bool sussmann = false;
    if (span.lineality_dimension() == 3) {
      sussmann = true;  // part 1: 0 inside the convex hull
      ++interior;
    } else if (span.lineality_dimension() == 0) {
      sussmann = false;  // part 2: an open half-space holds every field
      ++outside;
    } else {
      // 0 on the boundary: the fields in Z (the lineality space) and their brackets.
      ++boundary;
      std::vector<Vec3> extended = fields;
      for (std::size_t i = 0; i < set.size(); ++i)
        for (std::size_t j = 0; j < set.size(); ++j)
          if (i != j && !is_zero(fields[i]) && !is_zero(fields[j]) && span.lineality_contains(fields[i]) &&
              span.lineality_contains(fields[j]))
            extended.push_back(lie_bracket(set[i], set[j], o.c, o.s));
      sussmann = PositiveSpan(extended).lineality_dimension() == 3;
      boundary_stlc += sussmann;
    }
    stlc += sussmann;
    agree += direction_properties(set).stlc == sussmann;
    if (k % 250 == 0) in.report(static_cast<double>(k) / kSets);
  }
  const bool ok = agree == kSets && interior > 0 && outside > 0 && boundary_stlc > 0 && boundary_stlc < boundary;
  r.status = ok ? Status::kReproduced : Status::kFailed;
  r.instances = kSets;
  r.experiment =
      "For " + count(kSets) +
      " random direction sets (general ones; sets spanning a random plane, rotating or the w = 0 plane; half-spaces; "
      "wedges) at a random orientation with rational cosine and sine, Sussmann's condition is evaluated in the "
      "world frame exactly: 0 in the interior of the convex hull of the fields X(q) (part 1), 0 outside it (part 2), "
      "or, with 0 on its boundary, the fields in the subspace Z and their Lie brackets at q added and the interior "
      "test repeated. The result is compared with the toolkit's STLC verdict (Prop. 4 in the slider frame).";
  r.result = "Sussmann's condition and the toolkit's verdict agree on " + count(agree) + " of " + count(kSets) +
             " sets: " + count(interior) + " with 0 inside the hull, " + count(outside) + " with 0 outside, " +
             count(boundary) + " on the boundary, of which the brackets make " + count(boundary_stlc) +
             " STLC (Z a rotating plane) and leave the others not (Z a line or the w = 0 plane).";
  r.detail = count(agree) + "/" + count(kSets) + " agree; interior " + count(interior) + ", outside " +
             count(outside) + ", boundary " + count(boundary) + " (" + count(boundary_stlc) + " STLC by brackets)";
  r.facts = {{"direction sets", count(kSets)},
             {"agree with the STLC verdict", count(agree) + " / " + count(kSets)},
             {"0 inside the hull (part 1)", count(interior)},
             {"0 outside the hull (part 2)", count(outside)},
             {"0 on the boundary", count(boundary)},
             {"... made STLC by the brackets", count(boundary_stlc)},
             {"STLC in all", count(stlc)}};
}

// ---------------------------------------------------------------------------------
// prop4

/// Whether a not-STLC witness holds exactly against every extreme ray of the set.
bool not_stlc_witness_holds(const std::vector<Vec3>& generators, const StlcWitness& w) {
  if (w.kind == StlcWitness::Kind::kOppositePairs) return false;
  if (w.kind == StlcWitness::Kind::kTwoNormals && (w.normals.size() != 2 || parallel(w.normals[0], w.normals[1])))
    return false;
  if (w.normals.empty()) return false;
  for (const Vec3& g : generators)
    for (const Vec3& n : w.normals)
      if (sign(dot(n, g)) < 0) return false;
  return true;
}

struct Fig7Example {
  const char* name;
  const char* what;
  std::vector<std::pair<Vec2, int>> centers;  // rotation center and sense (+1 ccw, -1 cw)
  int lineality, rank;
};

void run_prop4(const Inputs& in, ItemResult& r) {
  SeededRandom rng(derived_seed(in.seed, 106));
  const int kCases = 150;
  long sets = 0, stlc = 0, witness_ok = 0;
  for (int k = 0; k < kCases; ++k) {
    const Case c = random_case(rng, k);
    const std::vector<ContactStable> stable = analyze_stable(c);
    for (int t = 0; t < 5; ++t) {
      const std::vector<std::size_t> set = random_contact_set(rng, c.contacts.size(), 4);
      const SetVerdicts v = certify_set(c, stable, set);
      ++sets;
      stlc += v.stlc;
      witness_ok += v.stlc ? stlc_witness_holds(stable, v.stlc_witness)
                           : not_stlc_witness_holds(set_generators(stable, set), v.stlc_witness);
    }
    if (k % 15 == 0) in.report(0.9 * k / kCases);
  }
  // Fig. 7: rotation center sets that positively span a great circle (A with three,
  // B with four), a closed hemisphere (C) and the whole sphere (D).
  const std::vector<Fig7Example> fig7 = {
      {"A", "three centers on a line span a great circle", {{{0, 0}, 1}, {{1, 0}, -1}, {{2, 0}, 1}}, 2, 2},
      {"B", "four centers on a line span a great circle", {{{0, 0}, 1}, {{2, 0}, 1}, {{1, 0}, -1}, {{3, 0}, -1}}, 2, 2},
      {"C", "four centers span a closed hemisphere", {{{0, 0}, 1}, {{1, 0}, -1}, {{2, 0}, 1}, {{0, 1}, 1}}, 2, 3},
      {"D", "four centers span the sphere", {{{0, 0}, 1}, {{1, 0}, -1}, {{0, 1}, -1}, {{1, 1}, 1}}, 3, 3}};
  long fig7_ok = 0;
  std::string fig7_text;
  for (const Fig7Example& e : fig7) {
    std::vector<Vec3> dirs;
    Figure f;
    f.kind = Figure::Kind::kPlane;
    f.title = std::string("Fig. 7 ") + e.name;
    f.caption = std::string(e.what) + ": counterclockwise centers in blue, clockwise in red" +
                (std::string(e.name) == "D" ? std::string(".")
                                            : std::string(", the line y = 0 of centers dashed (a great circle of the "
                                                          "velocity sphere)."));
    f.x_label = "x";
    f.y_label = "y";
    Series ccw{"ccw", Series::Style::kMarkers, 0, {}}, cw{"cw", Series::Style::kMarkers, 3, {}};
    for (const auto& [center, sense] : e.centers) {
      dirs.push_back(rotation_about(center, Rational(sense)));
      (sense > 0 ? ccw : cw).points.push_back({to_double(center.x), to_double(center.y)});
    }
    // The line y = 0 of rotation centers that the examples' great circles share.
    double lo = 0, hi = 0;
    for (const auto& c : e.centers) {
      lo = std::min(lo, to_double(c.first.x));
      hi = std::max(hi, to_double(c.first.x));
    }
    Series line{"line of centers", Series::Style::kDashed, 7, {{lo - 1, 0}, {hi + 1, 0}}};
    f.series = {line, ccw, cw};
    if (std::string(e.name) == "D") f.series.erase(f.series.begin());
    const PositiveSpan span(dirs);
    const bool ok = span.lineality_dimension() == e.lineality && span.rank() == e.rank &&
                    direction_properties(dirs).stlc;
    fig7_ok += ok;
    fig7_text += std::string(fig7_text.empty() ? "" : "; ") + e.name + ": " + (ok ? "STLC" : "NOT as drawn");
    r.figures.push_back(f);
  }
  const bool ok = witness_ok == sets && fig7_ok == 4 && stlc > 0 && stlc < sets;
  r.status = ok ? Status::kReproduced : Status::kFailed;
  r.instances = sets + 4;
  r.experiment = "On " + count(kCases) +
                 " random convex polygons (3 to 8 hull edges as line contacts, COF at the centroid or a random inside "
                 "point, mu in {0, 1/4, 1/2, 1}) random sets of up to four contacts are certified, and each verdict's "
                 "witness is checked exactly: for STLC two independent opposite pairs p, -p and q, -q, conic "
                 "combinations of directions in the contacts' Stable cones, spanning a great circle that is not the w "
                 "= 0 plane; for not STLC the normals of a wedge or of one sense of rotation, nonnegative on every "
                 "extreme ray. Fig. 7's four rotation-center sets are built and their positive spans computed.";
  r.result = count(stlc) + " of " + count(sets) + " sets are STLC; every verdict's witness holds exactly (" +
             count(witness_ok) + " of " + count(sets) + "). Fig. 7: " + fig7_text +
             ", with the positive spans the caption names (great circle, great circle, closed hemisphere, sphere).";
  r.detail = count(witness_ok) + "/" + count(sets) + " verdict witnesses hold (" + count(stlc) + " STLC); Fig. 7 " +
             count(fig7_ok) + "/4";
  r.facts = {{"contact sets", count(sets)},
             {"STLC", count(stlc)},
             {"witnesses that hold exactly", count(witness_ok) + " / " + count(sets)},
             {"Fig. 7 examples reproduced", count(fig7_ok) + " / 4"}};
  in.report(1);
}

// ---------------------------------------------------------------------------------
// cor2

/// The smallest subset of `set` (at most four elements tried) that is STLC, by size.
std::size_t smallest_stlc_subset(const std::vector<Vec3>& set) {
  const std::size_t n = set.size();
  for (std::size_t size = 1; size <= std::min<std::size_t>(4, n); ++size) {
    std::vector<std::size_t> idx(size);
    for (std::size_t i = 0; i < size; ++i) idx[i] = i;
    for (;;) {
      std::vector<Vec3> sub;
      for (std::size_t i : idx) sub.push_back(set[i]);
      if (direction_properties(sub).stlc) return size;
      std::size_t i = size;
      while (i > 0 && idx[i - 1] == n - size + i - 1) --i;
      if (i == 0) break;
      ++idx[i - 1];
      for (std::size_t j = i; j < size; ++j) idx[j] = idx[j - 1] + 1;
    }
  }
  return 0;
}

void run_cor2(const Inputs& in, ItemResult& r) {
  SeededRandom rng(derived_seed(in.seed, 107));
  const int kPairs = 2000, kSets = 1500;
  long pairs_stlc = 0;
  for (int k = 0; k < kPairs; ++k) {
    const Vec3 a = random_direction(rng, 5);
    const Vec3 b = k % 4 == 0 ? Rational(-rng.between(1, 3)) * a : random_direction(rng, 5);
    pairs_stlc += direction_properties({a, b}).stlc;
  }
  long stlc_sets = 0, by3 = 0, by4 = 0, fewer = 0, none = 0;
  for (int k = 0; k < kSets; ++k) {
    // STLC sets of 5 to 10 directions: sets that span R^3 or a rotating plane, with
    // directions added at random.
    std::vector<Vec3> set = thm1_set(rng, k % 2 ? 0 : 1);
    while (set.size() < 5 + rng.below(6)) set.push_back(random_direction(rng, 4));
    if (!direction_properties(set).stlc) continue;
    ++stlc_sets;
    const std::size_t m = smallest_stlc_subset(set);
    by3 += m == 3;
    by4 += m == 4;
    fewer += m == 1 || m == 2;
    none += m == 0;
    if (k % 150 == 0) in.report(static_cast<double>(k) / kSets);
  }
  // The certificates: an STLC witness of certify_set names up to five directions
  // (docs/certificates.md); four of them always suffice.
  const int kCases = 100;
  long witnesses = 0, witness_sizes[6] = {0, 0, 0, 0, 0, 0}, witness_reduced = 0;
  for (int k = 0; k < kCases; ++k) {
    const Case c = random_case(rng, k);
    const std::vector<ContactStable> stable = analyze_stable(c);
    for (int t = 0; t < 5; ++t) {
      const SetVerdicts v = certify_set(c, stable, random_contact_set(rng, c.contacts.size(), 4));
      if (!v.stlc) continue;
      ++witnesses;
      std::vector<Vec3> dirs;
      for (const SetDirection& d : v.stlc_witness.directions) dirs.push_back(d.v);
      ++witness_sizes[std::min<std::size_t>(5, dirs.size())];
      const std::size_t m = smallest_stlc_subset(dirs);
      witness_reduced += m >= 3 && m <= 4;
    }
  }
  const bool ok = pairs_stlc == 0 && fewer == 0 && none == 0 && stlc_sets > 0 && witness_reduced == witnesses &&
                  witnesses > 0;
  r.status = ok ? Status::kReproduced : Status::kFailed;
  r.instances = kPairs + stlc_sets + witnesses;
  r.experiment = count(kPairs) + " random pairs of directions (one in four a direction and its reverse) are decided; "
                 "then, for " + count(stlc_sets) +
                 " random STLC sets of 5 to 10 directions, every subset of one to four directions is tried, by "
                 "increasing size, for the smallest one that is still STLC. The same for the directions of the "
                 "STLC witnesses that certify_set returns for random contact sets of " + count(kCases) +
                 " random convex polygons.";
  r.result = "No pair is STLC (" + count(pairs_stlc) + " of " + count(kPairs) +
             "): at least three controls are needed. Every STLC set keeps an STLC subset of at most four: three "
             "directions suffice for " + count(by3) + " sets and four are needed for " + count(by4) + "; " +
             count(none) + " sets needed more than four and " + count(fewer) + " fewer than three. Of " +
             count(witnesses) + " STLC witnesses, " + count(witness_sizes[3]) + " name three directions, " +
             count(witness_sizes[4]) + " four and " + count(witness_sizes[5]) +
             " five (the certificate format allows five), and " + count(witness_reduced) + " of " + count(witnesses) +
             " have an STLC subset of at most four of their directions.";
  r.detail = count(pairs_stlc) + "/" + count(kPairs) + " pairs STLC; smallest STLC subset 3 for " + count(by3) +
             ", 4 for " + count(by4) + ", more for " + count(none);
  r.facts = {{"pairs", count(kPairs)},
             {"STLC pairs", count(pairs_stlc)},
             {"STLC sets", count(stlc_sets)},
             {"smallest STLC subset of three", count(by3)},
             {"smallest STLC subset of four", count(by4)},
             {"needing more than four", count(none)},
             {"STLC with fewer than three", count(fewer)},
             {"STLC witnesses of certify_set (3 / 4 / 5 directions)",
              count(witness_sizes[3]) + " / " + count(witness_sizes[4]) + " / " + count(witness_sizes[5])},
             {"... reduced to an STLC subset of at most four", count(witness_reduced) + " / " + count(witnesses)}};
}

}  // namespace

std::vector<Experiment> control_system_experiments() {
  return {
      {"prop1",
       "The pushing control system is small-time accessible if and only if its velocity directions contain two that "
       "are not both translations and not opposite (the Lie Algebra Rank Condition with the closed-form bracket).",
       "Section 2.3, Proposition 1", run_prop1},
      {"prop2",
       "Accessibility implies controllability: with two such directions the slider can be moved from any "
       "configuration to any other in the obstacle-free plane, by the construction of Figs. 4 and 5.",
       "Section 2.3, Proposition 2", run_prop2},
      {"cor1",
       "At least two controls are needed for controllability, and from any controllable set two suffice.",
       "Section 2.3, Corollary 1", run_cor1},
      {"prop3",
       "Any path using directions in the convex hull of a direction set on the velocity sphere can be followed "
       "arbitrarily closely using only directions of the set.",
       "Section 2.3, Proposition 3", run_prop3},
      {"thm1",
       "Sussmann's condition: 0 inside the convex hull of the fields (with the brackets of the fields in Z when 0 is "
       "on its boundary) gives STLC, 0 outside it rules it out; for this system the condition is also necessary.",
       "Section 2.3, Theorem 1", run_thm1},
      {"prop4",
       "The system is small-time locally controllable if and only if its directions positively span a great circle "
       "of the velocity sphere that does not lie in the w = 0 plane (Fig. 7).",
       "Section 2.3, Proposition 4", run_prop4},
      {"cor2",
       "At least three controls are needed for small-time local controllability, and from any STLC set at most four "
       "are needed.",
       "Section 2.3, Corollary 2", run_cor2},
  };
}

}  // namespace pushcert::reproduction
