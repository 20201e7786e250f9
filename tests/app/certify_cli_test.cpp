#define BOOST_TEST_MODULE certify_cli
#include <boost/test/unit_test.hpp>

// `pushcert certify` and `pushcert steer` as a user runs them.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/process.h"

#include "reports/json_document.h"
#include "reports/rational_literal.h"

namespace fs = std::filesystem;
using pushcert::JsonNode;

namespace {

using pushcert::test::Run;
using pushcert::test::slurp;

fs::path scratch() { return pushcert::test::scratch("pushcert_certify_cli"); }

Run run(const std::string& binary, const std::string& args) { return pushcert::test::run(binary, args, scratch()); }

Run run_pushcert(const std::string& args) { return run(PUSHCERT_BINARY, args); }

const std::string kSquare = std::string(PUSHCERT_CASES_DIR) + "/square.json";

}  // namespace

BOOST_AUTO_TEST_CASE(TheDefaultSetsAreEachContactAloneAndAllTogether) {
  const Run r = run_pushcert("certify " + kSquare);
  BOOST_TEST(r.code == 0);
  BOOST_TEST(r.out.find("{bottom}: controllable, not STLC") != std::string::npos, r.out);
  BOOST_TEST(r.out.find("{top}: controllable, not STLC") != std::string::npos);
  BOOST_TEST(r.out.find("{bottom, top}: controllable, STLC") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(TheJsonHasTheDocumentedShapeAndIsByteIdentical) {
  const Run a = run_pushcert("certify " + kSquare + " --json");
  const Run b = run_pushcert("certify " + kSquare + " --json");
  BOOST_TEST(a.code == 0);
  BOOST_TEST(a.out == b.out);
  const JsonNode doc = pushcert::parse_json_document(a.out);
  BOOST_TEST(doc.find("case")->text == "square");
  const JsonNode* sets = doc.find("sets");
  BOOST_REQUIRE(sets);
  BOOST_TEST(sets->items.size() == 3u);
  for (const char* key : {"contacts", "small_time_accessible", "controllable", "stlc", "theorems", "certificate"})
    BOOST_TEST(sets->items[2].find(key) != nullptr, "missing " << key);
  BOOST_TEST(sets->items[2].find("stlc")->boolean);
}

BOOST_AUTO_TEST_CASE(EverySubsetIsCertifiedWithSetsAll) {
  const Run r = run_pushcert("certify " + std::string(PUSHCERT_CASES_DIR) + "/l_shape.json --sets all --json");
  BOOST_TEST(r.code == 0);
  const JsonNode doc = pushcert::parse_json_document(r.out);
  BOOST_TEST(doc.find("sets")->items.size() == 3u);  // two line contacts: 2^2 - 1 sets
}

BOOST_AUTO_TEST_CASE(WrittenCertificatesAreAcceptedByTheChecker) {
  const fs::path dir = scratch() / "certs";
  const Run r = run_pushcert("certify " + kSquare + " -o " + dir.string());
  BOOST_TEST(r.code == 0, r.err);
  for (const char* name : {"bottom.cert.json", "top.cert.json", "bottom+top.cert.json", "certify.json"})
    BOOST_TEST(fs::exists(dir / name), "missing " << name);
  const Run check = run(PUSHCERT_CHECK_BINARY, (dir / "bottom+top.cert.json").string() + " " + kSquare);
  BOOST_TEST(check.code == 0, check.err);
  // The same certificate against another case is the wrong case.
  const Run wrong = run(PUSHCERT_CHECK_BINARY,
                        (dir / "bottom+top.cert.json").string() + " " + PUSHCERT_CASES_DIR + "/legs.json");
  BOOST_TEST(wrong.code == 4);
}

BOOST_AUTO_TEST_CASE(APartWithManyEdgesIsCertifiedAndChecked) {
  // Every edge of a 48-gon (integer vertices near an ellipse) a contact: the set of all
  // of them has some 200 extreme directions, which takes the convex-hull method of the
  // positive span. Every certificate is re-checked by pushcert-check; a corrupted
  // coefficient of the whole set's STLC witness is rejected.
  std::string vertices, contacts;
  for (int i = 0; i < 48; ++i) {
    const double a = 6.283185307179586 * (i + 0.3 * ((i * 7) % 5) / 5.0) / 48;
    vertices += (i ? "," : "") + std::string("[") + std::to_string(std::lround(1000 * std::cos(a))) + "," +
                std::to_string(std::lround(700 * std::sin(a))) + "]";
    contacts += (i ? "," : "") + std::string(R"({"id": "e)") + std::to_string(i) + R"(", "type": "line", "edge": )" +
                std::to_string(i) + "}";
  }
  const fs::path file = scratch() / "p48.json";
  std::ofstream(file) << R"({"name": "p48", "slider": {"vertices": [)" << vertices
                      << R"(]}, "mu": "1/2", "contacts": [)" << contacts << "]}";
  const fs::path dir = scratch() / "certs48";
  const Run r = run_pushcert("certify " + file.string() + " -o " + dir.string());
  BOOST_TEST(r.code == 0, r.err);
  // The whole set's label is too long for a file name: first and last ids, the count
  // between and a digest.
  fs::path cert;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().filename().string().rfind("e0+46_more+e47_", 0) == 0) cert = entry.path();
  BOOST_REQUIRE(!cert.empty());
  BOOST_TEST(cert.filename().string().size() == std::string("e0+46_more+e47_").size() + 12 + 10);
  const std::string text = slurp(cert);
  BOOST_TEST(text.find("\"opposite_pairs\"") != std::string::npos);
  const Run check = run(PUSHCERT_CHECK_BINARY, cert.string() + " " + file.string());
  BOOST_TEST(check.code == 0, check.err);
  // Corrupt the first "minus" coefficient list's first nonzero entry.
  const std::size_t minus = text.find("\"minus\"");
  BOOST_REQUIRE(minus != std::string::npos);
  std::size_t q = text.find('"', text.find('[', minus) + 1);
  while (text.compare(q, 3, "\"0\"") == 0) q = text.find('"', text.find(',', q) + 1);
  std::string bad = text;
  bad.insert(q + 1, "7");
  const fs::path bad_cert = scratch() / "bad48.cert.json";
  std::ofstream(bad_cert) << bad;
  const Run rejected = run(PUSHCERT_CHECK_BINARY, bad_cert.string() + " " + file.string());
  BOOST_TEST(rejected.code == 3, rejected.out << rejected.err);
}

BOOST_AUTO_TEST_CASE(BadSetsAreBadInput) {
  BOOST_TEST(run_pushcert("certify " + kSquare + " --set nosuch").code == 2);
  BOOST_TEST(run_pushcert("certify " + kSquare + " --set bottom,bottom").code == 2);
  BOOST_TEST(run_pushcert("certify " + std::string(PUSHCERT_CASES_DIR) + "/l_shape.json --set bottom,corner").code == 2);
  BOOST_TEST(run_pushcert("certify " + kSquare + " --sets some").code == 2);
  BOOST_TEST(run_pushcert("certify").code == 2);
}

BOOST_AUTO_TEST_CASE(SteerPrintsAPlanThatLandsOnTheGoal) {
  const Run r = run_pushcert("steer " + kSquare + " --set bottom --from 0,0,0 --to=-3,1/2,90 --json");
  BOOST_TEST(r.code == 0, r.err);
  const JsonNode doc = pushcert::parse_json_document(r.out);
  const JsonNode& segments = *doc.find("segments");
  BOOST_REQUIRE(!segments.items.empty());
  const JsonNode& end = *segments.items.back().find("end");
  BOOST_TEST(std::abs(std::stod(end.items[0].text) + 3) < 1e-9);
  BOOST_TEST(std::abs(std::stod(end.items[1].text) - 0.5) < 1e-9);
  BOOST_TEST(std::abs(std::stod(end.items[2].text) - 90) < 1e-7);
  BOOST_TEST(std::stod(doc.find("landing_error")->text) < 1e-9);
  // Not controllable: a frictionless edge only translates.
  BOOST_TEST(run_pushcert("steer " + std::string(PUSHCERT_CASES_DIR) + "/frictionless.json --set bottom --from 0,0,0 --to 1,1,1")
                 .code == 2);
  BOOST_TEST(run_pushcert("steer " + kSquare + " --set bottom --from 0,0 --to 1,1,1").code == 2);
}

BOOST_AUTO_TEST_CASE(DesignRanksMinimalSetsByFrictionMargin) {
  const Run r = run_pushcert("design " + kSquare + " --bits 8 --json");
  BOOST_TEST(r.code == 0, r.err);
  const JsonNode doc = pushcert::parse_json_document(r.out);
  const JsonNode& stlc = *doc.find("stlc");
  BOOST_REQUIRE(stlc.items.size() == 1u);
  BOOST_TEST(stlc.items[0].find("contacts")->items.size() == 2u);
  // {bottom, top} stays STLC for every mu' > 0: the margin is mu (1 - 2^-8).
  BOOST_TEST(stlc.items[0].find("friction_margin")->text == "255/512");
  // A positive COF margin below the hull limit 1, to a resolution of 1/256.
  const pushcert::Rational cof = *pushcert::parse_rational_literal(stlc.items[0].find("cof_margin")->text, nullptr);
  BOOST_TEST(pushcert::sign(cof) > 0);
  BOOST_TEST((cof < pushcert::Rational(1)));
  BOOST_TEST(doc.find("controllable")->items.size() == 2u);
  BOOST_TEST(run_pushcert("design " + kSquare + " --bits 0").code == 2);
  BOOST_TEST(run_pushcert("design").code == 2);
}
