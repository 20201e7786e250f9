#define BOOST_TEST_MODULE dxf_export_cli
#include <boost/test/unit_test.hpp>

// `pushcert certify --dxf` and `pushcert design --dxf` as a user runs them: the drawing
// written, imported back with the export's layers to the same case, the design's best
// set on its layer, the rounding said on stderr and in --json, and bad paths refused
// with exit code 2 before anything is computed or written.

#include <filesystem>
#include <fstream>
#include <string>

#include "reports/case_reader.h"
#include "reports/json_document.h"
#include "tests/support/process.h"

namespace fs = std::filesystem;
using pushcert::test::Run;
using pushcert::test::slurp;

namespace {

fs::path scratch() { return pushcert::test::scratch("pushcert_dxf_export_cli"); }

Run run(const std::string& args) { return pushcert::test::run(PUSHCERT_BINARY, args, scratch()); }

const std::string kSquare = std::string(PUSHCERT_CASES_DIR) + "/square.json";
const std::string kRect = std::string(PUSHCERT_CASES_DIR) + "/library/rect_2x1.json";
const std::string kReadBack = " --outline-layer 'PUSHCERT_PART_*' --contact-layer 'PUSHCERT_CONTACT_*' --cof-layer PUSHCERT_COF";

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

BOOST_AUTO_TEST_CASE(CertifyWritesADrawingThatImportsBackToTheSquare) {
  const fs::path dxf = scratch() / "square.dxf", parts = scratch() / "square_parts";
  const Run r = run("certify " + kSquare + " --dxf " + dxf.string());
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(r.out.find("drawing written to " + dxf.string()) != std::string::npos, r.out);
  BOOST_TEST(r.err.empty(), r.err);  // every coordinate of the square is an integer
  const Run back = run("import " + dxf.string() + " --mu 1/2 -o " + parts.string() + kReadBack);
  BOOST_TEST(back.code == 0, back.err);
  const pushcert::Case c = pushcert::read_case_file((parts / "square.json").string());
  const pushcert::Case original = pushcert::read_case_file(kSquare);
  BOOST_TEST((c.slider.vertices().size() == 4u && c.slider.cof_case() == original.slider.cof_case()));
  BOOST_REQUIRE(c.contacts.size() == 2u);
  BOOST_TEST(c.contacts[0].id == "bottom");
  BOOST_TEST(c.contacts[1].id == "top");
}

// rect_2x1 (cases/library): design ranks its minimal STLC sets; the best-ranked one is
// drawn on PUSHCERT_BEST_SET, the first lexicographic one on PUSHCERT_MINIMAL_STLC_SET.
BOOST_AUTO_TEST_CASE(DesignDrawsTheFirstMinimalAndTheBestRankedSets) {
  const fs::path dxf = scratch() / "rect.dxf";
  const Run r = run("design " + kRect + " --dxf " + dxf.string());
  BOOST_TEST(r.code == 0, r.err);
  const std::string text = slurp(dxf);
  BOOST_TEST(count(text, "\n  8\nPUSHCERT_BEST_SET\n") >= 2u);
  BOOST_TEST(count(text, "\n  8\nPUSHCERT_MINIMAL_STLC_SET\n") >= 2u);
  BOOST_TEST(text.find("best-ranked minimal STLC set") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(CoordinatesThatAreNoDecimalsAreRoundedAndSaidSo) {
  const fs::path c = scratch() / "thirds.json", dxf = scratch() / "thirds.dxf";
  std::ofstream(c) << R"({"name": "thirds", "slider": {"vertices": [["0", "0"], ["2/3", "0"], ["2/3", "2/3"], ["0", "2/3"]]},
    "mu": "1/2", "contacts": [{"id": "bottom", "type": "line", "edge": 0}]})";
  const Run r = run("certify " + c.string() + " --dxf " + dxf.string() + " --json");
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(r.err.find("7 of 14 coordinates are not decimal and were rounded") != std::string::npos, r.err);
  const pushcert::JsonNode doc = pushcert::parse_json_document(r.out);
  const pushcert::JsonNode* d = doc.find("dxf");
  BOOST_REQUIRE(d != nullptr);
  BOOST_TEST(d->find("rounded")->text == "7");
  BOOST_TEST(d->find("coordinates")->text == "14");
}

BOOST_AUTO_TEST_CASE(CertifiedRegionsGetTheirLayers) {
  const fs::path dxf = scratch() / "certified.dxf";
  const Run r = run("certify " + kSquare + " --set bottom --directions certified --grid 20 --samples 200 --dxf " +
                    dxf.string());
  BOOST_TEST(r.code == 0, r.err);
  const std::string text = slurp(dxf);
  BOOST_TEST(count(text, "\n  8\nPUSHCERT_CERTIFIED_CCW\n") >= 1u);
  BOOST_TEST(count(text, "\n  8\nPUSHCERT_CERTIFIED_CW\n") >= 1u);
}

// A folder, a path under a file, no value: exit code 2, the reason, nothing written.
BOOST_AUTO_TEST_CASE(BadDxfPathsAreRefusedBeforeAnythingIsWritten) {
  const fs::path file = scratch() / "plain_file";
  std::ofstream(file) << "x";
  const fs::path under = file / "out.dxf";
  for (const std::string& command : {std::string("certify"), std::string("design")}) {
    Run r = run(command + " " + kSquare + " --dxf " + scratch().string());
    BOOST_TEST(r.code == 2, command);
    BOOST_TEST(r.err.find("--dxf: " + scratch().string() + " is a folder") != std::string::npos, r.err);
    r = run(command + " " + kSquare + " --dxf " + under.string());
    BOOST_TEST(r.code == 2, command);
    BOOST_TEST(r.err.find("is not a folder") != std::string::npos, r.err);
    BOOST_TEST(!fs::exists(under));
    r = run(command + " " + kSquare + " --dxf");
    BOOST_TEST(r.code == 2, command);
  }
  // A bad case: nothing written either.
  const fs::path dxf = scratch() / "never.dxf";
  const Run r = run("certify " + scratch().string() + "/missing.json --dxf " + dxf.string());
  BOOST_TEST(r.code == 2);
  BOOST_TEST(!fs::exists(dxf));
}
