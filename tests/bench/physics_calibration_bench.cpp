// The physics engine's calibration and its sensitivity (docs/simulate.md): the
// validation campaign over bundled cases, once with the calibration and once with each
// of its settings changed (half the time step, twice the iterations, half the speed,
// twice the slider size, the previous feet), printed as a Markdown table of verdict
// counts, drifts and simulations per second. Run by hand:
//   build/tests/physics_calibration_bench [--base SETTING] [CASE...]
//     (file names in cases/ without .json; default square triangle offset_cof legs l_shape)
//   --resolution            the table of ever smaller refutations below
//   --benchmark-shapes      a smaller campaign on the shapes of a public pushing benchmark
//   --listed SETTING...     the physics item's pushes that disagreed in its first campaign
//                           (docs/simulate.md, "Diagnosis"), re-run under each setting
//   --cone-edge SETTING     its cone-edge translations turned by small angles in and out
//   --trace INDEX FRACTION [EVERY [SETTING [ANGLE]]]  one of them step by step: drift,
//                           feet's forces over their caps, the contact's forces and the
//                           model's
//   --timing SETTING...     one core's seconds per simulation of a stuck push
// A SETTING is "STEPS_PER_SECOND:VELOCITY_ITERATIONS+POSITION_ITERATIONS[:FOOT[:SPEED[:RAMP]]]"
// (parse_variant below), e.g. "300:10+5:0.001" for the calibration before the diagnosis.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "analysis/adversary/probe.h"
#include "analysis/adversary/slack_facets.h"
#include "analysis/physics/feet.h"
#include "analysis/physics/validation_campaign.h"
#include "analysis/reproduction/physics_cases.h"
#include "analysis/stable_analysis.h"
#include "geometry/polygon.h"
#include "geometry/seeded_random.h"
#include "geometry/velocity.h"
#include "reports/case_reader.h"

using namespace pushcert;

// How small a refutation the engine resolves: on the square's bottom contact the
// rotations ccw about (x, 0) are refuted exactly for x > -2 (at x = -2 the adversary's
// slack is exactly 0); the centers (-2 + 1/k, 0) are refuted by ever smaller margins,
// and each is simulated under its own witness.
void resolution(const PushSimulationOptions& o) {
  const Case c = read_case_file(std::string(PUSHCERT_CASES_DIR) + "/square.json");
  const std::vector<ContactStable> st = analyze_stable(c, {0});
  std::printf("\n| center x | slack | witness feet | verdict | drift / tol |\n|---|---|---|---|---|\n");
  for (long k : {4L, 10L, 30L, 100L, 300L, 1000L, 3000L, 10000L}) {
    const Rational x = Rational(-2) + Rational(1, k);
    const Vec3 v = rotation_about({x, Rational(0)}, Rational(1));
    const ProbeResult r = probe(c.slider, st[0].region->composite, v);
    if (!r.refuted) {
      std::printf("| -2 + 1/%ld | %.3g | not refuted | | |\n", k, r.slack);
      continue;
    }
    const PushSimulation sim = simulate_push(c, 0, v, r.witness, Rational(1, 2), Rational(2), o);
    std::printf("| -2 + 1/%ld | %.3g | %zu | %s | %.3g |\n", k, r.slack, r.witness.size(),
                sim.stuck ? "stuck" : "slipped", sim.max_drift / sim.tolerance);
    std::fflush(stdout);
  }
}

// The physics item's pushes that disagreed with the theory in its first campaign
// (docs/simulate.md, "Diagnosis"), re-run exactly: the item's random sliders and feet
// (reproduction seed 1996), each under the calibration and under settings that each
// change one thing, to find what makes them slip.
struct ListedPush {
  int slider;           // index of the item's random slider
  const char* contact;  // its contact id
  const char* v[3];     // direction, slider frame
  const char* feet;     // "worst", "witness" or a random_feet seed
};

// The ten positive-slack pushes predicted stuck that slipped early, and the refuted
// push that stuck.
const ListedPush kEarlySlips[] = {
    {8, "e0", {"21398774", "37749788", "-6003"}, "17606761078148093032"},
    {8, "e0", {"21398774", "37749788", "-6003"}, "14000761769406252810"},
    {8, "e0", {"21398774", "37749788", "-6003"}, "1616241937562769487"},
    {8, "e0", {"21398774", "37749788", "-6003"}, "7686545928766562508"},
    {8, "e0", {"21398774", "37749788", "-6003"}, "17690058340548883254"},
    {8, "e0", {"21398774", "37749788", "-6003"}, "12088731013564024049"},
    {8, "e0", {"21398774", "37749788", "-6003"}, "866789345718126158"},
    {10, "e3", {"-6251", "-69378", "77"}, "worst"},
    {10, "e3", {"-2905909", "-35421960", "16247"}, "worst"},
    {7, "e0", {"4881702084925439/49768144986336", "122992855693615/7109734998048", "-1"}, "worst"},
    {16, "e5", {"16", "-24", "-1"}, "witness"},
};

// The translations at Stable's extreme rays that slipped late (their wrench on the
// boundary of the contact's friction cone for every distribution), one entry per
// contact and direction, under the LP's worst feet.
const ListedPush kConeEdge[] = {
    {0, "e1", {"-3373", "12745", "0"}, "worst"},   {0, "e2", {"-12217", "6112", "0"}, "worst"},
    {3, "e0", {"12251", "1014", "0"}, "worst"},    {3, "e3", {"12251", "1014", "0"}, "worst"},
    {4, "e2", {"0", "-1", "0"}, "worst"},          {7, "e0", {"7563", "1345", "0"}, "worst"},
    {7, "e1", {"7563", "1345", "0"}, "worst"},     {7, "e2", {"-37707", "5638", "0"}, "worst"},
    {7, "e3", {"-37707", "5638", "0"}, "worst"},   {7, "e4", {"56718", "-13247", "0"}, "worst"},
    {8, "e0", {"4", "7", "0"}, "worst"},           {8, "e3", {"1351", "-1783", "0"}, "worst"},
    {8, "e4", {"1351", "-1783", "0"}, "worst"},    {10, "e3", {"-5", "-53", "0"}, "worst"},
    {12, "e1", {"-4305", "4709", "0"}, "worst"},   {13, "e0", {"37", "68", "0"}, "worst"},
    {13, "e3", {"-5", "-9", "0"}, "worst"},        {14, "e1", {"-16114", "23189", "0"}, "worst"},
    {14, "e3", {"-7", "-11", "0"}, "worst"},       {15, "e1", {"-5", "-1", "0"}, "worst"},
    {20, "e2", {"-30524", "-7765", "0"}, "worst"}, {22, "e2", {"2960", "397", "0"}, "worst"},
    {22, "e3", {"2960", "397", "0"}, "worst"},
};

constexpr std::uint64_t kReproductionSeed = 1996;

struct Prepared {
  const Case* c = nullptr;
  std::size_t contact = 0;
  Vec3 v;
  std::vector<PointMass> feet;
  double slack = 0;       // the LP's slack for v (its worst feet)
  double feet_slack = 0;  // the slack of f(v) under these feet
  double length_m = 0;    // the contact's length at the engine's scale
};

Prepared prepare(const std::vector<Case>& sliders, const ListedPush& p) {
  Prepared out;
  out.c = &sliders.at(static_cast<std::size_t>(p.slider));
  const Case& c = *out.c;
  while (c.contacts[out.contact].id != p.contact) ++out.contact;
  out.v = Vec3{Rational(p.v[0]), Rational(p.v[1]), Rational(p.v[2])};
  const std::vector<ContactStable> stable = analyze_stable(c, {out.contact});
  const StableRegion& region = *stable[out.contact].region;
  ProbeOptions lp;
  lp.samples = CampaignOptions{}.adversary_samples;
  lp.global_evaluations = 0;
  lp.refine = false;
  lp.seed = static_cast<unsigned>(kReproductionSeed);
  const ProbeResult worst = probe(c.slider, region.composite, out.v, lp);
  out.slack = worst.slack;
  const std::string feet = p.feet;
  out.feet = feet == "worst" || feet == "witness" ? worst.witness
                                                    : random_feet(c.slider, 6, std::stoull(feet));
  Rational total(0);
  for (const PointMass& m : out.feet) total += m.weight;
  std::vector<PointMass> unit = out.feet;
  for (PointMass& m : unit) m.weight /= total;
  out.feet_slack = slack_of(slack_facets(region.composite), pusher_wrench(unit, out.v));
  const BoundingBox box = bounding_box(c.slider.vertices());
  const double extent = std::max(to_double(box.xhi - box.xlo), to_double(box.yhi - box.ylo));
  const LineContact& line = c.contacts[out.contact].line;
  out.length_m = std::hypot(to_double(line.b.x - line.a.x), to_double(line.b.y - line.a.y)) / extent *
                 PushSimulationOptions{}.slider_size;
  return out;
}

struct Variant {
  const char* name;
  PushSimulationOptions o;
};

// Push `index` of kEarlySlips over `fraction` of its distance under `o`, every step a
// frame, printed every `every` steps: each contact end point's displacement from its
// place on the pusher (tangential part along b - a, and normal part, positive into the
// pusher) in tolerances, the relative rotation, and each foot's friction force over its
// cap and their sum over the total cap.
void trace(const Prepared& q, double fraction, const PushSimulationOptions& base, std::size_t every) {
  PushSimulationOptions o = base;
  o.max_frames = 100000;
  const Rational distance = default_push_distance(q.c->slider) * Rational(static_cast<int>(fraction * 1e6), 1000000);
  const PushSimulation r = simulate_push(*q.c, q.contact, q.v, q.feet, Rational(1, 2), distance, o);
  const LineContact& line = q.c->contacts[q.contact].line;
  const double ax = to_double(line.a.x), ay = to_double(line.a.y), bx = to_double(line.b.x), by = to_double(line.b.y);
  const double len = std::hypot(bx - ax, by - ay), tx = (bx - ax) / len, ty = (by - ay) / len;
  const PushTrajectory& t = r.trajectory;
  std::printf("steps %zu, stuck %d, drift/tol %.3g; tol %.3g case units\n", r.steps, r.stuck ? 1 : 0,
              r.max_drift / r.tolerance, r.tolerance);
  std::printf("t | distance/push | a: tangential, normal | b: tangential, normal | rotation | each |F_foot| / its cap | "
              "sum |F_foot| / total cap\n");
  for (const PointMass& m : q.feet) std::printf("foot weight %.4g\n", to_double(m.weight));
  const double cap = t.foot_force_cap.sum();
  // The model's contact forces for the stuck push (quasi-static, no inertia): f(v) of
  // the feet with unit total weight, times mu_support and the load, at the engine's
  // scale; its normal part split between a and b by the moment about a (tangential
  // forces at a and b have none), its tangential part the total.
  double model[3];
  {
    Rational total(0);
    for (const PointMass& m : q.feet) total += m.weight;
    std::vector<PointMass> unit = q.feet;
    for (PointMass& m : unit) m.weight /= total;
    const Wrench w = pusher_wrench(unit, q.v);
    const double load = 0.5 * o.normal_load, scale = r.scale;
    const double Fx = load * w[0], Fy = load * w[1], M = load * w[2] * scale;
    const double sax = ax * scale, say = ay * scale;
    const double Ma = M - (sax * Fy - say * Fx);
    const double N = -Fx * ty + Fy * tx, T = Fx * tx + Fy * ty;
    model[1] = Ma / (len * scale);
    model[0] = N - model[1];
    model[2] = T;
  }
  for (Eigen::Index f = 1; f < t.time.size(); ++f) {
    if (static_cast<std::size_t>(f) % every != 0 && f + 1 != t.time.size()) continue;
    const double th = t.pusher_pose(f, 2), c = std::cos(-th), sn = std::sin(-th);
    const double rx = t.slider_pose(f, 0) - t.pusher_pose(f, 0), ry = t.slider_pose(f, 1) - t.pusher_pose(f, 1);
    const double relx = c * rx - sn * ry, rely = sn * rx + c * ry, dth = t.slider_pose(f, 2) - th;
    std::printf("%.4f | %.5f |", t.time[f], t.distance[f] / to_double(default_push_distance(q.c->slider)));
    for (auto [ex, ey] : {std::pair<double, double>{ax, ay}, {bx, by}}) {
      const double dx = relx + std::cos(dth) * ex - std::sin(dth) * ey - ex;
      const double dy = rely + std::sin(dth) * ex + std::cos(dth) * ey - ey;
      std::printf(" %+.4f, %+.4f |", (dx * tx + dy * ty) / r.tolerance, -(dx * -ty + dy * tx) / r.tolerance);
    }
    double force = 0;
    std::printf(" %+.3g |", dth);
    for (Eigen::Index k = 0; k < t.foot_force.cols() / 2; ++k) {
      const double fk = std::hypot(t.foot_force(f, 2 * k), t.foot_force(f, 2 * k + 1));
      force += fk;
      std::printf(" %.3f", fk / t.foot_force_cap[k]);
    }
    const double na = t.contact_force(f, 0), ta = t.contact_force(f, 1), nb = t.contact_force(f, 2),
                 tb = t.contact_force(f, 3), mu = to_double(q.c->mu);
    std::printf(" | %.4f | contact a %.4g %.4g (%.4f) b %.4g %.4g (%.4f) T/(mu N) %.5f | model na %.4g nb %.4g T/(mu N) %.5f\n",
                force / cap, na, ta, std::abs(ta) / (mu * na), nb, tb, std::abs(tb) / (mu * nb),
                std::abs(ta + tb) / (mu * (na + nb)), model[0], model[1], std::abs(model[2]) / (mu * (model[0] + model[1])));
  }
}

// A setting as "STEPS_PER_SECOND:VELOCITY_ITERATIONS+POSITION_ITERATIONS[:FOOT[:SPEED[:RAMP]]]",
// FOOT the foot bodies' mass fraction, each ("0.001") or the feet's total shared by load
// ("0.05L"); what is left out is the calibration's.
Variant parse_variant(const std::string& spec) {
  Variant v{nullptr, {}};
  double sps = 0, foot = v.o.foot_mass_fraction, speed = v.o.speed, ramp = v.o.ramp_time;
  int vi = 0, pi = 0;
  char by_load = 0;
  const int n = std::sscanf(spec.c_str(), "%lf:%d+%d:%lf%c", &sps, &vi, &pi, &foot, &by_load);
  if (n < 3) throw std::invalid_argument("setting '" + spec + "' is not STEPS:VI+PI[:FOOT[L][:SPEED[:RAMP]]]");
  std::size_t rest = spec.find(':');
  for (int field = 0; field < 2 && rest != std::string::npos; ++field) rest = spec.find(':', rest + 1);
  if (rest != std::string::npos) std::sscanf(spec.c_str() + rest, ":%lf:%lf", &speed, &ramp);
  v.o.time_step = 1 / sps;
  v.o.velocity_iterations = vi;
  v.o.position_iterations = pi;
  v.o.foot_mass_fraction = foot;
  if (n >= 4) v.o.foot_mass_by_load = n == 5 && by_load == 'L';
  v.o.speed = speed;
  v.o.ramp_time = ramp;
  return v;
}

// v turned by about `angle` (rad) in the plane w = 0, by an exact rational rotation
// (tan(angle / 2) rounded to 1e-8), toward the inside of `cone` for a positive angle and
// away from it for a negative one; nullopt if neither turn is on the asked side.
std::optional<Vec3> turned_translation(const Vec3& v, double angle, const PolyhedralCone& cone) {
  if (angle == 0) return v;
  auto turn = [&](double a) {
    const Rational t = Rational(static_cast<int>(std::lround(a / 2 * 1e8)), 100000000);
    const Rational c = (Rational(1) - t * t) / (Rational(1) + t * t), sn = Rational(2) * t / (Rational(1) + t * t);
    return Vec3{c * v.x - sn * v.y, sn * v.x + c * v.y, Rational(0)};
  };
  for (double a : {angle, -angle})
    if (const Vec3 u = turn(a); cone.contains(u) == (angle > 0)) return u;
  return std::nullopt;
}

// Each translation of kConeEdge turned by small angles in its plane (w = 0) by exact
// rational rotations, toward the inside of Stable's cone and away from it, each pushed
// under the same feet with setting `spec`: the verdict, the drift and how far into the
// push it slipped. The turn's side is decided exactly (Stable's cone contains the
// turned direction or not).
void cone_edge(const std::string& spec) {
  const std::vector<Case> sliders =
      reproduction::physics_random_sliders(derived_seed(kReproductionSeed, reproduction::kPhysicsRandomSliderStream),
                                           reproduction::kPhysicsRandomSliders);
  const PushSimulationOptions o = parse_variant(spec).o;
  const double angles[] = {-1e-2, -1e-3, -1e-4, 0, 1e-4, 1e-3, 1e-2};  // rad, positive: into Stable's cone
  std::printf("setting %s; angle into Stable's cone (rad): verdict drift/tol at pushed fraction\n| push |", spec.c_str());
  for (double a : angles) std::printf(" %g |", a);
  std::printf("\n|---|");
  for (std::size_t i = 0; i < std::size(angles); ++i) std::printf("---|");
  std::printf("\n");
  for (const ListedPush& p : kConeEdge) {
    const Prepared q = prepare(sliders, p);
    const std::vector<ContactStable> stable = analyze_stable(*q.c, {q.contact});
    const PolyhedralCone& cone = stable[q.contact].region->cone;
    std::printf("| random_%d/%s (%s, %s), mu %s, %.3g m |", p.slider, p.contact, p.v[0], p.v[1],
                to_string(q.c->mu).c_str(), q.length_m);
    for (double angle : angles) {
      const std::optional<Vec3> v = turned_translation(q.v, angle, cone);
      if (!v) {
        std::printf(" neither side |");
        continue;
      }
      PushSimulationOptions so = o;
      so.stop_when_slipped = true;
      so.max_frames = 2;
      const PushSimulation r =
          simulate_push(*q.c, q.contact, *v, q.feet, Rational(1, 2), default_push_distance(q.c->slider), so);
      std::printf(" %s %.3g at %.3g |", r.stuck ? "stuck" : "slip", r.max_drift / r.tolerance,
                  r.distance / to_double(default_push_distance(q.c->slider)));
      std::fflush(stdout);
    }
    std::printf("\n");
  }
}

void listed_pushes(const std::vector<std::string>& specs) {
  const std::vector<Case> sliders =
      reproduction::physics_random_sliders(derived_seed(kReproductionSeed, reproduction::kPhysicsRandomSliderStream),
                                           reproduction::kPhysicsRandomSliders);
  std::vector<Variant> settings;
  for (const std::string& spec : specs) settings.push_back(parse_variant(spec));
  std::vector<std::string> names = specs;
  for (std::size_t i = 0; i < settings.size(); ++i) settings[i].name = names[i].c_str();
  std::vector<double> seconds(settings.size(), 0);
  std::printf("| push | feet | mu | contact (m) | LP slack | feet's slack |");
  for (const Variant& s : settings) std::printf(" %s |", s.name);
  std::printf("\n|---|---|---|---|---|---|");
  for (std::size_t i = 0; i < settings.size(); ++i) std::printf("---|");
  std::printf("\n");
  for (const ListedPush& p : kEarlySlips) {
    const Prepared q = prepare(sliders, p);
    std::printf("| random_%d/%s (%s, %s, %s) | %s | %s | %.3g | %.3g | %.3g |", p.slider, p.contact, p.v[0], p.v[1],
                p.v[2], p.feet, to_string(q.c->mu).c_str(), q.length_m, q.slack, q.feet_slack);
    std::fflush(stdout);
    for (const Variant& s : settings) {
      PushSimulationOptions o = s.o;
      o.stop_when_slipped = true;
      o.max_frames = 2;
      const auto t0 = std::chrono::steady_clock::now();
      const PushSimulation r =
          simulate_push(*q.c, q.contact, q.v, q.feet, Rational(1, 2), default_push_distance(q.c->slider), o);
      seconds[static_cast<std::size_t>(&s - settings.data())] +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf(" %s %.3g at %.3g |", r.stuck ? "stuck" : "slip", r.max_drift / r.tolerance,
                  r.distance / to_double(default_push_distance(q.c->slider)));
      std::fflush(stdout);
    }
    std::printf("\n");
  }
  std::printf("| s of simulation (one core) | | | | | |");
  for (double t : seconds) std::printf(" %.2f |", t);
  std::printf("\n");
}

int main(int argc, char** argv) {
  std::vector<std::string> names(argv + 1, argv + argc);
  if (names.size() == 1 && names[0] == "--resolution") {
    resolution({});
    return 0;
  }
  if (names.size() >= 3 && names[0] == "--trace") {
    // --trace INDEX FRACTION [EVERY [SETTING [ANGLE]]]: a listed early slip, or with an
    // ANGLE (rad, positive into Stable's cone) the cone-edge translation INDEX turned by it.
    const PushSimulationOptions o = names.size() >= 5 ? parse_variant(names[4]).o : PushSimulationOptions{};
    const std::vector<Case> sliders =
        reproduction::physics_random_sliders(derived_seed(kReproductionSeed, reproduction::kPhysicsRandomSliderStream),
                                             reproduction::kPhysicsRandomSliders);
    const std::size_t index = std::stoul(names[1]);
    Prepared q = prepare(sliders, names.size() >= 6 ? kConeEdge[index] : kEarlySlips[index]);
    if (names.size() >= 6) {
      const std::vector<ContactStable> stable = analyze_stable(*q.c, {q.contact});
      q.v = turned_translation(q.v, std::stod(names[5]), stable[q.contact].region->cone).value();
    }
    trace(q, std::stod(names[2]), o, names.size() >= 4 ? std::stoul(names[3]) : 1);
    return 0;
  }
  if (names.size() >= 2 && names[0] == "--timing") {
    // --timing SETTING...: one core's seconds per simulation of the square's normal push
    // under six random feet (stuck: the whole push), the settings taken in turn, five
    // rounds, so that the load shared with other processes falls on all alike.
    const Case c = read_case_file(std::string(PUSHCERT_CASES_DIR) + "/square.json");
    const std::vector<PointMass> feet = random_feet(c.slider, 6, 7);
    std::vector<double> seconds(names.size() - 1, 0);
    for (int round = 0; round < 5; ++round)
      for (std::size_t i = 1; i < names.size(); ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        simulate_push(c, 0, {Rational(0), Rational(1), Rational(0)}, feet, Rational(1, 2), Rational(2),
                      parse_variant(names[i]).o);
        seconds[i - 1] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      }
    for (std::size_t i = 1; i < names.size(); ++i) std::printf("%s: %.4f s per simulation\n", names[i].c_str(), seconds[i - 1] / 5);
    return 0;
  }
  if (names.size() == 2 && names[0] == "--cone-edge") {
    cone_edge(names[1]);
    return 0;
  }
  if (!names.empty() && names[0] == "--listed") {
    std::vector<std::string> specs(names.begin() + 1, names.end());
    // By default the settings of docs/simulate.md's diagnosis table.
    if (specs.empty())
      specs = {"300:10+5:0.001",  "600:20+10:0.001", "300:20+10:0.001", "300:100+50:0.001", "300:10+5:0.001:0.05:10",
               "300:10+5:0.05L", "300:20+5:0.05L",  "200:20+5:0.05L",  "400:20+5:0.05L"};
    listed_pushes(specs);
    return 0;
  }
  if (names.size() == 1 && names[0] == "--benchmark-shapes") {
    const std::vector<Case> shapes = reproduction::pushing_benchmark_cases();
    std::vector<CampaignCase> named;
    for (const Case& c : shapes) named.push_back({c.name, &c});
    CampaignOptions o;
    o.random_feet_sets = 2;
    o.interior_directions = 1;
    o.refuted_directions = 2;
    const CampaignResult r = run_validation_campaign(named, o);
    std::printf("benchmark shapes: %zu cases, %zu contacts, %zu simulations in %.1f s: stuck %zu of %zu (largest drift "
                "%.3g tol), slipped %zu of %zu (latest slip at %.3g of the push), strip stuck %zu of %zu, marginal stuck "
                "%zu of %zu, below the resolution stuck %zu of %zu\n",
                shapes.size(), r.contacts, r.runs.size(), r.seconds, r.stuck_agree, r.stuck_total,
                r.largest_stuck_drift, r.slip_agree, r.slip_total, r.latest_slip, r.strip_stuck, r.strip_total,
                r.marginal_stuck, r.marginal_total, r.below_resolution_stuck, r.below_resolution_total);
    for (const CampaignRun& run : r.runs)
      if (run.disagrees())
        std::printf("  disagreement: %s %s %s (%s, %s, %s) feet %s slack %.3g drift/tol %.3g\n", run.case_name.c_str(),
                    run.contact.c_str(), to_string(run.kind), to_string(run.direction.x).c_str(),
                    to_string(run.direction.y).c_str(), to_string(run.direction.z).c_str(), run.feet.c_str(), run.slack,
                    run.max_drift / run.tolerance);
    return 0;
  }
  PushSimulationOptions base;
  if (names.size() >= 2 && names[0] == "--base") {
    base = parse_variant(names[1]).o;
    names.erase(names.begin(), names.begin() + 2);
  }
  if (names.empty()) names = {"square", "triangle", "offset_cof", "legs", "l_shape"};
  std::vector<Case> cases;
  for (const std::string& n : names) cases.push_back(read_case_file(std::string(PUSHCERT_CASES_DIR) + "/" + n + ".json"));
  std::vector<CampaignCase> named;
  for (std::size_t i = 0; i < cases.size(); ++i) named.push_back({names[i], &cases[i]});

  struct Setting {
    std::string name;
    PushSimulationOptions o;
  };
  auto describe = [](const PushSimulationOptions& o) {
    char text[200];
    std::snprintf(text, sizeof text, "dt 1/%ld s, %d + %d iterations, %g m/s, %g m, feet %g of the slider's mass%s",
                  std::lround(1 / o.time_step), o.velocity_iterations, o.position_iterations, o.speed, o.slider_size,
                  o.foot_mass_fraction, o.foot_mass_by_load ? " shared by load" : " each");
    return std::string(text);
  };
  std::vector<Setting> settings(6, Setting{"", base});
  settings[0].name = "calibration (" + describe(base) + ")";
  settings[1].o.time_step /= 2;
  settings[1].name = "half the time step (" + describe(settings[1].o) + ")";
  settings[2].o.velocity_iterations *= 2;
  settings[2].o.position_iterations *= 2;
  settings[2].name = "twice the iterations (" + describe(settings[2].o) + ")";
  settings[3].o.speed /= 2;
  settings[3].name = "half the speed (" + describe(settings[3].o) + ")";
  settings[4].o.slider_size *= 2;
  settings[4].name = "twice the size (" + describe(settings[4].o) + ")";
  settings[5].o.foot_mass_fraction = 1e-3;
  settings[5].o.foot_mass_by_load = false;
  settings[5].name = "the previous feet (" + describe(settings[5].o) + ")";
  std::printf("| setting | stuck as predicted | slipped as predicted | largest stuck drift / tol | "
              "latest slip / push | simulations per second |\n|---|---|---|---|---|---|\n");
  std::vector<bool> baseline;
  for (const Setting& s : settings) {
    CampaignOptions o;
    o.simulation = s.o;
    const CampaignResult r = run_validation_campaign(named, o);
    std::size_t changed = 0;
    for (std::size_t i = 0; i < r.runs.size(); ++i) {
      if (baseline.size() < r.runs.size()) baseline.push_back(r.runs[i].stuck);
      else if (baseline[i] != r.runs[i].stuck) ++changed;
    }
    std::printf("| %s | %zu of %zu | %zu of %zu | %.3g | %.3g | %.3g |", s.name.c_str(), r.stuck_agree, r.stuck_total,
                r.slip_agree, r.slip_total, r.largest_stuck_drift, r.latest_slip,
                static_cast<double>(r.runs.size()) / r.seconds);
    std::printf(" verdicts changed from the calibration: %zu; strip stuck %zu of %zu; marginal stuck %zu of %zu; below "
                "the resolution stuck %zu of %zu; %zu runs in %.1f s, inputs fixed after %.1f s\n",
                changed, r.strip_stuck, r.strip_total, r.marginal_stuck, r.marginal_total, r.below_resolution_stuck,
                r.below_resolution_total, r.runs.size(), r.seconds, r.preparation_seconds);
    for (const CampaignRun& run : r.runs)
      if (run.disagrees())
        std::printf("  disagreement: %s %s %s (%s, %s, %s) feet %s slack %.3g drift/tol %.3g\n", run.case_name.c_str(),
                    run.contact.c_str(), to_string(run.kind), to_string(run.direction.x).c_str(),
                    to_string(run.direction.y).c_str(), to_string(run.direction.z).c_str(), run.feet.c_str(), run.slack,
                    run.max_drift / run.tolerance);
    std::fflush(stdout);
  }
  return 0;
}
