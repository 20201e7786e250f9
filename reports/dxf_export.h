#pragma once
// A case and what certify or design found, as a DXF drawing (AC1015, written with
// dxflib) that opens in a CAD program and that `pushcert import` reads back: the
// outline and holes, every line contact on the layer of its verdict alone with its id
// as a TEXT on it, the chosen contact sets, and each contact's rotation-center regions
// clipped to a window, in a panel beside the part (docs/export.md).

#include <cstddef>
#include <string>
#include <vector>

#include "analysis/case.h"
#include "analysis/stable_analysis.h"
#include "reports/contact_alone.h"

namespace pushcert {

/// The layers of an export, their names stable (docs/export.md lists them with their
/// colours): what import reads back first, then what it is told to skip.
inline constexpr const char* kDxfOutlineLayer = "PUSHCERT_PART_OUTLINE";
inline constexpr const char* kDxfHolesLayer = "PUSHCERT_PART_HOLES";
inline constexpr const char* kDxfCofLayer = "PUSHCERT_COF";
/// The prefix of the contact layers, one per ContactAlone class: ..._STLC,
/// ..._CONTROLLABLE, ..._STABLE, ..._NO_DIRECTION, ..._NOT_CERTIFIED.
inline constexpr const char* kDxfContactLayerPrefix = "PUSHCERT_CONTACT_";

/// The contact layer of a class ("PUSHCERT_CONTACT_STLC", ...).
std::string dxf_contact_layer(ContactAlone a);

/// What an export shows besides the case's own geometry. Vectors indexed as
/// Case::contacts (or empty).
struct DxfExportContent {
  /// Stable's results per contact (analyze_stable): the regions drawn on the
  /// PUSHCERT_STABLE_CCW / _CW layers, and the windows they are clipped to.
  std::vector<ContactStable> stable;
  /// Certified regions (with_certified_cones), drawn on PUSHCERT_CERTIFIED_CCW / _CW in
  /// the same windows; empty: none.
  std::vector<ContactStable> certified;
  /// The class of each line contact alone (contact_alone), its layer.
  std::vector<ContactAlone> alone;
  /// The chosen minimal STLC set (contact indices), on PUSHCERT_MINIMAL_STLC_SET, and
  /// what it is ("first minimal STLC set", ...); empty: none.
  std::vector<std::size_t> minimal_stlc_set;
  std::string minimal_stlc_caption;
  /// The design's best-ranked set, on PUSHCERT_BEST_SET; empty: none.
  std::vector<std::size_t> best_set;
  std::string best_set_caption;
  /// The drawing's units ("mm", "in", ...; "" unknown): $INSUNITS.
  std::string units;
};

/// The DXF and what writing it found.
struct DxfExport {
  std::string text;  ///< the DXF file
  /// Coordinates of the case written (outline, holes, contact ends, COF, circle), and
  /// how many of them are no terminating decimal (denominator not 2^a 5^b) and were
  /// written rounded to 17 significant digits. The others are the case's exact numbers.
  std::size_t coordinates = 0, rounded = 0;
  std::size_t regions = 0;  ///< closed polylines of rotation-center regions written
};

/// Writes the export of `c` (case frame: every slider-frame point plus the COF, so the
/// outline has the case file's coordinates). The regions of contact k are drawn in
/// panel k, translated to the right of the part by a documented offset (its window's
/// lower left corner at (x_k, part's ymin)). Deterministic: the same input gives the
/// same bytes. O(size of the case) plus the clipping, O(h^2) per region.
DxfExport dxf_export(const Case& c, const DxfExportContent& content);

/// A number as the DXF text of its value: a terminating decimal exactly ("12.345");
/// otherwise the nearest decimal of 17 significant digits, counted in *rounded.
std::string dxf_number(const Rational& q, std::size_t* rounded);

}  // namespace pushcert
