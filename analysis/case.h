#pragma once
// A pushing case: a slider, the pusher-slider friction coefficient and the candidate
// pushing contacts, all in the slider frame (origin at the COF). Readers in reports/
// build it from case files; nothing here does I/O.

#include <string>
#include <vector>

#include "geometry/contact.h"
#include "geometry/exact.h"
#include "geometry/slider.h"

namespace pushcert {

/// One candidate pushing contact of a case.
struct ContactSpec {
  enum class Type {
    kLine,       ///< a line contact on a convex-hull edge (Stable applies)
    kPoint,      ///< a point contact at a given point with a given normal
    kPointEdge,  ///< a point pusher anywhere on one polygon edge
    kBoundary,   ///< a point pusher anywhere on the boundary (Theorem 3)
  };
  std::string id;
  Type type = Type::kLine;
  LineContact line;    ///< valid when type == kLine (slider frame)
  PointContact point;  ///< valid when type == kPoint (slider frame)
  int edge = -1;       ///< valid when type == kPointEdge: the polygon edge index
  /// Whether this is one of the point-type contacts (kPoint, kPointEdge, kBoundary).
  bool is_point_type() const { return type != Type::kLine; }
};

/// A validated case.
struct Case {
  std::string name;
  std::string comment;  ///< what the case shows, free text (may be empty)
  Slider slider;
  Rational mu;          ///< pusher-slider friction coefficient, >= 0
  std::vector<ContactSpec> contacts;
  /// The canonical text of the case as given (docs/certificates.md) and its SHA-256,
  /// set by the reader: they tie certificates to their input.
  std::string canonical;
  std::string fingerprint;
};

}  // namespace pushcert
