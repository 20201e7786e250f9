#pragma once
// Reader of SVG drawings for `pushcert import`. The XML is parsed by pugixml, which
// keeps every attribute as its text, so each coordinate is read from the file's own
// decimal into an exact rational; the path grammar, shapes and transforms are read here.

#include <string>

#include "reports/read_drawing.h"

namespace pushcert {

/// Reads the text of an SVG file: <path> (M L H V C S Q T A Z, absolute and relative),
/// <polygon>, <polyline>, <line>, <rect> (rounded corners too), <circle>, <ellipse>,
/// nested transform attributes (matrix, translate, scale, rotate, skewX, skewY) and
/// <text> (labels). A <g> whose id or inkscape:label is the contact layer holds contact
/// segments, the COF layer holds centers of friction (<circle> centers). Units from the
/// root's width/height and viewBox (mm, cm, in, pt, pc, px; unitless: user units). The
/// y axis is turned to point up (y -> -y) so that parts keep their handedness as seen.
/// Elements inside <defs>, <symbol>, <clipPath>, <mask>, <pattern>, <marker> and
/// unsupported elements are skipped with the reason. Throws DrawingReadError for
/// malformed XML, a root that is not <svg> or an unknown unit; a malformed element is a
/// problem naming its id and line. O(size of the text).
ReadDrawing read_svg(const std::string& text, const DrawingReadOptions& options);

}  // namespace pushcert
