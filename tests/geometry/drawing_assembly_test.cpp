#define BOOST_TEST_MODULE drawing_assembly
#include <boost/test/unit_test.hpp>

// Pieces of a drawing assembled into parts, with known answers derived by hand: loops
// chained in any order and direction, gaps closed within the tolerance and reported,
// open and branching chains named, holes found by containment, the footprint's
// centroid, which hull edges are line contacts, the contact layer, overlaps refused.

#include <algorithm>

#include "geometry/drawing_assembly.h"
#include "geometry/polygon.h"

using namespace pushcert;

namespace {

Vec2 P(long x, long y) { return {Rational(x), Rational(y)}; }

BoundaryPiece seg(long x0, long y0, long x1, long y1, const std::string& name) {
  return segment_piece(P(x0, y0), P(x1, y1), name);
}

AssemblyOptions options(const Rational& tol = Rational(1, 1000), const Rational& chord = Rational(1, 100)) {
  return AssemblyOptions{tol, chord};
}

DrawingContents pieces(std::vector<BoundaryPiece> list) {
  DrawingContents c;
  c.pieces = std::move(list);
  c.piece_names.assign(c.pieces.size(), "");
  return c;
}

// The rectangle [0, 40] x [0, 20] as four segments, shuffled and two reversed.
std::vector<BoundaryPiece> rectangle() {
  return {seg(40, 20, 40, 0, "right"), seg(0, 0, 0, 20, "left"), seg(40, 0, 0, 0, "bottom"),
          seg(40, 20, 0, 20, "top")};
}

bool has_problem(const DrawingAssembly& a, const std::string& source, const std::string& words) {
  return std::any_of(a.problems.begin(), a.problems.end(), [&](const DrawingProblem& p) {
    return p.source == source && p.reason.find(words) != std::string::npos;
  });
}

}  // namespace

// Every side of a rectangle is a hull edge and a straight segment: four contacts, each
// one whole outline edge; the centroid is the center (20, 10).
BOOST_AUTO_TEST_CASE(ARectangleOfShuffledSegmentsIsOnePartWithFourEdgeContacts) {
  const DrawingAssembly a = assemble_parts(pieces(rectangle()), options());
  BOOST_TEST(a.problems.empty());
  BOOST_REQUIRE(a.parts.size() == 1u);
  const DrawnPart& p = a.parts[0];
  BOOST_TEST(p.outline.size() == 4u);
  BOOST_TEST(sign(twice_signed_area(p.outline)) > 0);
  BOOST_TEST((p.centroid == P(20, 10)));
  BOOST_REQUIRE(p.contacts.size() == 4u);
  for (const PartContact& c : p.contacts) BOOST_TEST(c.edge.has_value());
  BOOST_TEST(p.contacts[0].id == "h1");
}

// A gap of 1/2000 (below the tolerance 1/1000) between the bottom's end and the right
// side is closed and reported with both pieces; a gap of 1/100 leaves the chain open,
// named by the piece whose end meets nothing.
BOOST_AUTO_TEST_CASE(GapsWithinTheToleranceAreClosedAndReportedAndWiderOnesNamed) {
  std::vector<BoundaryPiece> r = rectangle();
  r[2].from = Vec2{Rational(40), Rational(1, 2000)};
  const DrawingAssembly a = assemble_parts(pieces(r), options());
  BOOST_TEST(a.problems.empty());
  BOOST_REQUIRE(a.gaps.size() == 1u);
  BOOST_TEST(a.gaps[0].distance == 0.0005, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(a.parts.size() == 1u);

  r[2].from = Vec2{Rational(40), Rational(1, 100)};
  const DrawingAssembly b = assemble_parts(pieces(r), options());
  BOOST_TEST(b.parts.empty());
  BOOST_REQUIRE(b.problems.size() == 1u);
  BOOST_TEST(b.problems[0].source == "right");
  BOOST_TEST(b.problems[0].reason.find("open outline: the end (40, 0) meets no other end") == 0u, b.problems[0].reason);
}

BOOST_AUTO_TEST_CASE(ThreePiecesMeetingAtOnePointAreABranchingOutline) {
  std::vector<BoundaryPiece> r = rectangle();
  r.push_back(seg(0, 0, 20, 10, "diagonal"));
  r.push_back(seg(20, 10, 30, 10, "spur"));
  const DrawingAssembly a = assemble_parts(pieces(r), options());
  BOOST_TEST(a.parts.empty());
  BOOST_TEST(has_problem(a, "left", "more than two pieces meet at (0, 0)"));
}

// A bow tie (0,0)-(4,4)-(4,0)-(0,4): its first and third segments cross.
BOOST_AUTO_TEST_CASE(ASelfIntersectingOutlineIsAProblemNamingTheCrossingPieces) {
  const DrawingAssembly a = assemble_parts(
      pieces({seg(0, 0, 4, 4, "a"), seg(4, 4, 4, 0, "b"), seg(4, 0, 0, 4, "c"), seg(0, 4, 0, 0, "d")}), options());
  BOOST_TEST(a.parts.empty());
  BOOST_TEST(has_problem(a, "a", "self-intersecting outline: a meets c"));
}

// The square [0, 10]^2 with the square hole [6, 8] x [2, 4] (area 4, centroid (7, 3))
// and, inside the hole, an island [6.5, 7.5] x [2.5, 3.5] that is a part of its own.
// Footprint centroid: (100 (5, 5) - 4 (7, 3)) / 96 = (472/96, 488/96) = (59/12, 61/12).
BOOST_AUTO_TEST_CASE(LoopsInsideLoopsAreHolesAndIslandsAndTheCentroidLeavesHolesOut) {
  std::vector<BoundaryPiece> list = {seg(0, 0, 10, 0, "o1"), seg(10, 0, 10, 10, "o2"), seg(10, 10, 0, 10, "o3"),
                                     seg(0, 10, 0, 0, "o4"),   seg(6, 2, 6, 4, "h1"),    seg(6, 4, 8, 4, "h2"),
                                     seg(8, 4, 8, 2, "h3"),    seg(8, 2, 6, 2, "h4")};
  const Rational a(13, 2), b(15, 2), c(5, 2), d(7, 2);
  list.push_back(segment_piece(Vec2{a, c}, Vec2{b, c}, "i1"));
  list.push_back(segment_piece(Vec2{b, c}, Vec2{b, d}, "i2"));
  list.push_back(segment_piece(Vec2{b, d}, Vec2{a, d}, "i3"));
  list.push_back(segment_piece(Vec2{a, d}, Vec2{a, c}, "i4"));
  const DrawingAssembly r = assemble_parts(pieces(list), options());
  BOOST_TEST(r.problems.empty());
  BOOST_REQUIRE(r.parts.size() == 2u);
  const DrawnPart& outer = r.parts[0];  // ordered by the smallest vertex: (0, 0) first
  BOOST_TEST(outer.holes.size() == 1u);
  BOOST_TEST((outer.centroid == Vec2{Rational(59, 12), Rational(61, 12)}));
  BOOST_TEST(sign(twice_signed_area(outer.holes[0])) > 0);
  BOOST_TEST(r.parts[1].holes.empty());
  BOOST_TEST((r.parts[1].centroid == P(7, 3)));
}

// The rectangle with its top right corner rounded (radius 5 about (35, 15)): the hull
// runs along the bottom, the right side up to the arc, the top from the arc on and the
// left side; the arc's tangent chain is on the hull too but is one curve, so the
// contacts are exactly the four straight runs.
BOOST_AUTO_TEST_CASE(ARoundedCornersArcGivesNoContactButItsStraightNeighboursDo) {
  BoundaryPiece arc;
  arc.kind = BoundaryPiece::Kind::kConicArc;
  arc.source = "arc";
  arc.center = P(35, 15);
  arc.u = P(5, 0);
  arc.v = P(0, 5);
  arc.t_from = 0;
  arc.t_to = 3.14159265358979323846 / 2;
  arc.from = P(40, 15);
  arc.to = P(35, 20);
  const DrawingAssembly a = assemble_parts(
      pieces({seg(0, 0, 40, 0, "bottom"), seg(40, 0, 40, 15, "right"), arc, seg(35, 20, 0, 20, "top"),
              seg(0, 20, 0, 0, "left")}),
      options());
  BOOST_TEST(a.problems.empty());
  BOOST_REQUIRE(a.parts.size() == 1u);
  const std::vector<PartContact>& c = a.parts[0].contacts;
  BOOST_REQUIRE(c.size() == 4u);
  BOOST_TEST((c[0].from == P(0, 0) && c[0].to == P(40, 0)));
  BOOST_TEST((c[1].from == P(40, 0) && c[1].to == P(40, 15)));
  BOOST_TEST((c[2].from == P(35, 20) && c[2].to == P(0, 20)));
  BOOST_TEST((c[3].from == P(0, 20) && c[3].to == P(0, 0)));
  BOOST_TEST(a.parts[0].curves == 1u);
}

// One full circle of rational radius is a disk; an ellipse has no straight hull edge
// and no chord of it is a contact.
BOOST_AUTO_TEST_CASE(AFullCircleIsADiskAndAnEllipseOffersNoLineContact) {
  const DrawingAssembly a = assemble_parts(pieces({circle_piece(P(3, 4), Rational(2), "circle")}), options());
  BOOST_REQUIRE(a.parts.size() == 1u);
  BOOST_REQUIRE(a.parts[0].disk.has_value());
  BOOST_TEST(a.parts[0].disk->radius == Rational(2));
  BOOST_TEST(a.parts[0].contacts.empty());

  BoundaryPiece e = circle_piece(P(0, 0), Rational(4), "ellipse");
  e.v = P(0, 1);
  const DrawingAssembly b = assemble_parts(pieces({e}), options());
  BOOST_REQUIRE(b.parts.size() == 1u);
  BOOST_TEST(!b.parts[0].disk.has_value());
  BOOST_TEST(b.parts[0].contacts.empty());
}

// An L-shape (0,0) (12,0) (12,4) (4,4) (4,12) (0,12): the hull edge from (12,4) to
// (4,12) bridges the notch and is a contact (a pusher face touching both arms); the
// notch's own edges are not on the hull.
BOOST_AUTO_TEST_CASE(AHullEdgeBridgingANotchIsAContact) {
  const DrawingAssembly a = assemble_parts(pieces({seg(0, 0, 12, 0, "1"), seg(12, 0, 12, 4, "2"), seg(12, 4, 4, 4, "3"),
                                                   seg(4, 4, 4, 12, "4"), seg(4, 12, 0, 12, "5"), seg(0, 12, 0, 0, "6")}),
                                           options());
  BOOST_REQUIRE(a.parts.size() == 1u);
  const std::vector<PartContact>& c = a.parts[0].contacts;
  BOOST_REQUIRE(c.size() == 5u);
  BOOST_TEST((c[2].from == P(12, 4) && c[2].to == P(4, 12)));
  BOOST_TEST(!c[2].edge.has_value());
}

// Segments on the contact layer replace the hull contacts; a label on one names it; a
// segment off every hull edge is a problem naming it; a COF point inside the part is
// its center of friction.
BOOST_AUTO_TEST_CASE(ContactLayerSegmentsBecomeThePartsContacts) {
  DrawingContents c = pieces(rectangle());
  c.contact_segments.push_back({P(10, 0), P(30, 0), "LINE 5", "5"});
  c.contact_segments.push_back({P(0, 5), P(0, 15), "LINE 6", "6"});
  c.labels.push_back({P(20, 0), "fence"});
  c.cof_points.push_back({P(15, 12), "POINT 7"});
  const DrawingAssembly a = assemble_parts(c, options());
  BOOST_TEST(a.problems.empty());
  BOOST_REQUIRE(a.parts.size() == 1u);
  const DrawnPart& p = a.parts[0];
  BOOST_TEST(p.designer_contacts);
  BOOST_REQUIRE(p.contacts.size() == 2u);
  BOOST_TEST(p.contacts[0].id == "fence");
  BOOST_TEST(p.contacts[1].id == "6");
  BOOST_TEST((p.cof_mark && *p.cof_mark == P(15, 12)));

  c.contact_segments.push_back({P(10, 5), P(30, 5), "LINE 8", "8"});
  const DrawingAssembly b = assemble_parts(c, options());
  BOOST_TEST(has_problem(b, "LINE 8", "lies on no hull edge of a part"));
}

BOOST_AUTO_TEST_CASE(OverlappingPartsAreRefusedNamingBoth) {
  std::vector<BoundaryPiece> list = rectangle();
  for (const BoundaryPiece& p : {seg(30, 10, 50, 10, "s1"), seg(50, 10, 50, 30, "s2"), seg(50, 30, 30, 30, "s3"),
                                 seg(30, 30, 30, 10, "s4")})
    list.push_back(p);
  const DrawingAssembly a = assemble_parts(pieces(list), options());
  BOOST_TEST(a.parts.empty());
  BOOST_REQUIRE(a.problems.size() == 1u);
  BOOST_TEST(a.problems[0].reason.find("overlapping outlines") == 0u, a.problems[0].reason);
}
