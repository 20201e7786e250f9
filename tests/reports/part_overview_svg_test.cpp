#define BOOST_TEST_MODULE part_overview_svg
#include <boost/test/unit_test.hpp>

// The overview figure of a part report: every contact drawn once where it is, in the
// colour of its verdict alone; contacts that overlap on one edge in lanes of their own;
// labels that never overlap, with a few contacts or with hundreds.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "analysis/controllability/controllability.h"
#include "reports/case_reader.h"
#include "reports/part_overview_svg.h"
#include "tests/support/text.h"

using namespace pushcert;

namespace {

using pushcert::test::count;

// Each contact of the drawing, in the order drawn: its colour, its segment (pixels; a
// dot has equal ends) and its label's anchor, turn and text.
struct DrawnContact {
  std::string color;
  double ax = 0, ay = 0, bx = 0, by = 0, lx = 0, ly = 0;
  bool turned = false;
  std::string label;
};

std::vector<DrawnContact> contacts_of(const std::string& svg) {
  std::vector<DrawnContact> out;
  const std::string start = "<g class=\"contact\" stroke=\"";
  for (std::size_t p = svg.find(start); p != std::string::npos; p = svg.find(start, p + 1)) {
    const std::size_t end = svg.find("</g>", p);
    const std::string g = svg.substr(p, end - p);
    DrawnContact d;
    d.color = g.substr(start.size(), 7);
    const std::size_t path = g.find("<path d=\"M"), circle = g.find("<circle cx=\"");
    if (path != std::string::npos && path < g.find("class=\"leader\""))
      std::sscanf(g.c_str() + path + 10, "%lf %lfL%lf %lf", &d.ax, &d.ay, &d.bx, &d.by);
    else if (circle != std::string::npos)
      std::sscanf(g.c_str() + circle, "<circle cx=\"%lf\" cy=\"%lf\"", &d.ax, &d.ay), d.bx = d.ax, d.by = d.ay;
    const std::size_t text = g.find("<text x=\"");
    std::sscanf(g.c_str() + text, "<text x=\"%lf\" y=\"%lf\"", &d.lx, &d.ly);
    d.turned = g.find("rotate(", text) != std::string::npos;
    const std::size_t open = g.find('>', text) + 1;
    d.label = g.substr(open, g.find("</text>", open) - open);
    out.push_back(d);
  }
  return out;
}

// The font size the figure's style gives its labels.
double label_font(const std::string& svg) {
  const std::size_t p = svg.find(".contact text{stroke:none;font-size:");
  BOOST_TEST_REQUIRE(p != std::string::npos);
  return std::stod(svg.substr(p + 36));
}

std::vector<SetVerdicts> singles(const Case& c, const std::vector<ContactStable>& stable) {
  std::vector<SetVerdicts> sets;
  for (std::size_t i = 0; i < c.contacts.size(); ++i)
    if (c.contacts[i].type == ContactSpec::Type::kLine) sets.push_back(certify_set(c, stable, {i}));
  return sets;
}

// A convex polygon of n vertices on an ellipse, with integer coordinates (so that no
// two consecutive ones coincide and every edge is a hull edge), every edge a contact.
Case many_contacts(int n) {
  std::string vertices, contacts;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * 3.14159265358979323846 * k / n;
    vertices += (k ? "," : "") + std::string("[") + std::to_string(std::lround(30000 * std::cos(t))) + "," +
                std::to_string(std::lround(20000 * std::sin(t))) + "]";
    contacts += (k ? "," : "") + std::string("{\"id\": \"edge") + std::to_string(k) +
                "\", \"type\": \"line\", \"edge\": " + std::to_string(k) + "}";
  }
  return read_case("{\"name\": \"ellipse\", \"slider\": {\"vertices\": [" + vertices +
                   "]}, \"mu\": \"1/2\", \"contacts\": [" + contacts + "]}");
}

// How many pairs of labels overlap: turned labels (along their radius) closer than a
// font size between their anchors, level ones whose boxes meet (a character at least
// 5.5 px wide at 12 px; the figure allows 7).
std::size_t overlapping_labels(const std::string& svg) {
  const std::vector<DrawnContact> drawn = contacts_of(svg);
  const double font = label_font(svg);
  BOOST_TEST(font >= 7.0);
  std::size_t overlaps = 0;
  for (std::size_t i = 0; i < drawn.size(); ++i)
    for (std::size_t j = i + 1; j < drawn.size(); ++j) {
      const DrawnContact &a = drawn[i], &b = drawn[j];
      if (a.turned) {
        overlaps += std::hypot(a.lx - b.lx, a.ly - b.ly) < font - 0.75;
      } else {
        const double wa = 5.5 * a.label.size(), wb = 5.5 * b.label.size();
        const bool apart_y = std::abs(a.ly - b.ly) >= font - 0.75;
        const bool apart_x = std::abs(a.lx - b.lx) >= std::min(wa, wb);
        overlaps += !apart_x && !apart_y;
      }
    }
  return overlaps;
}

}  // namespace

BOOST_AUTO_TEST_CASE(EveryContactIsDrawnOnceInTheColourOfItsVerdictAlone) {
  // The square of cases/square.json: bottom and top alone are controllable (Stable gives
  // rotations both ways about the apexes (-3, 0) and (3, 0), Prop. 2) and not STLC (the
  // directions lie in a wedge): blue, and the pair is the first minimal STLC set.
  const Case c = read_case_file(std::string(PUSHCERT_CASES_DIR) + "/square.json");
  const std::vector<ContactStable> stable = analyze_stable(c);
  const std::vector<SetVerdicts> sets = singles(c, stable);
  BOOST_TEST((contact_alone(stable, sets, 0) == ContactAlone::kControllable));
  const std::string svg = part_overview_svg(c, stable, sets, {0, 1}, "first minimal STLC set: {bottom, top}");
  const std::vector<DrawnContact> drawn = contacts_of(svg);
  BOOST_TEST_REQUIRE(drawn.size() == 2u);
  BOOST_TEST(drawn[0].color == "#3b6fb6");
  BOOST_TEST(drawn[0].label == "bottom");
  BOOST_TEST(drawn[1].label == "top");
  // The bottom edge lies below the top one (y grows downwards in the figure), and the
  // square's 2 x 2 is drawn as a square.
  BOOST_TEST(drawn[0].ay > drawn[1].ay);
  BOOST_TEST(std::abs(std::abs(drawn[0].bx - drawn[0].ax) - (drawn[0].ay - drawn[1].ay)) <= 1.0);
  BOOST_TEST(count(svg, "stroke-width=\"10\"") == 2u + 1u);  // both marked, and the legend's swatch
  BOOST_TEST(svg.find("controllable alone (2)") != std::string::npos);
  BOOST_TEST(svg.find("first minimal STLC set: {bottom, top}") != std::string::npos);
  BOOST_TEST(svg == part_overview_svg(c, stable, sets, {0, 1}, "first minimal STLC set: {bottom, top}"));
  // Without verdicts alone, a contact is grey and says so.
  const std::string bare = part_overview_svg(c, stable, {}, {}, "");
  BOOST_TEST(contacts_of(bare)[0].color == "#888888");
  BOOST_TEST(bare.find("not certified alone (2)") != std::string::npos);
}

// The best-ranked set (pushcert design's first) under a gold halo, beside the first
// minimal set's black outline: on the hexagon of the library, {e1, e4} ranks first (COF
// margin 3071/3072 against 819/1024) while {e0, e3} comes first in lexicographic order.
BOOST_AUTO_TEST_CASE(TheBestRankedSetIsMarkedBesideTheFirstMinimalSet) {
  const Case c = read_case_file(std::string(PUSHCERT_CASES_DIR) + "/library/hexagon.json");
  const std::vector<ContactStable> stable = analyze_stable(c);
  const std::vector<SetVerdicts> sets = singles(c, stable);
  const std::string svg = part_overview_svg(c, stable, sets, {0, 3}, "first minimal STLC set: {e0, e3}", {1, 4},
                                            "best-ranked minimal STLC set: {e1, e4}");
  BOOST_TEST(count(svg, "class=\"best\"") == 2u);  // one halo per contact of the best set
  BOOST_TEST(count(svg, "stroke=\"#e0a800\"") == 2u + 1u);  // and the legend's swatch
  BOOST_TEST(svg.find("best-ranked minimal STLC set: {e1, e4}") != std::string::npos);
  BOOST_TEST(count(svg, "font-weight=\"bold\"") == 4u);  // the labels of both sets
  BOOST_TEST(part_overview_svg(c, stable, sets, {0, 3}, "first").find("class=\"best\"") == std::string::npos);
}

BOOST_AUTO_TEST_CASE(AContactWithoutStableDirectionsIsRed) {
  // cases/frictionless.json: with mu = 0 the contact "beside" has no stable direction
  // (its composite cone cannot balance the support friction), and bottom only
  // translates: not controllable.
  const Case c = read_case_file(std::string(PUSHCERT_CASES_DIR) + "/frictionless.json");
  const std::vector<ContactStable> stable = analyze_stable(c);
  const std::vector<SetVerdicts> sets = singles(c, stable);
  BOOST_TEST((contact_alone(stable, sets, 0) == ContactAlone::kStable));
  BOOST_TEST((contact_alone(stable, sets, 1) == ContactAlone::kNoDirection));
  const std::vector<DrawnContact> drawn = contacts_of(part_overview_svg(c, stable, sets, {}, ""));
  BOOST_TEST(drawn[0].color == "#d08a2e");
  BOOST_TEST(drawn[1].color == "#b42318");
}

BOOST_AUTO_TEST_CASE(ContactsOverlappingOnOneEdgeAreDrawnInLanesOfTheirOwn) {
  // The C shape of the library: the mouth (4,0)-(4,4) bridges the notch, and the two
  // tips (4,0)-(4,1) and (4,3)-(4,4), listed before it, lie on it: the tips take the
  // first lane, on the edge (they do not overlap each other), and the mouth the next,
  // 6 px outward, to the right.
  const Case c = read_case_file(std::string(PUSHCERT_CASES_DIR) + "/library/c_shape.json");
  const std::vector<ContactStable> stable = analyze_stable(c);
  const std::vector<DrawnContact> drawn = contacts_of(part_overview_svg(c, stable, singles(c, stable), {}, ""));
  auto find = [&](const std::string& id) {
    const auto it = std::find_if(drawn.begin(), drawn.end(), [&](const DrawnContact& d) { return d.label == id; });
    BOOST_TEST_REQUIRE((it != drawn.end()), id);
    return *it;
  };
  const DrawnContact mouth = find("mouth"), upper = find("upper_tip"), lower = find("lower_tip");
  BOOST_TEST(mouth.ax == mouth.bx);  // vertical
  BOOST_TEST(std::abs(mouth.ax - upper.ax - 6) <= 1.0);
  BOOST_TEST(std::abs(mouth.ax - lower.ax - 6) <= 1.0);
  BOOST_TEST(std::abs(find("back").ax - find("bottom").ax) <= 1.0);  // the back edge meets the bottom's end
  BOOST_TEST(overlapping_labels(part_overview_svg(c, stable, singles(c, stable), {}, "")) == 0u);
}

BOOST_AUTO_TEST_CASE(LabelsNeverOverlapWithFewOrManyContacts) {
  for (int n : {3, 8, 24, 60, 166, 300}) {
    const Case c = many_contacts(n);
    const std::vector<ContactStable> stable = analyze_stable(c);
    const std::string svg = part_overview_svg(c, stable, singles(c, stable), {}, "");
    const std::vector<DrawnContact> drawn = contacts_of(svg);
    BOOST_TEST(drawn.size() == static_cast<std::size_t>(n));
    BOOST_TEST_MESSAGE(n << " contacts: labels " << (drawn[0].turned ? "turned" : "level") << ", font "
                         << label_font(svg) << " px, " << svg.size() << " bytes");
    if (n <= 8) BOOST_TEST(!drawn[0].turned);
    if (n >= 166) BOOST_TEST(drawn[0].turned);
    // Up to a ring full at the smallest font (about 260 labels) they keep apart; beyond,
    // they must overlap somewhere, which the check sees (its control).
    if (n <= 260) BOOST_TEST(overlapping_labels(svg) == 0u, n << " contacts");
    else BOOST_TEST(overlapping_labels(svg) > 0u, n << " contacts");
  }
}

BOOST_AUTO_TEST_CASE(LabelsNeverOverlapOnSeededRandomParts) {
  std::mt19937 rng(20261222);
  for (int trial = 0; trial < 20; ++trial) {
    // A star-shaped polygon of 12 to 200 vertices at random radii: notches and bridges.
    const int n = std::uniform_int_distribution<int>(12, 200)(rng);
    std::vector<double> radius(n);
    for (double& r : radius) r = std::uniform_real_distribution<double>(600, 1000)(rng);
    std::string vertices;
    for (int k = 0; k < n; ++k) {
      const double t = 2 * 3.14159265358979323846 * k / n;
      vertices += (k ? "," : "") + std::string("[") + std::to_string(std::lround(radius[k] * std::cos(t))) + "," +
                  std::to_string(std::lround(radius[k] * std::sin(t))) + "]";
    }
    const Case shape = read_case("{\"name\": \"star\", \"slider\": {\"vertices\": [" + vertices +
                                 "], \"center_of_friction\": [0, 0]}, \"mu\": \"1/3\", \"contacts\": [{\"id\": \"x\", "
                                 "\"type\": \"boundary\"}]}");
    // Every hull edge a contact (bridging a notch where its ends are not neighbours).
    std::string contacts;
    const std::size_t h = shape.slider.hull_indices().size();
    for (std::size_t k = 0; k < h; ++k) {
      const Vec2& a = shape.slider.hull_vertex(k);
      const Vec2& b = shape.slider.hull_vertex((k + 1) % h);
      contacts += (k ? "," : "") + std::string("{\"id\": \"h") + std::to_string(k) + "\", \"type\": \"line\", \"from\": [\"" +
                  to_string(a.x) + "\", \"" + to_string(a.y) + "\"], \"to\": [\"" + to_string(b.x) + "\", \"" +
                  to_string(b.y) + "\"]}";
    }
    const Case c = read_case("{\"name\": \"star\", \"slider\": {\"vertices\": [" + vertices +
                             "], \"center_of_friction\": [0, 0]}, \"mu\": \"1/3\", \"contacts\": [" + contacts + "]}");
    const std::vector<ContactStable> stable = analyze_stable(c);
    const std::string svg = part_overview_svg(c, stable, singles(c, stable), {}, "");
    BOOST_TEST(contacts_of(svg).size() == h);
    BOOST_TEST(overlapping_labels(svg) == 0u, h << " contacts");
  }
}

BOOST_AUTO_TEST_CASE(HolesAreDrawnAndCounted) {
  // A 4 x 4 plate with a 2 x 2 window: the window is drawn white, inside the outline.
  const Case c = read_case(R"({"name": "plate", "slider": {"vertices": [[-2,-2],[2,-2],[2,2],[-2,2]],
      "center_of_friction": [0, 0], "support": {"polygon": [[-2,-2],[2,-2],[2,2],[-2,2]],
      "holes": [[[-1,-1],[1,-1],[1,1],[-1,1]]]}},
      "mu": "1/2", "contacts": [{"id": "bottom", "type": "line", "edge": 0}]})");
  const std::vector<ContactStable> stable = analyze_stable(c);
  const std::string svg = part_overview_svg(c, stable, singles(c, stable), {}, "");
  BOOST_TEST(count(svg, "class=\"hole\"") == 1u);
  BOOST_TEST(svg.find(">1 hole</text>") != std::string::npos);
  const std::size_t hole = svg.find("class=\"hole\" d=\"M");
  double x = 0, y = 0;
  std::sscanf(svg.c_str() + hole + 17, "%lf %lf", &x, &y);
  // (-1, -1) is a quarter of the way in from the plate's corner (-2, -2), the window's
  // lower left, below the figure's middle (y grows downwards).
  BOOST_TEST(x < 440);
  BOOST_TEST(y > 430);
}

BOOST_AUTO_TEST_CASE(ADiskHasNoOverview) {
  const Case c = read_case_file(std::string(PUSHCERT_CASES_DIR) + "/disk.json");
  BOOST_TEST(part_overview_svg(c, analyze_stable(c), {}, {}, "").empty());
}
