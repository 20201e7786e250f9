#pragma once
// The overview figure of a part report: the part as it lies on the table, with every
// candidate contact drawn where it is, so that a reader sees which contact is which
// before reading any table.

#include <cstddef>
#include <string>
#include <vector>

#include "analysis/case.h"
#include "analysis/controllability/controllability.h"
#include "analysis/stable_analysis.h"
#include "reports/contact_alone.h"

namespace pushcert {

/// The overview of a polygon part, an SVG drawing in the slider frame (origin at the
/// COF, y up): the slider polygon and its holes (white), the support region when it
/// is not the polygon (dashed, or the legs as squares), the convex hull (dotted), the
/// COF; each line contact as a thick segment on its hull edge coloured by
/// contact_alone, point contacts as dots; `marked` (a set of contact indices, e.g. a
/// minimal STLC set) outlined in black, with `marked_caption` in the legend; `best` (e.g.
/// the best-ranked minimal STLC set of pushcert design) under a wider gold halo, with
/// `best_caption` (a contact in both shows both). Labels sit
/// on a ring around the part, turned along their radius and spread so that they do not
/// overlap, each joined to its contact by a leader line, so that they stay readable with
/// hundreds of contacts (the font shrinks, to no less than 7 px, when the ring is full).
/// Doubles for drawing only; deterministic. Returns "" for a disk slider.
std::string part_overview_svg(const Case& c, const std::vector<ContactStable>& stable,
                              const std::vector<SetVerdicts>& sets, const std::vector<std::size_t>& marked,
                              const std::string& marked_caption, const std::vector<std::size_t>& best = {},
                              const std::string& best_caption = "");

}  // namespace pushcert
