#define BOOST_TEST_MODULE query_cli
#include <boost/test/unit_test.hpp>

// The results database as a user meets it: `pushcert batch` writes OUT/library.sqlite,
// every row agrees with the files beside it (each certificate's SHA-256, the checker's
// verdict, the margins of the index), `pushcert query` prints rows as a table, JSON or
// CSV, and the queries of docs/reports.md give what they promise, two runs compared.

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "reports/sha256.h"
#include "tests/support/process.h"

namespace fs = std::filesystem;
using pushcert::test::Run;
using pushcert::test::slurp;

namespace {

fs::path scratch() { return pushcert::test::scratch("pushcert_query_cli"); }
Run run(const std::string& args) { return pushcert::test::run(PUSHCERT_BINARY, args, scratch()); }
const std::string kLibrary = std::string(PUSHCERT_CASES_DIR) + "/library";

// The bundled library, certified once.
const fs::path& library_out() {
  static const fs::path out = [] {
    const fs::path o = scratch() / "lib";
    const Run r = run("batch " + kLibrary + " -o " + o.string());
    BOOST_TEST_REQUIRE(r.code == 0, r.err);
    return o;
  }();
  return out;
}

nlohmann::json rows(const fs::path& out, const std::string& sql, const std::string& more = "") {
  const Run r = run("query " + out.string() + " \"" + sql + "\" --json" + more);
  BOOST_TEST_REQUIRE(r.code == 0, sql << ": " << r.err);
  return nlohmann::json::parse(r.out);
}

// The queries of docs/reports.md, "The results database", word for word.
const char* kNoStlcPair =
    "SELECT part FROM parts WHERE status <> 'bad_input' AND NOT EXISTS (SELECT 1 FROM contact_sets s "
    "WHERE s.part = parts.part AND s.minimal_stlc = 1 AND s.size <= 2) ORDER BY part";
const char* kBestMargin =
    "SELECT part, members, friction_margin_exact AS delta, cof_margin_exact AS epsilon FROM contact_sets "
    "WHERE friction_margin IS NOT NULL ORDER BY friction_margin DESC, part";
const char* kRejected =
    "SELECT part, certificate, checker_exit, checker_message FROM contact_sets WHERE checker_exit <> 0 "
    "ORDER BY part, set_index";
const char* kChanged =
    "SELECT part, b.status AS status_before, a.status AS status_now, b.stlc AS stlc_before, a.stlc AS stlc_now "
    "FROM parts a JOIN before.parts b USING (part) WHERE a.status <> b.status OR a.stlc <> b.stlc "
    "OR a.controllable <> b.controllable ORDER BY part";

}  // namespace

BOOST_AUTO_TEST_CASE(EveryRowAgreesWithTheFilesBesideIt) {
  const fs::path& out = library_out();
  BOOST_TEST(rows(out, "SELECT count(*) AS n FROM parts")[0]["n"] == 24);
  // Each certificate: the file is there, its bytes hash to the row's SHA-256, and the
  // checker accepted it, as the part's report says.
  const nlohmann::json sets = rows(out, "SELECT certificate, certificate_sha256, checker_exit FROM contact_sets");
  BOOST_TEST(sets.size() == 209u);  // the certificates of the library (tests/app/library_certificates.sha256)
  for (const nlohmann::json& s : sets) {
    const fs::path cert = out / s["certificate"].get<std::string>();
    BOOST_TEST(fs::exists(cert), cert);
    BOOST_TEST(pushcert::sha256_hex(slurp(cert)) == s["certificate_sha256"].get<std::string>(), cert);
    BOOST_TEST(s["checker_exit"] == 0);
  }
  // Each part: its summary's verdicts, and a set's members are its members' rows.
  for (const nlohmann::json& p : rows(out, "SELECT part, controllable, stlc, line_contacts FROM parts")) {
    const nlohmann::json summary = nlohmann::json::parse(slurp(out / p["part"].get<std::string>() / "summary.json"));
    BOOST_TEST(summary["stlc"].get<bool>() == (p["stlc"] == 1), p["part"]);
    BOOST_TEST(summary["controllable"].get<bool>() == (p["controllable"] == 1), p["part"]);
    BOOST_TEST(summary["line_contacts"] == p["line_contacts"], p["part"]);
  }
  const nlohmann::json mismatched = rows(
      out,
      "SELECT s.part, s.set_index FROM contact_sets s WHERE s.size <> (SELECT count(*) FROM set_members m "
      "WHERE m.part = s.part AND m.set_index = s.set_index)");
  BOOST_TEST(mismatched.empty(), mismatched.dump());
}

BOOST_AUTO_TEST_CASE(TheDocumentedQueriesAnswerWhatTheySay) {
  const fs::path& out = library_out();
  // corners_no_pure_force is not STLC with all its contacts (its summary says so), so
  // it has no STLC pair; every part whose minimal STLC sets are pairs is absent.
  const nlohmann::json none = rows(out, kNoStlcPair);
  bool corners = false;
  for (const nlohmann::json& r : none) corners = corners || r["part"] == "corners_no_pure_force";
  BOOST_TEST(corners, none.dump());
  for (const nlohmann::json& r : none) {
    const nlohmann::json sizes = rows(out, "SELECT min(size) AS k FROM contact_sets WHERE minimal_stlc = 1 AND part = '" +
                                               r["part"].get<std::string>() + "'");
    BOOST_TEST((sizes[0]["k"].is_null() || sizes[0]["k"].get<int>() > 2), r["part"]);
  }
  // The best margins are the index's: one row per part with a minimal STLC set.
  const nlohmann::json best = rows(out, kBestMargin);
  BOOST_TEST(best.size() == rows(out, "SELECT DISTINCT part FROM contact_sets WHERE minimal_stlc = 1").size());
  const std::string index = slurp(out / "index.html");
  for (const nlohmann::json& r : best) BOOST_TEST(index.find(r["part"].get<std::string>()) != std::string::npos);
  BOOST_TEST(rows(out, kRejected).empty());
}

BOOST_AUTO_TEST_CASE(TwoRunsAreComparedWithAnAttachedDatabase) {
  // The library again, with rect_2x1 frictionless: nothing is controllable any more.
  const fs::path lib = scratch() / "changed_lib";
  fs::create_directories(lib);
  for (const auto& e : fs::directory_iterator(kLibrary)) fs::copy_file(e.path(), lib / e.path().filename());
  std::string text = slurp(lib / "rect_2x1.json");
  const std::size_t mu = text.find("\"mu\": ");
  BOOST_TEST_REQUIRE(mu != std::string::npos);
  const std::size_t end = text.find(',', mu);
  text.replace(mu, end - mu, "\"mu\": 0");
  std::ofstream(lib / "rect_2x1.json") << text;
  const fs::path after = scratch() / "changed_out";
  BOOST_TEST_REQUIRE(run("batch " + lib.string() + " -o " + after.string()).code == 0);
  const nlohmann::json changed = rows(after, kChanged, " --attach before=" + library_out().string());
  BOOST_TEST_REQUIRE(changed.size() == 1u, changed.dump());
  BOOST_TEST(changed[0]["part"] == "rect_2x1");
  BOOST_TEST(changed[0]["stlc_before"] == 1);
  BOOST_TEST(changed[0]["stlc_now"] == 0);
}

BOOST_AUTO_TEST_CASE(RowsPrintAsATableAsJsonAndAsCsv) {
  const fs::path& out = library_out();
  const std::string sql = "SELECT part, line_contacts, NULL AS missing FROM parts ORDER BY part LIMIT 2";
  const Run table = run("query " + out.string() + " \"" + sql + "\"");
  BOOST_TEST(table.code == 0);
  BOOST_TEST(table.out ==
             "part      line_contacts  missing\n"
             "--------  -------------  -------\n"
             "bar_10x1  7              NULL\n"
             "c_shape   6              NULL\n"
             "(2 rows)\n");
  const Run csv = run("query " + (out / "library.sqlite").string() + " \"" + sql + "\" --csv");
  BOOST_TEST(csv.out == "part,line_contacts,missing\r\nbar_10x1,7,\r\nc_shape,6,\r\n");
  const nlohmann::json json = rows(out, sql);
  BOOST_TEST(json[0]["line_contacts"] == 7);  // a number, not text
  BOOST_TEST(json[0]["missing"].is_null());
  // A value with a comma or a quote is quoted in CSV.
  const Run quoted = run("query " + out.string() + " \"SELECT 'a,b' AS x, 'say \\\"hi\\\"' AS y\" --csv");
  BOOST_TEST(quoted.out == "x,y\r\n\"a,b\",\"say \"\"hi\"\"\"\r\n", quoted.out);
}

BOOST_AUTO_TEST_CASE(BadQueriesExitTwoAndChangeNothing) {
  const fs::path& out = library_out();
  const std::string before = slurp(out / "library.sqlite");
  const Run write = run("query " + out.string() + " \"DELETE FROM parts\"");
  BOOST_TEST(write.code == 2);
  BOOST_TEST(write.err.find("readonly") != std::string::npos, write.err);
  BOOST_TEST(slurp(out / "library.sqlite") == before);
  const Run syntax = run("query " + out.string() + " \"SELEC part FROM parts\"");
  BOOST_TEST(syntax.code == 2);
  BOOST_TEST(syntax.err == "pushcert query: the query: near \"SELEC\": syntax error\n", syntax.err);
  const Run missing = run("query " + (scratch() / "nowhere").string() + " \"SELECT 1\"");
  BOOST_TEST(missing.code == 2);
  BOOST_TEST(missing.err.find("no results database there") != std::string::npos, missing.err);
  BOOST_TEST(!fs::exists(scratch() / "nowhere"));
  BOOST_TEST(run("query " + out.string()).code == 2);
  BOOST_TEST(run("query " + out.string() + " \"SELECT 1\" --json --csv").code == 2);
  const Run attach = run("query " + out.string() + " \"SELECT 1\" --attach 1x=" + out.string());
  BOOST_TEST(attach.code == 2);
  BOOST_TEST(attach.err.find("pushcert query: --attach '1x=") == 0u, attach.err);
}
