#define BOOST_TEST_MODULE part_report
#include <boost/test/unit_test.hpp>

#include "reports/case_reader.h"
#include "reports/part_report.h"

using namespace pushcert;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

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
  // One shaded group per contact, and its four extreme rays dotted.
  BOOST_TEST(count(svg, "class=\"cone\"") == 2u);
  BOOST_TEST(count(svg, "<circle") == 8u);
  // Witnesses: v1, v2 and the STLC directions d1..d4.
  BOOST_TEST(count(svg, "class=\"witness\"") == 6u);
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
  BOOST_TEST(count(html, "<svg") == 3u);  // the Stable regions and two sphere plots
  BOOST_TEST(html.find("</html>") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(TheIndexListsBadPartsWithTheirErrors) {
  std::vector<IndexRow> rows(2);
  rows[0].part = "good";
  rows[0].report_link = "good/report.html";
  rows[0].line_contacts = 2;
  rows[0].controllable = rows[0].stlc = rows[0].all_checked = true;
  rows[0].minimal_stlc = "a, b";
  rows[1].part = "bad";
  rows[1].error = "mu: the friction coefficient must be >= 0";
  const std::string html = index_html("library", rows);
  BOOST_TEST(html.find("<a href=\"good/report.html\">good</a>") != std::string::npos);
  BOOST_TEST(html.find("bad input: mu: the friction coefficient must be &gt;= 0") != std::string::npos);
  BOOST_TEST(html.find("2 parts: 1 analysed, 1 rejected as bad input") != std::string::npos);
}
