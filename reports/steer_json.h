#pragma once
// The `pushcert steer --json` document (docs/cli.md).

#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/case.h"
#include "analysis/controllability/controllability.h"
#include "analysis/controllability/steering.h"
#include "analysis/pose.h"

namespace pushcert {

/// Theta in degrees, wrapped to (-180, 180] by fmod (the steer output's convention).
double steer_degrees(double theta);

/// {"case", "directions": [{"contact", "v"}] (the two directions of the controllability
/// witness), "segments": [{"contact", "v", "t", "start", "end"}], "landing_error"}: the
/// push sequence `plan` (controls index `directions`) integrated from `from`; poses are
/// [x, y, theta_deg], world frame.
nlohmann::ordered_json steer_json(const Case& c, const SetDirection (&directions)[2], const Pose& from,
                                  const std::vector<PushSegment>& plan, double landing_error);

}  // namespace pushcert
