#pragma once
// Writer of case files, format v1 (docs/case-format.md): the inverse of case_reader.h
// for the fields a generated part uses.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "geometry/exact.h"
#include "geometry/slider.h"

namespace pushcert {

/// One contact of a case document: a line contact on a polygon edge by index, or a
/// segment on a hull edge given by its end points (case frame); with `point`, a point
/// contact at `from` (with `normal` when set) or, with `edge`, a point pusher anywhere
/// on that polygon edge; or, with `boundary`, a point pusher anywhere on the boundary
/// (the contact of a disk).
struct CaseDocumentContact {
  std::string id;
  std::optional<std::size_t> edge;  ///< polygon edge index; else `from`, `to`
  Vec2 from, to;
  bool point = false;               ///< {"type": "point"}: at `from`, or on `edge`
  std::optional<Vec2> normal{};     ///< a point contact's pusher normal
  bool boundary = false;            ///< {"type": "boundary"}; edge, from, to unused
};

/// The fields of a case file that a writer sets. Nothing is validated here: read the
/// text back with read_case to validate it.
struct CaseDocument {
  std::string name;
  std::string comment;                      ///< omitted when empty
  std::vector<Vec2> vertices;               ///< case frame (a polygon slider)
  std::optional<Circle> circle;             ///< a disk slider instead (vertices unused)
  std::optional<Vec2> center_of_friction;  ///< omitted: the area centroid
  /// Holes of the footprint: written as "support": {"polygon": vertices, "holes": ...}
  /// (the case format asks for the COF then). Empty: no support field.
  std::vector<std::vector<Vec2>> holes;
  Rational mu;
  std::vector<CaseDocumentContact> contacts;
};

/// A number of the case format as a JSON string: a terminating decimal ("12.34",
/// "-0.5", "7") when the denominator has no prime factors but 2 and 5, else the
/// fraction in lowest terms ("123/7"). Exact: the reader gives back the same rational.
std::string case_number_literal(const Rational& q);

/// The case file text: one member per line, vertices on one line, one contact per
/// line, numbers as case_number_literal strings (mu as its fraction). Deterministic:
/// equal documents give equal bytes. O(size of the document).
std::string case_document_json(const CaseDocument& doc);

/// A case file (format v1) holding exactly the values of a case's canonical text
/// (Case::canonical, docs/certificates.md): name, mu, the polygon or circle, the COF and
/// the support as given (or omitted where the canonical text says "default"), and every
/// contact in its given form; `comment` and `expected`, which the canonical text leaves
/// out, are not written. Reading the result gives back the same canonical text, so the
/// same fingerprint: the reader and this printer are each other's inverse on what a
/// certificate depends on. Throws std::invalid_argument if `canonical` is not such a
/// text. O(size of the text).
std::string case_json_from_canonical(const std::string& canonical);

}  // namespace pushcert
