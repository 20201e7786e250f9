// The physics engine's calibration and its sensitivity (docs/simulate.md): the
// validation campaign over bundled cases, once with the calibration and once with each
// of its settings changed (half the time step, twice the iterations, half the speed,
// twice the slider size), printed as a Markdown table of verdict counts, drifts and
// time per simulation. Run by hand: build/tests/physics_calibration_bench [CASE...]
// (file names in cases/ without .json; default square triangle offset_cof legs l_shape);
// with --resolution instead, the table of ever smaller refutations below; with
// --benchmark-shapes, a smaller campaign (two random sets, one interior and two refuted
// directions per contact) on the shapes of a public pushing benchmark.

#include <cstdio>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "analysis/adversary/probe.h"
#include "analysis/physics/validation_campaign.h"
#include "analysis/reproduction/items.h"
#include "analysis/stable_analysis.h"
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

// The shapes of a public pushing benchmark at their published sizes (mm): rectangles
// 90 x 90, 89.91 x 112.58 and 135.01 x 89.94; right triangles with legs 125.87 / 125.90,
// 125.87 / 151.00 and 125.61 / 176.5; a regular hexagon of circumradius 60.5 (its
// vertices' sqrt(3)/2 rounded to 1e-9); ellipses of 105 x 105, 105 x 130.89 and
// 105 x 157 as 16-gons of exact points on the ellipse (rational tangent half-angles
// near multiples of 11.25 degrees). COF at the centroid, a line contact on every hull
// edge, mu = 1/4 and 1.
std::vector<std::pair<std::string, Case>> benchmark_shapes() {
  auto q = [](const char* text) { return Rational(text); };
  auto mm = [](long hundredths) { return Rational(static_cast<int>(hundredths), 100); };
  std::vector<std::pair<std::string, std::vector<Vec2>>> shapes;
  for (auto [w, h] : {std::pair<long, long>{9000, 9000}, {8991, 11258}, {13501, 8994}})
    shapes.push_back({"rect_" + std::to_string(w) + "x" + std::to_string(h),
                      {{mm(0), mm(0)}, {mm(w), mm(0)}, {mm(w), mm(h)}, {mm(0), mm(h)}}});
  for (auto [a, b] : {std::pair<long, long>{12587, 12590}, {12587, 15100}, {12561, 17650}})
    shapes.push_back({"tri_" + std::to_string(a) + "x" + std::to_string(b), {{mm(0), mm(0)}, {mm(a), mm(0)}, {mm(0), mm(b)}}});
  {
    const Rational r = mm(6050), half = Rational(1, 2), s3 = q("866025404/1000000000");
    shapes.push_back({"hexagon_6050",
                      {{r, Rational(0)}, {half * r, s3 * r}, {-(half * r), s3 * r}, {-r, Rational(0)},
                       {-(half * r), -(s3 * r)}, {half * r, -(s3 * r)}}});
  }
  for (long b : {10500L, 13089L, 15700L}) {
    const Rational ax = mm(10500) / 2, ay = mm(b) / 2;
    // First quadrant from the x axis to the y axis, then mirrored.
    std::vector<Vec2> quarter;
    for (const char* t : {"0", "198912/1000000", "414214/1000000", "668179/1000000", "1"}) {
      const Rational tt = q(t), d = Rational(1) + tt * tt;
      quarter.push_back({ax * (Rational(1) - tt * tt) / d, ay * Rational(2) * tt / d});
    }
    std::vector<Vec2> poly;
    for (std::size_t i = 0; i + 1 < quarter.size(); ++i) poly.push_back(quarter[i]);
    for (std::size_t i = quarter.size() - 1; i > 0; --i) poly.push_back({-quarter[i].x, quarter[i].y});
    for (std::size_t i = 0; i + 1 < quarter.size(); ++i) poly.push_back({-quarter[i].x, -quarter[i].y});
    for (std::size_t i = quarter.size() - 1; i > 0; --i) poly.push_back({quarter[i].x, -quarter[i].y});
    shapes.push_back({"ellipse_10500x" + std::to_string(b), poly});
  }
  std::vector<std::pair<std::string, Case>> out;
  for (const auto& [name, poly] : shapes)
    for (const char* mu : {"1/4", "1"}) {
      const std::string label = name + (std::string(mu) == "1" ? "_mu1" : "_mu1_4");
      out.push_back({label, reproduction::hull_edge_case(label, poly, std::nullopt, Rational(mu))});
    }
  return out;
}

int main(int argc, char** argv) {
  std::vector<std::string> names(argv + 1, argv + argc);
  if (names.size() == 1 && names[0] == "--resolution") {
    resolution({});
    return 0;
  }
  if (names.size() == 1 && names[0] == "--benchmark-shapes") {
    const std::vector<std::pair<std::string, Case>> shapes = benchmark_shapes();
    std::vector<CampaignCase> named;
    for (const auto& [name, c] : shapes) named.push_back({name, &c});
    CampaignOptions o;
    o.random_feet_sets = 2;
    o.interior_directions = 1;
    o.refuted_directions = 2;
    const CampaignResult r = run_validation_campaign(named, o);
    std::printf("benchmark shapes: %zu cases, %zu contacts, %zu simulations in %.1f s: stuck %zu of %zu (largest drift "
                "%.3g tol), slipped %zu of %zu (latest slip at %.3g of the push), strip stuck %zu of %zu\n",
                shapes.size(), r.contacts, r.runs.size(), r.seconds, r.stuck_agree, r.stuck_total,
                r.largest_stuck_drift, r.slip_agree, r.slip_total, r.latest_slip, r.strip_stuck, r.strip_total);
    for (const CampaignRun& run : r.runs)
      if (!run.agrees())
        std::printf("  disagreement: %s %s %s (%s, %s, %s) feet %s slack %.3g drift/tol %.3g\n", run.case_name.c_str(),
                    run.contact.c_str(), to_string(run.kind), to_string(run.direction.x).c_str(),
                    to_string(run.direction.y).c_str(), to_string(run.direction.z).c_str(), run.feet.c_str(), run.slack,
                    run.max_drift / run.tolerance);
    return 0;
  }
  if (names.empty()) names = {"square", "triangle", "offset_cof", "legs", "l_shape"};
  std::vector<Case> cases;
  for (const std::string& n : names) cases.push_back(read_case_file(std::string(PUSHCERT_CASES_DIR) + "/" + n + ".json"));
  std::vector<CampaignCase> named;
  for (std::size_t i = 0; i < cases.size(); ++i) named.push_back({names[i], &cases[i]});

  struct Setting {
    const char* name;
    PushSimulationOptions o;
  };
  std::vector<Setting> settings(5);
  settings[0].name = "calibration (dt 1/300 s, 10+5 iterations, 0.05 m/s, 1.5 m)";
  settings[1].name = "half the time step (1/600 s)";
  settings[1].o.time_step /= 2;
  settings[2].name = "twice the iterations (20+10)";
  settings[2].o.velocity_iterations *= 2;
  settings[2].o.position_iterations *= 2;
  settings[3].name = "half the speed (0.025 m/s)";
  settings[3].o.speed /= 2;
  settings[4].name = "twice the size (3 m)";
  settings[4].o.slider_size *= 2;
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
    std::printf("| %s | %zu of %zu | %zu of %zu | %.3g | %.3g | %.3g |", s.name, r.stuck_agree, r.stuck_total,
                r.slip_agree, r.slip_total, r.largest_stuck_drift, r.latest_slip,
                static_cast<double>(r.runs.size()) / r.seconds);
    std::printf(" verdicts changed from the calibration: %zu; strip stuck %zu of %zu; %zu runs in %.1f s, inputs fixed "
                "after %.1f s\n", changed, r.strip_stuck, r.strip_total, r.runs.size(), r.seconds, r.preparation_seconds);
    for (const CampaignRun& run : r.runs)
      if (!run.agrees())
        std::printf("  disagreement: %s %s %s (%s, %s, %s) feet %s slack %.3g drift/tol %.3g\n", run.case_name.c_str(),
                    run.contact.c_str(), to_string(run.kind), to_string(run.direction.x).c_str(),
                    to_string(run.direction.y).c_str(), to_string(run.direction.z).c_str(), run.feet.c_str(), run.slack,
                    run.max_drift / run.tolerance);
    std::fflush(stdout);
  }
  return 0;
}
