#pragma once
// What the drawing readers (DXF, SVG, outline point lists) return: the drawing's pieces
// for the assembly of parts (geometry/drawing_assembly.h), in the output units, with
// what was skipped and why.

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/drawing_assembly.h"
#include "reports/length_unit.h"

namespace pushcert {

/// A drawing file that cannot be read at all (malformed, binary DXF, an unknown unit):
/// `line` is the file's line (0: the file as a whole), `reason` says why.
class DrawingReadError : public std::runtime_error {
 public:
  DrawingReadError(std::size_t line, const std::string& reason);
  std::size_t line() const { return line_; }
  const std::string& reason() const { return reason_; }

 private:
  std::size_t line_;
  std::string reason_;
};

/// How to read a drawing.
struct DrawingReadOptions {
  /// Output units: with a drawing that states its units, coordinates are converted to
  /// these exactly; a drawing without units is taken to be in these. Nullopt: the
  /// drawing's own units (or none).
  std::optional<LengthUnit> units;
  /// The layer (DXF) or group (SVG id or label) whose segments are fixture contacts, and
  /// the one whose points are centers of friction. Layer patterns (layer_matches).
  std::string contact_layer = "CONTACTS";
  std::string cof_layer = "COF";
  /// DXF only: the layer whose POINTs are point contacts (Section 3.2) and whose LINEs
  /// along a whole outline edge are point pushers anywhere on that edge, and the layer
  /// whose LINEs give a point contact's pusher normal (from the point, into the part;
  /// needed at a vertex). Layer patterns.
  std::string point_contact_layer = "POINT_CONTACTS";
  std::string point_normal_layer = "POINT_NORMALS";
  /// The layers (groups) whose entities are the outlines (and the parts' names); empty:
  /// every layer. With a pattern, entities on layers that match none of the
  /// patterns are skipped, so a drawing's annotation layers (or the regions of a DXF
  /// that `pushcert certify --dxf` wrote) stay out of the parts. A layer pattern.
  std::string outline_layer;
};

/// The drawing as read.
struct ReadDrawing {
  DrawingContents contents;
  /// The units of the coordinates in `contents` ("" when neither the drawing nor the
  /// options say).
  std::string units;
  /// Entities read into `contents` (outline pieces, contacts, marks, labels).
  std::size_t entities_read = 0;
  /// Entities not read, each with why ("3DFACE 2B (line 410): a 3-D entity").
  std::vector<std::string> skipped;
  /// Entities that are bad input (a refused entity: a fit-point spline, a curve on the
  /// contact layer): each a problem for the import.
  std::vector<DrawingProblem> problems;
};

/// Lower-case copy of an ASCII string, for names compared without regard to case.
std::string ascii_lower(std::string s);

/// Whether a layer (group) name matches a layer pattern: equal without regard to case,
/// or, for a pattern ending in '*', starting with what precedes the '*' (without regard
/// to case). '*' is no character of a DXF layer name, so no name is ambiguous.
bool layer_matches(const std::string& layer, const std::string& pattern);

}  // namespace pushcert
