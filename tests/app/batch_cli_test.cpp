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

namespace {

// An executable shell script in the scratch folder, standing in for pushcert-check.
fs::path fake_checker(const std::string& name, const std::string& body) {
  const fs::path p = scratch() / name;
  std::ofstream(p) << "#!/bin/sh\n" << body << "\n";
  fs::permissions(p, fs::perms::owner_all);
  return p;
}

// Files a stopped batch must not leave: temporaries, or an index or summary of parts whose
// certificates were not all checked.
void nothing_half_written(const fs::path& out) {
  if (!fs::exists(out)) return;
  for (const auto& e : fs::recursive_directory_iterator(out))
    BOOST_TEST(e.path().extension() != ".tmp", e.path());
  BOOST_TEST(!fs::exists(out / "index.html"));
}

}  // namespace

// The long-lived checker dies, hangs or talks nonsense: the batch says so and exits 1,
// and every part it finished keeps its summary; a run with the real checker resumes.
BOOST_AUTO_TEST_CASE(ACheckerThatDiesOrHangsStopsTheBatch) {
  const fs::path lib = library();
  struct Case {
    std::string what, checker, message;
  };
  const std::vector<Case> cases = {
      // The script is gone either before the batch writes its next request ("stopped reading
      // requests") or after ("died"): both are right, so only the exit status is pinned.
      {"dies", fake_checker("dies.sh", "read line; exit 7").string(), " (it exited with code 7) while checking "},
      {"killed", fake_checker("killed.sh", "read line; kill -9 $$").string(), " (it was killed by signal 9"},
      {"hangs", fake_checker("hangs.sh", "exec sleep 30").string() + " --check-timeout 0.5",
       "gave no verdict within 0.5 s (killed) while checking "},
      {"garbles", fake_checker("garbles.sh", "while read line; do echo nonsense; done").string(),
       "answered out of protocol (\"nonsense\")"},
  };
  for (const Case& c : cases) {
    const fs::path out = scratch() / ("checker_" + c.what);
    const Run r = run("batch " + lib.string() + " -o " + out.string() + " --checker " + c.checker);
    BOOST_TEST(r.code == 1, c.what << ": " << r.err);
    BOOST_TEST(r.err.find("pushcert: error: the checker ") != std::string::npos, c.what << ": " << r.err);
    BOOST_TEST(r.err.find(c.message) != std::string::npos, c.what << ": " << r.err);
    if (c.what == "dies" || c.what == "killed")
      BOOST_TEST((r.err.find("the checker " + c.checker + " died") != std::string::npos ||
                  r.err.find("the checker " + c.checker + " stopped reading requests") != std::string::npos),
                 c.what << ": " << r.err);
    BOOST_TEST(r.err.find("the batch stopped") != std::string::npos, c.what << ": " << r.err);
    nothing_half_written(out);
    for (const char* part : {"frictionless", "offset_cof", "square"})
      BOOST_TEST(!fs::exists(out / part / "summary.json"), c.what << ": " << part);
  }
  // A checker that is not there is refused before anything is written.
  const Run missing = run("batch " + lib.string() + " -o " + (scratch() / "checker_missing").string() + " --checker " +
                          (scratch() / "no-such-checker").string());
  BOOST_TEST(missing.code == 2);
  BOOST_TEST(missing.err.find("--checker " + (scratch() / "no-such-checker").string() + ": not an executable file") !=
                 std::string::npos,
             missing.err);
  BOOST_TEST(!fs::exists(scratch() / "checker_missing"));
  // It answers the first three certificates, then is gone: parts whose certificates were
  // all answered are done, the rest are redone by the next run, which ends as a clean one.
  const fs::path out = scratch() / "checker_stops_later", clean = scratch() / "checker_clean";
  const std::string real = (fs::path(PUSHCERT_BINARY).parent_path() / "pushcert-check").string();
  const fs::path three = fake_checker(
      "three.sh", "n=0; while [ $n -lt 3 ] && read -r line; do printf '%s\\n' \"$line\"; n=$((n+1)); done | " + real +
                      " --batch -");
  const Run stopped = run("batch " + lib.string() + " -o " + out.string() + " --jobs 1 --check-timeout 20 --checker " +
                          three.string());
  BOOST_TEST(stopped.code == 1, stopped.err);
  // Gone before or after it read the fourth request: "stopped reading requests" or "died".
  BOOST_TEST(stopped.err.find("(it exited with code 0) while checking") != std::string::npos, stopped.err);
  nothing_half_written(out);
  BOOST_TEST(fs::exists(out / "frictionless" / "summary.json"));  // the first part by name: 2 certificates
  BOOST_TEST(!fs::exists(out / "offset_cof" / "summary.json"));
  const Run resumed = run("batch " + lib.string() + " -o " + out.string());
  BOOST_TEST(resumed.out.find("3 certified (1 already done)") != std::string::npos, resumed.out);
  BOOST_TEST(run("batch " + lib.string() + " -o " + clean.string()).code == 2);
  BOOST_TEST(slurp(out / "index.html") == slurp(clean / "index.html"));
  BOOST_TEST(slurp(out / "offset_cof" / "report.html") == slurp(clean / "offset_cof" / "report.html"));
}

// A checker that rejects every certificate: its verdicts reach the reports and the exit code.
BOOST_AUTO_TEST_CASE(RejectedCertificatesAreReported) {
  const fs::path lib = library(), out = scratch() / "rejecting";
  const fs::path no = fake_checker("rejects.sh", "while read line; do echo '3 pushcert-check: refuted: by the test'; done");
  const Run r = run("batch " + lib.string() + " -o " + out.string() + " --jobs 2 --checker " + no.string());
  BOOST_TEST(r.code == 1);
  BOOST_TEST(r.err.find("pushcert-check rejected certificates of 3 part(s)") != std::string::npos, r.err);
  BOOST_TEST(slurp(out / "index.html").find("REJECTED") != std::string::npos);
  BOOST_TEST(slurp(out / "square" / "report.html").find("refuted: by the test") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(BadUsageIsRejected) {
  BOOST_TEST(run("batch").code == 2);
  BOOST_TEST(run("batch " + (scratch() / "nowhere").string() + " -o x").code == 2);
}
