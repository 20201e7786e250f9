#define BOOST_TEST_MODULE dxf_export
#include <boost/test/unit_test.hpp>

// The DXF export and its round trip: a case exported and imported again (with the
// export's layers, docs/export.md) gives back its outline, holes, contacts and COF
// exactly, as rationals, whenever its coordinates are decimals; other rationals are
// rounded and counted; which contact lies on which verdict layer, by hand for the
// square; the file has the sections a CAD program expects.

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "analysis/controllability/controllability.h"
#include "analysis/design/minimal_sets.h"
#include "reports/case_reader.h"
#include "reports/drawing_import.h"
#include "reports/dxf_export.h"
#include "reports/rational_literal.h"
#include "tests/support/process.h"

using namespace pushcert;
namespace fs = std::filesystem;

namespace {

Rational Q(const std::string& text) {
  std::string why;
  return *parse_rational_literal(text, &why);
}

// What certify --dxf draws: every line contact's class alone, the first minimal STLC set.
DxfExportContent content_of(const Case& c) {
  DxfExportContent content;
  content.stable = analyze_stable(c);
  std::vector<SetVerdicts> alone;
  for (std::size_t k = 0; k < c.contacts.size(); ++k)
    if (c.contacts[k].type == ContactSpec::Type::kLine) alone.push_back(certify_set(c, content.stable, {k}));
  content.alone.assign(c.contacts.size(), ContactAlone::kNotCertified);
  for (std::size_t k = 0; k < c.contacts.size(); ++k) content.alone[k] = contact_alone(content.stable, alone, k);
  if (!c.slider.circle()) {
    const MinimalSets minimal = minimal_sets(c, content.stable, 1);
    if (!minimal.stlc.empty()) content.minimal_stlc_set = minimal.stlc.front();
  }
  return content;
}

// The export's DXF imported as `pushcert import --outline-layer 'PUSHCERT_PART_*'
// --contact-layer 'PUSHCERT_CONTACT_*' --cof-layer PUSHCERT_COF` reads it.
Case reimported(const std::string& dxf, const Rational& mu) {
  ImportOptions options;
  options.mu = mu;
  options.read.outline_layer = "PUSHCERT_PART_*";
  options.read.contact_layer = "PUSHCERT_CONTACT_*";
  options.read.cof_layer = kDxfCofLayer;
  options.read.point_contact_layer = "PUSHCERT_POINT_CONTACTS";
  options.read.point_normal_layer = "PUSHCERT_POINT_NORMALS";
  const DrawingImport imported = import_drawing("export.dxf", dxf, options);
  for (const DrawingProblem& p : imported.problems) BOOST_TEST_MESSAGE(p.source + ": " + p.reason);
  BOOST_REQUIRE(imported.problems.empty());
  BOOST_REQUIRE(imported.parts.size() == 1u);
  return read_case(imported.parts[0].text);
}

std::vector<Vec2> in_case_frame(const Case& c, const std::vector<Vec2>& pts) {
  std::vector<Vec2> out;
  for (const Vec2& p : pts) out.push_back(p + c.slider.cof_case());
  return out;
}

// Whether two closed polygons are the same cycle of points (any start, either way).
bool same_cycle(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (a.size() != b.size()) return false;
  const std::size_t n = a.size();
  for (std::size_t s = 0; s < n; ++s)
    for (int dir : {1, -1}) {
      bool all = true;
      for (std::size_t i = 0; i < n && all; ++i)
        all = a[i] == b[dir == 1 ? (s + i) % n : (s + n - i) % n];
      if (all) return true;
    }
  return false;
}

// The line contacts by id, each an unordered pair of end points in the case frame.
std::map<std::string, std::set<std::pair<std::string, std::string>>> line_contacts(const Case& c) {
  std::map<std::string, std::set<std::pair<std::string, std::string>>> out;
  for (const ContactSpec& s : c.contacts)
    if (s.type == ContactSpec::Type::kLine)
      for (const Vec2& p : {s.line.a, s.line.b}) {
        const Vec2 q = p + c.slider.cof_case();
        out[s.id].insert({to_string(q.x), to_string(q.y)});
      }
  return out;
}

// The point contacts by id: where (case frame) and with which normal, or on which edge
// (its two ends, unordered: the imported outline may start elsewhere).
std::map<std::string, std::string> point_contacts(const Case& c) {
  std::map<std::string, std::string> out;
  const std::vector<Vec2>& v = c.slider.vertices();
  for (const ContactSpec& s : c.contacts) {
    if (s.type == ContactSpec::Type::kPoint) {
      const Vec2 at = s.point.at + c.slider.cof_case();
      const Vec2 n = primitive(s.point.normal);
      out[s.id] = "at " + to_string(at.x) + "," + to_string(at.y) + " normal " + to_string(n.x) + "," + to_string(n.y);
    } else if (s.type == ContactSpec::Type::kPointEdge) {
      std::set<std::string> ends;
      for (const Vec2& p : {v[static_cast<std::size_t>(s.edge)], v[(static_cast<std::size_t>(s.edge) + 1) % v.size()]})
        ends.insert(to_string((p + c.slider.cof_case()).x) + "," + to_string((p + c.slider.cof_case()).y));
      out[s.id] = "edge " + *ends.begin() + " " + *ends.rbegin();
    }
  }
  return out;
}

// Exports `c`, imports it back, and checks the geometry exactly; returns the export.
DxfExport round_trip(const Case& c) {
  const DxfExport dxf = dxf_export(c, content_of(c));
  const Case back = reimported(dxf.text, c.mu);
  if (c.slider.circle()) {
    BOOST_REQUIRE(back.slider.circle().has_value());
    BOOST_TEST((back.slider.circle()->center + back.slider.cof_case() == c.slider.circle()->center + c.slider.cof_case()));
    BOOST_TEST(back.slider.circle()->radius == c.slider.circle()->radius);
    return dxf;
  }
  BOOST_TEST(same_cycle(in_case_frame(back, back.slider.vertices()), in_case_frame(c, c.slider.vertices())), c.name);
  const auto& holes = c.slider.support().holes;
  const auto& back_holes = back.slider.support().holes;
  BOOST_REQUIRE(back_holes.size() == holes.size());
  for (const std::vector<Vec2>& h : holes)
    BOOST_TEST(std::any_of(back_holes.begin(), back_holes.end(),
                           [&](const std::vector<Vec2>& g) { return same_cycle(in_case_frame(back, g), in_case_frame(c, h)); }),
               c.name);
  BOOST_TEST((line_contacts(back) == line_contacts(c)), c.name);
  BOOST_TEST((point_contacts(back) == point_contacts(c)), c.name);
  if (dxf.rounded == 0) BOOST_TEST((back.slider.cof_case() == c.slider.cof_case()), c.name);
  return dxf;
}

// The entities of a DXF's ENTITIES section, as (type, layer) with every group.
struct Entity {
  std::string type, layer;
  std::multimap<int, std::string> groups;
};
std::vector<Entity> entities(const std::string& dxf) {
  std::vector<Entity> out;
  std::istringstream in(dxf);
  std::string code, value;
  bool inside = false;
  while (std::getline(in, code) && std::getline(in, value)) {
    const int g = std::stoi(code);
    if (g == 2 && value == "ENTITIES") inside = true;
    if (!inside) continue;
    if (g == 0) {
      if (value == "ENDSEC") break;
      out.push_back({value, "", {}});
    } else if (!out.empty()) {
      if (g == 8) out.back().layer = value;
      out.back().groups.insert({g, value});
    }
  }
  return out;
}

const char* kDecimalCase = R"({
  "name": "plate_with_hole",
  "slider": {
    "vertices": [["0.1000000000000000000001", "0"], ["120.5", "0"], ["120.5", "60.25"], ["0.1000000000000000000001", "60.25"]],
    "center_of_friction": ["60.3", "30.125"],
    "support": {"polygon": [["0.1000000000000000000001", "0"], ["120.5", "0"], ["120.5", "60.25"], ["0.1000000000000000000001", "60.25"]],
                "holes": [[["20", "20"], ["40.125", "20"], ["40.125", "40"], ["20", "40"]]]}
  },
  "mu": "1/4",
  "contacts": [
    {"id": "fence", "type": "line", "from": ["10.5", "0"], "to": ["100.25", "0"]},
    {"id": "pusher", "type": "line", "edge": 1},
    {"id": "top", "type": "line", "edge": 2}
  ]
})";

}  // namespace

BOOST_AUTO_TEST_CASE(TheSquareComesBackExactlyWithItsContactIdsAndName) {
  const Case c = read_case_file(std::string(PUSHCERT_CASES_DIR) + "/square.json");
  const DxfExport dxf = round_trip(c);
  BOOST_TEST(dxf.rounded == 0u);
  // 4 vertices, 2 contacts of 2 ends, the COF: 8 + 8 + 2 coordinates.
  BOOST_TEST(dxf.coordinates == 18u);
  BOOST_TEST(reimported(dxf.text, c.mu).name == "square");
}

// The square (cases/square.json): each edge contact alone is controllable but not STLC
// (its directions lie in a wedge: the expected verdicts in certify_cli_test), the two
// together are STLC, so the layers hold: two LINEs on ..._CONTROLLABLE, none on the
// other verdict layers, and both edges on PUSHCERT_MINIMAL_STLC_SET; Stable's region of
// each has ccw and cw centers, so each panel has one polygon per sense.
BOOST_AUTO_TEST_CASE(TheSquaresContactsLieOnTheLayersOfTheirVerdicts) {
  const Case c = read_case_file(std::string(PUSHCERT_CASES_DIR) + "/square.json");
  const DxfExport dxf = dxf_export(c, content_of(c));
  std::map<std::string, std::size_t> lines;
  std::map<std::string, std::string> label_layer;
  for (const Entity& e : entities(dxf.text)) {
    if (e.type == "LINE") ++lines[e.layer];
    if (e.type == "TEXT") label_layer[e.groups.find(1)->second] = e.layer;
  }
  BOOST_TEST(lines["PUSHCERT_CONTACT_CONTROLLABLE"] == 2u);
  BOOST_TEST(lines["PUSHCERT_CONTACT_STLC"] == 0u);
  BOOST_TEST(lines["PUSHCERT_CONTACT_STABLE"] == 0u);
  BOOST_TEST(lines["PUSHCERT_CONTACT_NO_DIRECTION"] == 0u);
  BOOST_TEST(lines["PUSHCERT_MINIMAL_STLC_SET"] == 2u);
  BOOST_TEST(label_layer["bottom"] == "PUSHCERT_CONTACT_CONTROLLABLE");
  BOOST_TEST(label_layer["top"] == "PUSHCERT_CONTACT_CONTROLLABLE");
  BOOST_TEST(dxf.regions == 4u);
  std::map<std::string, std::size_t> polylines;
  for (const Entity& e : entities(dxf.text))
    if (e.type == "LWPOLYLINE") ++polylines[e.layer];
  BOOST_TEST(polylines["PUSHCERT_STABLE_CCW"] == 2u);
  BOOST_TEST(polylines["PUSHCERT_STABLE_CW"] == 2u);
  BOOST_TEST(polylines["PUSHCERT_PART_OUTLINE"] == 1u);
}

// The bundled drawing's six parts (curves flattened, holes, a contact layer, a disk),
// imported to cases, exported and imported again: the same geometry. Two parts' COFs
// are area centroids with denominator 26 and one with a large one: those are rounded.
BOOST_AUTO_TEST_CASE(TheBundledDrawingsPartsComeBackExactly) {
  ImportOptions options;
  options.mu = Rational(1, 4);
  const DrawingImport parts =
      import_drawing("fixture_parts.dxf", test::slurp(fs::path(PUSHCERT_CASES_DIR) / "cad" / "fixture_parts.dxf"), options);
  BOOST_REQUIRE(parts.parts.size() == 6u);
  std::size_t rounded_parts = 0;
  for (const ImportedPart& p : parts.parts) {
    const DxfExport dxf = round_trip(read_case(p.text));
    if (dxf.rounded) ++rounded_parts;
    BOOST_TEST(dxf.rounded <= 2u, p.name);
  }
  BOOST_TEST(rounded_parts == 3u);
}

// Decimals beyond a double's 17 digits (0.1000000000000000000001), a hole, a contact
// given by its ends and two by edges: all come back exactly, and the file holds the
// decimal as written. The negative control: through a double that coordinate would be
// 0.1, so the round trip above would fail had it been written with dxfReal.
BOOST_AUTO_TEST_CASE(DecimalsBeyondADoublesPrecisionComeBackExactly) {
  const Case c = read_case(kDecimalCase);
  const DxfExport dxf = round_trip(c);
  BOOST_TEST(dxf.rounded == 0u);
  BOOST_TEST(dxf.text.find("\n 10\n0.1000000000000000000001\n") != std::string::npos);
  BOOST_TEST(Rational(to_double(Q("0.1000000000000000000001"))) != Q("0.1000000000000000000001"));
  const Case back = reimported(dxf.text, c.mu);
  BOOST_TEST(back.name == "plate_with_hole");
  BOOST_TEST(back.slider.support().holes.size() == 1u);
}

// Thirds are no decimals: the square of side 2/3 has 8 vertex coordinates, a contact of
// 2 ends and its COF (1/3, 1/3): 8 + 4 + 2 coordinates, of which those equal to 2/3 or
// 1/3 are rounded.
BOOST_AUTO_TEST_CASE(RationalsThatAreNoDecimalsAreRoundedAndCounted) {
  const Case c = read_case(R"({"name": "thirds", "slider": {"vertices": [["0", "0"], ["2/3", "0"], ["2/3", "2/3"], ["0", "2/3"]]},
    "mu": "1/2", "contacts": [{"id": "bottom", "type": "line", "edge": 0}]})");
  const DxfExport dxf = dxf_export(c, content_of(c));
  BOOST_TEST(dxf.coordinates == 14u);
  // Zeros: 4 of the vertices', 3 of the contact's ends (0, 0) and (2/3, 0); the COF
  // (1/3, 1/3) is rounded.
  BOOST_TEST(dxf.rounded == 14u - 7u);
  std::size_t rounded = 0;
  BOOST_TEST(dxf_number(Q("2/3"), &rounded) == "0.66666666666666667");
  BOOST_TEST(dxf_number(Q("-1/3"), &rounded) == "-0.33333333333333333");
  BOOST_TEST(dxf_number(Q("12.345"), &rounded) == "12.345");
  BOOST_TEST(dxf_number(Q("1000/3"), &rounded) == "333.33333333333333");
  BOOST_TEST(rounded == 3u);
}

// What a CAD program needs: the sections in order, the layer table with every layer
// the entities use, and the file's end.
BOOST_AUTO_TEST_CASE(TheFileHasTheSectionsAndLayersACadProgramReads) {
  const Case c = read_case(kDecimalCase);
  const std::string text = dxf_export(c, content_of(c)).text;
  std::size_t at = 0;
  for (const char* section : {"HEADER", "TABLES", "BLOCKS", "ENTITIES", "OBJECTS"}) {
    const std::size_t p = text.find("  0\nSECTION\n  2\n" + std::string(section) + "\n", at);
    BOOST_TEST(p != std::string::npos, section);
    at = p;
  }
  BOOST_TEST(text.size() >= 8u);
  BOOST_TEST(text.compare(text.size() - 8, 8, "  0\nEOF\n") == 0);
  for (const Entity& e : entities(text))
    BOOST_TEST((text.find("\n  2\n" + e.layer + "\n") < text.find("\nENTITIES\n")), e.layer);
  BOOST_TEST(text.find("$ACADVER\n  1\nAC1015\n") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(TheSameCaseGivesTheSameBytes) {
  const Case c = read_case(kDecimalCase);
  BOOST_TEST(dxf_export(c, content_of(c)).text == dxf_export(c, content_of(c)).text);
}

// Point contacts come back too (cases/l_shape.json has a point contact on an edge and
// one anywhere on an edge; here a pentagon adds one at a vertex, with its normal, which
// the drawing carries on PUSHCERT_POINT_NORMALS): each with its id, where it is and
// its normal's direction, or its edge.
BOOST_AUTO_TEST_CASE(PointContactsComeBackWithTheirNormalsAndEdges) {
  const Case l = read_case_file(std::string(PUSHCERT_CASES_DIR) + "/l_shape.json");
  round_trip(l);
  const Case c = read_case(R"({"name": "pentagon", "slider": {"vertices": [[0,0],[4,0],[5,3],[2,5],[-1,3]]},
      "mu": "1/4", "contacts": [{"id": "base", "type": "line", "edge": 0},
        {"id": "corner", "type": "point", "at": [4, 0], "normal": [-1, 1]},
        {"id": "side", "type": "point", "at": [0.5, 4]},
        {"id": "slide", "type": "point", "edge": 1}]})");
  BOOST_REQUIRE(c.contacts[2].type == ContactSpec::Type::kPoint);
  const DxfExport dxf = round_trip(c);
  BOOST_TEST(dxf.text.find("PUSHCERT_POINT_NORMALS") != std::string::npos);
  const std::map<std::string, std::string> back = point_contacts(reimported(dxf.text, c.mu));
  BOOST_TEST(back.at("corner") == "at 4,0 normal -1,1");
  BOOST_TEST(back.size() == 3u);
}
