#pragma once
// Human reports: one self-contained HTML page per part (the index of a library is
// reports/library_index.h).

#include <string>
#include <vector>

#include "analysis/case.h"
#include "analysis/controllability/controllability.h"
#include "analysis/controllability/point_contact.h"
#include "analysis/design/minimal_sets.h"
#include "analysis/stable_analysis.h"

namespace pushcert {

/// What pushcert-check said about one written certificate.
struct CheckerResult {
  std::string certificate_file;  ///< file name, relative to the report
  int exit_code = -1;            ///< 0: every claim established
  std::string message;           ///< its one-line verdict
};

/// The direction set of a contact set on the velocity sphere, as an equirectangular
/// map: longitude the direction of (vx, vy), latitude asin(w/|v|), so translations lie
/// on the equator, counterclockwise directions above and clockwise below. Each
/// contact's Stable cone is shaded in its colour, its extreme rays dotted, and the
/// witness directions of the verdicts marked. Doubles for drawing only; deterministic.
std::string direction_sphere_svg(const Case& c, const std::vector<ContactStable>& stable, const SetVerdicts& v);

/// A self-contained HTML page for one part: the part's data, a summary of the sets,
/// the minimal controllable and STLC sets; one figure with a panel per line contact (its
/// Stable region in the COR plane and its cone on the velocity sphere, drawn once per
/// page as shared SVG drawings that the set figures reference) and its extremal
/// directions in words; for every certified set each verdict in words with its exact
/// witness and the checker's result linking the certificate file (the certificate
/// itself when there is no checker result), and for sets of two or more contacts the
/// direction set on the sphere. `checks[i]` belongs to `sets[i]`; sets of point-type
/// contacts (Section 3.2) follow with their verdicts in words, `point_checks[i]`
/// belonging to `point_sets[i]`. Doubles for drawing only; deterministic. Size about
/// linear in the contacts and sets (docs/reports.md).
/// What a part report says beyond its verdicts.
struct PartReportOptions {
  /// `stable` holds each line contact's certified cone (with_certified_cones) and the
  /// page says so: its regions are the certified ones, Stable's cone included.
  bool certified_directions = false;
  /// The best-ranked minimal STLC set (as pushcert design ranks them: friction margin,
  /// then COF margin, then size) and its margins in words; marked in the overview and
  /// named in the summary. Empty: none is marked.
  std::vector<std::size_t> best_stlc;
  std::string best_stlc_margins;
};

std::string part_report_html(const Case& c, const std::vector<ContactStable>& stable,
                             const std::vector<SetVerdicts>& sets, const std::vector<CheckerResult>& checks,
                             const MinimalSets& minimal, const std::vector<PointSetVerdicts>& point_sets = {},
                             const std::vector<CheckerResult>& point_checks = {}, const PartReportOptions& options = {});

}  // namespace pushcert
