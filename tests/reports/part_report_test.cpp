#define BOOST_TEST_MODULE part_report
#include <boost/test/unit_test.hpp>

#include "reports/case_reader.h"
#include "reports/part_report.h"
#include "reports/random_case.h"
#include "tests/support/text.h"

using namespace pushcert;

namespace {

using pushcert::test::count;

struct Fixture {
  Case c = read_case(R"({"name": "sq <&> part", "comment": "a \"square\" & more",
      "slider": {"vertices": [[-1,-1],[1,-1],[1,1],[-1,1]]}, "mu": "1/2",
      "contacts": [{"id": "bottom", "type": "line", "edge": 0}, {"id": "top", "type": "line", "edge": 2}]})");
  std::vector<ContactStable> stable = analyze_stable(c);
};

}  // namespace

BOOST_FIXTURE_TEST_CASE(TheSpherePlotShowsEachConeAndTheWitnesses, Fixture) {
  const SetVerdicts v = certify_set(c, stable, {0, 1});
  const std::string svg = direction_sphere_svg(c, stable, v);
  BOOST_TEST(svg.rfind("<svg", 0) == 0u);
  // One shaded group per contact, and its four extreme rays dotted (one zero-length
  // round-capped segment each).
  BOOST_TEST(count(svg, "class=\"cone\"") == 2u);
  BOOST_TEST(count(svg, "class=\"rays\"") == 2u);
  BOOST_TEST(count(svg, "h0") == 8u);
  // Witnesses: v1, v2 and the STLC directions d1..d4.
  BOOST_TEST(count(svg, "class=\"witness\"") == 6u);
  BOOST_TEST(svg.find("<use") == std::string::npos);  // self-contained
  BOOST_TEST(svg == direction_sphere_svg(c, stable, v));
}

BOOST_FIXTURE_TEST_CASE(TheReportStatesEachVerdictWithItsCheckerResult, Fixture) {
  const std::vector<SetVerdicts> sets = {certify_set(c, stable, {0}), certify_set(c, stable, {0, 1})};
  const std::vector<CheckerResult> checks = {{"bottom.cert.json", 0, "all 4 claims established"},
                                             {"bottom+top.cert.json", 3, "refuted: stlc"}};
  const std::string html = part_report_html(c, stable, sets, checks, minimal_sets(c));
  BOOST_TEST(html.rfind("<!DOCTYPE html>", 0) == 0u);
  BOOST_TEST(html.find("sq &lt;&amp;&gt; part") != std::string::npos);  // escaped name
  BOOST_TEST(html.find("a &quot;square&quot; &amp; more") != std::string::npos);
  BOOST_TEST(html.find("<b>Not small-time locally controllable</b>") != std::string::npos);
  BOOST_TEST(html.find("<b>Small-time locally controllable</b>") != std::string::npos);
  BOOST_TEST(html.find("REJECTED (exit 3)") != std::string::npos);  // a rejection is shown, not hidden
  BOOST_TEST(html.find("Minimal STLC sets: {bottom, top}") != std::string::npos);
  // The overview of the part, the shared drawings, the contacts' figure and the sphere
  // plot of the pair (a single contact's directions are in its panel of the contacts'
  // figure).
  BOOST_TEST(count(html, "<svg xmlns") == 4u);
  BOOST_TEST(count(html, "class=\"overview\"") == 2u);  // the figure and its drawing
  BOOST_TEST(count(html, "class=\"sphere\"") == 1u);
  BOOST_TEST(count(html, "class=\"panel\"") == 2u);
  // Each checker result in words, linking its certificate; the certificates are files
  // beside the report, not repeated in it.
  BOOST_TEST(html.find("pushcert-check <a href=\"bottom.cert.json\">bottom.cert.json</a>: all 4 claims established") !=
             std::string::npos);
  BOOST_TEST(html.find("<a href=\"bottom+top.cert.json\">bottom+top.cert.json</a>: refuted: stlc") != std::string::npos);
  BOOST_TEST(html.find("<pre>") == std::string::npos);
  // The witnesses in words, exactly: bottom's controllability witness v1.
  BOOST_TEST(html.find("v1 = (" + to_string(sets[0].controllability.v1.v.x) + ", " +
                       to_string(sets[0].controllability.v1.v.y) + ", " + to_string(sets[0].controllability.v1.v.z) +
                       ") from bottom") != std::string::npos);
  BOOST_TEST(html.find("</html>") != std::string::npos);
}

BOOST_FIXTURE_TEST_CASE(EachContactsConeIsDrawnOnceAndUsedByTheSets, Fixture) {
  const std::vector<SetVerdicts> sets = {certify_set(c, stable, {0}), certify_set(c, stable, {1}),
                                         certify_set(c, stable, {0, 1})};
  const std::vector<CheckerResult> checks = {{"bottom.cert.json", 0, "ok"}, {"top.cert.json", 0, "ok"},
                                             {"bottom+top.cert.json", 0, "ok"}};
  const std::string html = part_report_html(c, stable, sets, checks, minimal_sets(c));
  BOOST_TEST(count(html, "class=\"cone\"") == 2u);  // drawn once each
  BOOST_TEST(count(html, "id=\"cone-0\"") == 1u);
  // Used by its panel and by the pair's plot.
  BOOST_TEST(count(html, "href=\"#cone-0\"") == 2u);
  BOOST_TEST(count(html, "href=\"#cone-1\"") == 2u);
  BOOST_TEST(count(html, "href=\"#slider\"") == 2u);
  BOOST_TEST(count(html, "href=\"#mark\"") == 4u);  // v1 and v2 of each contact alone
  // Every reference resolves to a drawing defined in the page.
  for (std::size_t p = html.find(" href=\"#"); p != std::string::npos; p = html.find(" href=\"#", p + 1)) {
    const std::size_t start = p + 8, end = html.find('"', start);
    const std::string id = html.substr(start, end - start);
    BOOST_TEST(count(html, "id=\"" + id + "\"") == 1u, id);
  }
  // Figure coordinates are whole numbers: no decimal point inside the figures' numeric
  // attributes (the scale factors of the transforms aside).
  for (const char* attr : {" d=\"", " points=\"", " cx=\"", " cy=\"", " x=\"", " y=\""}) {
    for (std::size_t p = html.find(attr); p != std::string::npos; p = html.find(attr, p + 1)) {
      const std::size_t start = p + std::string(attr).size(), end = html.find('"', start);
      BOOST_TEST(html.substr(start, end - start).find('.') == std::string::npos, attr << html.substr(start, end - start));
    }
  }
}

BOOST_AUTO_TEST_CASE(AGeneratedPartsReportStaysSmall) {
  // A 40-edge generated part with fractional coordinates, every edge alone and all
  // together as the batch certifies it: the report holds every verdict and checker
  // result, and its figures cost a few hundred bytes per contact.
  RandomCaseOptions o;
  o.min_edges = o.max_edges = 40;
  const Case c = read_case(random_case(3, 1, o).text);
  const std::vector<ContactStable> stable = analyze_stable(c);
  std::vector<SetVerdicts> sets;
  std::vector<CheckerResult> checks;
  std::vector<std::size_t> all;
  for (std::size_t i = 0; i < c.contacts.size(); ++i) {
    sets.push_back(certify_set(c, stable, {i}));
    checks.push_back({c.contacts[i].id + ".cert.json", 0, "all 4 claims established"});
    all.push_back(i);
  }
  sets.push_back(certify_set(c, stable, all));
  checks.push_back({"all.cert.json", 0, "all 4 claims established"});
  const std::string html = part_report_html(c, stable, sets, checks, MinimalSets{});
  BOOST_TEST(count(html, "<h2>Contact set ") == 41u);
  BOOST_TEST(count(html, "all 4 claims established") == 41u);
  BOOST_TEST(count(html, "class=\"panel\"") == 40u);
  BOOST_TEST(count(html, "controllable</b>") + count(html, "Controllable</b>") == 82u);  // two verdicts per set
  BOOST_TEST(html.size() < 100000u, html.size());
}

// The header's exact numbers: short ones as they are; one whose exact text is long (an
// imported drawing's float noise, here a vertex at 1.9539925233402755e-14 as FreeCAD
// writes them) as a decimal with the exact text on hover, never a line of hundreds of
// digits across the page.
BOOST_AUTO_TEST_CASE(LongExactNumbersAreShownAsDecimalsWithTheExactTextOnHover) {
  const Case small = read_case(R"({"name": "sq", "slider": {"vertices": [[-1,-1],[1,-1],[1,1],[-1,1]]},
      "mu": "1/2", "contacts": [{"id": "bottom", "type": "line", "edge": 0}]})");
  const std::string plain = part_report_html(small, analyze_stable(small), {}, {}, MinimalSets{});
  BOOST_TEST(plain.find("center of friction = (0, 0) (case frame); r<sup>2</sup> = 2.") != std::string::npos);
  const Case noisy = read_case(R"({"name": "noisy", "slider": {"vertices": [["1.9539925233402755e-14", "0"],
      ["10.00000000000003", "0.0000000000000071"], ["10", "10.000000000000036"], ["0", "10"]]},
      "mu": "1/4", "contacts": [{"id": "bottom", "type": "line", "edge": 0}]})");
  const std::string html = part_report_html(noisy, analyze_stable(noisy), {}, {}, MinimalSets{});
  const std::size_t at = html.find("center of friction &asymp; (<span title=\"");
  BOOST_TEST_REQUIRE(at != std::string::npos);
  const std::string header = html.substr(at, html.find("</p>", at) - at);
  BOOST_TEST(header.find("r<sup>2</sup> &asymp; <span title=\"") != std::string::npos, header);
  BOOST_TEST(header.find(">5</span>") != std::string::npos, header);  // the COF's x, about 5
  BOOST_TEST(header.find(">50</span>") != std::string::npos, header);  // r^2 about 50
  BOOST_TEST(header.find(to_string(noisy.slider.r2())) != std::string::npos);  // exact on hover
  BOOST_TEST(html.find("p,td,li,figcaption{overflow-wrap:anywhere}") != std::string::npos);
}
