// A finding beyond the paper, from a physics engine nobody here wrote (docs/simulate.md):
// Stable's directions and the certified ones beyond it stick in Box2D under random and
// worst-case feet, directions the adversary refutes slip under their witnesses, and
// what the engine does in Theorem 4's strip (physics).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <string>
#include <vector>

#include "analysis/physics/validation_campaign.h"
#include "analysis/reproduction/items.h"
#include "analysis/reproduction/physics_cases.h"
#include "geometry/seeded_random.h"

namespace pushcert::reproduction {

namespace {

// The bundled cases of the campaign (those of the calibration's sensitivity table,
// docs/simulate.md): symmetric, asymmetric, an off-center COF, legs, non-convex.
const char* const kCampaignCases[] = {"square", "triangle", "offset_cof", "legs", "l_shape"};

// Random foot sets per direction (besides the adversary's worst one), and on the
// benchmark shapes (150 contacts, many more than the random sliders').
constexpr int kRandomFeetSets = 6;
constexpr int kBenchmarkFeetSets = 1;

// One run in a sentence, for the listings of the report.
std::string describe(const CampaignRun& run) {
  return run.case_name + "/" + run.contact + " " + pushcert::to_string(run.kind) + " (" +
         pushcert::to_string(run.direction.x) + ", " + pushcert::to_string(run.direction.y) + ", " +
         pushcert::to_string(run.direction.z) + ") feet " + run.feet + ", adversary's slack " + fmt(run.slack) + ": " +
         (run.stuck ? "stuck" : "slipped") + ", drift " + fmt(run.max_drift / run.tolerance) + " tolerances after " +
         fmt(run.pushed) + " of the push";
}

std::string of(std::size_t a, std::size_t b) {
  return count(static_cast<long long>(a)) + " of " + count(static_cast<long long>(b));
}

void run_physics(const Inputs& in, ItemResult& r) {
  std::vector<CampaignCase> cases;
  for (const char* name : kCampaignCases) cases.push_back({name, &in.find_case(name)});
  const std::vector<Case> random_cases =
      physics_random_sliders(derived_seed(in.seed, kPhysicsRandomSliderStream), kPhysicsRandomSliders);
  for (const Case& c : random_cases) cases.push_back({c.name, &c});
  const std::vector<Case> benchmark = pushing_benchmark_cases();
  for (const Case& c : benchmark) cases.push_back({c.name, &c, kBenchmarkFeetSets});
  CampaignOptions o;  // the calibration, fixed before the campaign (docs/simulate.md)
  o.seed = in.seed;
  o.random_feet_sets = kRandomFeetSets;
  const CampaignResult c = run_validation_campaign(cases, o);
  in.report(1);
  long by_class[7] = {0, 0, 0, 0, 0, 0, 0};
  long random_runs = 0, benchmark_runs = 0;
  Series stuck_runs{"predicted stuck", Series::Style::kMarkers, 0, {}};
  Series slip_runs{"refuted: predicted to slip", Series::Style::kMarkers, 1, {}};
  Series unpredicted_runs{"not predicted (Theorem 4's strip, marginal, below resolution)", Series::Style::kMarkers, 3,
                          {}};
  std::string disagreements, marginal_slips, unresolved;
  for (std::size_t i = 0; i < c.runs.size(); ++i) {
    const CampaignRun& run = c.runs[i];
    ++by_class[static_cast<int>(run.kind)];
    random_runs += run.case_name.rfind("random_", 0) == 0 ? 1 : 0;
    benchmark_runs += std::any_of(benchmark.begin(), benchmark.end(),
                                            [&](const Case& b) { return b.name == run.case_name; });
    const double ratio = std::max(run.max_drift / run.tolerance, 1e-3);
    (!run.predicted() ? unpredicted_runs : run.expected_stuck ? stuck_runs : slip_runs)
        .points.push_back({static_cast<double>(i), std::log10(ratio)});
    auto list = [&](std::string* to) { *to += (to->empty() ? "" : "; ") + describe(run); };
    if (run.disagrees()) list(&disagreements);
    if (run.kind == CampaignClass::kMarginal && !run.stuck) list(&marginal_slips);
    if (run.kind == CampaignClass::kBelowResolution) list(&unresolved);
  }
  const bool all_agree = c.stuck_agree == c.stuck_total && c.slip_agree == c.slip_total;
  const PushSimulationOptions& so = o.simulation;
  r.experiment = "The validation campaign of docs/simulate.md in Box2D with its fixed calibration (time step 1/" +
                 std::to_string(std::lround(1 / so.time_step)) + " s, " + std::to_string(so.velocity_iterations) +
                 " + " + std::to_string(so.position_iterations) + " iterations, feet bodies of " +
                 fmt(so.foot_mass_fraction) + " of the slider's mass shared by load, " + fmt(so.speed) +
                 " m/s, slider " + fmt(so.slider_size) + " m, stuck within " + fmt(so.stuck_tolerance * 1000) +
                 " mm, a slipped push ended where its drift crossed the tolerance): every line contact of " +
                 std::to_string(std::size(kCampaignCases)) + " bundled cases, " +
                 std::to_string(kPhysicsRandomSliders) +
                 " seeded random sliders (convex integer polygons of 3 to 6 vertices, the COF at the centroid, mu 1/4 "
                 "to 3/2, a contact on every hull edge) and the " + std::to_string(benchmark.size()) +
                 " shapes of a public pushing benchmark at their published sizes (rectangles, right triangles, a "
                 "hexagon and ellipses, mu 1/4 and 1, a contact on every hull edge; " +
                 count(static_cast<long long>(c.contacts)) +
                 " contacts with a nonempty Stable region): Stable's extreme rays and " +
                 std::to_string(o.interior_directions) + " random directions inside its cone and up to " +
                 std::to_string(o.certified_directions) +
                 " certified directions beyond Stable (extreme directions of the certified region as pushcert "
                 "enlarge finds it, each with an envelope certificate), each under the LP's worst feet over " +
                 count(static_cast<long long>(o.adversary_samples)) + " support samples and " +
                 std::to_string(o.random_feet_sets) + " random sets of " + std::to_string(o.feet_per_set) +
                 " feet (" + std::to_string(kBenchmarkFeetSets) +
                 " on the benchmark shapes; predicted stuck), and up to " + std::to_string(o.refuted_directions) +
                 " directions per contact refuted by the LP's exact witness on a grid of rotation centers pressing "
                 "on the whole contact, simulated under the witness (predicted to slip); up to " +
                 std::to_string(o.strip_directions) +
                 " tested centers per contact in Theorem 4's strip with f(v) in F for every distribution, under the "
                 "same feet (not predicted: sticking is consistent there but not the only mode); Stable's "
                 "translations whose wrench lies on the boundary of the contact's friction cone for every "
                 "distribution (decided exactly; marginal, not predicted: zero margin at the friction cone's edge) "
                 "and refutations with a slack above -" + fmt(o.resolution) +
                 " (below the engine's resolution in one push, the resolution table of docs/simulate.md; not "
                 "predicted) are reported; one slider length of push each.";
  r.instances = static_cast<long>(c.runs.size());
  r.status = all_agree && c.stuck_total > 0 && c.slip_total > 0 ? Status::kReproduced : Status::kFailed;
  r.result = of(c.stuck_agree, c.stuck_total) + " pushes predicted stuck stuck (largest drift " +
             fmt(c.largest_stuck_drift) + " of the tolerance), " + of(c.slip_agree, c.slip_total) +
             " refuted pushes slipped (the latest at " + fmt(c.latest_slip) + " of the push); not predicted: in the "
             "strip " + of(c.strip_stuck, c.strip_total) + " pushes stuck, marginal (on the cone's boundary) " +
             of(c.marginal_stuck, c.marginal_total) + " stuck, refuted below the resolution " +
             of(c.below_resolution_stuck, c.below_resolution_total) + " stuck. " +
             (disagreements.empty() ? "No disagreement." : "Disagreements: " + disagreements + ".") +
             (marginal_slips.empty() ? "" : " Marginal pushes that slipped: " + marginal_slips + ".") +
             (unresolved.empty() ? "" : " Refutations below the resolution: " + unresolved + ".");
  r.detail = "stuck " + count(static_cast<long long>(c.stuck_agree)) + "/" +
             count(static_cast<long long>(c.stuck_total)) + ", slipped " + count(static_cast<long long>(c.slip_agree)) +
             "/" + count(static_cast<long long>(c.slip_total)) + ", " + count(static_cast<long long>(c.runs.size())) +
             " simulations in " + fixed(c.seconds, 1) + " s";
  r.facts = {{"pushes on the random sliders", count(random_runs)},
             {"pushes on the benchmark shapes", count(benchmark_runs)},
             {"pushes at Stable's extreme rays", count(by_class[0])},
             {"pushes at random directions inside Stable's cone", count(by_class[1])},
             {"refuted pushes under their witnesses", count(by_class[2])},
             {"pushes at certified directions beyond Stable", count(by_class[3])},
             {"pushes in Theorem 4's strip (not predicted): stuck", of(c.strip_stuck, c.strip_total)},
             {"marginal translations on the cone's boundary (not predicted): stuck",
              of(c.marginal_stuck, c.marginal_total)},
             {"refutations below the resolution (not predicted): stuck",
              of(c.below_resolution_stuck, c.below_resolution_total)},
             {"predicted stuck: stuck", of(c.stuck_agree, c.stuck_total)},
             {"predicted to slip: slipped", of(c.slip_agree, c.slip_total)},
             {"largest drift of a stuck push / tolerance", fmt(c.largest_stuck_drift)},
             {"latest slip of a refuted push, as a fraction of the push", fmt(c.latest_slip)},
             {"simulations per second (" + std::to_string(o.threads) + " threads, the searches overlapped)",
              fmt(static_cast<double>(c.runs.size()) / c.seconds)},
             {"the adversary's searches that fix the inputs: done after (s)", fixed(c.preparation_seconds, 1)}};
  Figure fig;
  fig.kind = Figure::Kind::kPlot;
  fig.title = "Drift against the rigid stuck motion, every push";
  fig.caption = "log10 of the largest drift of a contact end point as a multiple of the stuck tolerance (1 mm at the "
                "engine's scale), per push in campaign order; the dashed line is the tolerance. Pushes predicted "
                "stuck lie below it, refuted ones above.";
  fig.x_label = "push";
  fig.y_label = "log10(drift / tolerance)";
  const double last = static_cast<double>(c.runs.size());
  fig.series = {stuck_runs, slip_runs, unpredicted_runs, {"tolerance", Series::Style::kDashed, 2, {{0, 0}, {last, 0}}}};
  r.figures.push_back(std::move(fig));
}

}  // namespace

std::vector<Experiment> physics_experiments() {
  return {{"physics",
           "Held against an independent physics engine (Box2D), Stable's pushing directions keep the slider stuck "
           "under random and worst-case support feet, and the directions the adversary refutes slip under their "
           "witnesses.",
           "Beyond the paper (Sections 3.1 and 3.3.1: the quasistatic model and Stable)", run_physics}};
}

}  // namespace pushcert::reproduction
