#include "reports/part_case.h"

namespace pushcert {

CaseDocument part_case_document(const DrawnPart& part, const std::string& name, const Rational& mu,
                                const std::string& comment) {
  CaseDocument doc;
  doc.name = name;
  doc.comment = comment;
  doc.mu = mu;
  if (part.disk) {
    doc.circle = part.disk;
    if (part.cof_mark) doc.center_of_friction = part.cof_mark;
    CaseDocumentContact c;
    c.id = "boundary";
    c.boundary = true;
    doc.contacts.push_back(c);
    return doc;
  }
  doc.vertices = part.outline;
  doc.center_of_friction = part.cof_mark ? *part.cof_mark : part.centroid;
  doc.holes = part.holes;
  for (const PartContact& pc : part.contacts) {
    CaseDocumentContact c;
    c.id = pc.id;
    c.edge = pc.edge;
    c.from = pc.from;
    c.to = pc.to;
    doc.contacts.push_back(c);
  }
  for (const PartPointContact& pc : part.point_contacts) {
    CaseDocumentContact c;
    c.id = pc.id;
    c.point = true;
    c.edge = pc.edge;
    c.from = pc.at;
    c.normal = pc.normal;
    doc.contacts.push_back(c);
  }
  return doc;
}

}  // namespace pushcert
