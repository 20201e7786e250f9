#define BOOST_TEST_MODULE stable_svg
#include <boost/test/unit_test.hpp>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/stable_analysis.h"
#include "reports/case_reader.h"
#include "reports/stable_svg.h"

using namespace pushcert;

namespace {

// The square of the paper's running example pushed on its bottom edge; the name has
// XML specials so escaping is exercised. Stable's extremal directions: translations
// along (-1,2) and (1,2), ccw about (-3,0), cw about (3,0).
const char* kSquare = R"({"name": "square & <co>", "slider": {"vertices": [[-1,-1],[1,-1],[1,1],[-1,1]]},
  "mu": "1/2", "contacts": [{"id": "bottom", "type": "line", "edge": 0}]})";

// mu = 0 and a contact the COF does not project onto: Stable finds nothing.
const char* kEmpty = R"({"name": "square-empty", "slider": {"vertices": [[-1,-1],[1,-1],[1,1],[-1,1]]},
  "mu": 0, "contacts": [{"id": "side", "type": "line", "from": ["1/2", -1], "to": [1, -1]}]})";

// Asymmetric: ccw about (-3,1) and (-4,-2), cw about (7,3), translations (1,1), (-1,1).
// A point contact too, which gets a note instead of a panel.
const char* kRectangle = R"({"name": "rectangle", "slider": {"vertices": [[0,0],[4,0],[4,2],[0,2]],
  "center_of_friction": [1,1]}, "mu": 1,
  "contacts": [{"id": "long", "type": "line", "edge": 0}, {"id": "poke", "type": "point", "at": [4, 1]}]})";

// mu = 0 with the COF over the contact: the single translation along the normal.
const char* kSingleTranslation = R"({"name": "square-push", "slider": {"vertices": [[-1,-1],[1,-1],[1,1],[-1,1]]},
  "mu": 0, "contacts": [{"id": "bottom", "type": "line", "edge": 0}]})";

std::size_t count(const std::string& haystack, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = haystack.find(needle); at != std::string::npos;
       at = haystack.find(needle, at + needle.size()))
    ++n;
  return n;
}

struct Rendered {
  Case c;
  std::vector<ContactStable> results;
  std::string svg;
};

Rendered render(const char* json) {
  Case c = read_case(json);
  std::vector<ContactStable> results = analyze_stable(c);
  std::string svg = stable_svg(c, results);
  return {std::move(c), std::move(results), std::move(svg)};
}

// When PUSHCERT_SVG_DUMP_DIR is set, writes the SVG there for looking at it.
void dump(const std::string& file, const std::string& svg) {
  if (const char* dir = std::getenv("PUSHCERT_SVG_DUMP_DIR")) std::ofstream(std::string(dir) + "/" + file) << svg;
}

// Element tags nest properly (a small XML check: the writer puts no '<' or '>' inside
// attribute values or text) and every '&' starts an entity.
bool tags_nest(const std::string& svg) {
  std::vector<std::string> open;
  for (std::size_t at = svg.find('<'); at != std::string::npos; at = svg.find('<', at + 1)) {
    const std::size_t end = svg.find('>', at);
    if (end == std::string::npos) return false;
    const std::string tag = svg.substr(at + 1, end - at - 1);
    if (tag.empty()) return false;
    if (tag[0] == '/') {
      if (open.empty() || open.back() != tag.substr(1)) return false;
      open.pop_back();
    } else if (tag.back() != '/') {
      open.push_back(tag.substr(0, tag.find(' ')));
    }
  }
  for (std::size_t at = svg.find('&'); at != std::string::npos; at = svg.find('&', at + 1)) {
    const std::size_t semi = svg.find(';', at);
    if (semi == std::string::npos) return false;
    const std::string entity = svg.substr(at, semi - at + 1);
    if (entity != "&amp;" && entity != "&lt;" && entity != "&gt;" && entity != "&quot;" &&
        entity != "&apos;")
      return false;
  }
  return open.empty();
}

void check_well_formed(const std::string& svg) {
  BOOST_TEST(tags_nest(svg));
  BOOST_TEST(svg.rfind("<svg", 0) == 0);
  const std::string end = "</svg>\n";
  BOOST_TEST(svg.size() >= end.size());
  BOOST_TEST(svg.compare(svg.size() - end.size(), end.size(), end) == 0);
  BOOST_TEST(count(svg, "xmlns=\"http://www.w3.org/2000/svg\"") == 1u);
  BOOST_TEST(count(svg, "viewBox=\"") == 1u);
  BOOST_TEST(count(svg, "<g ") + count(svg, "<g>") == count(svg, "</g>"));
  BOOST_TEST(count(svg, "<text") == count(svg, "</text>"));
}

std::size_t count_kind(const std::vector<ExtremalDirection>& e, MotionKind k) {
  std::size_t n = 0;
  for (const ExtremalDirection& d : e) n += d.kind == k;
  return n;
}

// Pixel centers (cx, cy) of the dots with the given class, in document order.
std::vector<std::pair<double, double>> dots(const std::string& svg, const std::string& cls) {
  const std::regex re("<circle class=\"" + cls + "\" cx=\"([-0-9.]+)\" cy=\"([-0-9.]+)\"");
  std::vector<std::pair<double, double>> out;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it)
    out.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(square_has_both_regions_and_every_extremal_mark) {
  const Rendered r = render(kSquare);
  dump("square.svg", r.svg);
  check_well_formed(r.svg);
  BOOST_TEST(r.svg.find("square &amp; &lt;co&gt;") != std::string::npos);
  BOOST_TEST(r.svg.find("square & <co>") == std::string::npos);
  BOOST_TEST(count(r.svg, "<polygon class=\"ccw-region\"") == 1u);
  BOOST_TEST(count(r.svg, "<polygon class=\"cw-region\"") == 1u);
  BOOST_TEST(r.svg.find("Stable finds no direction") == std::string::npos);

  const auto& e = r.results[0].region->extremal;
  BOOST_TEST(count_kind(e, MotionKind::kCounterclockwise) == 1u);
  BOOST_TEST(count_kind(e, MotionKind::kClockwise) == 1u);
  BOOST_TEST(count_kind(e, MotionKind::kTranslation) == 2u);
  BOOST_TEST(count(r.svg, "class=\"extremal-ccw\"") == 1u);
  BOOST_TEST(count(r.svg, "class=\"extremal-cw\"") == 1u);
  BOOST_TEST(count(r.svg, "class=\"extremal-translation\"") == 2u);
  BOOST_TEST(r.svg.find("ccw (-3, 0)") != std::string::npos);
  BOOST_TEST(r.svg.find("cw (3, 0)") != std::string::npos);

  // Both centers are on the window (dots, not border arrows), ccw left of cw, at the
  // same height (y = 0 for both).
  const auto ccw = dots(r.svg, "extremal-ccw"), cw = dots(r.svg, "extremal-cw");
  BOOST_TEST_REQUIRE(ccw.size() == 1u);
  BOOST_TEST_REQUIRE(cw.size() == 1u);
  BOOST_TEST(ccw[0].first < cw[0].first);
  BOOST_TEST(ccw[0].second == cw[0].second);
  // Eight band lines: two per band, all crossing this window.
  BOOST_TEST(count(r.svg, "class=\"band-line\"") == 8u);
}

BOOST_AUTO_TEST_CASE(output_is_deterministic) {
  const Rendered r = render(kSquare);
  BOOST_TEST(stable_svg(r.c, r.results) == r.svg);
  const Rendered again = render(kSquare);
  BOOST_TEST(again.svg == r.svg);
}

BOOST_AUTO_TEST_CASE(empty_region_says_so_and_shades_nothing) {
  const Rendered r = render(kEmpty);
  dump("empty.svg", r.svg);
  check_well_formed(r.svg);
  BOOST_TEST_REQUIRE(r.results[0].region->empty());
  BOOST_TEST(r.svg.find("Stable finds no direction") != std::string::npos);
  BOOST_TEST(r.svg.find("ccw-region") == std::string::npos);
  BOOST_TEST(r.svg.find("cw-region") == std::string::npos);
  BOOST_TEST(r.svg.find("extremal-") == std::string::npos);
}

BOOST_AUTO_TEST_CASE(asymmetric_rectangle_draws_y_up_and_notes_point_contacts) {
  const Rendered r = render(kRectangle);
  dump("rectangle.svg", r.svg);
  check_well_formed(r.svg);
  const auto& e = r.results[0].region->extremal;
  BOOST_TEST(count_kind(e, MotionKind::kCounterclockwise) == 2u);
  BOOST_TEST(count_kind(e, MotionKind::kClockwise) == 1u);
  BOOST_TEST(count_kind(e, MotionKind::kTranslation) == 2u);
  BOOST_TEST(count(r.svg, "class=\"extremal-ccw\"") == 2u);
  BOOST_TEST(count(r.svg, "class=\"extremal-cw\"") == 1u);
  BOOST_TEST(count(r.svg, "class=\"extremal-translation\"") == 2u);
  BOOST_TEST(count(r.svg, "<polygon class=\"ccw-region\"") == 1u);
  BOOST_TEST(count(r.svg, "<polygon class=\"cw-region\"") == 1u);
  // One panel only: the point contact is listed in the note.
  BOOST_TEST(count(r.svg, "<g class=\"panel\">") == 1u);
  BOOST_TEST(r.svg.find("class=\"point-contacts\"") != std::string::npos);
  BOOST_TEST(r.svg.find("poke") != std::string::npos);

  // y points up: (-3, 1) is drawn above (smaller pixel y than) (-4, -2), and to its right.
  const auto ccw = dots(r.svg, "extremal-ccw");
  BOOST_TEST_REQUIRE(ccw.size() == 2u);
  const bool first_is_upper = r.svg.find("ccw (-3, 1)") < r.svg.find("ccw (-4, -2)");
  const auto& upper = first_is_upper ? ccw[0] : ccw[1];
  const auto& lower = first_is_upper ? ccw[1] : ccw[0];
  BOOST_TEST(upper.second < lower.second);
  BOOST_TEST(upper.first > lower.first);
}

BOOST_AUTO_TEST_CASE(region_without_area_marks_its_translation_only) {
  const Rendered r = render(kSingleTranslation);
  dump("single_translation.svg", r.svg);
  check_well_formed(r.svg);
  BOOST_TEST_REQUIRE(!r.results[0].region->empty());
  BOOST_TEST(r.results[0].region->cone.dimension() < 3);
  BOOST_TEST(r.svg.find("ccw-region") == std::string::npos);
  BOOST_TEST(r.svg.find("cw-region") == std::string::npos);
  BOOST_TEST(r.svg.find("Stable finds no direction") == std::string::npos);
  BOOST_TEST(count(r.svg, "class=\"extremal-translation\"") ==
             count_kind(r.results[0].region->extremal, MotionKind::kTranslation));
}

// A long bar on three support points, pushed on its short end: the extremal centers
// (0, 40) and (0, -40) are beyond six slider radii, so they get border arrows, not dots.
const char* kLongBar = R"({"name": "long bar", "slider": {"vertices": [[0,0],[10,0],[10,1],[0,1]],
  "support": {"points": [[1,"1/2"],[9,"1/2"],[5,"1/4"],[5,"3/4"]]}}, "mu": "1/10",
  "contacts": [{"id": "end", "type": "line", "edge": 1}, {"id": "mid", "type": "line", "from": [3,0], "to": [7,0]}]})";

BOOST_AUTO_TEST_CASE(far_centers_get_border_arrows_and_support_points_show) {
  const Rendered r = render(kLongBar);
  dump("long_bar.svg", r.svg);
  check_well_formed(r.svg);
  BOOST_TEST(count(r.svg, "<g class=\"panel\">") == 2u);
  BOOST_TEST(count(r.svg, "<rect class=\"support\"") == 2 * 4u);  // four points, two panels
  std::size_t ccw = 0, cw = 0, translations = 0;
  for (const ContactStable& s : r.results) {
    ccw += count_kind(s.region->extremal, MotionKind::kCounterclockwise);
    cw += count_kind(s.region->extremal, MotionKind::kClockwise);
    translations += count_kind(s.region->extremal, MotionKind::kTranslation);
  }
  BOOST_TEST(count(r.svg, "class=\"extremal-ccw\"") == ccw);
  BOOST_TEST(count(r.svg, "class=\"extremal-cw\"") == cw);
  BOOST_TEST(count(r.svg, "class=\"extremal-translation\"") == translations);
  // The end contact's centers (0, +-40) are drawn as arrows (groups), not dots.
  BOOST_TEST(count(r.svg, "<g class=\"extremal-cw\">") >= 1u);
  BOOST_TEST(count(r.svg, "<g class=\"extremal-ccw\">") >= 1u);
  BOOST_TEST(r.svg.find("cw (0, 40)") != std::string::npos);
  BOOST_TEST(r.svg.find("ccw (0, -40)") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(mismatched_results_are_rejected) {
  const Rendered r = render(kSquare);
  BOOST_CHECK_THROW(stable_svg(r.c, {}), std::invalid_argument);
}
