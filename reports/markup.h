#pragma once
// Text in XML and HTML documents (SVG figures, HTML reports): escaping, and the fixed
// number formats of the figures.

#include <string>

namespace pushcert {

/// Escapes text for XML/HTML character data and attribute values. Control characters
/// that XML 1.0 cannot carry at all are dropped rather than producing a broken document.
std::string markup_escape(const std::string& text);

/// A pixel coordinate for an SVG figure: two decimals, "-0.00" written "0.00", so that
/// equal drawings give equal bytes.
std::string svg_px(double v);

/// A pixel coordinate in whole units, for figures a few hundred pixels wide where a
/// fraction of a pixel is not visible (and costs bytes): rounded to the nearest
/// integer, ties to even; "-0" written "0". Deterministic.
std::string svg_whole(double v);

/// The stylesheet of the HTML reports (a part's report, a library's index), for one
/// <style> element: they look alike.
const char* report_stylesheet();

/// A value shown to the reader in a figure: four significant digits, "-0" written "0"
/// (the exact values are in the JSON beside it).
std::string display_number(double v);

}  // namespace pushcert
