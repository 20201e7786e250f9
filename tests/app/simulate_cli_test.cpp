#define BOOST_TEST_MODULE simulate_cli
#include <boost/test/unit_test.hpp>

// pushcert simulate run as a user runs it (docs/simulate.md): the document, the files
// of -o, the same command giving the same bytes, a refutation's witness as feet, and
// bad input (exit code 2, a message naming the flag or field, nothing written).

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/process.h"

namespace fs = std::filesystem;

namespace {

using pushcert::test::Run;

fs::path scratch() { return pushcert::test::scratch("pushcert_simulate_cli_test"); }
Run run(const std::string& args) { return pushcert::test::run(PUSHCERT_BINARY, args, scratch()); }
const std::string kSquare = std::string(PUSHCERT_CASES_DIR) + "/square.json";

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p) << text;
  return p;
}

}  // namespace

BOOST_AUTO_TEST_CASE(TheJsonDocumentHoldsTheVerdictTheFeetAndTheCalibration) {
  // Feet in the case frame of the square (COF at the origin): weights 1 and 1 at
  // (1/2, 0) and (-1/2, 0), mean at the COF. The translation along the normal sticks.
  const fs::path feet = write("feet.json", R"({"feet": [["1/2", 0, 1], ["-1/2", 0, 1]]})");
  const Run r = run("simulate " + kSquare + " --contact bottom --translation 0,1 --feet " + feet.string() + " --json");
  BOOST_REQUIRE_MESSAGE(r.code == 0, r.err);
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  BOOST_TEST(doc["format"] == "pushcert-simulation-v1");
  BOOST_TEST(doc["stuck"] == true);
  BOOST_TEST(doc["max_slip"].get<double>() <= doc["tolerance"].get<double>());
  BOOST_TEST(doc["feet"].dump() == R"([["1/2","0","1"],["-1/2","0","1"]])");
  BOOST_TEST(doc["direction"].dump() == R"(["0","1","0"])");
  BOOST_TEST(doc["dt"].get<double>() == 1.0 / 200);
  BOOST_TEST(doc["velocity_iterations"].get<int>() == 20);
  BOOST_TEST(doc["foot_mass_by_load"] == true);
  BOOST_TEST(doc["steps"].get<int>() > 0);
  BOOST_TEST(doc["trajectory"]["time"].size() == doc["trajectory"]["slip"].size());
}

BOOST_AUTO_TEST_CASE(AWitnessFromProbeSlipsAndOutputFilesAreWritten) {
  const Run cert = run("probe " + kSquare + " --contact bottom --cor=-11/10,-1 --sense ccw --json");
  BOOST_REQUIRE_MESSAGE(cert.code == 0, cert.err);
  const fs::path file = write("cert.json", cert.out);
  const fs::path dir = scratch() / "out";
  const Run r = run("simulate " + kSquare + " --contact bottom --cor=-11/10,-1 --sense ccw --witness " + file.string() +
                    " -o " + dir.string());
  BOOST_REQUIRE_MESSAGE(r.code == 0, r.err);
  BOOST_TEST(r.out.find("verdict: slipped") != std::string::npos);
  const nlohmann::json doc = nlohmann::json::parse(pushcert::test::slurp(dir / "simulate.json"));
  BOOST_TEST(doc["stuck"] == false);
  BOOST_TEST(doc["feet"].size() == 2u);
  const std::string html = pushcert::test::slurp(dir / "simulate.html");
  BOOST_TEST(html.find("<animateTransform") != std::string::npos);
  BOOST_TEST(html.find("<script") == std::string::npos);
  BOOST_TEST(pushcert::test::slurp(dir / "simulate.svg").find("<polyline") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(TheSameCommandGivesTheSameDocument) {
  const std::string args = "simulate " + kSquare + " --contact bottom --direction 1,4,1 --feet random:5 --seed 3 "
                           "--distance 1 --json";
  const Run a = run(args), b = run(args);
  BOOST_REQUIRE(a.code == 0);
  BOOST_TEST(a.out == b.out);
  const Run other = run("simulate " + kSquare + " --contact bottom --direction 1,4,1 --feet random:5 --seed 4 "
                        "--distance 1 --json");
  BOOST_TEST(other.out != a.out);
}

BOOST_AUTO_TEST_CASE(BadInputExitsTwoNamingTheFieldAndWritesNothing) {
  const fs::path off = write("off.json", R"({"feet": [["1/2", 0, 1], ["-1/4", 0, 1]]})");
  const fs::path outside = write("outside.json", R"({"feet": [[3, 0, 1], [-3, 0, 1]]})");
  const fs::path typo = write("typo.json", R"({"feet": [[0, 0]]})");
  const fs::path not_cert = write("notcert.json", R"({"kind": "controllability"})");
  const struct {
    std::string args, message;
  } cases[] = {
      {"--contact bottom --translation 0,1 --feet " + off.string(), "feet: the weighted mean of the feet is (1/8, 0)"},
      {"--contact bottom --translation 0,1 --feet " + outside.string(), "feet[0]: the point (3, 0)"},
      {"--contact bottom --translation 0,1 --feet " + typo.string(), "feet[0]: expected a foot [x, y, weight]"},
      {"--contact bottom --translation 0,1 --witness " + not_cert.string(), "kind: not a refutation certificate"},
      {"--contact bottom --translation 0,0", "--translation: the zero vector is not a direction"},
      {"--contact bottom --direction 0,0,0", "--direction: the zero twist is not a direction"},
      {"--contact bottom", "give exactly one of --direction"},
      {"--contact nowhere --translation 0,1", "nowhere"},
      {"--contact bottom --translation 0,1 --feet random:0", "--feet: 'random:0'"},
      {"--contact bottom --translation 0,1 --seed 3", "--seed goes with --feet random:N"},
      {"--contact bottom --translation 0,1 --mu-support 0", "--mu-support: 0 is not positive"},
      {"--contact bottom --translation 0,1 --distance -1", "--distance: -1 is not positive"},
      {"--contact bottom --translation 0,1 --frobnicate", "--frobnicate"},
  };
  for (const auto& c : cases) {
    const fs::path dir = scratch() / "never";
    const Run r = run("simulate " + kSquare + " " + c.args + " -o " + dir.string());
    BOOST_TEST(r.code == 2, c.args << ": exit " << r.code);
    BOOST_TEST(r.err.find(c.message) != std::string::npos, c.args << ": " << r.err);
    BOOST_TEST(!fs::exists(dir));
  }
}
