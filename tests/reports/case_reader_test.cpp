#define BOOST_TEST_MODULE case_reader
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "reports/case_reader.h"
#include "reports/case_writer.h"
#include "tests/support/process.h"

using namespace pushcert;

namespace {
Vec2 P(const Rational& x, const Rational& y) { return {x, y}; }
}  // namespace

BOOST_AUTO_TEST_CASE(NumbersAndStringsAreReadAsExactRationals) {
  const Case c = read_case(R"({"name": "n", "slider": {"vertices": [[0,0],["0.3",0],["0.3","1/3"],[0,"1/3"]],
      "center_of_friction": ["0.1", "1/6"]}, "mu": 0.1, "contacts": [{"id": "a", "type": "line", "edge": 0}]})");
  BOOST_TEST(to_string(c.mu) == "1/10");
  BOOST_TEST((c.slider.cof_case() == P(Rational(1, 10), Rational(1, 6))));
  // Slider frame: the COF is the origin.
  BOOST_TEST((c.slider.vertices()[1] == P(Rational(1, 5), Rational(-1, 6))));
}

BOOST_AUTO_TEST_CASE(TheDefaultCofIsTheAreaCentroidAndTheDefaultSupportTheSlider) {
  const Case c = read_case(R"({"name": "t", "slider": {"vertices": [[0,0],[6,0],[0,3]]}, "mu": 1,
      "contacts": [{"id": "a", "type": "line", "edge": 0}]})");
  BOOST_TEST((c.slider.cof_case() == P(2, 1)));
  BOOST_TEST((c.slider.support().kind == SupportRegion::Kind::kPolygon));
  BOOST_TEST(c.slider.support().vertices.size() == 3u);
  BOOST_TEST(to_string(c.slider.r2()) == "17");
}

BOOST_AUTO_TEST_CASE(LineContactsAreLabelledCanonicallyInEitherOrientation) {
  // The same square listed clockwise; edge 0 is then the left side x = -1.
  const Case c = read_case(R"({"name": "cw", "slider": {"vertices": [[-1,-1],[-1,1],[1,1],[1,-1]]},
      "mu": "1/2", "contacts": [{"id": "left", "type": "line", "edge": 0},
                                {"id": "bottom", "type": "line", "from": [1,-1], "to": [-1,-1]}]})");
  const LineContact& left = c.contacts[0].line;
  BOOST_TEST((left.normal == P(2, 0)));  // into the slider
  BOOST_TEST((left.a == P(-1, 1)));       // looking along +x, a is on the left
  const LineContact& bottom = c.contacts[1].line;
  BOOST_TEST((bottom.a == P(-1, -1)));
  BOOST_TEST((bottom.b == P(1, -1)));
  BOOST_TEST((bottom.normal == P(0, 2)));
}

BOOST_AUTO_TEST_CASE(PointContactsTakeTheEdgeNormalOrAGivenOneAtAVertex) {
  const Case c = read_case(R"({"name": "p", "slider": {"vertices": [[-1,-1],[1,-1],[1,1],[-1,1]]},
      "mu": 0, "contacts": [{"id": "mid", "type": "point", "at": [0,-1]},
                            {"id": "corner", "type": "point", "at": [1,-1], "normal": [-1,1]}]})");
  BOOST_TEST((c.contacts[0].point.normal == P(0, 2)));
  BOOST_TEST((c.contacts[1].point.normal == P(-1, 1)));
  BOOST_CHECK_THROW(read_case(R"({"name": "p", "slider": {"vertices": [[-1,-1],[1,-1],[1,1],[-1,1]]},
      "mu": 0, "contacts": [{"id": "corner", "type": "point", "at": [1,-1], "normal": [1,1]}]})"),
                    CaseError);
}

BOOST_AUTO_TEST_CASE(ErrorsCarryTheJsonPathAndTheReasonSeparately) {
  try {
    read_case(R"({"name": "x", "slider": {"vertices": [[0,0],[1,0],[0,1]]}, "mu": 0,
        "contacts": [{"id": "a", "type": "line", "edge": 7}]})");
    BOOST_FAIL("expected a CaseError");
  } catch (const CaseError& e) {
    BOOST_TEST(e.path() == "contacts[0].edge");
    BOOST_TEST(e.reason() == "edge 7 is out of range (the slider has 3 edges, 0 to 2)");
  }
}

namespace {
// A case with a convex 720-gon on the integer grid (every vertex distinct) whose
// vertex `bad` has `text` as its y coordinate, or with vertices k and k+1 swapped.
std::string big_case(int bad, const std::string& text, int swap_at = -1) {
  std::vector<std::pair<long, long>> v;
  for (int k = 0; k < 720; ++k)
    v.emplace_back(std::lround(1e6 * std::cos(2 * M_PI * k / 720)), std::lround(1e6 * std::sin(2 * M_PI * k / 720)));
  if (swap_at >= 0) std::swap(v[swap_at], v[swap_at + 1]);
  std::string s = R"({"name": "big", "slider": {"vertices": [)";
  for (int k = 0; k < 720; ++k)
    s += (k ? "," : "") + std::string("[") + std::to_string(v[k].first) + "," +
         (k == bad ? text : std::to_string(v[k].second)) + "]";
  return s + R"(]}, "mu": "1/2", "contacts": [{"id": "a", "type": "line", "edge": 0}]})";
}
std::string error_of(const std::string& text) {
  try {
    read_case(text);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

BOOST_AUTO_TEST_CASE(ALargeSliderIsReadWithTheFieldOfItsOneBadPoint) {
  BOOST_TEST(read_case(big_case(-1, "")).slider.vertices().size() == 720u);
  // Read without path strings for the good points, the bad one is still named.
  BOOST_TEST(error_of(big_case(500, "\"1/0\"")) == "slider.vertices[500][1]: '1/0' divides by zero");
  BOOST_TEST(error_of(big_case(17, "true")) ==
             "slider.vertices[17][1]: expected a number (or a number in a string), got a boolean");
  BOOST_TEST(error_of(big_case(-1, "", 300)) ==
             "slider.vertices: the polygon is self-intersecting: edges 299 and 301 meet");
  // Long literals go through the general reader, exactly.
  const Case c = read_case(big_case(3, "\"0.1234567890123456789012345\""));
  BOOST_TEST(to_string(c.slider.vertices()[3].y + c.slider.cof_case().y) ==
             "246913578024691357802469/2000000000000000000000000");
}

BOOST_AUTO_TEST_CASE(InputsBeyondTheFormatsLimitsAreRefusedNamingTheField) {
  const std::string digits(6000, '7');
  // A numerator of 6,000 digits (about 19,900 bits) is beyond kMaxLiteralBits.
  BOOST_TEST(error_of(big_case(5, "\"" + digits + "\"")) ==
             "slider.vertices[5][1]: '777777777777777777777777...' (6000 characters) is too large: its numerator "
             "or denominator has more than 16384 bits");
  // So is 10^5000 written with an exponent, and text beyond kMaxLiteralLength.
  BOOST_TEST(error_of(big_case(5, "\"1e5000\"")).find("has more than 16384 bits") != std::string::npos);
  BOOST_TEST(error_of(big_case(5, "\"1/" + std::string(20000, '3') + "\"")) ==
             "slider.vertices[5][1]: '1/3333333333333333333333...' (20002 characters) is longer than 10000 characters");
  // 4,000 digits are within the limits and read exactly.
  const Case c = read_case(big_case(5, "\"1/" + std::string(4000, '9') + "\""));
  BOOST_TEST(to_string(c.slider.vertices()[5].y + c.slider.cof_case().y) == "1/" + std::string(4000, '9'));
  // More contacts than kMaxCaseContacts.
  std::string many = R"({"name": "m", "slider": {"vertices": [[0,0],[1,0],[0,1]]}, "mu": 1, "contacts": [)";
  for (std::size_t k = 0; k <= kMaxCaseContacts; ++k)
    many += (k ? "," : "") + std::string(R"({"id": "c)") + std::to_string(k) + R"(", "type": "line", "edge": 0})";
  BOOST_TEST(error_of(many + "]}") == "contacts: more than 4096 contacts (got 4097): beyond the case format's limit");
  // More vertices than kMaxCaseVertices: refused before any geometry.
  std::string huge = R"({"name": "h", "slider": {"vertices": [)";
  huge.reserve(8 * kMaxCaseVertices);
  for (std::size_t k = 0; k <= kMaxCaseVertices; ++k) huge += k ? ",[0,0]" : "[0,0]";
  BOOST_TEST(error_of(huge + R"(]}, "mu": 1, "contacts": [{"id": "a", "type": "line", "edge": 0}]})") ==
             "slider.vertices: more than 1000000 points (got 1000001): beyond the case format's limit");
}

// Parse, print, parse: every bundled case (polygons, legs, disks, point and boundary
// contacts, segments, given and default COFs) printed from its canonical text reads
// back to the same canonical text and fingerprint, and printing that is a fixed point.
// Negative controls: a canonical text with a line changed or unknown is refused, and a
// printed case with mu changed reads to another fingerprint.
BOOST_AUTO_TEST_CASE(EveryBundledCasePrintsAndReadsBackToTheSameCanonicalText) {
  int cases = 0;
  for (const std::string& dir : {std::string(PUSHCERT_CASES_DIR), std::string(PUSHCERT_CASES_DIR) + "/library"})
    for (const auto& file : pushcert::test::json_files(dir)) {
      const Case c = read_case_file(file.string());
      const std::string printed = case_json_from_canonical(c.canonical);
      const Case again = read_case(printed);
      BOOST_TEST(again.canonical == c.canonical, file);
      BOOST_TEST(again.fingerprint == c.fingerprint, file);
      BOOST_TEST(case_json_from_canonical(again.canonical) == printed, file);
      ++cases;
    }
  BOOST_TEST(cases >= 30);
  const Case square = read_case_file(std::string(PUSHCERT_CASES_DIR) + "/square.json");
  std::string other = case_json_from_canonical(square.canonical);
  other.replace(other.find("\"1/2\""), 5, "\"1/3\"");
  BOOST_TEST(read_case(other).fingerprint != square.fingerprint);
  std::string bad = square.canonical;
  bad.replace(bad.find("mu "), 3, "nu ");
  BOOST_CHECK_THROW(case_json_from_canonical(bad), std::invalid_argument);
  BOOST_CHECK_THROW(case_json_from_canonical("pushcert-case-v2\n"), std::invalid_argument);
  BOOST_CHECK_THROW(case_json_from_canonical(square.canonical + "contact 61 line edge x\n"), std::invalid_argument);
}

// Holes of a support polygon (docs/case-format.md): read into the slider frame, named in
// the canonical text only when there are some (older fingerprints stay), printed back by
// case_json_from_canonical to the same canonical text; refused outside the polygon,
// overlapping each other, or without a given COF.
BOOST_AUTO_TEST_CASE(SupportHolesAreReadCanonicalAndRefusedWhereTheyCannotBe) {
  auto text = [](const std::string& cof, const std::string& holes) {
    return R"({"name": "ring", "slider": {"vertices": [[0, 0], [10, 0], [10, 10], [0, 10]],)" + cof +
           R"( "support": {"polygon": [[0, 0], [10, 0], [10, 10], [0, 10]], "holes": )" + holes +
           R"(}}, "mu": "1/2", "contacts": [{"id": "a", "type": "line", "edge": 0}]})";
  };
  const std::string cof = R"( "center_of_friction": [5, 5],)";
  const Case c = read_case(text(cof, "[[[4, 4], [6, 4], [6, 6], [4, 6]]]"));
  BOOST_REQUIRE(c.slider.support().holes.size() == 1u);
  BOOST_TEST((c.slider.support().holes[0][0] == P(Rational(-1), Rational(-1))));  // slider frame: COF at (5, 5)
  BOOST_TEST(c.canonical.find("support hole 4 4 4 6 4 6 6 4 6\n") != std::string::npos, c.canonical);
  BOOST_TEST(read_case(case_json_from_canonical(c.canonical)).canonical == c.canonical);
  BOOST_TEST(read_case(text(cof, "[]")).canonical.find("hole") == std::string::npos);

  auto refused = [&](const std::string& json, const std::string& path, const std::string& words) {
    try {
      read_case(json);
      BOOST_ERROR("accepted: " << json);
    } catch (const CaseError& e) {
      BOOST_TEST(e.path() == path);
      BOOST_TEST(e.reason().find(words) != std::string::npos, e.reason());
    }
  };
  refused(text("", "[[[4, 4], [6, 4], [6, 6], [4, 6]]]"), "slider.support.holes", "needs slider.center_of_friction");
  refused(text(cof, "[[[4, 4], [12, 4], [6, 6]]]"), "slider.support.holes[0][1]", "not strictly inside the support polygon");
  refused(text(cof, "[[[0, 4], [6, 4], [6, 6]]]"), "slider.support.holes[0][0]", "not strictly inside");
  refused(text(cof, "[[[4, 4], [6, 4], [6, 6], [4, 6]], [[5, 5], [7, 5], [7, 7]]]"), "slider.support.holes[1]",
          "meets or contains hole 0");
}
