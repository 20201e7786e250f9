#include "reports/certify_document.h"

#include <algorithm>

#include "analysis/controllability/verdict_pipeline.h"
#include "reports/case_reader.h"
#include "reports/certificate_json.h"

namespace pushcert {

CertifySets choose_certify_sets(const Case& c, const CertifySetsRequest& request, std::vector<std::string>* notes) {
  std::vector<std::size_t> lines, points;
  for (std::size_t i = 0; i < c.contacts.size(); ++i) (c.contacts[i].is_point_type() ? points : lines).push_back(i);
  const bool bounded = c.slider.support().kind != SupportRegion::Kind::kPoints;
  CertifySets sets;
  if (request.ids) {
    std::vector<std::size_t> set;
    for (const std::string& id : *request.ids) {
      auto it = std::find_if(c.contacts.begin(), c.contacts.end(), [&](const ContactSpec& s) { return s.id == id; });
      if (it == c.contacts.end()) throw CaseError(request.ids_name, "no contact with id \"" + id + "\"");
      const std::size_t index = static_cast<std::size_t>(it - c.contacts.begin());
      if (std::find(set.begin(), set.end(), index) != set.end())
        throw CaseError(request.ids_name, "contact \"" + id + "\" is listed twice");
      set.push_back(index);
    }
    if (set.empty()) throw CaseError(request.ids_name, "no contact ids given");
    std::sort(set.begin(), set.end());
    const bool any_point = std::any_of(set.begin(), set.end(), [&](std::size_t i) { return c.contacts[i].is_point_type(); });
    const bool any_line = std::any_of(set.begin(), set.end(), [&](std::size_t i) { return !c.contacts[i].is_point_type(); });
    if (any_point && any_line)
      throw CaseError(request.ids_name,
                      "mixes line contacts (stable pushes) with point contacts (point pushing); certify them as "
                      "separate sets");
    if (any_point && !bounded)
      throw CaseError(request.ids_name,
                      "point-contact verdicts assume a bounded support distribution (Prop. 5); this case's support "
                      "is a set of points");
    (any_point ? sets.point : sets.line).push_back(set);
    return sets;
  }
  if (lines.empty() && (points.empty() || !bounded))
    throw CaseError("contacts", "the case has no contact set to certify");
  if (!bounded && !points.empty())
    notes->push_back(
        "point contacts skipped: their verdicts assume a bounded support distribution (Prop. 5) and the support is "
        "a set of points");
  if (request.all) {
    for (const std::vector<std::size_t>* items : {&lines, &points})
      if (items->size() > kMaxAllSubsetContacts)
        throw CaseError(request.all_name, std::to_string(items->size()) +
                                              " contacts of one kind give too many subsets (at most " +
                                              std::to_string(kMaxAllSubsetContacts) + "); use " + request.ids_hint);
    sets.line = nonempty_subsets(lines);
    if (bounded) sets.point = nonempty_subsets(points);
    return sets;
  }
  for (std::size_t i : lines) sets.line.push_back({i});
  if (lines.size() > 1) sets.line.push_back(lines);
  if (bounded) {
    for (std::size_t i : points) sets.point.push_back({i});
    if (points.size() > 1) sets.point.push_back(points);
  }
  return sets;
}

nlohmann::ordered_json certify_document(const Case& c, const std::vector<ContactStable>& stable,
                                        const std::vector<SetVerdicts>& verdicts,
                                        const std::vector<PointSetVerdicts>& point_verdicts) {
  nlohmann::ordered_json doc;
  doc["case"] = c.name;
  doc["case_fingerprint"] = c.fingerprint;
  doc["theorem6"] = theorem6_json(c);
  doc["sets"] = nlohmann::ordered_json::array();
  for (const SetVerdicts& v : verdicts) doc["sets"].push_back(set_verdicts_json(c, stable, v));
  doc["point_sets"] = nlohmann::ordered_json::array();
  for (const PointSetVerdicts& v : point_verdicts) doc["point_sets"].push_back(point_set_verdicts_json(c, v));
  return doc;
}

}  // namespace pushcert
