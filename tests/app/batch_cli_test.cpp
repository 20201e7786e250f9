#define BOOST_TEST_MODULE batch_cli
#include <boost/test/unit_test.hpp>

// `pushcert batch`: a part library certified into reports, bad parts recorded, and a
// stopped batch resumed without losing or redoing finished parts.

#include <filesystem>
#include <fstream>

#include "tests/support/process.h"

namespace fs = std::filesystem;

namespace {

using pushcert::test::Run;
using pushcert::test::slurp;

fs::path scratch() { return pushcert::test::scratch("pushcert_batch_cli"); }

// Here stderr is a file, not a terminal: progress comes one line per part.
Run run(const std::string& args) { return pushcert::test::run(PUSHCERT_BINARY, args, scratch()); }

fs::path library() {
  const fs::path lib = scratch() / "lib";
  fs::create_directories(lib);
  for (const char* name : {"square.json", "frictionless.json", "offset_cof.json"})
    fs::copy_file(fs::path(PUSHCERT_CASES_DIR) / name, lib / name, fs::copy_options::overwrite_existing);
  std::ofstream(lib / "broken.json") << R"({"name": "broken", "slider": {"vertices": [[0,0],[1,0]]}, "mu": 0, "contacts": []})";
  return lib;
}

}  // namespace

BOOST_AUTO_TEST_CASE(ALibraryIsCertifiedAndABadPartIsRecorded) {
  const fs::path lib = library(), out = scratch() / "out";
  const Run r = run("batch " + lib.string() + " -o " + out.string());
  BOOST_TEST(r.code == 2);  // one bad part
  BOOST_TEST(r.out.find("4 parts: 3 certified (0 already done), 1 bad input") != std::string::npos, r.out);
  const std::string index = slurp(out / "index.html");
  BOOST_TEST(index.find("<a href=\"square/report.html\">square</a>") != std::string::npos);
  BOOST_TEST(index.find("bad input: slider.vertices: a polygon needs at least 3 vertices") != std::string::npos);
  BOOST_TEST(index.find("REJECTED") == std::string::npos);
  for (const char* f : {"square/report.html", "square/summary.json", "square/bottom+top.cert.json",
                        "frictionless/bottom.cert.json", "offset_cof/report.html"})
    BOOST_TEST(fs::exists(out / f), "missing " << f);
  BOOST_TEST(!fs::exists(out / "broken"));
  const std::string report = slurp(out / "square" / "report.html");
  BOOST_TEST(report.find("all 4 claims established") != std::string::npos);  // the checker's verdict
  // Progress is reported part by part (stderr is not a terminal here).
  BOOST_TEST(r.err.find("[4/4]") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(AStoppedBatchResumesWhereItStopped) {
  const fs::path lib = library(), out = scratch() / "resume";
  BOOST_TEST(run("batch " + lib.string() + " -o " + out.string()).code == 2);
  const auto stamp = fs::last_write_time(out / "square" / "report.html");
  // As if the batch had been killed while certifying offset_cof: its summary is missing.
  fs::remove(out / "offset_cof" / "summary.json");
  const Run again = run("batch " + lib.string() + " -o " + out.string());
  BOOST_TEST(again.out.find("3 certified (2 already done)") != std::string::npos, again.out);
  BOOST_TEST(fs::exists(out / "offset_cof" / "summary.json"));
  BOOST_TEST((fs::last_write_time(out / "square" / "report.html") == stamp));  // not redone
  // A changed part is redone: its fingerprint no longer matches.
  std::string text = slurp(lib / "square.json");
  text.replace(text.find("\"mu\": \"1/2\""), 11, "\"mu\": \"1/3\"");
  std::ofstream(lib / "square.json") << text;
  const Run changed = run("batch " + lib.string() + " -o " + out.string());
  BOOST_TEST(changed.out.find("3 certified (2 already done)") != std::string::npos, changed.out);
}

BOOST_AUTO_TEST_CASE(BadUsageIsRejected) {
  BOOST_TEST(run("batch").code == 2);
  BOOST_TEST(run("batch " + (scratch() / "nowhere").string() + " -o x").code == 2);
}
