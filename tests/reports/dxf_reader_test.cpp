#define BOOST_TEST_MODULE dxf_reader
#include <boost/test/unit_test.hpp>

// The DXF reader on drawings laid out as CAD programs write them
// (tests/reports/drawings/, R2000 with subclass markers and an R12 one): coordinates
// exactly as written, bulges as exact arcs, blocks inserted through nested transforms,
// units, and the refusals and skips with their reasons.

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "reports/dxf_reader.h"
#include "reports/rational_literal.h"
#include "tests/support/process.h"

using namespace pushcert;
namespace fs = std::filesystem;

namespace {

const fs::path kDrawings = fs::path(PUSHCERT_CASES_DIR) / ".." / "tests" / "reports" / "drawings";

ReadDrawing read(const std::string& name, DrawingReadOptions options = {}) {
  return read_dxf(pushcert::test::slurp(kDrawings / name), options);
}

Rational Q(const std::string& text) {
  std::string why;
  return *parse_rational_literal(text, &why);
}

// A minimal ASCII DXF around the given ENTITIES groups.
std::string dxf(const std::string& header, const std::string& entities) {
  return "  0\nSECTION\n  2\nHEADER\n" + header + "  0\nENDSEC\n  0\nSECTION\n  2\nENTITIES\n" + entities +
         "  0\nENDSEC\n  0\nEOF\n";
}

std::string line(const std::string& handle, const std::string& x0, const std::string& y0, const std::string& x1,
                  const std::string& y1, const std::string& layer = "PART") {
  return "  0\nLINE\n  5\n" + handle + "\n100\nAcDbEntity\n  8\n" + layer + "\n100\nAcDbLine\n 10\n" + x0 + "\n 20\n" + y0 +
         "\n 30\n0.0\n 11\n" + x1 + "\n 21\n" + y1 + "\n 31\n0.0\n";
}

}  // namespace

BOOST_AUTO_TEST_CASE(FourLinesAreReadWithTheirHandlesAndMillimetres) {
  const ReadDrawing d = read("rectangle_lines.dxf");
  BOOST_TEST(d.units == "mm");
  BOOST_REQUIRE(d.contents.pieces.size() == 4u);
  BOOST_TEST(d.contents.pieces[0].source.find("LINE 101 (line ") == 0u, d.contents.pieces[0].source);
  BOOST_TEST((d.contents.pieces[0].from == Vec2{Rational(40), Rational(20)}));
  BOOST_TEST(d.problems.empty());
  BOOST_TEST(d.skipped.empty());
}

// Decimals beyond a double's precision stay exact; "-0" is 0; exponents are read.
BOOST_AUTO_TEST_CASE(CoordinatesAreTheFilesDecimalsExactly) {
  const ReadDrawing d = read_dxf(dxf("", line("A1", "0.1000000000000000000001", "-0", "1.5E+01", " 2.25 ")), {});
  BOOST_REQUIRE(d.contents.pieces.size() == 1u);
  BOOST_TEST((d.contents.pieces[0].from == Vec2{Q("0.1000000000000000000001"), Rational(0)}));
  BOOST_TEST((d.contents.pieces[0].to == Vec2{Rational(15), Rational(9, 4)}));
}

// The slot's LWPOLYLINE: (30,0) to (30,10) with bulge 1 is a half circle about (30, 5),
// radius 5, counterclockwise; (0,10) to (0,0) with bulge 1 the other half circle.
BOOST_AUTO_TEST_CASE(BulgesBecomeArcsWithExactCentersAndEnds) {
  const ReadDrawing d = read("slot_bulges.dxf");
  BOOST_REQUIRE(d.contents.pieces.size() == 4u);
  const BoundaryPiece& a = d.contents.pieces[1];
  BOOST_TEST((a.kind == BoundaryPiece::Kind::kConicArc));
  BOOST_TEST((a.center == Vec2{Rational(30), Rational(5)}));
  BOOST_TEST((a.u == Vec2{Rational(0), Rational(-5)}));
  BOOST_TEST(sign(cross(a.u, a.v)) > 0);
  BOOST_TEST(a.t_to - a.t_from == 3.14159265358979323846, boost::test_tools::tolerance(1e-12));
  BOOST_TEST((d.contents.pieces[3].center == Vec2{Rational(0), Rational(5)}));
}

// R12: PAIR inserts TRIANGLE (0,0) (4,0) (0,3) as is and rotated by 180 degrees at
// (20, 10); the drawing inserts PAIR at (100, 50) scaled by 2: the second triangle's
// (4, 0) goes to 2 (20 - 4, 10 - 0) + (100, 50) = (132, 70).
BOOST_AUTO_TEST_CASE(NestedBlocksAreInsertedThroughTheirTransformsExactly) {
  const ReadDrawing d = read("nested_blocks_r12.dxf");
  BOOST_TEST(d.problems.empty());
  BOOST_REQUIRE(d.contents.pieces.size() == 6u);
  BOOST_TEST((d.contents.pieces[0].from == Vec2{Rational(100), Rational(50)}));
  BOOST_TEST((d.contents.pieces[1].from == Vec2{Rational(108), Rational(50)}));
  BOOST_TEST((d.contents.pieces[4].from == Vec2{Rational(132), Rational(70)}));
  BOOST_TEST(d.contents.piece_names[4] == "PAIR");
  BOOST_TEST(d.contents.pieces[4].source.find(" in block TRIANGLE via INSERT") != std::string::npos, d.contents.pieces[4].source);
}

// Inches converted to millimetres exactly (25.4 mm per inch); the contact layer's
// LINEs, the COF layer's POINT and TEXT labels land in their lists.
BOOST_AUTO_TEST_CASE(UnitsConvertExactlyAndLayersSortTheEntities) {
  DrawingReadOptions o;
  o.units = length_unit_named("mm");
  const ReadDrawing d = read("parts_with_holes.dxf", o);
  BOOST_TEST(d.units == "mm");
  BOOST_TEST(d.contents.contact_segments.size() == 2u);
  BOOST_REQUIRE(d.contents.cof_points.size() == 1u);
  BOOST_TEST((d.contents.cof_points[0].at == Vec2{Q("101.6"), Q("203.2")}));
  BOOST_TEST(d.contents.labels.size() == 2u);
  BOOST_TEST((d.contents.pieces[0].to == Vec2{Rational(254), Rational(0)}));
}

BOOST_AUTO_TEST_CASE(ABinaryDxfIsRefused) {
  BOOST_CHECK_EXCEPTION(read_dxf(std::string("AutoCAD Binary DXF\r\n\x1a", 21) + std::string(10, '\0'), {}),
                        DrawingReadError,
                        [](const DrawingReadError& e) { return e.reason().find("a binary DXF") == 0; });
}

BOOST_AUTO_TEST_CASE(AnUnknownUnitCodeIsRefusedWithItsLine) {
  BOOST_CHECK_EXCEPTION(read_dxf(dxf("  9\n$INSUNITS\n 70\n3\n", line("A", "0", "0", "1", "0")), {}), DrawingReadError,
                        [](const DrawingReadError& e) {
                          return e.line() == 8 && e.reason().find("unknown unit: $INSUNITS = 3") == 0;
                        });
}

BOOST_AUTO_TEST_CASE(AGroupCodeThatIsNoNumberIsRefusedWithItsLine) {
  BOOST_CHECK_EXCEPTION(read_dxf("  0\nSECTION\n  2\nENTITIES\nxyz\n1\n", {}), DrawingReadError,
                        [](const DrawingReadError& e) { return e.line() == 5; });
}

// 3-D entities and entities of other kinds are skipped, each with its reason; a LINE
// whose ends differ in z is 3-D; a number that is not a number is a problem naming the
// entity and the group.
BOOST_AUTO_TEST_CASE(ThreeDAndForeignEntitiesAreSkippedWithTheirReasons) {
  const std::string face = "  0\n3DFACE\n  5\nF1\n  8\n0\n 10\n0\n 20\n0\n 30\n0\n";
  const std::string hatch = "  0\nHATCH\n  5\nH1\n  8\n0\n";
  const std::string tilted = "  0\nLINE\n  5\nZ1\n  8\n0\n 10\n0\n 20\n0\n 30\n0\n 11\n1\n 21\n0\n 31\n5\n";
  const std::string bad = line("B1", "1,5", "0", "1", "0");
  const ReadDrawing d = read_dxf(dxf("", face + hatch + tilted + bad), {});
  BOOST_REQUIRE(d.skipped.size() == 3u);
  BOOST_TEST(d.skipped[0].find("3DFACE F1 (line ") == 0u);
  BOOST_TEST(d.skipped[0].find("a 3-D entity") != std::string::npos);
  BOOST_TEST(d.skipped[1].find("a HATCH is not part of an outline") != std::string::npos);
  BOOST_TEST(d.skipped[2].find("a 3-D line") != std::string::npos);
  BOOST_REQUIRE(d.problems.size() == 1u);
  BOOST_TEST(d.problems[0].source.find("LINE B1") == 0u);
  BOOST_TEST(d.problems[0].reason.find("'1,5' is not a number") != std::string::npos, d.problems[0].reason);
}

BOOST_AUTO_TEST_CASE(ASplineOfFitPointsOnlyIsAProblemAndAnArcOnTheContactLayerToo) {
  const std::string spline = "  0\nSPLINE\n  5\nS1\n  8\n0\n 71\n3\n 74\n2\n 11\n0\n 21\n0\n 11\n1\n 21\n1\n";
  const std::string arc = "  0\nARC\n  5\nA2\n  8\nCONTACTS\n 10\n0\n 20\n0\n 40\n1\n 50\n0\n 51\n90\n";
  const ReadDrawing d = read_dxf(dxf("", spline + arc), {});
  BOOST_REQUIRE(d.problems.size() == 2u);
  BOOST_TEST(d.problems[0].reason.find("fit points only") != std::string::npos);
  BOOST_TEST(d.problems[1].reason.find("a contact must be straight") == 0u);
}

// An ARC from 0 to 90 degrees has exact ends; from 0 to 30 it has not (cos 30 degrees
// is irrational), and its end is the nearest double, flagged inexact.
BOOST_AUTO_TEST_CASE(ArcEndsAreExactAtQuarterTurnsOnly) {
  const std::string a = "  0\nARC\n  5\nA1\n  8\n0\n 10\n1\n 20\n2\n 40\n3\n 50\n0\n 51\n90\n";
  const std::string b = "  0\nARC\n  5\nA2\n  8\n0\n 10\n1\n 20\n2\n 40\n3\n 50\n0\n 51\n30\n";
  const ReadDrawing d = read_dxf(dxf("", a + b), {});
  BOOST_REQUIRE(d.contents.pieces.size() == 2u);
  BOOST_TEST(d.contents.pieces[0].exact_ends);
  BOOST_TEST((d.contents.pieces[0].to == Vec2{Rational(1), Rational(5)}));
  BOOST_TEST(!d.contents.pieces[1].exact_ends);
}

// A layer pattern ending in '*' is a prefix; with an outline layer, entities on other
// layers are skipped with the reason, those on the contact layers are still contacts.
BOOST_AUTO_TEST_CASE(AnOutlineLayerKeepsOtherLayersOutAndPatternsArePrefixes) {
  DrawingReadOptions options;
  options.outline_layer = "PUSHCERT_PART_*";
  options.contact_layer = "PUSHCERT_CONTACT_*";
  const ReadDrawing d = read_dxf(dxf("", line("A1", "0", "0", "1", "0", "PUSHCERT_PART_OUTLINE") +
                                             line("A2", "0", "0", "1", "0", "PUSHCERT_CONTACT_STLC") +
                                             line("A3", "5", "5", "6", "5", "PUSHCERT_LABELS")),
                                 options);
  BOOST_TEST(d.contents.pieces.size() == 1u);
  BOOST_TEST(d.contents.contact_segments.size() == 1u);
  BOOST_REQUIRE(d.skipped.size() == 1u);
  BOOST_TEST(d.skipped[0].find("on layer PUSHCERT_LABELS, not an outline layer (PUSHCERT_PART_*)") != std::string::npos,
             d.skipped[0]);
  BOOST_TEST(layer_matches("pushcert_contact_stable", "PUSHCERT_CONTACT_*"));
  BOOST_TEST(!layer_matches("PUSHCERT_CONTACT", "PUSHCERT_CONTACT_*"));
  BOOST_TEST(!layer_matches("CONTACTS2", "CONTACTS"));
}

// dxflib, among other writers, starts a file with a comment (group 999).
BOOST_AUTO_TEST_CASE(ACommentBeforeTheFirstSectionIsSkipped) {
  const ReadDrawing d = read_dxf("999\ndxflib 3.26.4.0\n" + dxf("", line("A1", "0", "0", "1", "0")), {});
  BOOST_TEST(d.contents.pieces.size() == 1u);
}

// Angles and ellipse parameters at any size: an ARC's degrees are reduced exactly (10^400
// is 280 mod 360: the arc from 280 degrees round to 0, 80 degrees long); an ELLIPSE parameter beyond doubles is a problem of
// its entity; a sweep a hair over a full turn, as files round 2 pi, is a full ellipse.
BOOST_AUTO_TEST_CASE(HugeAnglesAreReducedAndParametersBeyondDoublesRefused) {
  const std::string huge = "1" + std::string(400, '0');
  const std::string arc = "  0\nARC\n  5\nA1\n  8\n0\n 10\n0\n 20\n0\n 40\n1\n 50\n" + huge + "\n 51\n0\n";
  const std::string bad = "  0\nELLIPSE\n  5\nE1\n  8\n0\n 10\n0\n 20\n0\n 11\n2\n 21\n0\n 40\n0.5\n 41\n1e400\n 42\n1\n";
  const std::string full =
      "  0\nELLIPSE\n  5\nE2\n  8\n0\n 10\n0\n 20\n0\n 11\n2\n 21\n0\n 40\n0.5\n 41\n0\n 42\n6.28318530718\n";
  const ReadDrawing d = read_dxf(dxf("", arc + bad + full), {});
  BOOST_REQUIRE(d.problems.size() == 1u);
  BOOST_TEST(d.problems[0].source.find("E1") != std::string::npos, d.problems[0].source);
  BOOST_TEST(d.problems[0].reason.find("out of the range of doubles") != std::string::npos, d.problems[0].reason);
  BOOST_REQUIRE(d.contents.pieces.size() == 2u);
  const BoundaryPiece& a = d.contents.pieces[0];
  BOOST_TEST((a.to == Vec2{Rational(1), Rational(0)}));
  BOOST_TEST(to_double(a.from.x) == std::cos(280 * 3.14159265358979323846 / 180), boost::test_tools::tolerance(1e-15));
  BOOST_TEST(a.t_to - a.t_from == 80 * 3.14159265358979323846 / 180, boost::test_tools::tolerance(1e-12));
  const BoundaryPiece& e = d.contents.pieces[1];
  BOOST_TEST((e.from == e.to));
  BOOST_TEST(e.t_to - e.t_from == 2 * 3.14159265358979323846, boost::test_tools::tolerance(1e-12));
}
