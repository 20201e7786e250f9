#pragma once
// Reader of ASCII DXF drawings (R12 / AC1009 to current versions) for `pushcert import`.
//
// Written by hand over the group-code pairs rather than with libdxflib, because
// dxflib hands coordinates over as doubles: here every coordinate is read from its
// token text straight into an exact rational, so a vertex written "0.1" is exactly 1/10
// in the case (docs/import.md).

#include <string>

#include "reports/read_drawing.h"

namespace pushcert {

/// Reads the text of an ASCII DXF file: LINE, LWPOLYLINE (bulges), POLYLINE/VERTEX
/// (2-D; closed by flag or by coincident ends), ARC, CIRCLE, ELLIPSE (full and
/// partial), SPLINE (control points, knots, weights), INSERT of blocks (scale,
/// rotation, mirroring by the extrusion (0, 0, -1), nested), POINT on the COF layer,
/// TEXT and MTEXT (labels); segments on the contact layer are contacts. Units from
/// $INSUNITS. Entities of other kinds, 3-D ones and paper-space ones are skipped with
/// the reason. Throws DrawingReadError for a binary DXF, a file that is not DXF, a
/// malformed group code or an unknown $INSUNITS; a malformed entity is a problem
/// naming its handle and line. O(size of the text) plus the pieces' conversions.
ReadDrawing read_dxf(const std::string& text, const DrawingReadOptions& options);

}  // namespace pushcert
