#pragma once
// Text in XML and HTML documents (SVG figures, HTML reports).

#include <string>

namespace pushcert {

/// Escapes text for XML/HTML character data and attribute values. Control characters
/// that XML 1.0 cannot carry at all are dropped rather than producing a broken document.
std::string markup_escape(const std::string& text);

}  // namespace pushcert
