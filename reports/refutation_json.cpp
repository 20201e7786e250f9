#include "reports/refutation_json.h"

#include "reports/stable_json.h"

namespace pushcert {

nlohmann::ordered_json refutation_document(const Case& c, const std::string& contact, const Vec3& v,
                                           const ProbeResult& r, bool in_stable, const CompositeFrictionCone& F) {
  nlohmann::ordered_json doc;
  doc["format"] = "pushcert-certificate-v1";
  doc["kind"] = "refutation";
  doc["case"] = c.name;
  doc["case_fingerprint"] = c.fingerprint;
  doc["verdict"] = r.refuted ? "refuted" : "not_refuted";
  doc["slack"] = r.slack;
  nlohmann::ordered_json pts = nlohmann::ordered_json::array(), ws = nlohmann::ordered_json::array();
  for (const PointMass& pm : r.witness) {
    pts.push_back(exact_json(pm.at));
    ws.push_back(exact_json(pm.weight));
  }
  doc["witness"] = {{"points", pts}, {"weights", ws}};
  doc["discrete_bound"] = r.discrete_bound;
  doc["contact"] = contact;
  doc["direction"] = exact_json(v);
  doc["in_stable"] = in_stable;
  if (r.facet) doc["violated_facet"] = exact_json(F.cone.halfspaces()[*r.facet]);
  doc["witness_source"] = r.source;
  doc["samples"] = r.sample_size;
  return doc;
}

}  // namespace pushcert
