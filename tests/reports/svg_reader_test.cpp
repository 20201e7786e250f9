#define BOOST_TEST_MODULE svg_reader
#include <boost/test/unit_test.hpp>

// The SVG reader: a path of relative commands and arcs inside a translated group, a
// polygon under nested transforms, a contact layer, units from width and viewBox, the
// y axis turned up, and malformed input refused with its line.

#include <filesystem>

#include "reports/svg_reader.h"
#include "tests/support/process.h"

using namespace pushcert;
namespace fs = std::filesystem;

namespace {

const fs::path kDrawings = fs::path(PUSHCERT_CASES_DIR) / ".." / "tests" / "reports" / "drawings";

Vec2 P(long x, long y) { return {Rational(x), Rational(y)}; }

std::string svg(const std::string& attrs, const std::string& body) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" " + attrs + ">\n" + body + "\n</svg>\n";
}

}  // namespace

// The tab: M 0,0 h 30 v 10 a 5 5 0 0 1 -5 5 h -20 a 5 5 0 0 1 -5 -5 z, translated by
// (10, 5), y turned up: corners (10,-5) (40,-5) (40,-15), the arc to (35,-20) about
// (35,-15), the bottom to (15,-20), the arc to (10,-15) about (15,-15), back up.
BOOST_AUTO_TEST_CASE(ARelativePathWithArcsInATranslatedGroupIsReadExactly) {
  const ReadDrawing d = read_svg(pushcert::test::slurp(kDrawings / "tab_relative.svg"), {});
  BOOST_TEST(d.units == "mm");
  BOOST_TEST(d.problems.empty());
  const std::vector<BoundaryPiece>& p = d.contents.pieces;
  BOOST_REQUIRE(p.size() == 10u);  // 6 of the path, 1 circle, 3 of the polygon
  BOOST_TEST((p[0].from == P(10, -5) && p[0].to == P(40, -5)));
  BOOST_TEST((p[1].to == P(40, -15)));
  BOOST_TEST((p[2].kind == BoundaryPiece::Kind::kConicArc));
  BOOST_TEST((p[2].from == P(40, -15) && p[2].to == P(35, -20)));
  BOOST_TEST((p[2].center == P(35, -15)));
  BOOST_TEST((p[4].center == P(15, -15)));
  BOOST_TEST((p[5].from == P(10, -15) && p[5].to == P(10, -5)));
  BOOST_TEST(d.contents.piece_names[0] == "tab");
  // The hole: a circle of radius 2.5 about (25, -12.5).
  BOOST_TEST((p[6].center == Vec2{Rational(25), Rational(-25, 2)}));
  // The wedge: points 0,0 10,0 0,-7.5 scaled by 2 then moved by (60, 40): (60,-40) (80,-40) (60,-25).
  BOOST_TEST((p[8].from == P(80, -40) && p[8].to == P(60, -25)));
  BOOST_REQUIRE(d.contents.contact_segments.size() == 1u);
  BOOST_TEST(d.contents.contact_segments[0].default_id == "wedge-base");
}

// 210mm over a viewBox 420 wide: a user unit is 1/2 mm; --units cm converts exactly.
BOOST_AUTO_TEST_CASE(WidthAndViewBoxGiveTheUnitsAndUnitsConvertExactly) {
  const std::string s = svg("width=\"210mm\" height=\"100mm\" viewBox=\"0 0 420 200\"",
                            "<polygon points=\"0,0 100,0 100,50\"/>");
  const ReadDrawing mm = read_svg(s, {});
  BOOST_TEST(mm.units == "mm");
  BOOST_TEST((mm.contents.pieces[0].to == P(50, 0)));
  DrawingReadOptions o;
  o.units = length_unit_named("cm");
  const ReadDrawing cm = read_svg(s, o);
  BOOST_TEST(cm.units == "cm");
  BOOST_TEST((cm.contents.pieces[1].to == Vec2{Rational(5), Rational(-5, 2)}));
}

// Cubic and smooth cubic segments, quadratic and smooth quadratic, relative: control
// points reflected exactly.
BOOST_AUTO_TEST_CASE(BezierCommandsKeepTheirControlPointsAndReflections) {
  const ReadDrawing d = read_svg(svg("", "<path d=\"M0 0 c 1 1 3 1 4 0 s 3 -1 4 0 q 2 -2 4 0 t 4 0 Z\"/>"), {});
  BOOST_TEST(d.problems.empty());
  const std::vector<BoundaryPiece>& p = d.contents.pieces;
  BOOST_REQUIRE(p.size() == 5u);
  BOOST_TEST((p[0].control[2] == P(3, -1)));  // y turned up
  BOOST_TEST((p[1].control[1] == P(5, 1)));   // (4,0) + ((4,0) - (3,1)), turned up
  BOOST_TEST((p[3].control[1] == P(14, -2)));  // (12,0) + ((12,0) - (10,-2)), turned up
  BOOST_TEST((p[4].kind == BoundaryPiece::Kind::kSegment));
}

BOOST_AUTO_TEST_CASE(MalformedXmlIsRefusedWithItsLine) {
  BOOST_CHECK_EXCEPTION(read_svg("<svg>\n<path d=\"M 0 0\">\n</svg>\n", {}), DrawingReadError,
                        [](const DrawingReadError& e) { return e.reason().find("malformed XML") == 0 && e.line() >= 2; });
  BOOST_CHECK_EXCEPTION(read_svg("<html/>", {}), DrawingReadError,
                        [](const DrawingReadError& e) { return e.reason() == "the root element is not <svg>"; });
}

BOOST_AUTO_TEST_CASE(ABadElementIsAProblemNamingItsIdAndLine) {
  const ReadDrawing d = read_svg(svg("", "<path id=\"p1\" d=\"M 0 0 L 1 x\"/>\n<image id=\"i\"/>"), {});
  BOOST_REQUIRE(d.problems.size() == 1u);
  BOOST_TEST(d.problems[0].source == "<path id=\"p1\"> (line 2)");
  BOOST_REQUIRE(d.skipped.size() == 1u);
  BOOST_TEST(d.skipped[0].find("<image id=\"i\"> (line 3): a <image> is not part of an outline") == 0u, d.skipped[0]);
}

// Numbers at the limits of doubles (found by the fuzzer: an arc whose center overflows)
// are a problem of their element, never a crash; a rotation or skew by a huge angle is
// reduced exactly first and stays finite.
BOOST_AUTO_TEST_CASE(NumbersBeyondDoublesAreAProblemOfTheirElement) {
  const ReadDrawing d = read_svg(svg("", "<path id=\"a\" d=\"M 0 0 A 1e300 1e300 0 0 1 1e300 -1e300 z\"/>\n"
                                         "<path id=\"b\" d=\"M 0 0 A 1 1 0 0 1 1e308 1e308 z\"/>\n"
                                         "<g transform=\"rotate(1e400) skewX(1e400)\"><path id=\"c\" d=\"M 0 0 L 1 0 L 0 1 z\"/></g>"),
                                 {});
  for (const DrawingProblem& p : d.problems)
    BOOST_TEST((p.source.find("id=\"a\"") != std::string::npos || p.source.find("id=\"b\"") != std::string::npos), p.source);
  BOOST_TEST(d.problems.size() >= 1u);
  std::size_t from_c = 0;
  for (const BoundaryPiece& p : d.contents.pieces) from_c += p.source.find("id=\"c\"") != std::string::npos;
  BOOST_TEST(from_c == 3u);
}
