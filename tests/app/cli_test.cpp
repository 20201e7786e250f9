#define BOOST_TEST_MODULE cli
#include <boost/test/unit_test.hpp>

// The pushcert command line, run as a user runs it: exit codes, messages naming the
// JSON path and the reason, and no output file after bad input.

#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "tests/support/process.h"

namespace fs = std::filesystem;

namespace {

using pushcert::test::Run;
using pushcert::test::slurp;

fs::path scratch() { return pushcert::test::scratch("pushcert_cli_test"); }

Run run(const std::string& args) { return pushcert::test::run(PUSHCERT_BINARY, args, scratch()); }

fs::path write_case(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / (name + ".json");
  std::ofstream(p) << text;
  return p;
}

const std::string kSquare = R"("vertices": [[-1,-1],[1,-1],[1,1],[-1,1]])";

std::string square_case(const std::string& contacts, const std::string& mu = "\"1/2\"",
                        const std::string& slider_extra = "") {
  return R"({"name": "t", "slider": {)" + kSquare + slider_extra + R"(}, "mu": )" + mu +
         R"(, "contacts": [)" + contacts + "]}";
}

const std::string kBottom = R"({"id": "bottom", "type": "line", "edge": 0})";

struct BadInput {
  const char* name;
  std::string json;
  const char* message;  // expected in stderr
};

std::vector<BadInput> bad_inputs() {
  const std::string l_shape = R"("vertices": [[0,0],[2,0],[2,1],[1,1],[1,2],[0,2]])";
  return {
      {"fewer_than_three_vertices",
       R"({"name":"t","slider":{"vertices":[[0,0],[1,0]]},"mu":0,"contacts":[)" + kBottom + "]}",
       "slider.vertices: a polygon needs at least 3 vertices (got 2)"},
      {"repeated_vertex",
       R"({"name":"t","slider":{"vertices":[[0,0],[1,0],[1,1],[1,0]]},"mu":0,"contacts":[)" + kBottom + "]}",
       "slider.vertices: vertices 1 and 3 are the same point"},
      {"collinear_vertices",
       R"({"name":"t","slider":{"vertices":[[0,0],[1,1],[3,3]]},"mu":0,"contacts":[)" + kBottom + "]}",
       "slider.vertices: all vertices lie on one line"},
      {"zero_area",
       R"({"name":"t","slider":{"vertices":[[0,0],[1,0],[2,0],["3","0.0"]]},"mu":0,"contacts":[)" + kBottom + "]}",
       "(the polygon has zero area)"},
      {"self_intersecting",
       R"({"name":"t","slider":{"vertices":[[0,0],[2,2],[2,0],[0,2]]},"mu":0,"contacts":[)" + kBottom + "]}",
       "slider.vertices: the polygon is self-intersecting: edges 0 and 2 meet"},
      {"nan_string",
       R"({"name":"t","slider":{"vertices":[[-1,-1],["NaN",-1],[1,1],[-1,1]]},"mu":0,"contacts":[)" + kBottom + "]}",
       "slider.vertices[1][0]: 'NaN' is not a number"},
      {"infinity_string", square_case(kBottom, "\"Infinity\""), "mu: 'Infinity' is not a number"},
      {"nan_literal", square_case(kBottom, "NaN"), "malformed JSON"},
      {"huge_exponent", square_case(kBottom, "\"1e99999\""), "mu: '1e99999' has an exponent beyond +-10000"},
      {"boolean_number", square_case(kBottom, "true"),
       "mu: expected a number (or a number in a string), got a boolean"},
      {"word_number", square_case(kBottom, "\"half\""), "mu: 'half' is not a number"},
      {"negative_mu", square_case(kBottom, "\"-1/2\""),
       "mu: the friction coefficient must be >= 0 (got -1/2)"},
      {"edge_not_on_hull",
       R"({"name":"t","slider":{)" + l_shape + R"(},"mu":0,"contacts":[{"id":"notch","type":"line","edge":2}]})",
       "contacts[0].edge: edge 2 is not on the convex hull of the slider"},
      {"segment_not_on_hull",
       square_case(R"({"id":"inside","type":"line","from":[-1,0],"to":[1,0]})"),
       "contacts[0]: the segment from \"from\" to \"to\" does not lie on an edge of the convex hull"},
      {"zero_length_contact",
       square_case(R"({"id":"dot","type":"line","from":[0,-1],"to":["0.0",-1]})"),
       "contacts[0]: the contact has zero length"},
      {"edge_out_of_range", square_case(R"({"id":"e","type":"line","edge":4})"),
       "contacts[0].edge: edge 4 is out of range (the slider has 4 edges, 0 to 3)"},
      {"edge_not_integer", square_case(R"({"id":"e","type":"line","edge":"1/2"})"),
       "contacts[0].edge: an edge index must be an integer"},
      {"duplicate_ids", square_case(kBottom + "," + kBottom), "contacts[1].id: duplicate contact id \"bottom\""},
      {"cof_outside_support",
       square_case(kBottom, "\"1/2\"", R"(, "center_of_friction": [5, 0])"),
       "slider.center_of_friction: the center of friction (5, 0) lies outside the support region"},
      {"cof_outside_legs",
       square_case(kBottom, "\"1/2\"", R"(, "support": {"points": [[0,0],[1,0],[0,1]]}, "center_of_friction": ["-1/2", 0])"),
       "slider.center_of_friction: the center of friction (-1/2, 0) lies outside the support region"},
      {"cof_on_support_boundary",
       square_case(kBottom, "\"1/2\"", R"(, "center_of_friction": [1, 0])"),
       "slider.center_of_friction: the center of friction (1, 0) lies on the boundary"},
      {"support_outside_slider",
       square_case(kBottom, "\"1/2\"", R"(, "support": {"points": [[0,0],[2,0]]})"),
       "slider.support.points[1]: (2, 0) lies outside the slider polygon"},
      {"unknown_field", square_case(kBottom, "\"1/2\"", R"(, "centre_of_friction": [0, 0])"),
       "slider.centre_of_friction: unknown field"},
      {"missing_mu", R"({"name":"t","slider":{)" + kSquare + R"(},"contacts":[)" + kBottom + "]}",
       "mu: required field is missing"},
      {"point_contact_at_vertex_without_normal",
       square_case(R"({"id":"corner","type":"point","at":[1,-1]})"),
       "contacts[0]: a point contact at a vertex needs \"normal\""},
      {"point_contact_off_boundary", square_case(R"({"id":"p","type":"point","at":[0,0]})"),
       "contacts[0].at: (0, 0) is not on the slider boundary"},
      {"bad_contact_type", square_case(R"({"id":"p","type":"edge","edge":0})"),
       "contacts[0].type: expected \"line\", \"point\" or \"boundary\", got \"edge\""},
      {"malformed_json", "{\"name\": \"t\", ", "malformed JSON"},
  };
}

}  // namespace

BOOST_AUTO_TEST_CASE(EachBadInputExitsWithTwoAMessageNamingTheFieldAndNoOutputFile) {
  for (const BadInput& b : bad_inputs()) {
    BOOST_TEST_CONTEXT("bad input " << b.name) {
      const fs::path file = write_case(b.name, b.json);
      const fs::path svg = scratch() / (std::string(b.name) + ".svg");
      const Run r = run("stable " + file.string() + " --svg " + svg.string());
      BOOST_TEST(r.code == 2);
      BOOST_TEST(r.err.find(b.message) != std::string::npos, "stderr was: " << r.err);
      BOOST_TEST(r.err.find(file.string()) != std::string::npos);  // names the file too
      BOOST_TEST(r.out.empty());
      BOOST_TEST(!fs::exists(svg));
      BOOST_TEST(!fs::exists(svg.string() + ".tmp"));
    }
  }
}

BOOST_AUTO_TEST_CASE(AMissingFileIsBadInput) {
  const Run r = run("stable " + (scratch() / "no_such_case.json").string());
  BOOST_TEST(r.code == 2);
  BOOST_TEST(r.err.find("cannot open the file") != std::string::npos);
}

// A named pipe that no program writes to: read as an empty file at once (bad input),
// not waited on forever.
BOOST_AUTO_TEST_CASE(ANamedPipeWithoutAWriterIsBadInputNotAHang, *boost::unit_test::timeout(60)) {
  const fs::path pipe = scratch() / "no_writer.json";
  fs::remove(pipe);
  BOOST_TEST_REQUIRE(::mkfifo(pipe.c_str(), 0600) == 0);
  const Run r = run("stable " + pipe.string());
  BOOST_TEST(r.code == 2);
  BOOST_TEST(r.err.find(pipe.string()) != std::string::npos, r.err);
  BOOST_TEST(r.out.empty());
  fs::remove(pipe);
}

BOOST_AUTO_TEST_CASE(BadUsageIsRejectedWithTheUsage) {
  for (const char* args : {"", "frobnicate", "stable", "stable --bogus x.json", "stable --svg"}) {
    BOOST_TEST_CONTEXT("args '" << args << "'") {
      const Run r = run(args);
      BOOST_TEST(r.code == 2);
      BOOST_TEST(r.err.find("usage: pushcert") != std::string::npos);
    }
  }
  BOOST_TEST(run("--help").code == 0);
  BOOST_TEST(run("stable --help").code == 0);
}

BOOST_AUTO_TEST_CASE(StableJsonPrintsTheExactRegion) {
  const fs::path file = write_case("square_ok", square_case(kBottom));
  const Run r = run("stable --json " + file.string());
  BOOST_TEST(r.code == 0);
  BOOST_TEST(r.err.empty());
  // The known answer of docs/stable.md, as exact strings in the slider frame.
  for (const char* piece : {R"("case": "t")", R"("center_of_friction": [)", R"("kind": "ccw")",
                            R"("cor": [)", R"("-3")", R"("pure_force": "interior")", R"("empty": false)"})
    BOOST_TEST(r.out.find(piece) != std::string::npos, "missing " << piece);
}

BOOST_AUTO_TEST_CASE(ValuesMayBeGivenAsExactDecimalStrings) {
  // "0.1" is exactly 1/10: COF (1/10, 0) shows as "1/10", not 0.1000000000000000055.
  const fs::path file =
      write_case("decimal", square_case(kBottom, "\"0.5\"", R"(, "center_of_friction": ["0.1", 0])"));
  const Run r = run("stable --json " + file.string());
  BOOST_TEST(r.code == 0);
  BOOST_TEST(r.out.find(R"("center_of_friction": ["1/10", "0"])") != std::string::npos,
             r.out.substr(0, 200));
}

BOOST_AUTO_TEST_CASE(TheBatchModeWritesJsonAndSvgPerCaseAndGoesOnPastBadOnes) {
  const fs::path good = write_case("batch_good", square_case(kBottom));
  const fs::path bad = write_case("batch_bad", square_case(kBottom, "\"-1\""));
  const fs::path dir = scratch() / "batch_out";
  const Run r = run("stable " + good.string() + " " + bad.string() + " -o " + dir.string());
  BOOST_TEST(r.code == 2);  // one case was bad
  BOOST_TEST(fs::exists(dir / "batch_good.json"));
  BOOST_TEST(fs::exists(dir / "batch_good.svg"));
  BOOST_TEST(!fs::exists(dir / "batch_bad.json"));
  BOOST_TEST(!fs::exists(dir / "batch_bad.svg"));
  BOOST_TEST(r.err.find("mu: the friction coefficient must be >= 0") != std::string::npos);
  BOOST_TEST(r.out.find("1 of 2 cases written") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(TheSvgOptionWritesTheDiagram) {
  const fs::path file = write_case("svg_ok", square_case(kBottom));
  const fs::path svg = scratch() / "svg_ok.svg";
  const Run r = run("stable " + file.string() + " --svg " + svg.string());
  BOOST_TEST(r.code == 0);
  const std::string text = slurp(svg);
  BOOST_TEST(text.rfind("<svg", 0) == 0u);
  BOOST_TEST(r.out.find("ccw about (-3, 0)") != std::string::npos, r.out);
}
