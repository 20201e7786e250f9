#define BOOST_TEST_MODULE adversary_cli
#include <boost/test/unit_test.hpp>

// The adversary commands run as a user runs them: output formats, the two flag
// spellings, exact witnesses in the output, bad input (exit code 2, a message naming
// the flag or field, no output written), and a map killed and resumed.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/rational_literal.h"
#include "tests/support/process.h"

namespace fs = std::filesystem;

namespace {

using pushcert::test::Run;

fs::path scratch() { return pushcert::test::scratch("pushcert_adversary_cli_test"); }
Run run(const std::string& args) { return pushcert::test::run(PUSHCERT_BINARY, args, scratch()); }
const std::string kSquare = std::string(PUSHCERT_CASES_DIR) + "/square.json";

pushcert::Rational exact(const nlohmann::json& s) {
  std::string why;
  const auto q = pushcert::parse_rational_literal(s.get<std::string>(), &why);
  BOOST_REQUIRE_MESSAGE(q, why);
  return *q;
}

// prefix, then `count` copies of `item` separated by commas, then suffix.
std::string many(const std::string& prefix, const std::string& item, std::size_t count, const std::string& suffix) {
  std::string out = prefix;
  for (std::size_t i = 0; i < count; ++i) out += (i ? "," : "") + item;
  return out + suffix;
}

}  // namespace

BOOST_AUTO_TEST_CASE(ProbeRefutesATranslationOutsideTheFrictionCone) {
  const Run r = run("probe " + kSquare + " --contact bottom --translation 1,1 --json --evaluations 500");
  BOOST_TEST(r.code == 0, r.err);
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  BOOST_TEST(doc["verdict"] == "refuted");
  BOOST_TEST(doc["slack"].get<double>() < 0);
  // The witness is exact: weights >= 0 summing to 1, COF exactly at the origin, points
  // in the square.
  pushcert::Rational total(0), mx(0), my(0);
  const auto& pts = doc["witness"]["points"];
  const auto& ws = doc["witness"]["weights"];
  BOOST_REQUIRE(pts.size() == ws.size());
  BOOST_REQUIRE(!pts.empty());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const pushcert::Rational w = exact(ws[i]), x = exact(pts[i][0]), y = exact(pts[i][1]);
    BOOST_TEST(pushcert::sign(w) >= 0);
    BOOST_TEST((x >= pushcert::Rational(-1) && x <= pushcert::Rational(1)));
    BOOST_TEST((y >= pushcert::Rational(-1) && y <= pushcert::Rational(1)));
    total += w;
    mx += w * x;
    my += w * y;
  }
  BOOST_TEST((total == pushcert::Rational(1)));
  BOOST_TEST(pushcert::sign(mx) == 0);
  BOOST_TEST(pushcert::sign(my) == 0);
}

BOOST_AUTO_TEST_CASE(ProbeAcceptsBothFlagSpellingsAndNegativeRationals) {
  const Run a = run("probe " + kSquare + " --contact bottom --cor=-3,0 --sense ccw --json --evaluations 500");
  const Run b = run("probe " + kSquare + " --contact=bottom --cor -3,0 --sense=ccw --json --evaluations=500");
  BOOST_TEST(a.code == 0, a.err);
  BOOST_TEST(a.out == b.out);
  const nlohmann::json doc = nlohmann::json::parse(a.out);
  BOOST_TEST(doc["verdict"] == "not_refuted");  // Stable's apex (-3, 0)
  BOOST_TEST(doc["in_stable"] == true);
  BOOST_TEST((doc["direction"] == nlohmann::json::array({"0", "3", "1"})));
  const Run c = run("probe " + kSquare + " --contact bottom --cor=-3/2,1/2 --sense cw --evaluations 500");
  BOOST_TEST(c.code == 0, c.err);
  BOOST_TEST(c.out.find("verdict: ") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(ProbeBadInputExitsTwoWithAMessage) {
  struct Bad {
    std::string args;
    std::string message;
  };
  const std::vector<Bad> bad = {
      {"probe " + kSquare + " --contact nowhere --translation 0,1", "no contact with id 'nowhere'"},
      {"probe " + kSquare + " --translation 0,1", "--contact ID is required"},
      {"probe " + kSquare + " --contact bottom", "give exactly one of"},
      {"probe " + kSquare + " --contact bottom --translation 0,1 --direction 1,0,0", "give exactly one of"},
      {"probe " + kSquare + " --contact bottom --cor=-3,x --sense ccw", "--cor: component 2 ('x')"},
      {"probe " + kSquare + " --contact bottom --cor 1,2", "--cor needs --sense"},
      {"probe " + kSquare + " --contact bottom --cor 1,2 --sense up", "--sense: 'up' is not ccw or cw"},
      {"probe " + kSquare + " --contact bottom --direction 0,0,0", "the zero twist is not a direction"},
      {"probe " + kSquare + " --contact bottom --direction 1,2", "expected 3 comma-separated numbers"},
      {"probe " + kSquare + " --contact bottom --translation 0,1 --samples many", "--samples: 'many'"},
      {"probe " + kSquare + " --contact bottom --translation 0,1 --frobnicate", "unknown option '--frobnicate'"},
      {"probe " + kSquare + " --contact bottom --translation", "--translation needs a value"},
      {"probe /nonexistent/case.json --contact bottom --translation 0,1", "/nonexistent/case.json"},
  };
  for (const Bad& b : bad) {
    const Run r = run(b.args);
    BOOST_TEST(r.code == 2, b.args);
    BOOST_TEST(r.err.find(b.message) != std::string::npos, b.args << " -> " << r.err);
    BOOST_TEST(r.out.empty(), b.args);
  }
  // A point contact is not probed (Stable and the adversary are for line contacts).
  const fs::path point = scratch() / "point.json";
  std::ofstream(point) << R"({"name": "p", "slider": {"vertices": [[-1,-1],[1,-1],[1,1],[-1,1]]}, "mu": "1/2",
    "contacts": [{"id": "tip", "type": "point", "at": [0, -1], "normal": [0, 1]}]})";
  const Run r = run("probe " + point.string() + " --contact tip --translation 0,1");
  BOOST_TEST(r.code == 2);
  BOOST_TEST(r.err.find("is not a line contact") != std::string::npos, r.err);
}

BOOST_AUTO_TEST_CASE(MapWritesTheHeatMapAndItsNumbers) {
  const fs::path dir = scratch() / "map_square";
  const Run r = run("map " + kSquare + " --contact bottom -o " + dir.string() +
                    " --grid 24 --samples 600 --translations 36");
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(r.out.find("Stable directions refuted: 0") != std::string::npos, r.out);
  const nlohmann::json doc = nlohmann::json::parse(pushcert::test::slurp(dir / "map.json"));
  BOOST_TEST(doc["directions"].get<int>() == 2 * 24 * 24 + 36);
  BOOST_TEST(doc["stable_directions_refuted"].get<int>() == 0);
  BOOST_TEST(doc["in_stable"].get<int>() > 0);
  BOOST_TEST(doc["refuted"].get<int>() > 0);
  const double share = doc["share_found_by_stable"].get<double>();
  BOOST_TEST((share > 0 && share < 1));  // Stable is conservative: it misses some
  BOOST_TEST(doc["ccw_rows"].size() == 24u);
  // The translations along the friction-cone edges' inside are in Stable; (1,1)-like
  // ones outside it are refuted.
  BOOST_TEST(doc["translations"]["in_stable"].get<int>() > 0);
  BOOST_TEST(doc["translations"]["refuted"].get<int>() > 0);
  const std::string svg = pushcert::test::slurp(dir / "map.svg");
  BOOST_TEST(svg.find("<svg") == 0u);
  BOOST_TEST(svg.find("Stable directions refuted: 0") != std::string::npos);
}

// The same map for any number of threads and on every run: map.svg byte for byte, and
// map.json but for its "seconds" (the measured times).
BOOST_AUTO_TEST_CASE(MapIsTheSameForAnyNumberOfThreads) {
  std::string first_json, first_svg;
  int runs = 0;
  for (const char* threads : {"1", "2", "3", "2"}) {
    const fs::path dir = scratch() / (std::string("map_threads_") + threads + "_" + std::to_string(runs));
    const Run r = run("map " + std::string(PUSHCERT_CASES_DIR) + "/offset_cof.json --contact bottom -o " +
                      dir.string() + " --grid 20 --samples 500 --translations 24 --threads " + threads);
    BOOST_TEST_REQUIRE(r.code == 0, r.err);
    nlohmann::ordered_json doc = nlohmann::ordered_json::parse(pushcert::test::slurp(dir / "map.json"));
    BOOST_TEST_REQUIRE(doc.contains("seconds"));
    doc.erase("seconds");
    const std::string json = doc.dump(), svg = pushcert::test::slurp(dir / "map.svg");
    if (runs++ == 0) {
      first_json = json;
      first_svg = svg;
      continue;
    }
    BOOST_TEST(json == first_json, "--threads " << threads);
    BOOST_TEST(svg == first_svg, "--threads " << threads);
  }
}

namespace {

// A map's outputs as a test compares them: map.json without "seconds", and map.svg.
std::string map_outputs(const fs::path& dir) {
  nlohmann::ordered_json doc = nlohmann::ordered_json::parse(pushcert::test::slurp(dir / "map.json"));
  BOOST_TEST(doc.contains("seconds"));
  doc.erase("seconds");
  return doc.dump(1) + "\n" + pushcert::test::slurp(dir / "map.svg");
}

std::size_t files_in(const fs::path& dir) {
  std::size_t n = 0;
  if (fs::exists(dir))
    for (const auto& e : fs::directory_iterator(dir)) n += e.path().filename().string().rfind("run-", 0) == 0;
  return n;
}

}  // namespace

// SIGKILL at seeded moments, five times, each run resuming what the last one left in
// map.partial/: the finished map equals an uninterrupted one's (but for "seconds"), and
// leaves no checkpoint and no temporary file. A cut-off or foreign run file is computed
// again, and another map's checkpoint is cleared.
BOOST_AUTO_TEST_CASE(AKilledMapResumesToTheSameOutputs) {
  const std::string offset = std::string(PUSHCERT_CASES_DIR) + "/offset_cof.json";
  const std::string options = " --contact bottom --grid 100 --samples 2000 --translations 360";
  const fs::path whole_dir = scratch() / "map_whole", out = scratch() / "map_killed";
  const auto t0 = std::chrono::steady_clock::now();
  const Run whole = run("map " + offset + options + " -o " + whole_dir.string());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  BOOST_TEST_REQUIRE(whole.code == 0, whole.err);
  BOOST_TEST(!fs::exists(whole_dir / "map.partial"));
  BOOST_TEST(whole.out.find("resumed") == std::string::npos, whole.out);
  const std::string expected = map_outputs(whole_dir);
  constexpr std::size_t kRuns = (2 * 100 * 100 + 360 + 511) / 512;  // 40

  const std::string binary = PUSHCERT_BINARY;
  const std::vector<std::string> argv = {binary, "map", offset, "--contact", "bottom", "--grid", "100",
                                        "--samples", "2000", "--translations", "360", "-o", out.string()};
  std::mt19937 rng(20261219);
  int killed = 0, midway = 0;
  for (int trial = 0; trial < 5; ++trial) {
    const pid_t pid = pushcert::test::spawn_quietly(argv);
    BOOST_TEST_REQUIRE(pid > 0);
    if (trial % 2 == 0) {
      // Soon after the run has saved one more run of directions, however fast or slow
      // the machine is at the moment.
      const std::size_t before = files_in(out / "map.partial");
      const auto give_up = std::chrono::steady_clock::now() + std::chrono::duration<double>(10 * seconds + 10);
      while (files_in(out / "map.partial") == before && pushcert::test::still_running(pid) &&
             std::chrono::steady_clock::now() < give_up)
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      std::this_thread::sleep_for(
          std::chrono::duration<double>(std::uniform_real_distribution<double>(0.0, 0.05)(rng) * seconds));
    } else {
      const double left = 1.0 - static_cast<double>(files_in(out / "map.partial")) / kRuns;
      std::this_thread::sleep_for(
          std::chrono::duration<double>(std::uniform_real_distribution<double>(0.1, 0.8)(rng) * left * seconds));
    }
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) ++killed;
    const std::size_t saved = files_in(out / "map.partial");
    if (saved > 0 && saved < kRuns) ++midway;
  }
  BOOST_TEST(killed >= 3);
  BOOST_TEST(midway >= 1);
  BOOST_TEST_MESSAGE("killed " << killed << " times, " << midway << " midway");

  // A run file cut short, and one whose key is another map's: both computed again.
  const fs::path partial = out / "map.partial";
  std::vector<fs::path> runs;
  for (const auto& e : fs::directory_iterator(partial))
    if (e.path().filename().string().rfind("run-", 0) == 0) runs.push_back(e.path());
  std::sort(runs.begin(), runs.end());
  BOOST_TEST_REQUIRE(runs.size() >= 1u);
  const std::string first = pushcert::test::slurp(runs.front());
  std::ofstream(runs.front(), std::ios::trunc) << first.substr(0, first.size() / 2);
  if (runs.size() >= 2) {
    std::string other = pushcert::test::slurp(runs.back());
    other[0] = other[0] == '0' ? '1' : '0';  // the key line, changed
    std::ofstream(runs.back(), std::ios::trunc) << other;
  }
  const Run last = run("map " + offset + options + " -o " + out.string());
  BOOST_TEST_REQUIRE(last.code == 0, last.err);
  BOOST_TEST(last.out.find("resumed: ") != std::string::npos, last.out);
  BOOST_TEST(map_outputs(out) == expected);
  BOOST_TEST(!fs::exists(partial));
  for (const auto& e : fs::recursive_directory_iterator(out)) BOOST_TEST(e.path().extension() != ".tmp", e.path());

  // Another map's checkpoint left in the folder is cleared, not used.
  const fs::path other_dir = scratch() / "map_other";
  fs::create_directories(other_dir / "map.partial");
  std::ofstream(other_dir / "map.partial" / "key") << "not this map\n";
  std::ofstream(other_dir / "map.partial" / "run-000000") << "not this map\nrun 0 cells 512\n";
  const Run fresh = run("map " + offset + options + " -o " + other_dir.string());
  BOOST_TEST_REQUIRE(fresh.code == 0, fresh.err);
  BOOST_TEST(fresh.out.find("resumed") == std::string::npos, fresh.out);
  BOOST_TEST(map_outputs(other_dir) == expected);
  BOOST_TEST(!fs::exists(other_dir / "map.partial"));
}

// One map per folder: a second map into a folder that a running map holds is refused
// at once (exit 2, naming the holder's pid) and touches nothing; once the holder is
// killed, the folder is free again.
BOOST_AUTO_TEST_CASE(ASecondMapIntoABusyFolderIsRefused) {
  const std::string offset = std::string(PUSHCERT_CASES_DIR) + "/offset_cof.json";
  const fs::path out = scratch() / "map_busy";
  const pid_t pid = pushcert::test::spawn_quietly({PUSHCERT_BINARY, "map", offset, "--contact", "bottom", "--grid",
                                                   "600", "--samples", "20000", "--threads", "1", "-o", out.string()});
  BOOST_TEST_REQUIRE(pid > 0);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (pushcert::test::slurp(out / ".pushcert.lock").rfind(std::to_string(pid) + " map", 0) != 0 &&
         pushcert::test::still_running(pid) && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const Run second = run("map " + offset + " --contact bottom --grid 20 --samples 200 -o " + out.string());
  const bool held = pushcert::test::still_running(pid);
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  BOOST_TEST_REQUIRE(held, "the first map ended before the second was tried");
  BOOST_TEST(second.code == 2, second.err);
  BOOST_TEST(second.err == "pushcert: error: " + out.string() + " is in use by another pushcert run (pid " +
                               std::to_string(pid) + ", map); a folder takes one run at a time: wait for it to " +
                               "end, or write to another folder\n");
  BOOST_TEST(!fs::exists(out / "map.json"));
  const Run free = run("map " + offset + " --contact bottom --grid 20 --samples 200 -o " + out.string());
  BOOST_TEST(free.code == 0, free.err);
  BOOST_TEST(fs::exists(out / "map.json"));
  BOOST_TEST(!fs::exists(out / "map.partial"));  // the killed map's checkpoint, of another map, is cleared
}

BOOST_AUTO_TEST_CASE(MapBadInputWritesNothing) {
  const fs::path dir = scratch() / "map_bad";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"map " + kSquare + " --contact bottom", "-o DIR is required"},
      {"map " + kSquare + " -o " + dir.string(), "--contact ID is required"},
      {"map " + kSquare + " --contact nope -o " + dir.string(), "no contact with id 'nope'"},
      {"map " + kSquare + " --contact bottom -o " + dir.string() + " --grid 0", "--grid: '0'"},
      {"map " + kSquare + " --contact bottom -o " + dir.string() + " --window=-3,-3,0", "the side must be positive"},
      {"map " + kSquare + " --contact bottom -o " + dir.string() + " --window=-3,-3", "expected 3"},
  };
  for (const auto& [args, message] : bad) {
    const Run r = run(args);
    BOOST_TEST(r.code == 2, args);
    BOOST_TEST(r.err.find(message) != std::string::npos, args << " -> " << r.err);
  }
  BOOST_TEST(!fs::exists(dir));
}

namespace {

fs::path write_claim(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / (name + ".json");
  std::ofstream(p) << text;
  return p;
}

}  // namespace

BOOST_AUTO_TEST_CASE(AuditFindsNothingInStableAndRefutesAnEnlargedClaim) {
  // Stable's own half-spaces for the square's bottom edge (docs/stable.md).
  const fs::path own = write_claim("own", R"({"halfspaces": [["-2","1","-3"],["-2","1","3"],["2","1","3"],["2","1","-3"]]})");
  const Run a = run("audit " + kSquare + " --contact bottom --claim " + own.string() + " --json");
  BOOST_TEST(a.code == 0, a.err);
  const nlohmann::json da = nlohmann::json::parse(a.out);
  BOOST_TEST(da["refuted"].get<int>() == 0);
  BOOST_TEST(da["searched"].get<int>() == 4 + 4 * 8 + 32);
  // The same wedges with apexes at (+-1, 0) instead of (+-3, 0): the tight turns about
  // (-1, 0) are refuted (the two far corners make the force leave F).
  const fs::path big = write_claim("big", R"({"halfspaces": [["-2","1","-1"],["-2","1","1"],["2","1","1"],["2","1","-1"]]})");
  const Run b = run("audit " + kSquare + " --contact bottom --claim=" + big.string() + " --json");
  BOOST_TEST(b.code == 0, b.err);
  const nlohmann::json db = nlohmann::json::parse(b.out);
  BOOST_TEST(db["refuted"].get<int>() > 0);
  // Every finding went through pushcert-check (docs/certificates.md, "Refutations").
  BOOST_TEST(db["checked_by_pushcert_check"].get<int>() == db["refuted"].get<int>());
  bool apex = false;
  for (const auto& f : db["findings"]) {
    BOOST_TEST(f["slack"].get<double>() < 0);
    BOOST_TEST(f["in_stable"] == false);
    BOOST_TEST(!f["witness"]["points"].empty());
    BOOST_TEST(f["violated_facet"].size() == 3u);
    if (f["direction"] == nlohmann::json::array({"0", "1", "1"})) apex = true;
  }
  BOOST_TEST(apex);
  // Rotation-center polygons and translations: the translation (1, 1) is refuted.
  const fs::path cor = write_claim("cor", R"({"rotation_centers": {"ccw": [[-6,-1],[-4,0],[-6,1]]},
                                             "translations": [[0,1],["1","1"]]})");
  const Run c = run("audit " + kSquare + " --contact bottom --claim " + cor.string());
  BOOST_TEST(c.code == 0, c.err);
  BOOST_TEST(c.out.find("1 refuted") != std::string::npos, c.out);
  BOOST_TEST(c.out.find("refuted translation (1, 1, 0)") != std::string::npos, c.out);
  BOOST_TEST(c.out.find("re-checked by pushcert-check") != std::string::npos, c.out);
}

BOOST_AUTO_TEST_CASE(AuditBadClaimsExitTwoNamingTheField) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {R"({"halfspaces": [[1,0,0],[0,1,"x"]]})", "halfspaces[1][2]"},
      {R"({"halfspaces": [[1,0]]})", "halfspaces[0]: expected a half-space [A, B, C]"},
      {R"({"halfspaces": [[0,0,0]]})", "halfspaces[0]: the zero normal"},
      {R"({"halfspaces": [[1,0,0]]})", "contains a line"},
      {R"({"halfspace": [[1,0,0]]})", "halfspace: unknown field"},
      {R"({"rotation_centers": {"ccw": [[0,0],[1,0]]}})", "rotation_centers.ccw: not a simple polygon"},
      {R"({"rotation_centers": {"up": []}})", "rotation_centers.up: unknown field"},
      {R"({"translations": [[0,0]]})", "translations[0]: the zero vector"},
      {R"({})", "a claim needs"},
      {R"({"halfspaces": [[1,0,0]], "translations": [[0,1]]})", "not both"},
      {R"({"halfspaces": )", "pushcert: error"},
      {std::string(100000, '[') + std::string(100000, ']'), "nested more than 512 levels deep"},
      {R"({"halfspaces": [[1,0,"NaN"]]})", "halfspaces[0][2]"},
      {R"({"translations": [["Infinity",1]]})", "translations[0][0]"},
      // One more half-space, translation, or center than the claim format allows.
      {many("{\"halfspaces\": [", "[1,0,0]", 100001, "]}"), "halfspaces: more than 100000 entries (got 100001)"},
      {many("{\"translations\": [", "[0,1]", 100001, "]}"), "translations: more than 100000 entries (got 100001)"},
      {many("{\"rotation_centers\": {\"ccw\": [", "[0,5]", 100001, "]}}"),
       "rotation_centers.ccw: more than 100000 entries (got 100001)"},
  };
  int k = 0;
  for (const auto& [text, message] : bad) {
    const fs::path p = write_claim("bad" + std::to_string(k++), text);
    const Run r = run("audit " + kSquare + " --contact bottom --claim " + p.string());
    BOOST_TEST(r.code == 2, text);
    BOOST_TEST(r.err.find(message) != std::string::npos, text << " -> " << r.err);
    BOOST_TEST(r.out.empty(), text);
  }
  const Run missing = run("audit " + kSquare + " --contact bottom");
  BOOST_TEST(missing.code == 2);
  BOOST_TEST(missing.err.find("--claim CLAIM.json is required") != std::string::npos);
}
