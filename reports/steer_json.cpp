#include "reports/steer_json.h"

#include <cmath>

#include "reports/stable_json.h"

namespace pushcert {

double steer_degrees(double theta) {
  double d = std::fmod(theta * 180 / M_PI, 360.0);
  if (d > 180) d -= 360;
  if (d <= -180) d += 360;
  return d;
}

namespace {

nlohmann::ordered_json pose_json(const Pose& p) {
  return nlohmann::ordered_json::array({p.x, p.y, steer_degrees(p.theta)});
}

}  // namespace

nlohmann::ordered_json steer_json(const Case& c, const SetDirection (&directions)[2], const Pose& from,
                                  const std::vector<PushSegment>& plan, double landing_error) {
  nlohmann::ordered_json doc;
  doc["case"] = c.name;
  doc["directions"] = nlohmann::ordered_json::array();
  for (const SetDirection& x : directions)
    doc["directions"].push_back({{"contact", c.contacts[x.contact].id}, {"v", exact_json(x.v)}});
  doc["segments"] = nlohmann::ordered_json::array();
  Pose q = from;
  for (const PushSegment& s : plan) {
    const Pose next = integrate(q, s.v, s.t);
    doc["segments"].push_back({{"contact", c.contacts[directions[s.control].contact].id},
                               {"v", exact_json(s.v)},
                               {"t", s.t},
                               {"start", pose_json(q)},
                               {"end", pose_json(next)}});
    q = next;
  }
  doc["landing_error"] = landing_error;
  return doc;
}

}  // namespace pushcert
