#pragma once
// One drawing file imported as case files: read, assembled into parts, each part a case
// document read back by the case reader. The command line writes what this returns.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "geometry/drawing_assembly.h"
#include "reports/drawing_reader.h"
#include "reports/read_drawing.h"

namespace pushcert {

/// Options of an import. Tolerances are in the output units; nullopt: the defaults,
/// relative to the drawing's size s (the larger side of the bounding box of all its
/// pieces): gaps up to s / 10^6 are closed, curves flattened within s / 1000.
struct ImportOptions {
  DrawingReadOptions read;
  Rational mu;
  std::optional<Rational> tolerance;
  std::optional<Rational> chord_tolerance;
};

/// One part imported: its case file's name (without folder) and text.
struct ImportedPart {
  std::string file_name;  ///< "<stem>-<k>.json" or "<name from the drawing>.json"
  std::string name;       ///< the case's name
  std::string text;       ///< the case file, read back by read_case without error
  std::string source;     ///< the drawing entity it starts at
  std::size_t vertices = 0, holes = 0, contacts = 0, curves = 0;
  /// Qualifying line contacts left out beyond the case format's limit (the shortest).
  std::size_t contacts_dropped = 0;
  bool disk = false, designer_contacts = false, cof_from_drawing = false;
};

/// What importing one drawing gave.
struct DrawingImport {
  DrawingFormat format = DrawingFormat::kDxf;
  std::string units;
  Rational tolerance, chord_tolerance;  ///< as used
  std::vector<ImportedPart> parts;      ///< the good parts, in the assembly's order
  std::vector<ClosedGap> gaps;
  std::vector<std::string> gap_sources;  ///< per gap: "A and B"
  std::vector<std::string> skipped;
  std::vector<DrawingProblem> problems;  ///< reading, assembly and case-check problems
  std::size_t entities_read = 0;
};

/// Imports the drawing `text` of file `file_name` (its stem names the parts). Parts
/// with a problem are left out and listed; the rest are returned. Throws
/// DrawingReadError when the file cannot be read at all (unknown format, malformed,
/// binary DXF, unknown unit, no outline at all), std::invalid_argument for a bad
/// option (a tolerance that is not positive). Deterministic. O(size of the drawing)
/// plus the assembly's cost (assemble_parts) and one read_case per part.
DrawingImport import_drawing(const std::string& file_name, const std::string& text, const ImportOptions& options);

}  // namespace pushcert
