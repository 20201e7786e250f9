#define BOOST_TEST_MODULE random_case
#include <boost/test/unit_test.hpp>

// The case writer's numbers and the generated part libraries: exact round trips,
// byte-identical libraries from one seed, and every generated part accepted by the
// case reader with the drawn mix.

#include <set>

#include "geometry/polygon.h"
#include "reports/case_reader.h"
#include "reports/case_writer.h"
#include "reports/random_case.h"
#include "reports/rational_literal.h"

using namespace pushcert;

BOOST_AUTO_TEST_CASE(NumbersAreWrittenAsDecimalsWhenTheyTerminate) {
  // Known answers, by hand.
  BOOST_TEST(case_number_literal(Rational(1, 4)) == "0.25");
  BOOST_TEST(case_number_literal(Rational(-1, 2)) == "-0.5");
  BOOST_TEST(case_number_literal(Rational(7)) == "7");
  BOOST_TEST(case_number_literal(Rational(0)) == "0");
  BOOST_TEST(case_number_literal(Rational(1234, 100)) == "12.34");
  BOOST_TEST(case_number_literal(Rational(1, 2000)) == "0.0005");
  BOOST_TEST(case_number_literal(Rational(-3, 40)) == "-0.075");
  BOOST_TEST(case_number_literal(Rational(123, 7)) == "123/7");
  BOOST_TEST(case_number_literal(Rational(-5, 6)) == "-5/6");
  // Round trips through the case format's reader, on a grid of fractions.
  for (long p = -60; p <= 60; p += 7)
    for (long q : {1L, 2L, 3L, 8L, 20L, 25L, 70L, 128L, 1000L}) {
      const Rational x(p, q);
      std::string why;
      const std::optional<Rational> back = parse_rational_literal(case_number_literal(x), &why);
      BOOST_TEST((back && *back == x), p << "/" << q << " written " << case_number_literal(x));
    }
}

BOOST_AUTO_TEST_CASE(AWrittenDocumentReadsBack) {
  CaseDocument doc;
  doc.name = "notch \"a\"";
  doc.comment = "a C with its mouth bridged";
  doc.vertices = {{Rational(0), Rational(0)}, {Rational(4), Rational(0)}, {Rational(4), Rational(1)},
                  {Rational(1), Rational(1)}, {Rational(1), Rational(3)}, {Rational(4), Rational(3)},
                  {Rational(4), Rational(4)}, {Rational(0), Rational(4)}};
  doc.center_of_friction = Vec2{Rational(3, 7), Rational(5, 2)};
  doc.mu = Rational(3, 10);
  doc.contacts = {{"bottom", 0, {}, {}}, {"mouth", std::nullopt, {Rational(4), Rational(0)}, {Rational(4), Rational(4)}}};
  const Case c = read_case(case_document_json(doc));
  BOOST_TEST(c.name == doc.name);
  BOOST_TEST(c.comment == doc.comment);
  BOOST_TEST(c.mu == Rational(3, 10));
  BOOST_TEST(c.contacts.size() == 2u);
  BOOST_TEST(c.contacts[1].id == "mouth");
  BOOST_TEST((c.slider.cof_case() == Vec2{Rational(3, 7), Rational(5, 2)}));
  BOOST_TEST(case_document_json(doc) == case_document_json(doc));
}

BOOST_AUTO_TEST_CASE(OneSeedGivesByteIdenticalPartsWhateverTheLibrarySize) {
  const RandomCaseOptions o;
  for (std::size_t i : {0u, 1u, 17u, 4321u}) {
    const RandomCase a = random_case(2026, i, o), b = random_case(2026, i, o);
    BOOST_TEST(a.text == b.text);
    BOOST_TEST(a.name == "part_" + std::string(i < 10 ? "0000" : i < 100 ? "000" : "0") + std::to_string(i));
    BOOST_TEST(random_case(2027, i, o).text != a.text);  // the seed matters
  }
  BOOST_TEST(random_case(2026, 0, o).text != random_case(2026, 1, o).text);
  BOOST_TEST(random_case(1, 123456, o).name == "part_123456");
}

BOOST_AUTO_TEST_CASE(EveryGeneratedPartReadsAndHasTheDrawnShape) {
  RandomCaseOptions o;
  std::size_t convex = 0, decimal = 0, centroid = 0, clockwise = 0, bridged = 0;
  std::set<std::string> mus;
  std::set<std::size_t> edges;
  const std::size_t parts = 300;
  for (std::size_t i = 0; i < parts; ++i) {
    const RandomCase r = random_case(77, i, o);
    BOOST_TEST_CONTEXT(r.name) {
      std::optional<Case> parsed;
      BOOST_REQUIRE_NO_THROW(parsed.emplace(read_case(r.text)));
      const Case& c = *parsed;
      BOOST_TEST(c.slider.hull_indices().size() == r.hull_edges);
      BOOST_TEST(c.contacts.size() == r.hull_edges);
      BOOST_TEST((r.hull_edges >= 8u && r.hull_edges <= 64u));
      BOOST_TEST(c.slider.vertices().size() == r.vertices);
      BOOST_TEST((r.convex ? r.vertices == r.hull_edges : r.vertices > r.hull_edges));
      BOOST_TEST(c.mu == r.mu);
      // Every contact is a whole hull edge (its end points are consecutive hull
      // vertices), and the contacts cover the hull.
      std::size_t from_to = 0;
      for (const ContactSpec& s : c.contacts) {
        BOOST_TEST((s.type == ContactSpec::Type::kLine));
        from_to += r.text.find("{\"id\": \"" + s.id + "\", \"type\": \"line\", \"from\"") != std::string::npos;
      }
      BOOST_TEST(from_to == r.notches);
      BOOST_TEST((r.text.find("center_of_friction") == std::string::npos) == r.cof_at_centroid);
      BOOST_TEST(sign(twice_signed_area(c.slider.vertices())) != 0);
      // Decimal parts use no fraction, fractional parts use some (the denominators are
      // 3, 7, 9, 11 or 13 times the stretch's).
      const std::size_t vstart = r.text.find("\"vertices\"");
      const std::string vertices = r.text.substr(vstart, r.text.find(']', r.text.find("]]", vstart)) - vstart);
      BOOST_TEST((vertices.find('/') == std::string::npos) == r.decimal);
      convex += r.convex;
      decimal += r.decimal;
      centroid += r.cof_at_centroid;
      clockwise += r.clockwise;
      bridged += r.notches > 0;
      mus.insert(to_string(r.mu));
      edges.insert(r.hull_edges);
    }
  }
  // The mix: every kind occurs, in roughly the drawn shares.
  BOOST_TEST((convex > 100 && convex < 200), convex);
  BOOST_TEST((decimal > 100 && decimal < 200), decimal);
  BOOST_TEST((centroid > 100 && centroid < 200), centroid);
  BOOST_TEST((clockwise > 40 && clockwise < 120), clockwise);
  BOOST_TEST(bridged == parts - convex);
  BOOST_TEST(mus.size() == 6u);
  BOOST_TEST(edges.count(8) + edges.count(9) > 0u);
  BOOST_TEST(*edges.rbegin() >= 60u);
}

BOOST_AUTO_TEST_CASE(TheOptionsAreChecked) {
  RandomCaseOptions o;
  o.min_edges = 3;
  BOOST_CHECK_THROW(random_case(1, 0, o), std::invalid_argument);
  o = {};
  o.max_edges = kMaxRandomCaseEdges + 1;
  BOOST_CHECK_THROW(random_case(1, 0, o), std::invalid_argument);
  o = {};
  o.min_edges = 20;
  o.max_edges = 10;
  BOOST_CHECK_THROW(random_case(1, 0, o), std::invalid_argument);
  o = {};
  o.convex_percent = 0;
  o.min_edges = o.max_edges = kMaxRandomCaseEdges;
  const RandomCase r = random_case(1, 0, o);  // the largest part still reads
  BOOST_TEST(!r.convex);
  BOOST_TEST(r.hull_edges == static_cast<std::size_t>(kMaxRandomCaseEdges));
  o.convex_percent = 100;
  BOOST_TEST(random_case(1, 0, o).convex);
}
