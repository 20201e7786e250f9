#define BOOST_TEST_MODULE bad_input_catalogue
#include <boost/test/unit_test.hpp>

// The catalogue of bad input: one table of every kind of bad file tried on the four
// formats a user hands to pushcert (case files, scene files, claim files, certificates),
// each run through the command a user runs on it: `pushcert certify CASE -o DIR`,
// `pushcert plan SCENE --json --svg DIR/plan.svg`, `pushcert audit ... --claim CLAIM`,
// `pushcert-check CERT CASE`. Each must exit with its code (2 for bad input; the
// checker's 4 for a certificate of another case), print a message that names the file,
// the JSON path and the reason, print nothing on stdout and write no file. Its time is
// printed, not asserted, besides a generous bound that only a hang would cross.
//
// With PUSHCERT_CATALOGUE=FILE in the environment the table is also written to FILE as
// Markdown, with each input, its exit code, the first line of its message and its time:
// docs/bad-input.md is that table.

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/process.h"

namespace fs = std::filesystem;

namespace {

using pushcert::test::Run;
using pushcert::test::slurp;

fs::path scratch() { return pushcert::test::scratch("pushcert_bad_input_catalogue"); }
const std::string kCases = PUSHCERT_CASES_DIR;
const std::string kCheck = PUSHCERT_CHECK_BINARY;

// `text` with its first `from` replaced by `to` (which must be there).
std::string mutate(const std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  BOOST_REQUIRE_MESSAGE(at != std::string::npos, "'" << from << "' is not in " << text.substr(0, 200));
  return text.substr(0, at) + to + text.substr(at + from.size());
}

// prefix, `count` copies of `item` separated by commas, suffix.
std::string many(const std::string& prefix, const std::string& item, std::size_t count, const std::string& suffix) {
  std::string out = prefix;
  out.reserve(prefix.size() + count * (item.size() + 1) + suffix.size());
  for (std::size_t i = 0; i < count; ++i) {
    if (i) out += ',';
    out += item;
  }
  return out + suffix;
}

const std::string kDeep = std::string(100000, '[') + std::string(100000, ']');
const std::string kGarbage = std::string("\x7f" "ELF\x02\x01\x01\0\0\0\xff\xfe\x80", 14) + std::string(200, '\xc3');
const std::string kHugeDenominator = "\"1/1" + std::string(100000, '0') + "\"";  // 100,001 digits
const std::string kLongDenominator = "\"1/3" + std::string(5000, '7') + "\"";    // 5,001 digits, 16,600 bits

const std::string kCase =
    R"({"name": "square", "slider": {"vertices": [[-1,-1],[1,-1],[1,1],[-1,1]]}, "mu": "1/2", )"
    R"("contacts": [{"id": "bottom", "type": "line", "edge": 0}, {"id": "top", "type": "line", "edge": 2}]})";
const std::string kClaim = R"({"halfspaces": [["-2","1","-3"],["-2","1","3"],["2","1","3"],["2","1","-3"]]})";

std::string scene() {
  static const std::string text =
      mutate(slurp(kCases + "/scenes/gap.json"), "\"../library/fig12_slider.json\"",
             "\"" + kCases + "/library/fig12_slider.json\"");
  return text;
}

// A certificate that pushcert writes for the square's {bottom, top}.
std::string certificate() {
  static const std::string text = [] {
    const fs::path dir = scratch() / "good_certificates";
    const Run r = pushcert::test::run(PUSHCERT_BINARY, "certify " + kCases + "/square.json -o " + dir.string(),
                                      scratch());
    BOOST_REQUIRE_MESSAGE(r.code == 0, r.err);
    return slurp(dir / "bottom+top.cert.json");
  }();
  return text;
}

struct Entry {
  std::string format;   // case, scene, claim, certificate
  std::string what;     // what is wrong with it
  std::string text;     // the file
  std::string message;  // expected in stderr: the JSON path and the reason
  int code = 2;
  std::string case_file = kCases + "/square.json";  // certificates: the case it is checked against
};

std::vector<Entry> catalogue() {
  const std::string c = kCase, s = scene(), q = kClaim, t = certificate();
  auto bottom_v = [&](const std::string& to) {
    const std::size_t at = t.find("\"v\": [");
    BOOST_REQUIRE(at != std::string::npos);
    const std::size_t end = t.find(']', at);
    return t.substr(0, at) + "\"v\": " + to + t.substr(end + 1);
  };
  std::vector<Entry> e = {
      // Case files.
      {"case", "binary garbage", kGarbage, "malformed JSON"},
      {"case", "truncated JSON", c.substr(0, c.size() / 2), "malformed JSON"},
      {"case", "100,000 levels of nesting", kDeep, "nested more than 512 levels deep"},
      {"case", "an array, not an object", "[1, 2, 3]", "expected an object"},
      {"case", "a duplicate key", mutate(c, "\"mu\": \"1/2\"", "\"mu\": \"1/2\", \"mu\": \"1/3\""), "duplicate key \"mu\""},
      {"case", "a missing field", mutate(c, "\"mu\": \"1/2\", ", ""), "mu: required field is missing"},
      {"case", "an unknown field", mutate(c, "\"mu\"", "\"friction\": 1, \"mu\""), "friction: unknown field"},
      {"case", "a misspelt field", mutate(c, "]]}", "]], \"centre_of_friction\": [0, 0]}"),
       "slider.centre_of_friction: unknown field"},
      {"case", "the name as a number", mutate(c, "\"square\"", "7"), "name: expected a string"},
      {"case", "an empty name", mutate(c, "\"square\"", "\"\""), "name:"},
      {"case", "mu as a boolean", mutate(c, "\"1/2\"", "true"), "mu: expected a number (or a number in a string), got a boolean"},
      {"case", "mu as null", mutate(c, "\"1/2\"", "null"), "mu: expected a number"},
      {"case", "NaN as a literal", mutate(c, "\"1/2\"", "NaN"), "malformed JSON"},
      {"case", "NaN in a string", mutate(c, "[1,-1]", "[\"NaN\",-1]"), "slider.vertices[1][0]: 'NaN' is not a number"},
      {"case", "Infinity in a string", mutate(c, "\"1/2\"", "\"Infinity\""), "mu: 'Infinity' is not a number"},
      {"case", "a word for a number", mutate(c, "\"1/2\"", "\"half\""), "mu: 'half' is not a number"},
      {"case", "a zero denominator", mutate(c, "\"1/2\"", "\"1/0\""), "mu: '1/0'"},
      {"case", "a negative mu", mutate(c, "\"1/2\"", "\"-1/2\""), "mu: the friction coefficient must be >= 0"},
      {"case", "a huge exponent", mutate(c, "[1,1]", "[\"1e99999\",1]"), "slider.vertices[2][0]: '1e99999' has an exponent beyond +-10000"},
      {"case", "a huge coordinate (10^6000)", mutate(c, "[1,1]", "[\"1e6000\",1]"), "slider.vertices[2][0]:"},
      {"case", "mu with a 100,001-digit denominator", mutate(c, "\"1/2\"", kHugeDenominator), "mu:"},
      {"case", "mu with a 16,600-bit denominator", mutate(c, "\"1/2\"", kLongDenominator), "mu:"},
      {"case", "2 vertices", mutate(c, "[[-1,-1],[1,-1],[1,1],[-1,1]]", "[[-1,-1],[1,-1]]"),
       "slider.vertices: a polygon needs at least 3 vertices (got 2)"},
      {"case", "a repeated vertex", mutate(c, "[[-1,-1],[1,-1],[1,1],[-1,1]]", "[[-1,-1],[1,-1],[1,1],[1,-1]]"),
       "slider.vertices: vertices 1 and 3 are the same point"},
      {"case", "all vertices on a line", mutate(c, "[[-1,-1],[1,-1],[1,1],[-1,1]]", "[[0,0],[1,1],[3,3]]"),
       "slider.vertices: all vertices lie on one line"},
      {"case", "a self-intersecting polygon", mutate(c, "[[-1,-1],[1,-1],[1,1],[-1,1]]", "[[0,0],[2,2],[2,0],[0,2]]"),
       "slider.vertices: the polygon is self-intersecting"},
      {"case", "1,000,001 vertices", many("{\"name\": \"big\", \"slider\": {\"vertices\": [", "[0,0]", 1000001,
                                          "]}, \"mu\": 0, \"contacts\": [{\"id\": \"a\", \"type\": \"line\", \"edge\": 0}]}"),
       "slider.vertices: more than 1000000"},
      {"case", "4,097 contacts",
       many(c.substr(0, c.find("\"contacts\": [") + 13), "{\"type\": \"boundary\"}", 4097, "]}"),
       "contacts: more than 4096"},
      {"case", "no contacts", c.substr(0, c.find("\"contacts\": [") + 13) + "]}", "contacts:"},
      {"case", "duplicate contact ids", mutate(c, "\"top\"", "\"bottom\""), "contacts[1].id: duplicate contact id \"bottom\""},
      {"case", "an edge index out of range", mutate(c, "\"edge\": 2", "\"edge\": 4"),
       "contacts[1].edge: edge 4 is out of range"},
      {"case", "a fractional edge index", mutate(c, "\"edge\": 2", "\"edge\": \"1/2\""),
       "contacts[1].edge: an edge index must be an integer"},
      {"case", "an unknown contact type", mutate(c, "\"type\": \"line\", \"edge\": 2", "\"type\": \"edge\", \"edge\": 2"),
       "contacts[1].type: expected \"line\", \"point\" or \"boundary\", got \"edge\""},
      {"case", "a segment off the hull", mutate(c, "\"edge\": 2", "\"from\": [-1,0], \"to\": [1,0]"),
       "contacts[1]: the segment from \"from\" to \"to\" does not lie on an edge of the convex hull"},
      {"case", "a point contact off the boundary", mutate(c, "\"type\": \"line\", \"edge\": 2", "\"type\": \"point\", \"at\": [0,0]"),
       "contacts[1].at: (0, 0) is not on the slider boundary"},
      {"case", "the COF outside the support", mutate(c, "]]}", "]], \"center_of_friction\": [5, 0]}"),
       "slider.center_of_friction: the center of friction (5, 0) lies outside the support region"},
      {"case", "the COF on the boundary", mutate(c, "]]}", "]], \"center_of_friction\": [1, 0]}"),
       "slider.center_of_friction: the center of friction (1, 0) lies on the boundary"},
      {"case", "support outside the slider", mutate(c, "]]}", "]], \"support\": {\"points\": [[0,0],[2,0]]}}"),
       "slider.support.points[1]: (2, 0) lies outside the slider polygon"},

      // Scene files (pushcert plan).
      {"scene", "binary garbage", kGarbage, "malformed JSON"},
      {"scene", "truncated JSON", s.substr(0, s.size() / 2), "malformed JSON"},
      {"scene", "100,000 levels of nesting", kDeep, "nested more than 512 levels deep"},
      {"scene", "an unknown field", mutate(s, "\"collision\"", "\"colision\": 1, \"collision\""), "colision: unknown field"},
      {"scene", "a missing field", mutate(s, "\"start\": [20.6, 5, 26.565],", ""), "start"},
      {"scene", "a case file that is not there", mutate(s, "fig12_slider.json", "no_such_case.json"), "case"},
      {"scene", "NaN in a string", mutate(s, "[20.6, 5, 26.565]", "[\"NaN\", 5, 26.565]"), "start[0]"},
      {"scene", "Infinity in a string", mutate(s, "[20.6, 19, 26.565]", "[20.6, \"Infinity\", 26.565]"), "goal[1]"},
      {"scene", "a coordinate beyond the workspace limit", mutate(s, "[40, 25]", "[1e6, 25]"), "within [-10000, 10000]"},
      {"scene", "an obstacle of 2 vertices", mutate(s, "[[0, 10], [17, 10], [17, 13], [0, 13]]", "[[0, 10], [17, 10]]"),
       "obstacles[0]"},
      {"scene", "a self-intersecting obstacle", mutate(s, "[[0, 10], [17, 10], [17, 13], [0, 13]]", "[[0, 10], [17, 13], [17, 10], [0, 13]]"),
       "obstacles[0]"},
      {"scene", "10,001 obstacles", mutate(s, s.substr(s.find("\"obstacles\": ["), s.find("\"start\"") - s.find("\"obstacles\": [")),
                                           many("\"obstacles\": [", "[[20,20],[22,20],[21,22]]", 10001, "],\n ")),
       "obstacles: more than 10000 obstacles (got 10001)"},
      {"scene", "an unknown pusher kind", mutate(s, "\"omni\"", "\"tank\""), "pusher.kind"},
      {"scene", "a pusher contact the case lacks", mutate(s, "[\"bottom\"]", "[\"nope\"]"), "pusher.contacts[0]"},
      {"scene", "a negative step", mutate(s, "\"step\": 0.5", "\"step\": -1"), "search.step"},
      {"scene", "a search grid too fine", mutate(s, "[0.25, 0.25, 2]", "[0.001, 0.001, 0.1]"), "search.grid"},

      // Claim files (pushcert audit).
      {"claim", "binary garbage", kGarbage, "malformed JSON"},
      {"claim", "truncated JSON", q.substr(0, q.size() / 2), "malformed JSON"},
      {"claim", "100,000 levels of nesting", kDeep, "nested more than 512 levels deep"},
      {"claim", "an unknown field", mutate(q, "\"halfspaces\"", "\"halfspace\""), "halfspace: unknown field"},
      {"claim", "nothing claimed", "{}", "a claim needs"},
      {"claim", "a half-space of two numbers", mutate(q, "[\"-2\",\"1\",\"-3\"]", "[\"-2\",\"1\"]"),
       "halfspaces[0]: expected a half-space [A, B, C]"},
      {"claim", "a zero normal", mutate(q, "[\"-2\",\"1\",\"-3\"]", "[0,0,0]"), "halfspaces[0]: the zero normal"},
      {"claim", "NaN", mutate(q, "\"-3\"", "\"NaN\""), "halfspaces[0][2]"},
      {"claim", "a huge exponent", mutate(q, "\"-3\"", "\"1e100000\""), "halfspaces[0][2]"},
      {"claim", "a word for a number", mutate(q, "\"-3\"", "\"x\""), "halfspaces[0][2]"},
      {"claim", "100,001 half-spaces", many("{\"halfspaces\": [", "[1,0,0]", 100001, "]}"),
       "halfspaces: more than 100000 entries (got 100001)"},
      {"claim", "a zero translation", "{\"translations\": [[0,0]]}", "translations[0]: the zero vector"},
      {"claim", "rotation centers that are no polygon", "{\"rotation_centers\": {\"ccw\": [[0,0],[1,0]]}}",
       "rotation_centers.ccw: not a simple polygon"},

      // Certificates (pushcert-check).
      {"certificate", "binary garbage", kGarbage, "invalid JSON"},
      {"certificate", "truncated JSON", t.substr(0, t.size() / 2), "invalid JSON"},
      {"certificate", "100,000 levels of nesting", kDeep, "nesting deeper than 64"},
      {"certificate", "an array, not an object", "[1, 2]", "expected an object"},
      {"certificate", "a duplicate key", mutate(t, "\"case\": \"square\"", "\"case\": \"square\", \"case\": \"square\""),
       "duplicate key"},
      {"certificate", "an unknown format", mutate(t, "pushcert-certificate-v1", "pushcert-certificate-v9"), "format:"},
      {"certificate", "a missing field", mutate(t, "    \"accessible\": true,\n", ""), "claims.accessible: required field is missing"},
      {"certificate", "a claim as a string", mutate(t, "\"stlc\": true", "\"stlc\": \"true\""), "claims.stlc: expected a boolean"},
      {"certificate", "a number where a string is due", bottom_v("[1, \"2\", \"0\"]"), "expected a string, got a number"},
      {"certificate", "a direction of two numbers", bottom_v("[\"1\", \"2\"]"), "expected 3 numbers"},
      {"certificate", "NaN", bottom_v("[\"NaN\", \"2\", \"0\"]"), "'NaN' is not an exact rational"},
      {"certificate", "a zero denominator", bottom_v("[\"1\", \"2/0\", \"0\"]"), "'2/0' is not an exact rational"},
      {"certificate", "a huge exponent", bottom_v("[\"1e100000\", \"2\", \"0\"]"), "not an exact rational"},
      {"certificate", "a 1,000,001-character number", bottom_v("[\"1" + std::string(1000000, '0') + "\", \"2\", \"0\"]"),
       "more than the 1000000 of the checker's limit"},
      {"certificate", "an empty contact set", mutate(t, "[\"bottom\", \"top\"]", "[]"), "contacts: the contact set must not be empty"},
  };
  Entry other{"certificate", "a certificate of another case", t, "", 4, kCases + "/triangle.json"};
  other.message = "wrong case: ";
  e.push_back(other);
  return e;
}

// The command a user runs on the entry's file, writing into `out` (which must stay
// absent).
std::string command(const Entry& e, const fs::path& file, const fs::path& out) {
  if (e.format == "case") return std::string(PUSHCERT_BINARY) + " certify " + file.string() + " -o " + out.string();
  if (e.format == "scene")
    return std::string(PUSHCERT_BINARY) + " plan " + file.string() + " --json --svg " + (out / "plan.svg").string();
  if (e.format == "claim")
    return std::string(PUSHCERT_BINARY) + " audit " + kCases + "/square.json --contact bottom --claim " +
           file.string() + " --json";
  return kCheck + " " + file.string() + " " + e.case_file;
}

std::string markdown_cell(std::string s) {
  for (std::size_t at = 0; (at = s.find('|', at)) != std::string::npos; at += 2) s.replace(at, 1, "\\|");
  return s;
}

}  // namespace

BOOST_AUTO_TEST_CASE(EveryBadInputIsRefusedWithItsPathAndReasonAndNothingWritten) {
  const std::vector<Entry> entries = catalogue();
  std::ostringstream table;
  table << "| format | input | exit | message (first line; FILE is the input's path) | time |\n"
        << "|---|---|---|---|---|\n";
  int k = 0;
  for (const Entry& e : entries) {
    BOOST_TEST_CONTEXT(e.format << ": " << e.what) {
      const fs::path file = scratch() / (e.format + "_" + std::to_string(k) + ".json");
      const fs::path out = scratch() / ("out_" + std::to_string(k++));
      { std::ofstream(file, std::ios::binary) << e.text; }
      const std::string cmd = command(e, file, out) + " >" + (scratch() / "stdout.txt").string() + " 2>" +
                              (scratch() / "stderr.txt").string() + " </dev/null";
      const auto t0 = std::chrono::steady_clock::now();
      const int status = std::system(cmd.c_str());
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      const std::string err = slurp(scratch() / "stderr.txt"), stdout_text = slurp(scratch() / "stdout.txt");
      BOOST_TEST(code == e.code, err);
      BOOST_TEST(err.find(e.message) != std::string::npos, "stderr: " << err.substr(0, 600));
      BOOST_TEST(err.find(file.string()) != std::string::npos, "the file is not named: " << err.substr(0, 600));
      BOOST_TEST(stdout_text.empty(), stdout_text.substr(0, 300));
      BOOST_TEST(!fs::exists(out), "something was written");
      BOOST_TEST(ms < 20000.0);  // a hang guard only; the times are in the table
      std::string first = err.substr(0, err.find('\n'));
      for (std::size_t at; (at = first.find(file.string())) != std::string::npos;)
        first.replace(at, file.string().size(), "FILE");
      for (std::size_t at; (at = first.find(kCases)) != std::string::npos;) first.replace(at, kCases.size(), "cases");
      if (first.size() > 220) first = first.substr(0, 200) + " ...";
      std::ostringstream time;
      time << std::fixed;
      time.precision(ms < 10 ? 1 : 0);
      time << ms << " ms";
      table << "| " << e.format << " | " << markdown_cell(e.what) << " | " << code << " | `" << markdown_cell(first)
            << "` | " << time.str() << " |\n";
    }
  }
  BOOST_TEST_MESSAGE(entries.size() << " bad inputs tried");
  if (const char* path = std::getenv("PUSHCERT_CATALOGUE")) std::ofstream(path) << table.str();
}
