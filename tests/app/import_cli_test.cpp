#define BOOST_TEST_MODULE import_cli
#include <boost/test/unit_test.hpp>

// `pushcert import` as a user runs it: drawings of several parts through import and
// then batch with every certificate accepted, every written coordinate the file's own
// decimal, each kind of bad input with its message and exit code and nothing written,
// --keep-going, --json.

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "reports/case_reader.h"
#include "reports/rational_literal.h"
#include "tests/support/process.h"

namespace fs = std::filesystem;
using pushcert::test::Run;
using pushcert::test::slurp;

namespace {

const fs::path kDrawings = fs::path(PUSHCERT_CASES_DIR) / ".." / "tests" / "reports" / "drawings";

fs::path scratch() { return pushcert::test::scratch("pushcert_import_cli"); }

Run run(const std::string& args) { return pushcert::test::run(PUSHCERT_BINARY, args, scratch()); }

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

std::string dxf(const std::string& header, const std::string& entities) {
  return "  0\nSECTION\n  2\nHEADER\n" + header + "  0\nENDSEC\n  0\nSECTION\n  2\nENTITIES\n" + entities +
         "  0\nENDSEC\n  0\nEOF\n";
}

std::string line(const std::string& handle, const std::string& x0, const std::string& y0, const std::string& x1,
                 const std::string& y1, const std::string& layer = "PART") {
  return "  0\nLINE\n  5\n" + handle + "\n  8\n" + layer + "\n 10\n" + x0 + "\n 20\n" + y0 + "\n 11\n" + x1 + "\n 21\n" +
         y1 + "\n";
}

// A closed polygon of LINEs through the given points (strings), handles prefix + k.
std::string polygon(const std::string& prefix, const std::vector<std::pair<std::string, std::string>>& p) {
  std::string s;
  for (std::size_t k = 0; k < p.size(); ++k)
    s += line(prefix + std::to_string(k), p[k].first, p[k].second, p[(k + 1) % p.size()].first, p[(k + 1) % p.size()].second);
  return s;
}

pushcert::Rational Q(const std::string& text) {
  std::string why;
  return *pushcert::parse_rational_literal(text, &why);
}

// Runs import of `file` into a new folder and checks the refusal: exit code 2, the
// message's words on stderr, and no folder written.
void refused(const fs::path& file, const std::string& words, const std::string& extra = "") {
  const fs::path out = scratch() / ("refused_" + file.stem().string());
  const Run r = run("import " + file.string() + " -o " + out.string() + " --mu 1/4 " + extra);
  BOOST_TEST(r.code == 2, file);
  BOOST_TEST(r.err.find(words) != std::string::npos, r.err);
  BOOST_TEST(!fs::exists(out), out);
}

}  // namespace

BOOST_AUTO_TEST_CASE(DrawingsOfSeveralPartsImportAndBatchAcceptsEveryCertificate) {
  const fs::path parts = scratch() / "parts", out = scratch() / "library";
  const Run r = run("import " + (kDrawings / "parts_with_holes.dxf").string() + " " +
                    (kDrawings / "rounded_corner.dxf").string() + " " + (kDrawings / "tab_relative.svg").string() +
                    " -o " + parts.string() + " --mu 1/4");
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(r.out.find("parts_with_holes.dxf: dxf, units in, 3 part(s), 0 gap(s) closed") != std::string::npos, r.out);
  const auto files = pushcert::test::json_files(parts);
  BOOST_TEST(files.size() == 6u);
  BOOST_TEST(fs::exists(parts / "bracket.json"));  // named by the TEXT inside it
  BOOST_TEST(fs::exists(parts / "parts_with_holes-1.json"));
  for (const fs::path& f : files) BOOST_CHECK_NO_THROW(pushcert::read_case_file(f.string()));
  // The square with holes: the designer's two contacts, one named by its TEXT; its COF
  // the drawing's POINT.
  const nlohmann::json square = nlohmann::json::parse(slurp(parts / "parts_with_holes-1.json"));
  BOOST_TEST(square["contacts"].size() == 2u);
  BOOST_TEST(square["contacts"][0]["id"] == "fence");
  BOOST_TEST(square["slider"]["center_of_friction"] == nlohmann::json({"4", "8"}));
  // Its holes in the support region: the square one as drawn, the round one inscribed
  // in its circle (radius 2 about (5, 5)), so that no support point lies in a hole.
  const nlohmann::json& holes = square["slider"]["support"]["holes"];
  BOOST_REQUIRE(holes.size() == 2u);
  BOOST_TEST(holes[1] == nlohmann::json::parse(R"([["7","1"],["9","1"],["9","2.5"],["7","2.5"]])"));
  for (const nlohmann::json& v : holes[0]) {
    const pushcert::Rational dx = Q(v[0]) - pushcert::Rational(5), dy = Q(v[1]) - pushcert::Rational(5);
    BOOST_TEST(dx * dx + dy * dy <= pushcert::Rational(4));
  }
  const nlohmann::json disk = nlohmann::json::parse(slurp(parts / "parts_with_holes-3.json"));
  BOOST_TEST(disk["slider"]["circle"]["radius"] == "3");
  const Run b = run("batch " + parts.string() + " -o " + out.string());
  BOOST_TEST(b.code == 0, b.err);
  BOOST_TEST(b.out.find("6 parts: 6 certified (0 already done), 0 bad input") != std::string::npos, b.out);
  BOOST_TEST(slurp(out / "index.html").find("REJECTED") == std::string::npos);
}

// Decimals with more digits than a double holds, "-0" and an exponent: the case holds
// each as the same rational, and the COF is the exact centroid.
BOOST_AUTO_TEST_CASE(EveryWrittenCoordinateIsTheFilesDecimalExactly) {
  const std::vector<std::pair<std::string, std::string>> pts = {
      {"-0", "0.1"}, {"12.3456789012345678901", "0.1"}, {"1.23456789012345678901E+01", "7.000000000000000000003"},
      {"0", "7.000000000000000000003"}};
  const fs::path f = write("exact.dxf", dxf("", polygon("E", pts)));
  const fs::path out = scratch() / "exact";
  const Run r = run("import " + f.string() + " -o " + out.string() + " --mu 0.3");
  BOOST_TEST(r.code == 0, r.err);
  const nlohmann::json c = nlohmann::json::parse(slurp(out / "exact-1.json"));
  const nlohmann::json& v = c["slider"]["vertices"];
  BOOST_REQUIRE(v.size() == 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    BOOST_TEST((Q(v[k][0]) == Q(pts[k].first)), k);
    BOOST_TEST((Q(v[k][1]) == Q(pts[k].second)), k);
  }
  BOOST_TEST(c["mu"] == "3/10");
}

BOOST_AUTO_TEST_CASE(EveryBadInputIsRefusedWithItsMessageAndNothingWritten) {
  const std::string square = polygon("S", {{"0", "0"}, {"10", "0"}, {"10", "10"}, {"0", "10"}});
  refused(scratch() / "missing.dxf", "missing.dxf: cannot be read");
  refused(write("open.dxf", dxf("", line("L1", "0", "0", "10", "0") + line("L2", "10", "0", "10", "10"))),
          "open.dxf: LINE L1 (line 11): open outline: the end (0, 0) meets no other end");
  refused(write("bowtie.dxf", dxf("", polygon("B", {{"0", "0"}, {"4", "4"}, {"4", "0"}, {"0", "4"}}))),
          "self-intersecting outline: LINE B0");
  refused(write("contact.dxf", dxf("", square + line("C1", "2", "5", "8", "5", "CONTACTS"))),
          "contact.dxf: LINE C1 (line 67): the contact segment lies on no hull edge of a part");
  refused(write("overlap.dxf", dxf("", square + polygon("T", {{"5", "5"}, {"15", "5"}, {"15", "15"}, {"5", "15"}}))),
          "overlapping outlines");
  refused(write("unit.dxf", dxf("  9\n$INSUNITS\n 70\n3\n", square)), "unit.dxf: line 8: unknown unit: $INSUNITS = 3");
  refused(write("binary.dxf", "AutoCAD Binary DXF\r\n"), "a binary DXF");
  refused(write("cof.dxf", dxf("", square + "  0\nPOINT\n  5\nP1\n  8\nCOF\n 10\n20\n 20\n5\n")),
          "cof.dxf: POINT P1 (line 67): the center-of-friction point lies inside no part");
  refused(write("ellipse.dxf", dxf("", "  0\nELLIPSE\n  5\nE1\n  8\n0\n 10\n0\n 20\n0\n 11\n4\n 21\n0\n 40\n0.5\n")),
          "ellipse.dxf: ELLIPSE E1 (line 11): the part has no line contact");
  refused(write("words.txt", "hello\nworld\n"), "words.txt: line 2: 'world' is not a point");
  refused(write("note.md", "# notes\n"), "not a drawing pushcert reads");
  refused(write("ok.dxf", dxf("", square)), "unknown unit 'km'", "--units km");
  const fs::path out = scratch() / "no_mu";
  const Run r = run("import " + write("ok2.dxf", dxf("", square)).string() + " -o " + out.string());
  BOOST_TEST(r.code == 2);
  BOOST_TEST(r.err.find("--mu M (the friction coefficient is physics, not a default)") != std::string::npos, r.err);
  BOOST_TEST(!fs::exists(out));
}

// One good part and one open chain: without --keep-going nothing is written; with it
// the good part is written, the bad one listed, and the exit code is 1.
BOOST_AUTO_TEST_CASE(KeepGoingWritesTheGoodPartsAndListsTheBad) {
  const fs::path f = write("mixed.dxf", dxf("", polygon("S", {{"0", "0"}, {"10", "0"}, {"10", "10"}, {"0", "10"}}) +
                                                    line("X1", "20", "0", "30", "0")));
  const fs::path out = scratch() / "mixed";
  BOOST_TEST(run("import " + f.string() + " -o " + out.string() + " --mu 1/4").code == 2);
  BOOST_TEST(!fs::exists(out));
  const Run r = run("import " + f.string() + " -o " + out.string() + " --mu 1/4 --keep-going");
  BOOST_TEST(r.code == 1, r.err);
  BOOST_TEST(r.err.find("LINE X1") != std::string::npos, r.err);
  BOOST_TEST(r.out.find("left out: LINE X1") != std::string::npos, r.out);
  BOOST_TEST(pushcert::test::json_files(out).size() == 1u);
}

BOOST_AUTO_TEST_CASE(JsonSaysWhatWasRead) {
  const fs::path out = scratch() / "json";
  const Run r = run("import " + (kDrawings / "rounded_corner.dxf").string() + " -o " + out.string() + " --mu 1/4 --json");
  BOOST_TEST(r.code == 0, r.err);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const nlohmann::json& d = j["drawings"][0];
  BOOST_TEST(d["format"] == "dxf");
  BOOST_TEST(d["units"] == "mm");
  BOOST_TEST(d["tolerance"] == "1/25000");  // the drawing's size 40 / 10^6
  BOOST_TEST(d["chord_tolerance"] == "1/25");
  BOOST_TEST(d["parts"][0]["contacts"] == 4);
  BOOST_TEST(d["parts"][0]["curves_flattened"] == 1);
  BOOST_TEST(d["gaps_closed"].empty());
  // Run again into the same folder: the same files, byte for byte.
  const std::string first = slurp(out / "rounded_corner-1.json");
  BOOST_TEST(run("import " + (kDrawings / "rounded_corner.dxf").string() + " -o " + out.string() + " --mu 1/4").code == 0);
  BOOST_TEST(slurp(out / "rounded_corner-1.json") == first);
}

BOOST_AUTO_TEST_CASE(AFolderHoldingOtherCaseFilesIsRefused) {
  const fs::path out = scratch() / "occupied";
  fs::create_directories(out);
  write("occupied/other.json", "{}");
  const Run r = run("import " + (kDrawings / "rectangle_lines.dxf").string() + " -o " + out.string() + " --mu 1/4");
  BOOST_TEST(r.code == 2);
  BOOST_TEST(r.err.find("holds other case files (other.json)") != std::string::npos, r.err);
}

// The bundled drawing (cases/cad/fixture_parts.dxf, the main job's): six parts, the
// plate with its designer's contacts, its hole and its COF mark, two inserts of one
// block, a slot with a hole, a disk and a spline cam; all certified by batch.
BOOST_AUTO_TEST_CASE(TheBundledDrawingImportsIntoSixPartsThatBatchCertifies) {
  const fs::path parts = scratch() / "cad_parts", out = scratch() / "cad_library";
  const Run r = run("import " + (fs::path(PUSHCERT_CASES_DIR) / "cad" / "fixture_parts.dxf").string() + " -o " +
                    parts.string() + " --mu 1/4");
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(pushcert::test::json_files(parts).size() == 6u);
  const nlohmann::json plate = nlohmann::json::parse(slurp(parts / "plate.json"));
  BOOST_TEST(plate["contacts"][0]["id"] == "fence");
  BOOST_TEST(plate["contacts"][1]["id"] == "pusher");
  BOOST_TEST(plate["slider"]["center_of_friction"] == nlohmann::json({"24", "15"}));
  BOOST_TEST(plate["slider"]["support"]["holes"].size() == 1u);
  BOOST_TEST(nlohmann::json::parse(slurp(parts / "disk.json"))["slider"]["circle"]["radius"] == "10");
  const Run b = run("batch " + parts.string() + " -o " + out.string());
  BOOST_TEST(b.code == 0, b.err);
  BOOST_TEST(b.out.find("6 parts: 6 certified (0 already done), 0 bad input") != std::string::npos, b.out);
  BOOST_TEST(slurp(out / "index.html").find("REJECTED") == std::string::npos);
}

// A drawing laid out as FreeCAD's R12 export writes one (tried on a real export of a
// bracket): no handles, the outline in a BLOCK placed by an INSERT at the origin, every
// coordinate carrying float noise (60.00000000000003, 1.9539925233402755e-14) so that
// ends meet only within 1e-13, and an ARC given from 29.999999999997662 to -180.0
// degrees (negative and beyond a half turn: 150 degrees counterclockwise from 30). The
// part: a 50 x 20 plate whose top edge has a half-round notch of radius 5 about (25, 20).
BOOST_AUTO_TEST_CASE(AFreeCadStyleExportImportsWithItsNoiseAndNegativeArcAngles) {
  auto entity_line = [](const std::string& x0, const std::string& y0, const std::string& x1, const std::string& y1) {
    return "  0\nLINE\n  8\n0\n 62\n0\n 10\n" + x0 + "\n 20\n" + y0 + "\n 30\n0.0\n 11\n" + x1 + "\n 21\n" + y1 +
           "\n 31\n0.0\n";
  };
  // The notch: the arc from (30, 20) through (25, 15) to (20, 20) is the lower half of
  // the circle, from -0 to -180 degrees clockwise, that is from 180 to 360
  // counterclockwise; FreeCAD writes it as start 180.00000000000003, end -2.5e-14.
  const std::string block =
      "  0\nBLOCK\n  8\n0\n  2\nPLATE\n 70\n0\n 10\n0.0\n 20\n0.0\n 30\n0.0\n  3\nPLATE\n" +
      entity_line("0.0", "0.0", "50.00000000000003", "1.7763568394002505e-15") +
      entity_line("50.00000000000003", "1.7763568394002505e-15", "50.0", "20.000000000000014") +
      entity_line("50.0", "20.000000000000014", "30.000000000000018", "20.0") +
      "  0\nARC\n  8\n0\n 62\n0\n 10\n25.000000000000007\n 20\n20.0\n 30\n0.0\n 40\n5.000000000000011\n"
      " 50\n180.00000000000003\n 51\n-2.5e-14\n" +
      entity_line("19.999999999999996", "20.0", "1.9539925233402755e-14", "20.0") +
      entity_line("1.9539925233402755e-14", "20.0", "0.0", "0.0") + "  0\nENDBLK\n";
  const std::string text = "  0\nSECTION\n  2\nHEADER\n  9\n$ACADVER\n  1\nAC1009\n  0\nENDSEC\n"
                           "  0\nSECTION\n  2\nBLOCKS\n" + block + "  0\nENDSEC\n"
                           "  0\nSECTION\n  2\nENTITIES\n  0\nINSERT\n  2\nPLATE\n  8\n0\n 62\n0\n"
                           " 10\n0.0\n 20\n0.0\n 30\n0.0\n  0\nENDSEC\n  0\nEOF\n";
  const fs::path drawing = write("freecad_style.dxf", text), out = scratch() / "freecad_parts";
  const Run r = run("import " + drawing.string() + " --mu 1/4 -o " + out.string());
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  BOOST_TEST(r.out.find("1 part(s)") != std::string::npos, r.out);
  BOOST_TEST(r.out.find("gap(s) closed") != std::string::npos, r.out);
  BOOST_TEST(r.out.find("1 curve(s) flattened") != std::string::npos, r.out);
  const pushcert::Case c = pushcert::read_case_file((out / "PLATE.json").string());
  // The notch dips below the top edge: some vertex of the outline lies near (25, 15),
  // inside the plate, and none above y = 20 + noise.
  bool notch = false;
  for (const pushcert::Vec2& v : c.slider.vertices()) {
    const pushcert::Vec2 at = v + c.slider.cof_case();
    notch = notch || (std::abs(pushcert::to_double(at.x) - 25) < 0.5 && std::abs(pushcert::to_double(at.y) - 15) < 0.05);
    BOOST_TEST(pushcert::to_double(at.y) < 20.001);
  }
  BOOST_TEST(notch);
  const Run b = run("batch " + out.string() + " -o " + (scratch() / "freecad_out").string());
  BOOST_TEST(b.code == 0, b.err);
  BOOST_TEST(b.out.find("1 parts: 1 certified") != std::string::npos, b.out);
  const std::string report = slurp(scratch() / "freecad_out" / "PLATE" / "report.html");
  BOOST_TEST(report.find("REJECTED") == std::string::npos);
  BOOST_TEST(report.find("center of friction &asymp; (") != std::string::npos);  // noise: decimals shown
}

// Point contacts drawn on the point-contact layer: a POINT on an edge, a POINT at a
// corner with its pusher's normal drawn on the point-normal layer, a LINE along a whole
// edge (a point pusher anywhere on it), each named by the text on it; a POINT on no
// outline is refused with its entity.
BOOST_AUTO_TEST_CASE(PointContactsAreReadFromTheirLayers) {
  auto point = [](const std::string& handle, const std::string& x, const std::string& y) {
    return "  0\nPOINT\n  5\n" + handle + "\n  8\nPOINT_CONTACTS\n 10\n" + x + "\n 20\n" + y + "\n";
  };
  auto text = [](const std::string& x, const std::string& y, const std::string& t) {
    return "  0\nTEXT\n  8\nPOINT_CONTACTS\n 10\n" + x + "\n 20\n" + y + "\n 40\n0.5\n  1\n" + t + "\n";
  };
  const std::string plate = polygon("P", {{"0", "0"}, {"40", "0"}, {"40", "20"}, {"0", "20"}});
  const std::string drawing =
      dxf("", plate + point("A1", "10", "0") + text("10", "0", "pin") + point("A2", "40", "20") +
                  text("40", "20", "corner") + line("A3", "40", "20", "39", "19", "POINT_NORMALS") +
                  line("A4", "0", "20", "0", "0", "POINT_CONTACTS") + text("0", "10", "wall"));
  const fs::path out = scratch() / "points";
  const Run r = run("import " + write("points.dxf", drawing).string() + " --mu 1/4 -o " + out.string());
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  const nlohmann::json c = nlohmann::json::parse(slurp(out / "points-1.json"));
  std::map<std::string, nlohmann::json> by_id;
  for (const nlohmann::json& k : c["contacts"]) by_id[k["id"].get<std::string>()] = k;
  BOOST_TEST(by_id.at("pin")["type"] == "point");
  BOOST_TEST(by_id.at("pin")["at"] == nlohmann::json::parse(R"(["10", "0"])"));
  BOOST_TEST(!by_id.at("pin").contains("normal"));  // on an edge: the edge's inward normal
  BOOST_TEST(by_id.at("corner")["normal"] == nlohmann::json::parse(R"(["-1", "-1"])"));
  BOOST_TEST(by_id.at("wall")["type"] == "point");
  BOOST_TEST(by_id.at("wall").contains("edge"));
  BOOST_TEST(by_id.count("h1") == 1u);  // the hull's line contacts stay
  const pushcert::Case read = pushcert::read_case_file((out / "points-1.json").string());
  BOOST_TEST(read.contacts.size() == 7u);  // 4 hull edges and 3 point contacts
  const Run b = run("batch " + out.string() + " -o " + (scratch() / "points_out").string());
  BOOST_TEST(b.code == 0, b.err);
  refused(write("stray_point.dxf", dxf("", plate + point("B7", "50", "50"))), "POINT B7");
  refused(write("stray_point.dxf", dxf("", plate + point("B7", "50", "50"))),
          "the point contact lies on no part's outline");
}
