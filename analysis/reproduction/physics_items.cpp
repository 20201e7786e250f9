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
#include "geometry/random_polygon.h"

namespace pushcert::reproduction {

namespace {

// The bundled cases of the campaign (those of the calibration's sensitivity table,
// docs/simulate.md): symmetric, asymmetric, an off-center COF, legs, non-convex.
const char* const kCampaignCases[] = {"square", "triangle", "offset_cof", "legs", "l_shape"};

// The seeded random sliders of the campaign, besides the bundled cases.
constexpr int kRandomSliders = 24;
constexpr std::uint64_t kRandomSliderStream = 401;
// Random foot sets per direction (besides the adversary's worst one).
constexpr int kRandomFeetSets = 8;

// Random slider `index`: a strictly convex integer polygon of 3 to 6 vertices, the COF
// at the area centroid, mu in {1/4, 1/2, 1, 3/2}, a line contact on every hull edge (the
// generators of line_contact_support.cpp, with whole hull edges as contacts). Neither
// notches nor a COF drawn inside the hull as there: random_feet's rejection sampling
// then at times finds no triangle of feet around the COF (a notch crowding it, a COF
// near a vertex) and the campaign stops; l_shape and offset_cof are the bundled cases
// for those.
Case random_campaign_case(SeededRandom& rng, int index) {
  const int n = 3 + static_cast<int>(rng.below(4));
  const std::vector<Vec2> poly = random_convex_polygon(rng, n, 24);
  const Rational mus[] = {Rational(1, 4), Rational(1, 2), Rational(1), Rational(3, 2)};
  const Rational mu = mus[rng.below(4)];
  return hull_edge_case("random_" + std::to_string(index), poly, std::nullopt, mu);
}

void run_physics(const Inputs& in, ItemResult& r) {
  std::vector<CampaignCase> cases;
  for (const char* name : kCampaignCases) cases.push_back({name, &in.find_case(name)});
  SeededRandom rng(derived_seed(in.seed, kRandomSliderStream));
  std::vector<Case> random_cases;
  random_cases.reserve(kRandomSliders);  // CampaignCase points into it
  for (int i = 0; i < kRandomSliders; ++i) {
    random_cases.push_back(random_campaign_case(rng, i));
    cases.push_back({random_cases.back().name, &random_cases.back()});
  }
  CampaignOptions o;  // the calibration, fixed before the campaign (docs/simulate.md)
  o.seed = in.seed;
  o.random_feet_sets = kRandomFeetSets;
  const CampaignResult c = run_validation_campaign(cases, o);
  in.report(1);
  long by_class[5] = {0, 0, 0, 0, 0};
  long random_runs = 0;
  Series stuck_runs{"predicted stuck", Series::Style::kMarkers, 0, {}};
  Series slip_runs{"refuted: predicted to slip", Series::Style::kMarkers, 1, {}};
  Series strip_runs{"Theorem 4's strip: not predicted", Series::Style::kMarkers, 3, {}};
  std::string disagreements;
  for (std::size_t i = 0; i < c.runs.size(); ++i) {
    const CampaignRun& run = c.runs[i];
    ++by_class[static_cast<int>(run.kind)];
    random_runs += run.case_name.rfind("random_", 0) == 0 ? 1 : 0;
    const double ratio = std::max(run.max_drift / run.tolerance, 1e-3);
    (!run.predicted() ? strip_runs : run.expected_stuck ? stuck_runs : slip_runs)
        .points.push_back({static_cast<double>(i), std::log10(ratio)});
    if (!run.agrees())
      disagreements += (disagreements.empty() ? "" : "; ") + run.case_name + "/" + run.contact + " " +
                       pushcert::to_string(run.kind) + " (" + pushcert::to_string(run.direction.x) + ", " +
                       pushcert::to_string(run.direction.y) +
                       ", " + pushcert::to_string(run.direction.z) + ") feet " + run.feet + ", adversary's slack " +
                       fmt(run.slack) + ": " + (run.stuck ? "stuck" : "slipped") + ", drift " +
                       fmt(run.max_drift / run.tolerance) + " tolerances after " + fmt(run.pushed) + " of the push";
  }
  const bool all_agree = c.stuck_agree == c.stuck_total && c.slip_agree == c.slip_total;
  const PushSimulationOptions& so = o.simulation;
  r.experiment = "The validation campaign of docs/simulate.md in Box2D with its fixed calibration (time step 1/" +
                 std::to_string(std::lround(1 / so.time_step)) + " s, " + std::to_string(so.velocity_iterations) +
                 " + " + std::to_string(so.position_iterations) + " iterations, " + fmt(so.speed) + " m/s, slider " +
                 fmt(so.slider_size) + " m, stuck within " + fmt(so.stuck_tolerance * 1000) +
                 " mm, a slipped push ended where its drift crossed the tolerance): every line contact of " +
                 std::to_string(std::size(kCampaignCases)) + " bundled cases and " + std::to_string(kRandomSliders) +
                 " seeded random sliders (convex integer polygons of 3 to 6 vertices, the COF at the centroid, mu 1/4 to 3/2, a contact on every hull edge; " +
                 count(static_cast<long long>(c.contacts)) +
                 " contacts with a nonempty Stable region), Stable's extreme rays and " +
                 std::to_string(o.interior_directions) +
                 " random directions inside its cone and up to " + std::to_string(o.certified_directions) +
                 " certified directions beyond Stable (the generators of the certified region on a " +
                 std::to_string(o.certified_grid) + " x " + std::to_string(o.certified_grid) +
                 " grid, each with an envelope certificate), each under the LP's worst feet over " +
                 count(static_cast<long long>(o.adversary_samples)) + " support samples and " +
                 std::to_string(o.random_feet_sets) + " random sets of " + std::to_string(o.feet_per_set) +
                 " feet (predicted stuck), and up to " + std::to_string(o.refuted_directions) +
                 " directions per contact refuted by the LP's exact witness on a grid of rotation centers pressing "
                 "on the whole contact, simulated under the witness (predicted to slip); and up to " +
                 std::to_string(o.strip_directions) +
                 " grid directions per contact in Theorem 4's strip with f(v) in F for every distribution, under the "
                 "same feet (not predicted: sticking is consistent there but not the only mode); one slider length of "
                 "push each.";
  r.instances = static_cast<long>(c.runs.size());
  r.status = all_agree && c.stuck_total > 0 && c.slip_total > 0 ? Status::kReproduced : Status::kFailed;
  r.result = count(static_cast<long long>(c.stuck_agree)) + " of " + count(static_cast<long long>(c.stuck_total)) +
             " pushes predicted stuck stuck (largest drift " + fmt(c.largest_stuck_drift) + " of the tolerance), " +
             count(static_cast<long long>(c.slip_agree)) + " of " + count(static_cast<long long>(c.slip_total)) +
             " refuted pushes slipped (the latest at " + fmt(c.latest_slip) + " of the push); in the strip " +
             count(static_cast<long long>(c.strip_stuck)) + " of " + count(static_cast<long long>(c.strip_total)) +
             " pushes stuck. " +
             (disagreements.empty() ? "No disagreement." : "Disagreements: " + disagreements + ".");
  r.detail = "stuck " + count(static_cast<long long>(c.stuck_agree)) + "/" +
             count(static_cast<long long>(c.stuck_total)) + ", slipped " + count(static_cast<long long>(c.slip_agree)) +
             "/" + count(static_cast<long long>(c.slip_total)) + ", " + count(static_cast<long long>(c.runs.size())) +
             " simulations in " + fixed(c.seconds, 1) + " s";
  r.facts = {{"pushes on the random sliders", count(random_runs)},
             {"pushes at Stable's extreme rays", count(by_class[0])},
             {"pushes at random directions inside Stable's cone", count(by_class[1])},
             {"refuted pushes under their witnesses", count(by_class[2])},
             {"pushes at certified directions beyond Stable", count(by_class[3])},
             {"pushes in Theorem 4's strip (not predicted): stuck", count(static_cast<long long>(c.strip_stuck)) + " of " +
                                                                      count(static_cast<long long>(c.strip_total))},
             {"predicted stuck: stuck", count(static_cast<long long>(c.stuck_agree)) + " of " +
                                            count(static_cast<long long>(c.stuck_total))},
             {"predicted to slip: slipped", count(static_cast<long long>(c.slip_agree)) + " of " +
                                                count(static_cast<long long>(c.slip_total))},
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
  fig.series = {stuck_runs, slip_runs, strip_runs, {"tolerance", Series::Style::kDashed, 2, {{0, 0}, {last, 0}}}};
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
