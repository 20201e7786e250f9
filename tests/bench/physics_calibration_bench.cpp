// The physics engine's calibration and its sensitivity (docs/simulate.md): the
// validation campaign over bundled cases, once with the calibration and once with each
// of its settings changed (half the time step, twice the iterations, half the speed,
// twice the slider size), printed as a Markdown table of verdict counts, drifts and
// time per simulation. Run by hand: build/tests/physics_calibration_bench [CASE...]
// (file names in cases/ without .json; default square triangle offset_cof legs l_shape);
// with --resolution instead, the table of ever smaller refutations below.

#include <cstdio>
#include <string>
#include <vector>

#include "analysis/adversary/probe.h"
#include "analysis/physics/validation_campaign.h"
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

int main(int argc, char** argv) {
  std::vector<std::string> names(argv + 1, argv + argc);
  if (names.size() == 1 && names[0] == "--resolution") {
    resolution({});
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
  settings[0].name = "calibration (dt 1/600 s, 20+10 iterations, 0.05 m/s, 1.5 m)";
  settings[1].name = "half the time step (1/1200 s)";
  settings[1].o.time_step /= 2;
  settings[2].name = "twice the iterations (40+20)";
  settings[2].o.velocity_iterations *= 2;
  settings[2].o.position_iterations *= 2;
  settings[3].name = "half the speed (0.025 m/s)";
  settings[3].o.speed /= 2;
  settings[4].name = "twice the size (3 m)";
  settings[4].o.slider_size *= 2;
  std::printf("| setting | stuck as predicted | slipped as predicted | largest stuck drift / tol | "
              "smallest slip drift / tol | s per simulation |\n|---|---|---|---|---|---|\n");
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
                r.slip_agree, r.slip_total, r.largest_stuck_drift, r.smallest_slip_drift,
                r.seconds * o.threads / static_cast<double>(r.runs.size()));
    std::printf(" verdicts changed from the calibration: %zu\n", changed);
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
