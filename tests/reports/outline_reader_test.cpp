#define BOOST_TEST_MODULE outline_reader
#include <boost/test/unit_test.hpp>

// Outline point lists: "x y" or "x,y", a header, a third column, and a first and last
// point written 0 and -0 that are the same point (the benchmark's file that the case
// reader refused when converted by hand).

#include "reports/outline_reader.h"

using namespace pushcert;

BOOST_AUTO_TEST_CASE(ZeroAndMinusZeroCloseTheOutline) {
  const ReadDrawing d = read_outline_points("x,y,z\n0,0,0\n2,0,0\n2,1,0\n-0,-0.0,0\n", {});
  BOOST_REQUIRE(d.contents.pieces.size() == 3u);  // a triangle: the last point is the first
  BOOST_TEST((d.contents.pieces[2].to == Vec2{Rational(0), Rational(0)}));
  BOOST_REQUIRE(d.skipped.size() == 2u);
  BOOST_TEST(d.skipped[0] == "line 1: a header");
  BOOST_TEST(d.skipped[1] == "line 5: the first point again (closes the outline)");
}

BOOST_AUTO_TEST_CASE(BlanksCommentsAndSpacesAreReadAndDecimalsStayExact) {
  const ReadDrawing d = read_outline_points("# part\n0.1 0.2\n\n3\t0\n3 4.000000000000000000001\n", {});
  BOOST_REQUIRE(d.contents.pieces.size() == 3u);
  BOOST_TEST((d.contents.pieces[0].from == Vec2{Rational(1, 10), Rational(1, 5)}));
  BOOST_TEST(d.contents.pieces[0].source == "point 1 (line 2)");
}

BOOST_AUTO_TEST_CASE(ALineThatIsNoPointIsRefusedWithItsNumber) {
  BOOST_CHECK_EXCEPTION(read_outline_points("x,y\n0,0\n1,zero\n1,1\n", {}), DrawingReadError,
                        [](const DrawingReadError& e) { return e.line() == 3; });
  BOOST_CHECK_EXCEPTION(read_outline_points("0 0\n1 1\n0 0\n", {}), DrawingReadError,
                        [](const DrawingReadError& e) { return e.reason().find("an outline needs at least three distinct points") == 0; });
}
