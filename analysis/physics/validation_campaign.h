#pragma once
// The model's verdicts held against the engine for many pushes (docs/simulate.md,
// "The validation campaign"): for each line contact, Stable's extreme directions and
// random directions inside Stable's cone, each under random feet and under the
// adversary's worst distribution for that direction, where the theory says "stuck";
// certified directions beyond Stable (envelope certificates: in V_F for every
// distribution, outside Theorem 4's strip), under the same feet, where it also says
// "stuck"; directions the adversary refutes, under their exact witnesses, where it says
// "slips"; and directions of Theorem 4's strip whose f(v) lies in F for every
// distribution, where the theory does not decide (sticking is consistent, but not the
// only consistent mode): what the engine does there is reported, not judged. So are
// two classes the engine cannot decide in one push: Stable's translations whose wrench
// lies on the boundary of F for every distribution (zero margin, at the friction cone's
// edge), and refutations whose slack is smaller than the engine's resolution. Every run
// is simulated with one fixed calibration; a predicted run whose outcome differs from
// the theory's is a disagreement, listed with its numbers for diagnosis.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/case.h"
#include "analysis/physics/push_simulation.h"
#include "geometry/exact.h"

namespace pushcert {

/// What the campaign runs per line contact.
struct CampaignOptions {
  PushSimulationOptions simulation;  ///< the calibration, fixed for the whole campaign
  int random_feet_sets = 3;          ///< random foot sets per direction (besides the worst one)
  int feet_per_set = 6;              ///< feet of each random set
  int interior_directions = 2;       ///< random directions inside Stable's cone per contact
  int refuted_directions = 4;        ///< refuted directions sought per contact (at most)
  int refutation_grid = 9;           ///< rotation centers per axis searched for refutations, per sense
  int certified_directions = 2;      ///< certified directions beyond Stable per contact (at most)
  int strip_directions = 2;          ///< strip directions per contact (at most)
  std::size_t adversary_samples = 1500;  ///< the adversary's support sample
  /// The adversary's global search budget and its local refinement for the worst feet
  /// of a direction. None by default: the worst feet are the LP's, the distribution
  /// over the support sample closest to refuting the direction (exact witness); the
  /// searches beyond it cost more than the simulations they feed.
  int adversary_evaluations = 0;
  bool adversary_refine = false;
  Rational mu_support{1, 2};
  /// Slack per unit weight (the adversary's, of a unit-weight distribution): a refuted
  /// direction whose slack lies above minus this is below the engine's resolution, a
  /// slip too slow to cross the stuck tolerance within one push (the resolution table
  /// of docs/simulate.md, measured with the calibration), and is reported rather than
  /// predicted to slip.
  double resolution = 2e-3;
  std::uint64_t seed = 1;
  unsigned threads = 2;              ///< simulations in parallel (each engine world is its own)
};

/// Why a direction is in the campaign, and so what the theory predicts.
enum class CampaignClass {
  kStableRay,       ///< an extreme ray of Stable's cone: stuck
  kStableInterior,  ///< a random direction inside Stable's cone: stuck
  kRefuted,         ///< refuted by the adversary's exact witness: slips under it
  kCertified,       ///< certified beyond Stable (an envelope certificate): stuck
  kStrip,           ///< in Theorem 4's strip with f(v) in F: not predicted
  /// A translation of Stable's whose wrench lies on the boundary of F for every
  /// distribution (decided exactly): sticking with zero margin, at the friction cone's
  /// edge, which the engine cannot resolve: not predicted, reported.
  kMarginal,
  /// Refuted by the exact witness, with a slack above -CampaignOptions::resolution:
  /// a slip too slow for one push to show: not predicted, reported.
  kBelowResolution,
};

/// "stable_ray", "stable_interior", "refuted", "certified", "strip", "marginal",
/// "below_resolution".
const char* to_string(CampaignClass k);

/// One simulated push.
struct CampaignRun {
  std::string case_name;
  std::string contact;
  CampaignClass kind = CampaignClass::kStableRay;
  Vec3 direction;           ///< slider frame
  std::string feet;         ///< "worst", "random seed S" or "witness"
  double slack = 0;         ///< the adversary's slack for the direction (negative: refuted)
  bool expected_stuck = true;  ///< the prediction (strip runs have none: see predicted())
  bool stuck = true;        ///< the engine's verdict
  double max_drift = 0;     ///< case units (of a slipped run: up to the step it crossed the tolerance)
  double tolerance = 0;     ///< case units
  /// The fraction of the push distance simulated: 1 for a stuck run (stuck needs the
  /// whole push), for a slipped one the point where its drift crossed the tolerance and
  /// the run ended (slipping is final there).
  double pushed = 1;
  /// Whether the theory predicts this run's outcome in one push (all classes but the
  /// strip, the marginal translations and the refutations below the resolution).
  bool predicted() const {
    return kind != CampaignClass::kStrip && kind != CampaignClass::kMarginal && kind != CampaignClass::kBelowResolution;
  }
  /// A predicted run whose outcome differs from the prediction.
  bool disagrees() const { return predicted() && expected_stuck != stuck; }
};

/// The campaign's runs and their summary.
struct CampaignResult {
  std::vector<CampaignRun> runs;
  std::size_t contacts = 0;
  /// Wall-clock time of the campaign: the adversary's searches that fix the runs'
  /// inputs, overlapped with the simulations.
  double seconds = 0;
  /// Wall-clock time until every run's inputs were fixed (the adversary's searches).
  double preparation_seconds = 0;
  /// Runs predicted stuck that stuck, of those predicted stuck; runs predicted to slip
  /// that slipped, of those.
  std::size_t stuck_agree = 0, stuck_total = 0, slip_agree = 0, slip_total = 0;
  /// Strip runs that stuck, of the strip runs; the same for the marginal translations
  /// and for the refutations below the resolution.
  std::size_t strip_stuck = 0, strip_total = 0;
  std::size_t marginal_stuck = 0, marginal_total = 0;
  std::size_t below_resolution_stuck = 0, below_resolution_total = 0;
  double largest_stuck_drift = 0;   ///< as a fraction of the tolerance
  /// The largest fraction of the push distance a refuted run that slipped needed to
  /// cross the tolerance (near 1: barely resolved in one push).
  double latest_slip = 0;
};

/// A named case for the campaign.
struct CampaignCase {
  std::string name;
  const Case* value = nullptr;
  /// Random foot sets per direction for this case; negative: the options'.
  int random_feet_sets = -1;
};

/// Runs the campaign over every line contact of the cases whose Stable region is not
/// empty. Deterministic for given
/// options, whatever the thread count (each run's inputs are fixed before any runs).
/// Throws std::invalid_argument for options out of range (as simulate_push).
CampaignResult run_validation_campaign(const std::vector<CampaignCase>& cases, const CampaignOptions& options);

}  // namespace pushcert
