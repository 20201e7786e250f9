// `pushcert reproduce`: as a researcher runs it.
#define BOOST_TEST_MODULE reproduce_cli
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/process.h"

using namespace pushcert::test;
namespace fs = std::filesystem;

namespace {

const std::string kBin = PUSHCERT_BINARY;
const std::string kCases = PUSHCERT_CASES_DIR;

// The command run in `dir`, so that relative paths (-o out, --cases cases, the default
// report folder) land there.
std::string in(const fs::path& dir) { return "cd '" + dir.string() + "' && " + kBin; }

const nlohmann::json* item(const nlohmann::json& doc, const std::string& id) {
  for (const auto& i : doc["items"])
    if (i["id"] == id) return &i;
  return nullptr;
}

}  // namespace

BOOST_AUTO_TEST_CASE(OneItemRunsAndTheOthersAreListedAsNotRun) {
  const fs::path dir = scratch("reproduce_cli") / "one";
  fs::create_directories(dir);
  const Run r = run(in(dir), "reproduce --item prop4 --json", dir);
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  BOOST_TEST(doc["seed"] == 1996);
  std::set<std::string> ids;
  for (const auto& i : doc["items"]) {
    ids.insert(i["id"].get<std::string>());
    BOOST_TEST(!i["claim"].get<std::string>().empty());
    BOOST_TEST(i["command"] == "pushcert reproduce --item " + i["id"].get<std::string>());
    if (i["id"] == "prop4") {
      BOOST_TEST(i["status"] == "reproduced");
      BOOST_TEST(i["instances"].get<long>() > 0);
      BOOST_TEST(!i["detail"].get<std::string>().empty());
    } else {
      BOOST_TEST(i["status"] == "not_run", i["id"]);
    }
  }
  for (const char* id : {"prop1", "prop2", "prop3", "prop4", "prop5", "prop6", "thm1", "thm2", "thm3", "thm4", "thm5", "thm6", "thm7",
                         "cor1", "cor2", "sec4"})
    BOOST_TEST(ids.count(id) == 1u, id);
  // --json alone writes no report.
  BOOST_TEST(!fs::exists(dir / "reproduction"));
}

BOOST_AUTO_TEST_CASE(TheReportHasItsThreeFormsAndFigures) {
  const fs::path dir = scratch("reproduce_cli") / "report";
  fs::create_directories(dir);
  const Run r = run(in(dir), "reproduce --item prop3,sec4 -o out", dir);
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  BOOST_TEST(r.out.find("prop3: reproduced") != std::string::npos);
  BOOST_TEST(r.out.find("2 reproduced, 0 failed") != std::string::npos);
  const std::string html = slurp(dir / "out" / "report.html");
  const std::string md = slurp(dir / "out" / "report.md");
  const nlohmann::json doc = nlohmann::json::parse(slurp(dir / "out" / "report.json"));
  BOOST_TEST(html.find("<svg") != std::string::npos);  // figures inline
  BOOST_TEST(html.find("Chattering error against the switching period") != std::string::npos);
  BOOST_TEST(html.find("pushcert reproduce --item sec4") != std::string::npos);
  BOOST_TEST(md.find("](figures/prop3-0.svg)") != std::string::npos);
  BOOST_TEST(md.find("## thm7") != std::string::npos);  // listed, not run
  BOOST_TEST(slurp(dir / "out" / "figures" / "prop3-0.svg").find("<svg") == 0u);
  BOOST_TEST(fs::exists(dir / "out" / "figures" / "sec4-4.svg"));  // the five scenes' plans
  BOOST_TEST((*item(doc, "sec4"))["status"] == "reproduced");
  BOOST_TEST((*item(doc, "thm7"))["status"] == "not_run");
}

BOOST_AUTO_TEST_CASE(AFailedItemIsReportedAndSetsTheExitCode) {
  // The bundled cases without the scenes' fig13: the planning item cannot run its
  // first experiment and must say so, in the report and in the exit code.
  const fs::path dir = scratch("reproduce_cli") / "failed";
  fs::create_directories(dir / "cases");
  fs::copy(kCases, dir / "cases", fs::copy_options::recursive);
  fs::remove(dir / "cases" / "scenes" / "fig13.json");
  const Run r = run(in(dir), "reproduce --item sec4,thm1 --cases cases --json -o out", dir);
  BOOST_TEST(r.code == 1, r.err);
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  BOOST_TEST((*item(doc, "sec4"))["status"] == "failed");
  BOOST_TEST((*item(doc, "sec4"))["detail"].get<std::string>().find("fig13") != std::string::npos);
  BOOST_TEST((*item(doc, "thm1"))["status"] == "reproduced");
  BOOST_TEST(slurp(dir / "out" / "report.html").find("class=\"failed\">failed") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(BadUsageIsNamedAndWritesNothing) {
  const fs::path dir = scratch("reproduce_cli") / "bad";
  fs::create_directories(dir);
  Run r = run(in(dir), "reproduce --item prop9 -o out", dir);
  BOOST_TEST(r.code == 2);
  BOOST_TEST(r.err.find("unknown item 'prop9'") != std::string::npos, r.err);
  BOOST_TEST(r.err.find("prop1") != std::string::npos);  // the valid ids are listed
  r = run(in(dir), "reproduce --cases " + (dir / "nowhere").string() + " -o out", dir);
  BOOST_TEST(r.code == 2);
  BOOST_TEST(r.err.find("--cases") != std::string::npos, r.err);
  r = run(in(dir), "reproduce --seed -4 -o out", dir);
  BOOST_TEST(r.code == 2);
  r = run(in(dir), "reproduce --frobnicate", dir);
  BOOST_TEST(r.code == 2);
  // A case that does not read is bad input, with its file named.
  fs::create_directories(dir / "cases");
  fs::copy(kCases, dir / "cases", fs::copy_options::recursive);
  std::ofstream(dir / "cases" / "square.json") << R"({"name": "square", "slider": {"vertices": [[0, 0]]}})";
  r = run(in(dir), "reproduce --cases cases -o out", dir);
  BOOST_TEST(r.code == 2);
  BOOST_TEST(r.err.find("square.json") != std::string::npos, r.err);
  BOOST_TEST(!fs::exists(dir / "out"));
  r = run(in(dir), "reproduce --help", dir);
  BOOST_TEST(r.code == 0);
  BOOST_TEST(r.out.find("usage: pushcert reproduce") != std::string::npos);
}
