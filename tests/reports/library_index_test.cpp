#define BOOST_TEST_MODULE library_index
#include <boost/test/unit_test.hpp>

// The index of a part library: the summary names the parts that need a look and counts
// the rest in histograms; a small library's rows are on the index, a large one's on
// pages of a bounded size, each row on exactly one page.

#include <string>
#include <vector>

#include "reports/library_index.h"
#include "tests/support/text.h"

using namespace pushcert;

namespace {

using pushcert::test::count;

IndexRow part(const std::string& name, std::size_t contacts, bool stlc, std::size_t stlc_size = 2) {
  IndexRow r;
  r.part = name;
  r.report_link = name + "/report.html";
  r.line_contacts = contacts;
  r.controllable = true;
  r.stlc = stlc;
  r.all_checked = true;
  if (stlc) {
    r.minimal_stlc = "a, b";
    r.minimal_stlc_size = stlc_size;
    r.margins = "delta 0.25 (mu 0.5), epsilon 0.1";
    r.delta_fraction = 0.5;
    r.epsilon = 0.1;
  }
  return r;
}

}  // namespace

BOOST_AUTO_TEST_CASE(TheIndexNamesBadAndRejectedPartsFirst) {
  std::vector<IndexRow> rows = {part("good", 2, true), part("bad", 0, false), part("doubted", 4, true)};
  rows[1].report_link.clear();
  rows[1].error = "mu: the friction coefficient must be >= 0";
  rows[2].all_checked = false;
  const std::vector<IndexPage> pages = library_index("library", rows);
  BOOST_TEST_REQUIRE(pages.size() == 1u);
  const std::string& html = pages[0].html;
  BOOST_TEST(pages[0].path == "index.html");
  BOOST_TEST(html.find("3 parts: 2 analysed, 1 rejected as bad input; 2 controllable and 2 STLC") !=
             std::string::npos);
  BOOST_TEST(html.find("1 with a certificate that pushcert-check REJECTED") != std::string::npos);
  BOOST_TEST(html.find("<h2>Parts with a certificate the checker REJECTED (1)</h2>\n<ul>\n<li><a "
                       "href=\"doubted/report.html\">doubted</a></li>") != std::string::npos);
  BOOST_TEST(html.find("<li>bad: mu: the friction coefficient must be &gt;= 0</li>") != std::string::npos);
  // The problems come before the summary and the table of all parts.
  BOOST_TEST(html.find("REJECTED (1)") < html.find("<h2>Summary</h2>"));
  BOOST_TEST(html.find("<a href=\"good/report.html\">good</a>") != std::string::npos);
  BOOST_TEST(html.find("bad input: mu: the friction coefficient must be &gt;= 0") != std::string::npos);
  BOOST_TEST(html.find("<script") == std::string::npos);
}

BOOST_AUTO_TEST_CASE(TheHistogramsCountTheAnalysedParts) {
  // Line contacts 4, 4 and 6 (one bin per count: 4, 5, 6); smallest STLC sets of 2, 2
  // and none; friction margins half of mu for the two STLC parts.
  const std::vector<IndexRow> rows = {part("a", 4, true), part("b", 4, true), part("c", 6, false)};
  const std::string html = library_index("library", rows)[0].html;
  BOOST_TEST(count(html, "class=\"histogram\"") == 4u);
  const std::size_t contacts = html.find("<title>line contacts per part</title>");
  BOOST_TEST_REQUIRE(contacts != std::string::npos);
  const std::string first = html.substr(contacts, html.find("</svg>", contacts) - contacts);
  BOOST_TEST(count(first, "<rect") == 3u);                   // 4, 5 and 6
  BOOST_TEST(first.find(">2</text>") != std::string::npos);  // two parts of 4
  BOOST_TEST(first.find(">4</text>") != std::string::npos);  // the bin's label
  const std::size_t delta = html.find("<title>friction margin delta / mu");
  const std::string third = html.substr(delta, html.find("</svg>", delta) - delta);
  BOOST_TEST(count(third, "<rect") == 11u);  // ten bins of 0.1 and "none"
  BOOST_TEST(third.find(">none</text>") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(ALargeLibraryComesOnPagesEachRowOnOne) {
  std::vector<IndexRow> rows;
  for (int i = 0; i < 11; ++i) rows.push_back(part("p" + std::to_string(10 + i), 3 + i % 4, i % 3 != 0));
  const std::vector<IndexPage> pages = library_index("lib", rows, 4);
  BOOST_TEST_REQUIRE(pages.size() == 4u);  // the index and pages of 4, 4 and 3 rows
  BOOST_TEST(pages[1].path == "index-page-0001.html");
  BOOST_TEST(pages[3].path == "index-page-0003.html");
  const std::string& index = pages[0].html;
  BOOST_TEST(index.find("11 parts on 3 pages of 4") != std::string::npos);
  BOOST_TEST(index.find("<tr><td><a href=\"index-page-0003.html\">page 3</a></td><td>3</td><td>p18</td><td>p20</td>"
                        "</tr>") != std::string::npos);
  BOOST_TEST(index.find("p12/report.html") == std::string::npos);  // rows are on the pages
  for (const IndexRow& r : rows) {
    std::size_t seen = 0;
    for (std::size_t k = 1; k < pages.size(); ++k) seen += count(pages[k].html, "\"" + r.report_link + "\"");
    BOOST_TEST(seen == 1u, r.part);
  }
  BOOST_TEST(pages[1].html.find("<a href=\"index-page-0002.html\">page 2 &rarr;</a>") != std::string::npos);
  BOOST_TEST(pages[1].html.find("&larr;") == std::string::npos);
  BOOST_TEST(pages[3].html.find("<a href=\"index-page-0002.html\">&larr; page 2</a>") != std::string::npos);
  BOOST_TEST(pages[3].html.find("&rarr;") == std::string::npos);
  BOOST_TEST(pages[2].html.find("<a href=\"index.html\">the index</a>") != std::string::npos);
  // As many rows as a page holds: no pages.
  BOOST_TEST(library_index("lib", std::vector<IndexRow>(rows.begin(), rows.begin() + 4), 4).size() == 1u);
  // The same rows, the same bytes.
  const std::vector<IndexPage> again = library_index("lib", rows, 4);
  for (std::size_t k = 0; k < pages.size(); ++k) BOOST_TEST(again[k].html == pages[k].html);
}

BOOST_AUTO_TEST_CASE(AHundredThousandPartsGiveASmallIndex) {
  std::vector<IndexRow> rows;
  for (int i = 0; i < 100000; ++i) rows.push_back(part("part_" + std::to_string(100000 + i), 8 + i % 57, i % 5 != 0));
  rows[777].error = "slider.vertices: not a simple polygon";
  rows[777].report_link.clear();
  const std::vector<IndexPage> pages = library_index("lib", rows);
  BOOST_TEST(pages.size() == 1u + 100u);  // pages of 1,000
  BOOST_TEST(pages[0].html.size() < 100000u, pages[0].html.size());  // opens at once: no rows of its own
  BOOST_TEST(pages[0].html.find("<li>part_100777: slider.vertices: not a simple polygon</li>") != std::string::npos);
  std::size_t largest = 0;
  for (const IndexPage& p : pages) largest = std::max(largest, p.html.size());
  BOOST_TEST_MESSAGE("100,000 parts: index.html " << pages[0].html.size() << " bytes, the largest page " << largest);
  BOOST_TEST(largest < 1000000u);
}
