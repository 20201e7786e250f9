#pragma once
// A part assembled from a drawing as a case document (format v1).

#include <string>

#include "geometry/drawing_assembly.h"
#include "reports/case_writer.h"

namespace pushcert {

/// The case document of `part`: its outline as the slider polygon (a disk as a circle
/// slider with one `boundary` contact), its holes as the support polygon's holes, the center of friction from its COF mark or
/// else the area centroid of the footprint with the holes removed (written out, since
/// the case format's default is the centroid of the outline alone), and its line
/// contacts (by edge index where a contact is one whole outline edge). Exact; O(size).
CaseDocument part_case_document(const DrawnPart& part, const std::string& name, const Rational& mu,
                                const std::string& comment);

}  // namespace pushcert
