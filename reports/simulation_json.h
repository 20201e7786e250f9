#pragma once
// The document of a simulated push (docs/simulate.md): what `pushcert simulate --json`
// prints and writes as simulate.json, and what the Python package returns.

#include <string>

#include <nlohmann/json.hpp>

#include "analysis/case.h"
#include "analysis/physics/push_simulation.h"
#include "geometry/exact.h"

namespace pushcert {

/// What was asked of the engine, exactly, for the document.
struct SimulationRequest {
  std::string contact;  ///< the line contact's id
  Vec3 direction;       ///< the pusher twist direction, slider frame
  Rational mu_support;
  Rational distance;    ///< case units, path of the faster contact end point
  std::string feet_source;  ///< "file F", "random:N seed S", "witness F"
};

/// The document: the request (exact numbers as strings; the feet in the case frame),
/// the verdict and its measures (doubles; lengths in case units, angles in radians),
/// the calibration, and the trajectory's frames (time, slider pose, pusher pose,
/// distance, slip, rotation, separation).
nlohmann::ordered_json simulation_document(const Case& c, const SimulationRequest& request,
                                           const PushSimulationOptions& options, const PushSimulation& result);

}  // namespace pushcert
