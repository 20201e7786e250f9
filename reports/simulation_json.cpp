#include "reports/simulation_json.h"

#include "reports/stable_json.h"

namespace pushcert {

namespace {

nlohmann::ordered_json series(const Eigen::VectorXd& x) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < x.size(); ++i) out.push_back(x[i]);
  return out;
}

nlohmann::ordered_json rows(const Eigen::MatrixX3d& m) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) out.push_back({m(i, 0), m(i, 1), m(i, 2)});
  return out;
}

}  // namespace

nlohmann::ordered_json simulation_document(const Case& c, const SimulationRequest& request,
                                           const PushSimulationOptions& options, const PushSimulation& r) {
  nlohmann::ordered_json doc;
  doc["format"] = "pushcert-simulation-v1";
  doc["engine"] = engine_version();
  doc["case"] = c.name;
  doc["case_fingerprint"] = c.fingerprint;
  doc["contact"] = request.contact;
  doc["direction"] = exact_json(request.direction);
  doc["mu"] = exact_json(c.mu);
  doc["mu_support"] = exact_json(request.mu_support);
  doc["distance"] = exact_json(request.distance);
  doc["feet_source"] = request.feet_source;
  nlohmann::ordered_json feet = nlohmann::ordered_json::array();
  for (const PointMass& f : r.feet) {
    const Vec2 p = f.at + c.slider.cof_case();
    feet.push_back({exact_json(p.x), exact_json(p.y), exact_json(f.weight)});
  }
  doc["feet"] = feet;
  doc["stuck"] = r.stuck;
  doc["max_slip"] = r.max_slip;
  doc["max_rotation"] = r.max_rotation;
  doc["max_separation"] = r.max_separation;
  doc["max_drift"] = r.max_drift;
  doc["tolerance"] = r.tolerance;
  doc["inertia_ratio"] = r.inertia_ratio;
  doc["dt"] = options.time_step;
  doc["steps"] = r.steps;
  doc["duration"] = r.duration;
  doc["velocity_iterations"] = options.velocity_iterations;
  doc["position_iterations"] = options.position_iterations;
  doc["foot_mass_fraction"] = options.foot_mass_fraction;
  doc["foot_mass_by_load"] = options.foot_mass_by_load;
  doc["speed"] = options.speed;
  doc["ramp_time"] = options.ramp_time;
  doc["slider_size"] = options.slider_size;
  doc["scale"] = r.scale;
  doc["stuck_tolerance_m"] = options.stuck_tolerance;
  const PushTrajectory& t = r.trajectory;
  doc["trajectory"] = {{"time", series(t.time)},           {"slider_pose", rows(t.slider_pose)},
                       {"pusher_pose", rows(t.pusher_pose)}, {"distance", series(t.distance)},
                       {"slip", series(t.slip)},            {"rotation", series(t.rotation)},
                       {"separation", series(t.separation)}};
  return doc;
}

}  // namespace pushcert
