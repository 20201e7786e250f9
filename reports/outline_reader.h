#pragma once
// Reader of outline point lists (.csv, .txt, .xy) for `pushcert import`.

#include <string>

#include "reports/read_drawing.h"

namespace pushcert {

/// Reads an outline point list: one point per line, "x y" or "x,y" (tabs and
/// semicolons separate too), an optional third column (ignored), blank lines and lines
/// starting with '#' skipped, and one optional header line (the first line that is not
/// numbers). The points are the vertices of one closed outline in order; a last point
/// equal to the first (exactly, as rationals: "-0" equals "0") closes it and is
/// dropped, and a point equal to the one before it is dropped. Coordinates are read
/// from their text exactly. Throws DrawingReadError naming the line for a line that is
/// not two or three numbers, or fewer than three points. O(size of the text).
ReadDrawing read_outline_points(const std::string& text, const DrawingReadOptions& options);

}  // namespace pushcert
