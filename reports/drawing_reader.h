#pragma once
// The drawing readers behind one call: the format from the file's content and name.

#include <string>

#include "reports/read_drawing.h"

namespace pushcert {

/// The formats `pushcert import` reads.
enum class DrawingFormat { kDxf, kSvg, kOutline };

/// The format of a file from its first bytes (a DXF starts with a group code 0 and
/// SECTION, or "AutoCAD Binary DXF"; an SVG with '<' after blanks and a byte order
/// mark), else from its extension (.dxf, .svg, .csv/.txt/.xy). Nullopt when neither
/// tells.
std::optional<DrawingFormat> drawing_format(const std::string& file_name, const std::string& text);

/// Reads `text` in `format` (read_dxf, read_svg or read_outline_points).
ReadDrawing read_drawing(DrawingFormat format, const std::string& text, const DrawingReadOptions& options);

}  // namespace pushcert
