#define BOOST_TEST_MODULE checker
#include <boost/test/unit_test.hpp>

// pushcert-check, the independent certificate checker (docs/certificates.md), run as a
// user runs it on hand-written certificates for the bundled cases: valid certificates
// are established (exit 0), and each mutant is rejected with its exit code (1 usage,
// 2 malformed, 3 refuted, 4 wrong case) and a message naming the failed check.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <thread>

#include "geometry/exact.h"
#include "geometry/random_polygon.h"
#include "geometry/seeded_random.h"
#include "reports/json_document.h"
#include "tests/support/process.h"

namespace fs = std::filesystem;

namespace {

// SHA-256 of the canonical text of cases/square.json (docs/certificates.md), computed
// once with the checker's SHA-256 and confirmed with an independent implementation
// (Python's hashlib) of the text spelled out in CanonicalTextOfTheSquare below.
const std::string kSquareFingerprint = "dfe494f526dae55e4accd9a8734d139129001e92057513931ae90d8bfc2d590e";

using pushcert::test::Run;
using pushcert::test::slurp;

fs::path scratch() { return pushcert::test::scratch("pushcert_checker_test"); }

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

Run run_binary(const std::string& binary, const std::string& args) {
  return pushcert::test::run(binary, args, scratch());
}

Run checker(const std::string& args) { return run_binary(PUSHCERT_CHECK_BINARY, args); }

std::string bundled(const std::string& name) { return std::string(PUSHCERT_CASES_DIR) + "/" + name + ".json"; }

// Checks the certificate text against a case file.
Run check(const std::string& cert, const std::string& case_file = bundled("square")) {
  return checker(write_file("cert.json", cert).string() + " " + case_file);
}

std::string fingerprint_of(const std::string& case_file) {
  const Run r = checker("--fingerprint " + case_file);
  BOOST_REQUIRE_EQUAL(r.code, 0);
  BOOST_REQUIRE_EQUAL(r.out.size(), 65u);
  return r.out.substr(0, 64);
}

// `text` with its only occurrence of `from` replaced by `to` (a mutant).
std::string mutate(const std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  BOOST_REQUIRE_MESSAGE(at != std::string::npos, "mutation target '" << from << "' not found");
  BOOST_REQUIRE_MESSAGE(text.find(from, at + 1) == std::string::npos, "mutation target '" << from << "' is not unique");
  return text.substr(0, at) + to + text.substr(at + from.size());
}

std::string header(const std::string& name, const std::string& fingerprint, const std::string& contacts,
                   bool controllable, bool stlc) {
  const std::string c = controllable ? "true" : "false";
  return R"({"format": "pushcert-certificate-v1", "case": ")" + name + R"(", "case_fingerprint": ")" +
         fingerprint + R"(", "contacts": )" + contacts + R"(, "claims": {"small_time_accessible": )" + c +
         R"(, "accessible": )" + c + R"(, "controllable": )" + c + R"(, "stlc": )" + (stlc ? "true" : "false") +
         "},\n";
}

// Square {bottom, top}: controllable (a rotation and a translation of Stable(bottom)) and
// STLC: (0,3,1) of bottom and (0,-3,-1) of top are opposite, so are (1,2,0) of bottom and
// (-1,-2,0) of top; the plane they span is not w = 0.
const std::string kV1 = R"("v1": {"contact": "bottom", "v": ["0", "3", "1"]})";
const std::string kV2 = R"("v2": {"contact": "bottom", "v": ["1", "2", "0"]})";
const std::string kPair = R"("controllability": {"kind": "pair", )" + kV1 + ", " + kV2 + "},\n";
std::string square_true() {
  return header("square", kSquareFingerprint, R"(["bottom", "top"])", true, true) + kPair +
         R"("stlc": {"kind": "opposite_pairs",
         "directions": [{"contact": "bottom", "v": ["0", "3", "1"]}, {"contact": "top", "v": ["0", "-3", "-1"]},
                        {"contact": "bottom", "v": ["1", "2", "0"]}, {"contact": "top", "v": ["-1", "-2", "0"]}],
         "pairs": [{"plus": ["1", "0", "0", "0"], "minus": ["0", "1", "0", "0"]},
                   {"plus": ["0", "0", "1", "0"], "minus": ["0", "0", "0", "1"]}]}})";
}

// Square {bottom} alone: controllable, but not STLC. Stable(bottom) lies in the wedge
// vy >= 0 (the four friction half-spaces (-2,1,-3), (-2,1,3), (2,1,3), (2,1,-3) of
// bottom, 1/4 each, sum to (0,1,0)) and -2vx + vy - 3w >= 0 (friction_right.low itself).
std::string square_bottom_false() {
  return header("square", kSquareFingerprint, R"(["bottom"])", true, false) + kPair +
         R"("stlc": {"kind": "two_normals", "normals": [["0", "1", "0"], ["-2", "1", "-3"]], "bounds": [
  {"contact": "bottom", "normal": ["0", "1", "0"], "multipliers": {"friction_right.low": "1/4", "friction_right.high": "1/4", "friction_left.low": "1/4", "friction_left.high": "1/4"}}, )"
         R"({"contact": "bottom", "normal": ["-2", "1", "-3"], "multipliers": {"friction_right.low": "1"}}]}})";
}

// frictionless {bottom}: mu = 0, Stable(bottom) is the single translation (0,1,0). The
// friction half-spaces are (-1,0,-1), (-1,0,1), (1,0,1), (1,0,-1): halves of pairs give
// (+-1,0,0) and (0,0,+-1), so every direction has vx = 0 and w = 0.
const std::string kFrictionlessBounds = R"([
  {"contact": "bottom", "normal": ["1", "0", "0"], "multipliers": {"friction_left.low": "1/2", "friction_left.high": "1/2"}},
  {"contact": "bottom", "normal": ["-1", "0", "0"], "multipliers": {"friction_right.low": "1/2", "friction_right.high": "1/2"}},
  {"contact": "bottom", "normal": ["0", "0", "1"], "multipliers": {"friction_right.high": "1/2", "friction_left.low": "1/2"}},
  {"contact": "bottom", "normal": ["0", "0", "-1"], "multipliers": {"friction_right.low": "1/2", "friction_left.high": "1/2"}}])";

std::string frictionless(const std::string& controllability_kind) {
  const std::string fp = fingerprint_of(bundled("frictionless"));
  const std::string witness =
      controllability_kind == "one_line"
          ? R"({"kind": "one_line", "reason": "one_direction", "line": [["0", "1", "0"]],
               "normals": [["1", "0", "0"], ["0", "0", "1"]], "bounds": )" + kFrictionlessBounds + "}"
          : R"({"kind": "translations_only", "reason": "translations_only", "bounds": )" + kFrictionlessBounds + "}";
  return header("frictionless", fp, R"(["bottom"])", false, false) + R"("controllability": )" + witness +
         R"(, "stlc": {"kind": "one_sense", "normals": [["0", "0", "1"]], "bounds": [{"contact": "bottom", )"
         R"("normal": ["0", "0", "1"], "multipliers": {"friction_right.high": "1/2", "friction_left.low": "1/2"}}]}})";
}

void expect_code(const Run& r, int code, const std::string& message) {
  BOOST_TEST(r.code == code);
  BOOST_TEST(r.err.find(message) != std::string::npos, "stderr '" << r.err << "' lacks '" << message << "'");
  if (code != 0) BOOST_TEST(r.out.empty());
}

}  // namespace

BOOST_AUTO_TEST_CASE(Sha256OfTheStandardVectors) {
  Run r = checker("--sha256 " + write_file("abc.txt", "abc").string());
  BOOST_TEST(r.code == 0);
  BOOST_TEST(r.out == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad\n");
  r = checker("--sha256 " + write_file("empty.txt", "").string());
  BOOST_TEST(r.out == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855\n");
  // 56 bytes: the padding spills into a second block.
  r = checker("--sha256 " + write_file("two_blocks.txt", "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq").string());
  BOOST_TEST(r.out == "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1\n");
}

BOOST_AUTO_TEST_CASE(CanonicalTextOfTheSquare) {
  const Run r = checker("--canonical " + bundled("square"));
  BOOST_TEST(r.code == 0);
  BOOST_TEST(r.out ==
             "pushcert-case-v1\n"
             "name 737175617265\n"
             "mu 1/2\n"
             "vertices 4 -1 -1 1 -1 1 1 -1 1\n"
             "cof default\n"
             "support default\n"
             "contact 626f74746f6d line edge 0\n"
             "contact 746f70 line edge 2\n");
  BOOST_TEST(fingerprint_of(bundled("square")) == kSquareFingerprint);
  const Run h = checker("--sha256 " + write_file("canonical.txt", r.out).string());
  BOOST_TEST(h.out == kSquareFingerprint + "\n");
}

BOOST_AUTO_TEST_CASE(CanonicalTextUsesValuesAsGivenInLowestTerms) {
  const fs::path p = write_file("canon.json", R"({"name": "caf\u00e9", "comment": "ignored",
    "slider": {"vertices": [[0, 0], ["4", 0], [4, "2.0"], [0, 2]], "center_of_friction": ["2.0", "2/2"],
               "support": {"points": [["0.5", "0.5"], [3, "1/2"], ["25e-1", "1.5"]]}},
    "mu": "-0", "contacts": [{"id": "s", "type": "line", "from": ["+3", 0], "to": ["1e0", 0]},
                             {"id": "p", "type": "point", "at": [4, 1]},
                             {"id": "q", "type": "point", "at": [0, 0], "normal": ["4/8", 1]}],
    "expected": {"s": {"anything": true}}})");
  const Run r = checker("--canonical " + p.string());
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(r.out ==
             "pushcert-case-v1\n"
             "name 636166c3a9\n"
             "mu 0\n"
             "vertices 4 0 0 4 0 4 2 0 2\n"
             "cof 2 1\n"
             "support points 3 1/2 1/2 3 1/2 5/2 3/2\n"
             "contact 73 line segment 3 0 1 0\n"
             "contact 70 point 4 1\n"
             "contact 71 point 0 0 normal 1/2 1\n");
}

// The checker's bands and half-spaces agree with pushcert stable --json for every line
// contact of every bundled case (two independent derivations of docs/stable.md), and
// pushcert's extremal directions satisfy the checker's eight half-spaces.
namespace {

// An exact number from its literal ("-3/4", "12").
pushcert::Rational exact(const std::string& text) { return pushcert::Rational(text); }
pushcert::Rational magnitude(const pushcert::Rational& x) { return pushcert::sign(x) < 0 ? -x : x; }

// The checker's --halfspaces hook against `pushcert stable --json` on one case: the same
// bands, end points, normals and primitive half-spaces for every line contact, and every
// extremal direction of pushcert inside the checker's half-spaces. Returns how many bands
// and half-spaces were compared.
int compare_halfspaces(const std::string& case_file) {
  int compared = 0;
  const Run mine = checker("--halfspaces " + case_file);
  BOOST_REQUIRE_MESSAGE(mine.code == 0, mine.err);
  std::map<std::string, std::vector<std::string>> lines;  // "kind id label" -> numbers
  std::istringstream in(mine.out);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string kind, id, label, w;
    words >> kind >> id;
    if (kind != "contact") words >> label;
    std::vector<std::string> rest;
    while (words >> w) rest.push_back(w);
    lines[kind + " " + id + (kind == "contact" ? "" : " " + label)] = rest;
  }
  const Run theirs = run_binary(PUSHCERT_BINARY, "stable " + case_file + " --json");
  BOOST_REQUIRE_MESSAGE(theirs.code == 0, theirs.err);
  const pushcert::JsonNode doc = pushcert::parse_json_document(theirs.out);
  for (const auto& c : doc.find("contacts")->items) {
    if (c.find("type")->text != "line") continue;
    const std::string id = c.find("id")->text;
    auto texts = [](const pushcert::JsonNode& arr) {
      std::vector<std::string> out;
      for (const auto& x : arr.items) out.push_back(x.text);
      return out;
    };
    for (const auto& b : c.find("bands")->items) {
      std::vector<std::string> expected = texts(*b.find("normal"));
      for (const char* k : {"low", "high", "ccw_side"}) expected.push_back(b.find(k)->text);
      BOOST_TEST(lines["band " + id + " " + b.find("source")->text] == expected, id);
      ++compared;
    }
    const auto& hs = c.find("halfspaces")->items;
    const auto& sources = c.find("halfspace_sources")->items;
    BOOST_REQUIRE(hs.size() == sources.size());
    for (std::size_t i = 0; i < hs.size(); ++i) {
      BOOST_TEST(lines["halfspace " + id + " " + sources[i].text] == texts(hs[i]), id << " " << sources[i].text);
      ++compared;
    }
    const auto& ends = c.find("endpoints")->items;
    const std::vector<std::string> mine_ends = lines["contact " + id];
    BOOST_REQUIRE(mine_ends.size() == 9u);
    BOOST_TEST(std::vector<std::string>({mine_ends[1], mine_ends[2], mine_ends[4], mine_ends[5], mine_ends[7],
                                         mine_ends[8]}) ==
               std::vector<std::string>({ends[0].items[0].text, ends[0].items[1].text, ends[1].items[0].text,
                                         ends[1].items[1].text, c.find("normal")->items[0].text,
                                         c.find("normal")->items[1].text}));
    // Every extremal direction of pushcert is a direction of the set for the checker:
    // a one-direction certificate would be checked the same way, so use the hook data.
    for (const auto& e : c.find("extremal_directions")->items) {
      const std::vector<std::string> v = texts(*e.find("v"));
      for (const auto& kv : lines) {
        if (kv.first.rfind("halfspace " + id + " ", 0) != 0) continue;
        pushcert::Rational s = 0;
        for (int k = 0; k < 3; ++k) s += exact(kv.second[k]) * exact(v[k]);
        BOOST_TEST(pushcert::sign(s) >= 0, id << " " << kv.first);
      }
    }
  }
  return compared;
}

}  // namespace

BOOST_AUTO_TEST_CASE(HalfSpacesAgreeWithPushcertStable) {
  // The library's non-convex parts bridge their notches by contacts whose ends are
  // vertices (the checker's integer path); some top-level cases end off the vertices.
  int compared = 0;
  for (const std::string& dir : {std::string(PUSHCERT_CASES_DIR), std::string(PUSHCERT_CASES_DIR) + "/library"})
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.path().extension() != ".json") continue;
      BOOST_TEST_CONTEXT(entry.path().filename()) { compared += compare_halfspaces(entry.path().string()); }
    }
  BOOST_TEST(compared > 200);
}

// The checker decides orientations and extreme support points on machine integers when
// the scaled coordinates are below 2^62 in magnitude, and in GMP otherwise. Random convex
// parts blown up so that their vertices fall on both sides of that limit (and, for a
// control, the same parts unscaled): the half-spaces still agree with pushcert's, and a
// polygon made non-simple by swapping two vertices is still refused by both programs.
BOOST_AUTO_TEST_CASE(MachineIntegersAndGmpAgreeAcrossTheLimit) {
  pushcert::SeededRandom rng(62);
  int compared = 0, straddling = 0;
  for (int part = 0; part < 12; ++part) {
    const int n = 5 + static_cast<int>(rng.below(20));
    const std::vector<pushcert::Vec2> convex = pushcert::random_convex_polygon(rng, n, 100000000);
    // x 2^36: |x| up to about 2^62.6, so vertices beyond 2^26 ~ 6.7e7 leave the machine range.
    const bool scaled = part % 3 != 0;
    const std::string factor = scaled ? "68719476736" : "1";
    auto scaled_text = [&](const pushcert::Rational& x) {
      return pushcert::to_string(x * exact(factor));
    };
    bool small = false, big = false;
    std::string contacts;
    for (std::size_t i = 0; i < convex.size(); ++i) {
      const pushcert::Rational limit = exact("4611686018427387904");  // 2^62
      const bool fits = magnitude(convex[i].x * exact(factor)) < limit &&
                        magnitude(convex[i].y * exact(factor)) < limit;
      (fits ? small : big) = true;
      contacts += std::string(i ? ", " : "") + "{\"id\": \"e" + std::to_string(i) + "\", \"type\": \"line\", \"edge\": " +
                  std::to_string(i) + "}";
    }
    straddling += small && big;
    auto case_text = [&](const std::vector<pushcert::Vec2>& v) {
      std::string list;
      for (std::size_t i = 0; i < v.size(); ++i)
        list += std::string(i ? ", " : "") + "[\"" + scaled_text(v[i].x) + "\", \"" + scaled_text(v[i].y) + "\"]";
      return "{\"name\": \"limit" + std::to_string(part) + "\", \"mu\": \"1/3\", \"slider\": {\"vertices\": [" +
             list + "]}, \"contacts\": [" + contacts + "]}";
    };
    BOOST_TEST_CONTEXT("part " << part << (scaled ? " scaled" : "")) {
      compared += compare_halfspaces(write_file("limit.json", case_text(convex)).string());
      // The midpoint of edge 0 as a vertex of its own: collinear, still simple (the
      // contacts keep their edge numbers, edge 0 now ends at the midpoint).
      const pushcert::Vec2 mid = pushcert::Rational(1, 2) * (convex[0] + convex[1]);
      std::vector<pushcert::Vec2> straight = convex;
      straight.insert(straight.begin() + 1, mid);
      compared += compare_halfspaces(write_file("straight.json", case_text(straight)).string());
      // Refused by both programs: vertices 0 and 2 swapped (edges 0 -> 1 and 2 -> 3
      // cross), and the midpoint after vertex 1 (the boundary folds back at vertex 1).
      std::vector<pushcert::Vec2> crossed = convex, folded = convex;
      std::swap(crossed[0], crossed[2]);
      folded.insert(folded.begin() + 2, mid);
      for (const auto& [bad, reason] : {std::pair{crossed, "intersect"}, std::pair{folded, "folds back"}}) {
        const fs::path bad_file = write_file("bad.json", case_text(bad));
        const Run mine = checker("--canonical " + bad_file.string());
        BOOST_TEST(mine.code == 2);
        BOOST_TEST(mine.err.find(reason) != std::string::npos, mine.err);
        BOOST_TEST(run_binary(PUSHCERT_BINARY, "stable " + bad_file.string()).code == 2);
      }
    }
  }
  BOOST_TEST(straddling >= 4);
  BOOST_TEST(compared > 500);
  // Squares just inside and just outside the machine range, and across it (vertices that
  // share a coordinate are not the same vertex); a repeated vertex is refused.
  for (const auto& [lo, hi] : {std::pair{"4611686018427387903", "4611686018427387903"},
                               std::pair{"4611686018427387904", "4611686018427387904"},
                               std::pair{"4611686018427387903", "4611686018427387905"}}) {
    BOOST_TEST_CONTEXT("square " << lo << " " << hi) {
      const std::string square = std::string("{\"name\": \"square\", \"mu\": \"1/2\", \"slider\": {\"vertices\": [") +
                                 "[\"-" + lo + "\", \"-" + lo + "\"], [\"" + hi + "\", \"-" + lo + "\"], [\"" + hi +
                                 "\", \"" + hi + "\"], [\"-" + lo + "\", \"" + hi + "\"]";
      const std::string tail = "]}, \"contacts\": [{\"id\": \"bottom\", \"type\": \"line\", \"edge\": 0}, "
                               "{\"id\": \"right\", \"type\": \"line\", \"edge\": 1}]}";
      BOOST_TEST(compare_halfspaces(write_file("square.json", square + tail).string()) >= 8);  // 4 bands a contact
      const Run repeated = checker("--canonical " +
                                   write_file("repeated.json", square + ", [\"-" + lo + "\", \"" + hi + "\"]" + tail).string());
      BOOST_TEST(repeated.code == 2);
      BOOST_TEST(repeated.err.find("coincide") != std::string::npos, repeated.err);
    }
  }
}

// The checker validates a slider polygon by a sweep over the edges' boxes and the COF
// against the hull by the monotone chain. Random small polygons of small integer
// coordinates (many collinear and touching vertices, most of them not simple) are
// accepted or refused by the checker exactly when pushcert's own reader (CGAL's
// simplicity test) accepts or refuses them.
BOOST_AUTO_TEST_CASE(ThePolygonChecksAgreeWithPushcertsReader) {
  pushcert::SeededRandom rng(2027);
  int accepted = 0, refused = 0;
  for (int k = 0; k < 150; ++k) {
    const int n = 3 + static_cast<int>(rng.below(8));
    std::string vertices;
    for (int i = 0; i < n; ++i)
      vertices += std::string(i ? ", " : "") + "[" + std::to_string(rng.below(7)) + ", " + std::to_string(rng.below(7)) + "]";
    const std::string text = "{\"name\": \"random\", \"mu\": \"1/2\", \"slider\": {\"vertices\": [" + vertices +
                             "]}, \"contacts\": [{\"id\": \"p\", \"type\": \"boundary\"}]}";
    const fs::path file = write_file("random_polygon.json", text);
    const Run mine = checker("--canonical " + file.string());
    const Run theirs = run_binary(PUSHCERT_BINARY, "stable " + file.string() + " --json");
    BOOST_TEST_CONTEXT(vertices) {
      BOOST_TEST((mine.code == 0) == (theirs.code == 0), mine.err << " | " << theirs.err);
      BOOST_TEST((mine.code == 0 || mine.code == 2));
    }
    (mine.code == 0 ? accepted : refused) += 1;
  }
  BOOST_TEST(accepted >= 10);
  BOOST_TEST(refused >= 10);
}

// Large sliders: a 20,000-gon is accepted, and one change refuses it, named: two edges
// made to cross far apart in the vertex order, a repeated vertex, the COF outside.
BOOST_AUTO_TEST_CASE(LargePolygonsAreChecked) {
  const int n = 20000;
  std::vector<std::pair<long long, long long>> ring;
  for (int i = 0; i < n; ++i) {  // integer points near a circle, strictly convex
    const double t = 2 * M_PI * i / n;
    ring.push_back({std::llround(1e9 * std::cos(t)), std::llround(1e9 * std::sin(t))});
  }
  auto case_text = [&](const std::vector<std::pair<long long, long long>>& v, const std::string& extra) {
    std::string list;
    for (std::size_t i = 0; i < v.size(); ++i)
      list += std::string(i ? ", " : "") + "[" + std::to_string(v[i].first) + ", " + std::to_string(v[i].second) + "]";
    return "{\"name\": \"ring\", \"mu\": \"1/2\", \"slider\": {\"vertices\": [" + list + "]" + extra +
           "}, \"contacts\": [{\"id\": \"e0\", \"type\": \"line\", \"edge\": 0}]}";
  };
  BOOST_TEST(checker("--canonical " + write_file("ring.json", case_text(ring, "")).string()).code == 0);
  std::vector<std::pair<long long, long long>> crossed = ring;
  std::swap(crossed[100], crossed[10100]);
  expect_code(checker("--canonical " + write_file("crossed_ring.json", case_text(crossed, "")).string()), 2, "intersect");
  std::vector<std::pair<long long, long long>> repeated = ring;
  repeated[n - 2] = repeated[5];
  expect_code(checker("--canonical " + write_file("repeated_ring.json", case_text(repeated, "")).string()), 2,
              "vertices 5 and " + std::to_string(n - 2) + " coincide");
  expect_code(checker("--canonical " +
                      write_file("outside_ring.json", case_text(ring, ", \"center_of_friction\": [2000000000, 0]")).string()),
              2, "center of friction is not strictly inside");
}

BOOST_AUTO_TEST_CASE(ValidCertificatesAreEstablished) {
  Run r = check(square_true());
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(r.out == "pushcert-check: all 4 claims established for square {bottom,top}\n");
  BOOST_TEST(r.err.empty());

  r = check(square_bottom_false());
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(r.out == "pushcert-check: all 4 claims established for square {bottom}\n");

  for (const char* kind : {"one_line", "translations_only"}) {
    r = check(frictionless(kind), bundled("frictionless"));
    BOOST_TEST(r.code == 0, kind << ": " << r.err);
    BOOST_TEST(r.out == "pushcert-check: all 4 claims established for frictionless {bottom}\n");
  }

  // The comment and the expected block do not enter the fingerprint; "0.5" is 1/2.
  const std::string square_text = slurp(bundled("square"));
  const fs::path restated = write_file("square_restated.json",
                                       mutate(mutate(square_text, R"("mu": "1/2")", R"("mu": "0.5")"),
                                              R"("comment": ")", R"("comment": "restated. )"));
  BOOST_TEST(check(square_true(), restated.string()).code == 0);

  // Numbers need not be in lowest terms, and directions are rays.
  r = check(mutate(square_true(), kV1, R"("v1": {"contact": "bottom", "v": ["0", "6/2", "2/2"]})"));
  BOOST_TEST(r.code == 0, r.err);
}

BOOST_AUTO_TEST_CASE(AStlcWitnessInThePlaneWZeroIsRefuted) {
  // p = (-1,2,0) and q = (1,2,0) are both balanced by top's translations, but both are
  // translations: the plane they span is w = 0, which does not make the system STLC.
  const std::string cert =
      header("square", kSquareFingerprint, R"(["bottom", "top"])", true, true) + kPair +
      R"("stlc": {"kind": "opposite_pairs",
         "directions": [{"contact": "bottom", "v": ["-1", "2", "0"]}, {"contact": "bottom", "v": ["1", "2", "0"]},
                        {"contact": "top", "v": ["1", "-2", "0"]}, {"contact": "top", "v": ["-1", "-2", "0"]}],
         "pairs": [{"plus": ["1", "0", "0", "0"], "minus": ["0", "0", "1", "0"]},
                   {"plus": ["0", "1", "0", "0"], "minus": ["0", "0", "0", "1"]}]}})";
  expect_code(check(cert), 3, "refuted: stlc: neither pair rotates");
}

BOOST_AUTO_TEST_CASE(MutantsAreRefuted) {
  const std::string good = square_true();
  // A sign flipped in a direction: (0,-3,1) is not in Stable(bottom).
  expect_code(check(mutate(good, R"({"contact": "bottom", "v": ["0", "3", "1"]}, {"contact": "top")",
                           R"({"contact": "bottom", "v": ["0", "-3", "1"]}, {"contact": "top")")),
              3, "refuted: stlc: directions[0]: (0, -3, 1) violates");
  // A coefficient zeroed.
  expect_code(check(mutate(good, R"("minus": ["0", "1", "0", "0"])", R"("minus": ["0", "0", "0", "0"])")), 3,
              "refuted: stlc: pairs[0].minus does not sum to -p");
  // A direction dropped (with its coefficients): nothing balances q = (1,2,0) any more.
  expect_code(check(mutate(mutate(mutate(good, R"(, {"contact": "top", "v": ["-1", "-2", "0"]}])", "]"),
                                  R"("plus": ["1", "0", "0", "0"], "minus": ["0", "1", "0", "0"])",
                                  R"("plus": ["1", "0", "0"], "minus": ["0", "1", "0"])"),
                           R"({"plus": ["0", "0", "1", "0"], "minus": ["0", "0", "0", "1"]})",
                           R"({"plus": ["0", "0", "1"], "minus": ["0", "0", "0"]})")),
              3, "refuted: stlc: pairs[1].minus does not sum to -p");
  // A rational nudged by 1/1000: (0, 3, 1001/1000) leaves Stable(bottom) ...
  expect_code(check(mutate(good, kV1, R"("v1": {"contact": "bottom", "v": ["0", "3", "1001/1000"]})")), 3,
              "refuted: controllability: v1: (0, 3, 1001/1000) violates friction_right.low (-2, 1, -3) of Stable(bottom)");
  // ... and a nudged coefficient unbalances its pair.
  expect_code(check(mutate(good, R"("plus": ["1", "0", "0", "0"])", R"("plus": ["1001/1000", "0", "0", "0"])")), 3,
              "refuted: stlc: pairs[0].minus does not sum to -p");
  // A negative coefficient.
  expect_code(check(mutate(good, R"("plus": ["1", "0", "0", "0"], "minus": ["0", "1", "0", "0"])",
                           R"("plus": ["1", "0", "0", "0"], "minus": ["0", "1", "0", "-1"])")),
              3, "refuted: stlc: pairs[0].minus[3] is negative");
  // The pair v1, v2 replaced by two translations, and by opposite rays.
  expect_code(check(mutate(good, kV1, R"("v1": {"contact": "bottom", "v": ["-1", "2", "0"]})")), 3,
              "refuted: controllability: v1 and v2 are both translations");
  expect_code(check(mutate(good, kV2, R"("v2": {"contact": "bottom", "v": ["0", "6", "2"]})")),
              3, "refuted: controllability: v1 x v2 = 0");
  // The two pairs made dependent.
  expect_code(check(mutate(good, R"({"plus": ["0", "0", "1", "0"], "minus": ["0", "0", "0", "1"]})",
                           R"({"plus": ["2", "0", "0", "0"], "minus": ["0", "2", "0", "0"]})")),
              3, "refuted: stlc: the vectors of the two pairs are dependent");
  // A direction said to be of top that belongs to bottom.
  expect_code(check(mutate(good, R"({"contact": "top", "v": ["0", "-3", "-1"]})",
                           R"({"contact": "top", "v": ["0", "3", "1"]})")),
              3, "of Stable(top)");
}

BOOST_AUTO_TEST_CASE(FarkasMutantsAreRefuted) {
  const std::string good = square_bottom_false();
  // A multiplier made negative (and compensated so that the sum still matches).
  expect_code(check(mutate(good, R"("multipliers": {"friction_right.low": "1"})",
                           R"("multipliers": {"friction_right.low": "2", "friction_right.high": "-1", "friction_left.high": "0"})")),
              3, "refuted: stlc: bounds[1].multipliers.friction_right.high is negative");
  // A multiplier nudged: the sum is not the normal.
  expect_code(check(mutate(good, R"("friction_left.high": "1/4")", R"("friction_left.high": "251/1000")")), 3,
              "refuted: stlc: bounds[0]: the multipliers give (1/500, 1001/1000, -3/1000), not the normal (0, 1, 0)");
  // A bound dropped.
  expect_code(check(mutate(good, R"(, {"contact": "bottom", "normal": ["-2", "1", "-3"], "multipliers": {"friction_right.low": "1"}})",
                           "")),
              3, "refuted: stlc: no bound with normal (-2, 1, -3) for contact \"bottom\"");
  // Dependent normals.
  expect_code(check(mutate(mutate(good, R"([["0", "1", "0"], ["-2", "1", "-3"]])", R"([["0", "1", "0"], ["0", "2", "0"]])"),
                           R"("normal": ["-2", "1", "-3"], "multipliers": {"friction_right.low": "1"})",
                           R"("normal": ["0", "2", "0"], "multipliers": {"friction_right.low": "2"})")),
              3, "refuted: stlc: normals: n x m = 0");
  // Multipliers refer to the primitive half-spaces. In legs.json, friction_right.low of
  // bottom is low*w - psi_d(v) with d = (1,2), low = -3/2: (-2, 1, -3/2), primitive
  // (-4, 2, -3). The normal (-2, 1, -3/2) is 1/2 of the primitive one, not 1 of it.
  const std::string legs = bundled("legs");
  const std::string legs_cert =
      header("legs", fingerprint_of(legs), R"(["bottom"])", true, false) +
      R"("controllability": {"kind": "pair", "v1": {"contact": "bottom", "v": ["0", "3", "2"]}, )" + kV2 + "},\n" +
      R"("stlc": {"kind": "two_normals", "normals": [["0", "1", "0"], ["-2", "1", "-3/2"]], "bounds": [
  {"contact": "bottom", "normal": ["0", "1", "0"], "multipliers": {"friction_right.low": "1/8", "friction_right.high": "1/8", "friction_left.low": "1/8", "friction_left.high": "1/8"}}, )"
      R"({"contact": "bottom", "normal": ["-2", "1", "-3/2"], "multipliers": {"friction_right.low": "1/2"}}]}})";
  const Run legs_run = check(legs_cert, legs);
  BOOST_TEST(legs_run.code == 0, legs_run.err);
  expect_code(check(mutate(legs_cert, R"({"friction_right.low": "1/2"})", R"({"friction_right.low": "1"})"), legs), 3,
              "refuted: stlc: bounds[1]: the multipliers give (-4, 2, -3), not the normal (-2, 1, -3/2)");
  // one_sense with a normal that is not (0,0,+-1).
  expect_code(check(mutate(good, R"("kind": "two_normals", "normals": [["0", "1", "0"], ["-2", "1", "-3"]])",
                           R"("kind": "one_sense", "normals": [["0", "1", "0"]])")),
              3, "refuted: stlc: normals[0] must be (0, 0, 1) or (0, 0, -1)");
  // Square {bottom} rotates both ways: a one_sense bound for w >= 0 cannot be made.
  expect_code(check(mutate(good, R"("kind": "two_normals", "normals": [["0", "1", "0"], ["-2", "1", "-3"]])",
                           R"("kind": "one_sense", "normals": [["0", "0", "1"]])")),
              3, "refuted: stlc: no bound with normal (0, 0, 1)");
  // The frictionless certificates: a one_line line vector not orthogonal to the normals,
  // a missing bound for -n2, a wrong sum.
  const std::string one_line = frictionless("one_line");
  const fs::path fcase = bundled("frictionless");
  expect_code(check(mutate(one_line, R"([["0", "1", "0"]])", R"([["0", "1", "1"]])"), fcase.string()), 3,
              "refuted: controllability: the normals are not orthogonal to u");
  expect_code(check(mutate(frictionless("translations_only"), R"("friction_left.high": "1/2"}}])",
                           R"("friction_left.high": "1/3"}}])"),
                    fcase.string()),
              3, "the multipliers give (-1/6, 0, -5/6), not the normal (0, 0, -1)");
}

BOOST_AUTO_TEST_CASE(FlippedClaimsAreRefuted) {
  const std::string good = square_true();
  // stlc claimed false with a witness that proves it true.
  expect_code(check(mutate(good, R"("stlc": true)", R"("stlc": false)")), 3,
              "refuted: stlc: a \"opposite_pairs\" witness proves the opposite of the claim stlc = false");
  // Only one of the three equivalent claims flipped.
  expect_code(check(mutate(good, R"("accessible": true)", R"("accessible": false)")), 3,
              "refuted: claims: small_time_accessible, accessible and controllable must agree");
  // All three flipped: the pair witness proves the opposite; stlc true needs controllability.
  std::string flipped = mutate(good, R"("small_time_accessible": true)", R"("small_time_accessible": false)");
  flipped = mutate(mutate(flipped, R"("accessible": true)", R"("accessible": false)"), R"("controllable": true)",
                   R"("controllable": false)");
  expect_code(check(flipped), 3, "refuted: claims: stlc true with controllable false");
  flipped = mutate(flipped, R"("stlc": true)", R"("stlc": false)");
  expect_code(check(flipped), 3, "refuted: controllability: a \"pair\" witness proves the opposite");
  // The false certificate with its stlc claim flipped to true.
  expect_code(check(mutate(square_bottom_false(), R"("stlc": false)", R"("stlc": true)")), 3,
              "refuted: stlc: a \"two_normals\" witness proves the opposite of the claim stlc = true");
}

BOOST_AUTO_TEST_CASE(TheContactSetIsChecked) {
  const std::string good = square_true();
  // Unknown id: refuted (3), the certificate is well formed but its set is not the case's.
  expect_code(check(mutate(good, R"(["bottom", "top"])", R"(["bottom", "left"])")), 3,
              "refuted: contacts[1]: the case has no contact \"left\"");
  expect_code(check(mutate(good, R"(["bottom", "top"])", R"(["bottom", "bottom"])")), 3,
              "refuted: contacts[1]: \"bottom\" is listed twice");
  expect_code(check(mutate(good, R"(["bottom", "top"])", R"(["top", "bottom"])")), 3,
              "refuted: contacts[1]: \"bottom\" is not in case order");
  // A direction of a contact outside the set.
  expect_code(check(mutate(good, R"(["bottom", "top"])", R"(["bottom"])")), 3,
              "refuted: stlc: directions[1]: contact \"top\" is not in the certificate's set");
  // A point contact in the set (l_shape's corner).
  const std::string l_shape = bundled("l_shape");
  const std::string cert = header("l_shape", fingerprint_of(l_shape), R"(["bottom", "corner"])", true, true) + kPair +
                           R"("stlc": {"kind": "one_sense", "normals": [["0", "0", "1"]], "bounds": []}})";
  expect_code(check(cert, l_shape), 3, "refuted: contacts[1]: \"corner\" is a point contact");
}

BOOST_AUTO_TEST_CASE(ALineContactOffTheHullIsRefuted) {
  // The L's notch edge (2,1)-(1,1) is a polygon edge but not on the convex hull.
  const fs::path p = write_file("notch.json", R"({"name": "notch",
    "slider": {"vertices": [[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]]}, "mu": "1/2",
    "contacts": [{"id": "notch", "type": "line", "edge": 2},
                 {"id": "long", "type": "line", "from": [0, 0], "to": [3, 0]}]})");
  const std::string fp = fingerprint_of(p.string());
  const std::string tail = R"("controllability": {"kind": "translations_only", "reason": "empty", "bounds": []},
                              "stlc": {"kind": "one_sense", "normals": [["0", "0", "1"]], "bounds": []}})";
  expect_code(check(header("notch", fp, R"(["notch"])", false, false) + tail, p.string()), 3,
              "refuted: contact \"notch\" is not on the convex hull of the slider");
  expect_code(check(header("notch", fp, R"(["long"])", false, false) + tail, p.string()), 3,
              "refuted: contact \"long\" does not lie within an edge of the convex hull");
}

BOOST_AUTO_TEST_CASE(TheWrongCaseIsReportedFirst) {
  // A valid square certificate against legs.json (which also has a "bottom").
  expect_code(check(square_true(), bundled("legs")), 4, "the certificate's case_fingerprint");
  // Another case's fingerprint in the certificate, against square.json.
  const std::string other = mutate(square_true(), kSquareFingerprint, fingerprint_of(bundled("legs")));
  expect_code(check(other), 4, "wrong case");
  // Wrong case wins over refutation.
  expect_code(check(mutate(other, R"("stlc": true)", R"("stlc": false)")), 4, "wrong case");
  // A value of the case changed (mu), but not its comment.
  const fs::path changed = write_file("square_mu.json", mutate(slurp(bundled("square")), R"("mu": "1/2")", R"("mu": "0.51")"));
  expect_code(check(square_true(), changed.string()), 4, "wrong case");
  // The right fingerprint but another name in "case".
  expect_code(check(mutate(square_true(), R"("case": "square")", R"("case": "squar")")), 4,
              "the certificate names case \"squar\"");
}

BOOST_AUTO_TEST_CASE(MalformedCertificatesAndCases) {
  const std::string good = square_true();
  // Missing fields.
  expect_code(check(mutate(good, R"("contact": "top", "v": ["0", "-3", "-1"])", R"("v": ["0", "-3", "-1"])")), 2,
              "malformed: ");
  expect_code(check(mutate(good, "\"accessible\": true, ", "")), 2, "claims.accessible: required field is missing");
  const std::size_t stlc_at = good.find("\"stlc\": {");
  expect_code(check(good.substr(0, stlc_at - 2) + "}"), 2, "stlc: required field is missing");
  // Malformed JSON.
  expect_code(check(good.substr(0, good.size() - 1)), 2, "invalid JSON");
  expect_code(check(good + ","), 2, "invalid JSON");
  expect_code(check(mutate(good, R"("case": "square")", R"("case": "square", "case": "square")")), 2,
              "duplicate key");
  // Wrong types: a JSON number where the format asks for a string; a string claim.
  expect_code(check(mutate(good, kV2, R"("v2": {"contact": "bottom", "v": [1, "2", "0"]})")), 2,
              "controllability.v2.v[0]: expected a string, got a number");
  expect_code(check(mutate(good, R"("stlc": true)", R"("stlc": "true")")), 2, "claims.stlc: expected a boolean");
  expect_code(check(mutate(good, kV2, R"("v2": {"contact": "bottom", "v": ["1", "2"]})")), 2, "expected 3 numbers");
  expect_code(check(mutate(good, kV2, R"("v2": {"contact": "bottom", "v": ["1", "2", "0x0"]})")), 2,
              "'0x0' is not an exact rational");
  expect_code(check(mutate(good, kV2, R"("v2": {"contact": "bottom", "v": ["1", "2/0", "0"]})")), 2,
              "'2/0' is not an exact rational");
  // Unknown kinds, fields, labels, reasons, formats.
  expect_code(check(mutate(good, R"("kind": "pair")", R"("kind": "pairs")")), 2,
              "controllability.kind: unknown witness kind \"pairs\"");
  expect_code(check(mutate(good, R"("kind": "opposite_pairs")", R"("kind": "pair")")), 2, "unknown witness kind");
  expect_code(check(mutate(good, R"("kind": "pair",)", R"("kind": "pair", "note": "x",)")), 2,
              "controllability.note: unknown field");
  expect_code(check(mutate(square_bottom_false(), R"({"friction_right.low": "1"})", R"({"friction_right.lo": "1"})")),
              2, "unknown half-space label");
  expect_code(check(mutate(frictionless("one_line"), R"("one_direction")", R"("one direction")"),
                    bundled("frictionless")),
              2, "controllability.reason: unknown reason");
  expect_code(check(mutate(good, "pushcert-certificate-v1", "pushcert-certificate-v2")), 2, "format:");
  // Coefficient lists of the wrong length; too many directions; one pair only.
  expect_code(check(mutate(good, R"("minus": ["0", "1", "0", "0"])", R"("minus": ["0", "1", "0"])")), 2,
              "stlc.pairs[0].minus: expected one coefficient per direction (4)");
  expect_code(check(mutate(good, R"({"contact": "top", "v": ["-1", "-2", "0"]}])",
                           R"({"contact": "top", "v": ["-1", "-2", "0"]}, {"contact": "top", "v": ["-1", "-2", "0"]}, )"
                           R"({"contact": "top", "v": ["-1", "-2", "0"]}])")),
              2, "expected 1 to 5 directions");
  expect_code(check(mutate(good, R"("pairs": [)", R"("pairs": [{"plus": ["1", "0", "0", "0"], "minus": ["0", "1", "0", "0"]}, )")),
              2, "stlc.pairs: expected 2 pairs");
  // An empty contact set; a non-object document; deep nesting; a missing file.
  expect_code(check(mutate(good, R"(["bottom", "top"])", "[]")), 2, "contacts: the contact set must not be empty");
  expect_code(check("[1, 2]"), 2, "expected an object");
  expect_code(check(std::string(100000, '[') + std::string(100000, ']')), 2, "nesting deeper than 64");
  expect_code(checker(write_file("cert.json", good).string() + " /nonexistent/case.json"), 2, "cannot open the file");
  // A malformed case file.
  const fs::path bad_case = write_file("bad_case.json", mutate(slurp(bundled("square")), R"("mu": "1/2")", R"("mu": "-1/2")"));
  expect_code(check(good, bad_case.string()), 2, "bad_case.json: mu: the friction coefficient must be >= 0");
  const fs::path typo = write_file("typo_case.json", mutate(slurp(bundled("square")), R"("vertices")", R"("vertex")"));
  expect_code(check(good, typo.string()), 2, "slider.vertex: unknown field");
}

BOOST_AUTO_TEST_CASE(HugeNumbersAndBadUsage) {
  // Huge exact numbers are fine (GMP); a huge exponent is refused, not computed.
  const std::string big = "1" + std::string(3000, '0');
  auto v2 = [](const std::string& x, const std::string& y) {
    return R"("v2": {"contact": "bottom", "v": [")" + x + R"(", ")" + y + R"(", "0"]})";
  };
  Run r = check(mutate(square_true(), kV2, v2(big + big, big)));
  BOOST_TEST(r.code == 3);  // about (10^6000, 10^3000, 0): outside the friction cone
  r = check(mutate(square_true(), kV2, v2(big, "2" + big)));  // (10^3000, 2 10^3000, 0)
  BOOST_TEST(r.code == 0, r.err);
  expect_code(check(mutate(square_true(), kV2, v2("1e100000", "2"))), 2,
              "not an exact rational");
  // The checker's limits: a number's literal of 1,000,000 characters at most (the message
  // shows only its start), a certificate file of 64 MiB and a case file of 256 MiB
  // (sparse files here: the size alone refuses them, before any reading).
  r = check(mutate(square_true(), kV2, v2("1" + std::string(1000000, '0'), "2")));
  expect_code(r, 2, "has 1000001 characters, more than the 1000000 of the checker's limit");
  BOOST_TEST(r.err.size() < 400u);
  const fs::path huge_cert = write_file("huge.cert.json", square_true());
  fs::resize_file(huge_cert, (64u << 20) + 1);
  expect_code(checker(huge_cert.string() + " " + bundled("square")), 2, "larger than 64 MiB, the checker's limit");
  const fs::path huge_case = write_file("huge.case.json", slurp(bundled("square")));
  fs::resize_file(huge_case, (256u << 20) + 1);
  expect_code(checker(write_file("cert.json", square_true()).string() + " " + huge_case.string()), 2,
              "larger than 256 MiB, the checker's limit");
  // Usage.
  BOOST_TEST(checker("").code == 1);
  BOOST_TEST(checker("one.json").code == 1);
  BOOST_TEST(checker("a.json b.json c.json").code == 1);
  BOOST_TEST(checker("--frobnicate x.json").code == 1);
  BOOST_TEST(checker("--help").code == 0);
  // Binary garbage never crashes the checker.
  std::string garbage;
  for (int i = 0; i < 4096; ++i) garbage += static_cast<char>((i * 7919 + 13) % 256);
  BOOST_TEST(check(garbage).code == 2);
  BOOST_TEST(checker("--canonical " + write_file("garbage.json", garbage).string()).code == 2);
}

namespace {

// The number strings of a certificate's witnesses that no valid certificate can have
// changed: multipliers, normals, the line vector and the pair coefficients (a direction
// component may move a ray within its cone, so those are left alone). Each is returned
// as (offset of the literal, key it belongs to).
std::vector<std::pair<std::size_t, std::string>> rigid_numbers(const std::string& text) {
  std::vector<std::pair<std::size_t, std::string>> out;
  std::string key;
  const std::size_t start = text.find("\"controllability\"");
  for (std::size_t i = start; i != std::string::npos && i < text.size();) {
    const std::size_t open = text.find('"', i);
    if (open == std::string::npos) break;
    const std::size_t close = text.find('"', open + 1);
    const std::string token = text.substr(open + 1, close - open - 1);
    std::size_t after = close + 1;
    while (after < text.size() && text[after] == ' ') ++after;
    if (after < text.size() && text[after] == ':') {
      key = token;
    } else {
      const bool number = !token.empty() && token.find_first_not_of("-0123456789/") == std::string::npos;
      if (number && key != "v") out.emplace_back(open + 1, key);
    }
    i = close + 1;
  }
  return out;
}

// p/q times 1001/1000, or 1/1000 for zero.
std::string nudged(const std::string& literal) {
  const std::size_t slash = literal.find('/');
  const long long p = std::stoll(literal.substr(0, slash));
  const long long q = slash == std::string::npos ? 1 : std::stoll(literal.substr(slash + 1));
  if (p == 0) return "1/1000";
  return std::to_string(p * 1001) + "/" + std::to_string(q * 1000);
}

}  // namespace

namespace {

struct MutantCounts {
  int certificates = 0, point_certificates = 0, mutants = 0;
};

// One checker run: a certificate text, its case, the exit code it must give.
struct CheckJob {
  std::string what, text, case_file;
  int expect = 0;
};

// The line a one-at-a-time run prints: stdout when established, stderr otherwise,
// without its final newline.
std::string verdict_line(const Run& r) {
  std::string s = r.code == 0 ? r.out : r.err;
  while (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

// Runs the jobs on two worker threads (each with its own files; the checker runs are
// independent processes), then asserts on the main thread. Then the same certificates
// go through one `pushcert-check --batch LIST`, whose line for each job must be the
// one-at-a-time run's exit code and message, and whose exit code is the largest of them.
void run_checks(const std::vector<CheckJob>& jobs) {
  std::vector<Run> results(jobs.size());
  std::vector<fs::path> files(jobs.size());
  auto worker = [&](std::size_t first, const fs::path& dir) {
    fs::create_directories(dir);
    for (std::size_t k = first; k < jobs.size(); k += 2) {
      files[k] = dir / ("cert_" + std::to_string(k) + ".json");
      std::ofstream(files[k], std::ios::binary) << jobs[k].text;
      results[k] = pushcert::test::run(PUSHCERT_CHECK_BINARY, files[k].string() + " " + jobs[k].case_file, dir);
    }
  };
  std::thread second(worker, 1, scratch() / "worker1");
  worker(0, scratch() / "worker0");
  second.join();
  int worst = 0;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    BOOST_TEST(results[k].code == jobs[k].expect, jobs[k].what << ": exit " << results[k].code << " " << results[k].err);
    worst = std::max(worst, results[k].code);
  }
  const fs::path list = scratch() / "batch_list.txt";
  {
    std::ofstream l(list, std::ios::binary);
    for (std::size_t k = 0; k < jobs.size(); ++k) l << files[k].string() << "\t" << jobs[k].case_file << "\n";
  }
  const Run batch = checker("--batch " + list.string());
  BOOST_TEST(batch.code == worst);
  std::istringstream lines(batch.out);
  std::string line;
  std::size_t k = 0;
  for (; std::getline(lines, line); ++k) {
    BOOST_REQUIRE(k < jobs.size());
    BOOST_TEST(line == std::to_string(results[k].code) + " " + verdict_line(results[k]), jobs[k].what);
  }
  BOOST_TEST(k == jobs.size());
  for (const fs::path& f : files) fs::remove(f);
}

// Certifies every case of `cases_dir` with `sets` and runs the checker on each
// certificate (it must be established) and on its mutants (each must be refuted).
MutantCounts certify_and_mutate(const fs::path& cases_dir, const std::string& sets, const std::string& tag) {
  MutantCounts n;
  std::vector<CheckJob> jobs;
  for (const auto& entry : fs::directory_iterator(cases_dir)) {
    if (entry.path().extension() != ".json") continue;
    const fs::path dir = scratch() / ("certify_" + tag + "_" + entry.path().stem().string());
    const Run certify = run_binary(PUSHCERT_BINARY, "certify " + entry.path().string() + " " + sets + " -o " + dir.string());
    BOOST_REQUIRE_MESSAGE(certify.code == 0, entry.path() << ": " << certify.err);
    for (const auto& cert : fs::directory_iterator(dir)) {
      const std::string name = cert.path().filename().string();
      if (name.size() < 10 || name.substr(name.size() - 10) != ".cert.json") continue;
      const std::string where = entry.path().filename().string() + " " + name;
      const std::string text = slurp(cert.path());
      jobs.push_back({where, text, entry.path().string(), 0});
      ++n.certificates;
      // Point certificates (docs/certificates.md, Section 3.2) have no rigid numbers
      // (forces are rays in cones, u a ray): their mutant is the controllable claim
      // flipped, which the witness (or stlc true) contradicts.
      const pushcert::JsonNode doc = pushcert::parse_json_document(text);
      const pushcert::JsonNode* kind = doc.find("kind");
      if (kind && kind->text == "point") {
        const std::regex claim("\"controllable\"(\\s*):(\\s*)(true|false)");
        std::smatch m;
        BOOST_REQUIRE(std::regex_search(text, m, claim));
        const std::string flipped = m.prefix().str() + "\"controllable\"" + m[1].str() + ":" + m[2].str() +
                                    (m[3].str() == "true" ? "false" : "true") + m.suffix().str();
        jobs.push_back({where + " controllable flipped", flipped, entry.path().string(), 3});
        ++n.point_certificates;
        continue;
      }
      for (const auto& [at, key] : rigid_numbers(text)) {
        const std::size_t end = text.find('"', at);
        const std::string literal = text.substr(at, end - at);
        jobs.push_back({where + " " + key + " '" + literal + "' at " + std::to_string(at),
                        text.substr(0, at) + nudged(literal) + text.substr(end), entry.path().string(), 3});
        ++n.mutants;
      }
    }
  }
  run_checks(jobs);
  BOOST_TEST_MESSAGE(tag << ": " << n.certificates << " certificates (" << n.point_certificates
                         << " of point contacts), " << n.mutants << " mutants");
  return n;
}

}  // namespace

// pushcert certify's certificates for every contact set of every bundled case are
// established by the checker (the two canonicalizations agree), and every rigid number
// of every one of them, nudged by a factor 1001/1000, makes the checker refuse it.
BOOST_AUTO_TEST_CASE(PushcertCertificatesAreEstablishedAndTheirMutantsRefuted) {
  const MutantCounts n = certify_and_mutate(PUSHCERT_CASES_DIR, "--sets all", "cases");
  BOOST_TEST(n.certificates >= 15);
  BOOST_TEST(n.mutants > 100);
}

// The same for the part library, with the sets batch certifies (each contact alone and
// all together).
BOOST_AUTO_TEST_CASE(LibraryCertificatesAreEstablishedAndTheirMutantsRefuted) {
  const MutantCounts n = certify_and_mutate(std::string(PUSHCERT_CASES_DIR) + "/library", "", "library");
  BOOST_TEST(n.certificates >= 100);
  BOOST_TEST(n.mutants > 500);
}

// ---------------------------------------------------------------- point-contact sets
//
// docs/certificates.md, "Point-contact sets (Section 3.2)". The test slider is the
// square [-1,1]^2 (counterclockwise, COF at the centroid (0,0), so case and slider frames
// agree) with the point-type contacts p at (0,-1), q at (0,1), e anywhere on edge 0
// (the bottom) and all (anywhere on the boundary), and a line contact "side" (edge 1).
// Inward edge normals n_i = perp(v_{i+1} - v_i): n0 = (0,2), n1 = (-2,0), n2 = (0,-2),
// n3 = (2,0). With mu = 1/2, FC(n0) = cone((1,2), (-1,2)) (n0 +- mu perp_cw(n0),
// perp_cw(n0) = (2,0)) and FC(n2) = cone((-1,-2), (1,-2)).
//
// Wrenches (f, at x f), at x f = at.x f.y - at.y f.x:
// - p: at (0,-1) the moment is f.x: generators (1,2,1), (-1,2,-1).
// - q: at (0,1) the moment is -f.x: generators (-1,-2,1), (1,-2,-1).
// - e: at (x,-1) the moment is x f.y + f.x; generators at v0 = (-1,-1): (1,2,-1),
//   (-1,2,-3); at v1 = (1,-1): (1,2,3), (-1,2,1).
// An opposite pair of p and q needs (a, b, a) = -k (c, d, -c), so a = c = 0: only the
// pure pair (0,1) at p, (0,-1) at q. So {p, q} is controllable ((1,2,1) x (-1,2,-1) != 0)
// but its STLC is undetermined. {q, e} is STLC: besides the pure pair, (-1,2) at
// v1 = (1,-1), W = (-1,2,1), has its line of action through (0,1), where q pushes back
// with (1,-2), W = (1,-2,-1). For {all}, the diagonal pair (-1,1) at v1 (in
// cone(n0, n1), in neither friction cone) and (1,-1) at v3 = (-1,1) is pure too, so the
// two pure pairs need spin forces: (1,2) and (-1,2) at (0,-1), moments 1 and -1.
//
// Frictionless (mu = 0): every force is along the inward normal. p alone has the one
// wrench (0,1,0): pure_only for both claims. The boundary is controllable ((0,1) at
// (1/2,-1) has moment 1/2) and STLC ((0,1) at (1/2,-1) against (0,-1) at (1/2,1)).

namespace {

const std::string kPointContacts = R"([{"id": "p", "type": "point", "at": [0, -1]}, {"id": "q", "type": "point", "at": [0, 1]},
    {"id": "e", "type": "point", "edge": 0}, {"id": "all", "type": "boundary"}, {"id": "side", "type": "line", "edge": 1}])";

// The test square with mu and optional extra slider fields, written to the scratch folder.
fs::path point_case(const std::string& name, const std::string& mu, const std::string& extra_slider = "",
                    const std::string& contacts = kPointContacts) {
  return write_file(name + ".json", R"({"name": ")" + name + R"(", "slider": {"vertices": [[-1, -1], [1, -1], [1, 1], [-1, 1]])" +
                                        extra_slider + R"(}, "mu": ")" + mu + R"(", "contacts": )" + contacts + "}");
}
fs::path points() { return point_case("points", "1/2"); }
fs::path points0() { return point_case("points_frictionless", "0"); }

// A force witness.
std::string F(const std::string& contact, const std::string& ax, const std::string& ay, const std::string& fx,
              const std::string& fy) {
  return R"({"contact": ")" + contact + R"(", "at": [")" + ax + R"(", ")" + ay + R"("], "force": [")" + fx + R"(", ")" +
         fy + R"("]})";
}
std::string pair_of(const std::string& plus, const std::string& minus) {
  return R"({"plus": )" + plus + R"(, "minus": )" + minus + "}";
}
std::string force_pair(const std::string& f1, const std::string& f2) {
  return R"({"kind": "force_pair", "f1": )" + f1 + R"(, "f2": )" + f2 + "}";
}
std::string opposite(const std::string& pair1, const std::string& pair2, const std::string& spin = "") {
  return R"({"kind": "opposite_force_pairs", "pairs": [)" + pair1 + ", " + pair2 + "]" +
         (spin.empty() ? "" : R"(, "spin": )" + spin) + "}";
}
const std::string kUndetermined = R"({"kind": "undetermined"})";
const std::string kPureOnly = R"({"kind": "pure_only"})";

std::string point_cert(const fs::path& case_file, const std::string& contacts, const std::string& controllable,
                       const std::string& stlc, const std::string& controllability, const std::string& stlc_witness) {
  return R"({"format": "pushcert-certificate-v1", "kind": "point", "case": ")" + case_file.stem().string() +
         R"(", "case_fingerprint": ")" + fingerprint_of(case_file.string()) + R"(", "contacts": )" + contacts +
         R"(, "claims": {"controllable": )" + controllable + R"(, "stlc": )" + stlc + "},\n" +
         R"("controllability": )" + controllability + ",\n" + R"("stlc": )" + stlc_witness + "}";
}

// The forces of the derivation above.
const std::string kP12 = F("p", "0", "-1", "1", "2"), kPm12 = F("p", "0", "-1", "-1", "2");
const std::string kEUp = F("e", "0", "-1", "0", "1"), kEAtV1 = F("e", "1", "-1", "-1", "2");
const std::string kQDown = F("q", "0", "1", "0", "-1"), kQBack = F("q", "0", "1", "1", "-2");

// {p, q}: controllable, STLC undetermined.
std::string pq_cert() {
  return point_cert(points(), R"(["p", "q"])", "true", "null", force_pair(kP12, kPm12), kUndetermined);
}
// {q, e}: controllable and STLC, one pair rotates (no spin).
std::string qe_cert() {
  return point_cert(points(), R"(["q", "e"])", "true", "true", force_pair(kEUp, kEAtV1),
                    opposite(pair_of(kEUp, kQDown), pair_of(kEAtV1, kQBack)));
}
// {all}: two pure pairs and spin.
const std::string kAllUp = F("all", "0", "-1", "0", "1"), kAllDown = F("all", "0", "1", "0", "-1");
const std::string kAllDiag = F("all", "1", "-1", "-1", "1"), kAllDiagBack = F("all", "-1", "1", "1", "-1");
const std::string kSpin = "[" + F("all", "0", "-1", "1", "2") + ", " + F("all", "0", "-1", "-1", "2") + "]";
std::string all_cert() {
  return point_cert(points(), R"(["all"])", "true", "true", force_pair(kAllUp, F("all", "0", "-1", "1", "2")),
                    opposite(pair_of(kAllUp, kAllDown), pair_of(kAllDiag, kAllDiagBack), kSpin));
}
// Frictionless {p}: pure_only, pure_only.
std::string p0_cert() { return point_cert(points0(), R"(["p"])", "false", "false", kPureOnly, kPureOnly); }
// Frictionless {all}: controllable and STLC.
std::string all0_cert() {
  const std::string up = F("all", "0", "-1", "0", "1"), off = F("all", "1/2", "-1", "0", "1");
  return point_cert(points0(), R"(["all"])", "true", "true", force_pair(up, off),
                    opposite(pair_of(up, F("all", "0", "1", "0", "-1")), pair_of(off, F("all", "1/2", "1", "0", "-1"))));
}

}  // namespace

BOOST_AUTO_TEST_CASE(CanonicalTextOfPointTypeContacts) {
  const Run r = checker("--canonical " + points().string());
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(r.out ==
             "pushcert-case-v1\n"
             "name 706f696e7473\n"
             "mu 1/2\n"
             "vertices 4 -1 -1 1 -1 1 1 -1 1\n"
             "cof default\n"
             "support default\n"
             "contact 70 point 0 -1\n"
             "contact 71 point 0 1\n"
             "contact 65 point edge 0\n"
             "contact 616c6c boundary\n"
             "contact 73696465 line edge 1\n");
  // The edge index as a string or a JSON number, not in lowest-terms form: "2/2" is 1.
  const fs::path p = point_case("edges", "1/2", "",
                                R"([{"id": "a", "type": "point", "edge": "2/2"}, {"id": "b", "type": "point", "edge": 3}])");
  const Run e = checker("--canonical " + p.string());
  BOOST_TEST(e.code == 0, e.err);
  BOOST_TEST(e.out.find("contact 61 point edge 1\ncontact 62 point edge 3\n") != std::string::npos, e.out);
}

BOOST_AUTO_TEST_CASE(TheNewContactFormsAreRead) {
  auto read = [](const std::string& contacts) {
    return checker("--canonical " + point_case("forms", "1/2", "", contacts).string());
  };
  expect_code(read(R"([{"id": "a", "type": "point", "edge": 4}])"), 2, "contacts[0].edge: not an edge index 0..3");
  expect_code(read(R"([{"id": "a", "type": "point", "edge": "1/2"}])"), 2, "contacts[0].edge: not an edge index");
  expect_code(read(R"([{"id": "a", "type": "point", "edge": -1}])"), 2, "contacts[0].edge: not an edge index");
  expect_code(read(R"([{"id": "a", "type": "point", "edge": 0, "at": [0, -1]}])"), 2,
              "contacts[0]: give either \"edge\" or \"at\"");
  expect_code(read(R"([{"id": "a", "type": "point", "edge": 0, "normal": [0, 1]}])"), 2, "give either \"edge\" or \"at\"");
  expect_code(read(R"([{"id": "a", "type": "boundary", "edge": 0}])"), 2, "contacts[0].edge: unknown field");
  expect_code(read(R"([{"id": "a", "type": "boundary", "at": [0, -1]}])"), 2, "contacts[0].at: unknown field");
  expect_code(read(R"([{"id": "a", "type": "corner"}])"), 2,
              "contacts[0].type: expected \"line\", \"point\" or \"boundary\"");
  expect_code(read(R"([{"id": "a", "type": "point"}])"), 2, "contacts[0].at: required field is missing");
  // The generators of the table (hook --generators): p's two and e's four of the derivation.
  const Run g = checker("--generators " + points().string());
  BOOST_TEST(g.code == 0, g.err);
  BOOST_TEST(g.out.find("generator p 1 2 1\ngenerator p -1 2 -1\ngenerator q -1 -2 1\ngenerator q 1 -2 -1\n"
                        "generator e 1 2 -1\ngenerator e -1 2 -3\ngenerator e 1 2 3\ngenerator e -1 2 1\n") == 0,
             g.out);
  // The boundary: 4 per edge and 4 per vertex; no line contact.
  std::size_t all = 0;
  for (std::size_t at = g.out.find("generator all "); at != std::string::npos; at = g.out.find("generator all ", at + 1)) ++all;
  BOOST_TEST(all == 32u);
  BOOST_TEST(g.out.find("side") == std::string::npos);
}

BOOST_AUTO_TEST_CASE(ValidPointCertificatesAreEstablished) {
  Run r = check(pq_cert(), points().string());
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(r.out ==
             "pushcert-check: 1 claim established for points {p,q} (point contacts; stlc undetermined, nothing to check)\n");
  r = check(qe_cert(), points().string());
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(r.out == "pushcert-check: all 2 claims established for points {q,e} (point contacts)\n");
  r = check(all_cert(), points().string());
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(r.out == "pushcert-check: all 2 claims established for points {all} (point contacts)\n");
  // {p} alone: controllable, undetermined.
  r = check(point_cert(points(), R"(["p"])", "true", "null", force_pair(kP12, kPm12), kUndetermined), points().string());
  BOOST_TEST(r.code == 0, r.err);
  // The opposite pairs in the other order, plus and minus swapped, forces scaled.
  r = check(point_cert(points(), R"(["q", "e"])", "true", "true", force_pair(kEAtV1, kEUp),
                       opposite(pair_of(kQBack, F("e", "1", "-1", "-3", "6")), pair_of(F("q", "0", "1", "0", "-7/3"), kEUp))),
            points().string());
  BOOST_TEST(r.code == 0, r.err);
  // The spin forces in either order; the edge e carries a pure pair with q too.
  r = check(mutate(all_cert(), kSpin, "[" + F("all", "0", "-1", "-1", "2") + ", " + F("all", "0", "-1", "1", "2") + "]"),
            points().string());
  BOOST_TEST(r.code == 0, r.err);
  // "kind": "point" is what makes it a point certificate; "kind": "line" is the default.
  r = check(mutate(square_true(), R"("case": "square")", R"("kind": "line", "case": "square")"));
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(r.out == "pushcert-check: all 4 claims established for square {bottom,top}\n");

  // Frictionless.
  r = check(p0_cert(), points0().string());
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(r.out == "pushcert-check: all 2 claims established for points_frictionless {p} (point contacts)\n");
  // The other false witnesses also hold for {p}: its one wrench lies on the line (0,1,0)
  // (either form of "line"), and its moments are 0, so >= 0 and <= 0.
  for (const std::string line : {R"([["0", "1", "0"]])", R"(["0", "-3", "0"])"})
    for (const char* sense : {"ccw", "cw"}) {
      r = check(point_cert(points0(), R"(["p"])", "false", "false", R"({"kind": "one_line", "line": )" + line + "}",
                           R"({"kind": "one_sense", "sense": ")" + std::string(sense) + R"("})"),
                points0().string());
      BOOST_TEST(r.code == 0, line << " " << sense << ": " << r.err);
    }
  // {p, q} frictionless: (0,1,0) and (0,-1,0), pure only; not controllable, stlc false.
  r = check(point_cert(points0(), R"(["p", "q"])", "false", "false", R"({"kind": "one_line", "line": [["0", "1", "0"]]})",
                       kPureOnly),
            points0().string());
  BOOST_TEST(r.code == 0, r.err);
  r = check(all0_cert(), points0().string());
  BOOST_TEST(r.code == 0, r.err);
  // Frictionless {all} with two pure pairs (vertical, horizontal) and spin ((0,1) at
  // (1/2,-1) and at (-1/2,-1), moments 1/2 and -1/2).
  r = check(point_cert(points0(), R"(["all"])", "true", "true",
                       force_pair(F("all", "0", "-1", "0", "1"), F("all", "1/2", "-1", "0", "1")),
                       opposite(pair_of(F("all", "0", "-1", "0", "1"), F("all", "0", "1", "0", "-1")),
                                pair_of(F("all", "-1", "0", "1", "0"), F("all", "1", "0", "-1", "0")),
                                "[" + F("all", "1/2", "-1", "0", "1") + ", " + F("all", "-1/2", "-1", "0", "1") + "]")),
            points0().string());
  BOOST_TEST(r.code == 0, r.err);
  // Frictionless {e}: controllable ((0,1) at (0,-1) and at (1,-1), moments 0 and 1),
  // both senses (generators (0,2,-2), (0,2,2)), no opposite forces: undetermined.
  const std::string e0 = point_cert(points0(), R"(["e"])", "true", "null",
                                    force_pair(F("e", "0", "-1", "0", "1"), F("e", "1", "-1", "0", "1")), kUndetermined);
  r = check(e0, points0().string());
  BOOST_TEST(r.code == 0, r.err);
  expect_code(check(mutate(mutate(e0, R"("stlc": null)", R"("stlc": false)"), kUndetermined, R"({"kind": "one_sense", "sense": "ccw"})"),
                    points0().string()),
              3, "refuted: stlc: the generator (0, 2, -2) of \"e\" has a negative moment (not one_sense ccw)");
  // Without friction the cone is the ray of the normal: a force off it by 1/1000 is refuted.
  expect_code(check(mutate(e0, F("e", "1", "-1", "0", "1"), F("e", "1", "-1", "1/1000", "1")), points0().string()), 3,
              "refuted: controllability: f2: the force (1/1000, 1) at (1, -1) is outside the cones there: edge 0 allows "
              "cone((0, 2), (0, 2)) (contact \"e\")");
}

BOOST_AUTO_TEST_CASE(PointCertificateMutantsAreRefuted) {
  const std::string sq = points().string();
  const std::string qe = qe_cert(), all = all_cert();
  // Forces: off the friction cone, at the wrong place, zero.
  expect_code(check(mutate(pq_cert(), kP12, F("p", "0", "-1", "2", "2")), sq), 3,
              "refuted: controllability: f1: the force (2, 2) at (0, -1) is outside the cones there: the point (0, -1) "
              "allows cone((1, 2), (-1, 2)) (contact \"p\")");
  expect_code(check(mutate(pq_cert(), kP12, F("p", "1/2", "-1", "1", "2")), sq), 3,
              "refuted: controllability: f1: (1/2, -1) is not where the pusher may touch (the point (0, -1))");
  expect_code(check(mutate(pq_cert(), kP12, F("p", "0", "-1", "0", "0")), sq), 3,
              "refuted: controllability: f1: the force is zero");
  expect_code(check(mutate(qe, kEAtV1 + "},", F("e", "2", "-1", "-1", "2") + "},"), sq), 3,
              "refuted: controllability: f2: (2, -1) is not where the pusher may touch (edge 0 (-1, -1)-(1, -1))");
  // The diagonal force at the vertex v1 lies in cone(n0, n1): a boundary force, but
  // not one of the edge e (FC(n0) only).
  expect_code(check(mutate(qe, kEAtV1 + "},", F("e", "1", "-1", "-1", "1") + "},"), sq), 3,
              "f2: the force (-1, 1) at (1, -1) is outside the cones there: edge 0 allows cone((1, 2), (-1, 2))");
  // At v1 = (1,-1) the boundary allows FC(n0) U cone(n0, n1) U FC(n1), from (1,2)
  // counterclockwise to (-2,-1); (1,1) is just outside.
  expect_code(check(mutate(all, kAllDiag, F("all", "1", "-1", "1", "1")), sq), 3,
              "refuted: stlc: pairs[1].plus: the force (1, 1) at (1, -1) is outside the cones there: edge 0 allows "
              "cone((1, 2), (-1, 2)); edge 1 allows cone((-2, 1), (-2, -1)); vertex 1 allows cone((1, 2), (-1, 2)) or "
              "cone((-2, 1), (-2, -1)) or cone((0, 2), (-2, 0))");
  // A force of a contact outside the set.
  expect_code(check(mutate(qe, kEUp + ", \"f2\"", kP12 + ", \"f2\""), sq), 3,
              "refuted: controllability: f1: contact \"p\" is not in the certificate's set");
  // force_pair: dependent wrenches, both pure.
  expect_code(check(mutate(pq_cert(), kPm12, F("p", "0", "-1", "2", "4")), sq), 3,
              "refuted: controllability: W1 x W2 = 0 for W1 = (1, 2, 1), W2 = (2, 4, 2)");
  expect_code(check(mutate(all, F("all", "0", "-1", "1", "2") + "},", F("all", "-1", "0", "1", "0") + "},"), sq), 3,
              "refuted: controllability: both wrenches have moment 0");
  // Opposite pairs: a nudged minus force (still in FC(n2)), the same sense, dependent pairs.
  expect_code(check(mutate(qe, kQBack, F("q", "0", "1", "1", "-3")), sq), 3,
              "refuted: stlc: pairs[1]: W_minus = (1, -3, -1) is not a negative multiple of W_plus = (-1, 2, 1)");
  expect_code(check(mutate(qe, kQDown, F("e", "1/2", "-1", "0", "1")), sq), 3,
              "refuted: stlc: pairs[0]: W_minus = (0, 1, 1/2) is not a negative multiple of W_plus = (0, 1, 0)");
  expect_code(check(mutate(qe, kQDown, F("q", "0", "1", "0", "2")), sq), 3,
              "refuted: stlc: pairs[0].minus: the force (0, 2) at (0, 1)");
  expect_code(check(mutate(all, pair_of(kAllDiag, kAllDiagBack), pair_of(F("all", "0", "-1", "0", "3"), kAllDown)), sq), 3,
              "refuted: stlc: the W_plus of the two pairs are dependent ((0, 1, 0), (0, 3, 0))");
  // Spin: required iff both pairs are pure.
  expect_code(check(mutate(all, ", \"spin\": " + kSpin, ""), sq), 3,
              "refuted: stlc: both pairs have moment 0 (pure forces, the plane w = 0): spin forces are required");
  expect_code(check(mutate(qe, "]}}]}}", "]}}], \"spin\": " + kSpin + "}}"), sq), 3,
              "refuted: stlc: spin is given although a pair rotates");
  expect_code(check(mutate(all, kSpin, "[" + F("all", "0", "-1", "1", "2") + ", " + F("all", "1/2", "-1", "0", "1") + "]"), sq),
              3, "refuted: stlc: spin needs one force with positive and one with negative moment, the moments are 1 and 1/2");
  expect_code(check(mutate(all, kSpin, "[" + F("all", "0", "-1", "1", "2") + ", " + F("all", "0", "-1", "0", "1") + "]"), sq),
              3, "the moments are 1 and 0");
  expect_code(check(mutate(all, kSpin, "[" + F("all", "0", "-1", "1", "2") + ", " + F("all", "0", "-1", "-3", "2") + "]"), sq),
              3, "refuted: stlc: spin[1]: the force (-3, 2) at (0, -1) is outside the cones there");
  // False witnesses that do not hold for the set.
  expect_code(check(point_cert(points(), R"(["p"])", "false", "null", kPureOnly, kUndetermined), sq), 3,
              "refuted: controllability: the generator (1, 2, 1) of \"p\" has a nonzero moment (not pure_only)");
  expect_code(check(point_cert(points(), R"(["p"])", "false", "null", R"({"kind": "one_line", "line": [["1", "2", "1"]]})",
                               kUndetermined),
                    sq),
              3, "refuted: controllability: the generator (-1, 2, -1) of \"p\" is not parallel to u = (1, 2, 1)");
  expect_code(check(point_cert(points0(), R"(["p"])", "false", "false", R"({"kind": "one_line", "line": [["0", "0", "0"]]})",
                               kPureOnly),
                    points0().string()),
              3, "refuted: controllability: line: the vector u is zero");
  expect_code(check(point_cert(points0(), R"(["p"])", "false", "false", R"({"kind": "one_line", "line": [["0", "1", "1/1000"]]})",
                               kPureOnly),
                    points0().string()),
              3, "the generator (0, 2, 0) of \"p\" is not parallel to u = (0, 1, 1/1000)");
  expect_code(check(point_cert(points(), R"(["p", "q"])", "true", "false", force_pair(kP12, kPm12),
                               R"({"kind": "one_sense", "sense": "cw"})"),
                    sq),
              3, "refuted: stlc: the generator (1, 2, 1) of \"p\" has a positive moment (not one_sense cw)");
  expect_code(check(point_cert(points(), R"(["p", "q"])", "true", "false", force_pair(kP12, kPm12), kPureOnly), sq), 3,
              "refuted: stlc: the generator (1, 2, 1) of \"p\" has a nonzero moment (not pure_only)");
  // The frictionless {all}: the same certificate with friction forces is refuted.
  expect_code(check(mutate(all0_cert(), F("all", "1/2", "-1", "0", "1") + "},", F("all", "1/2", "-1", "1", "2") + "},"),
                    points0().string()),
              3, "refuted: controllability: f2: the force (1, 2) at (1/2, -1) is outside the cones there: edge 0 allows "
                 "cone((0, 2), (0, 2))");
}

BOOST_AUTO_TEST_CASE(PointClaimsAndWitnessesMustAgree) {
  const std::string sq = points().string();
  // stlc true needs controllable true.
  expect_code(check(mutate(qe_cert(), R"("controllable": true)", R"("controllable": false)"), sq), 3,
              "refuted: claims: stlc true with controllable false");
  // A witness for the other verdict.
  expect_code(check(mutate(pq_cert(), R"("controllable": true)", R"("controllable": false)"), sq), 3,
              "refuted: controllability: a \"force_pair\" witness proves the opposite of the claim controllable = false");
  expect_code(check(mutate(p0_cert(), R"("controllable": false)", R"("controllable": true)"), points0().string()), 3,
              "refuted: controllability: a \"pure_only\" witness proves the opposite of the claim controllable = true");
  expect_code(check(mutate(qe_cert(), R"("stlc": true)", R"("stlc": false)"), sq), 3,
              "refuted: stlc: a \"opposite_force_pairs\" witness proves the opposite of the claim stlc = false");
  expect_code(check(mutate(p0_cert(), R"("stlc": false)", R"("stlc": true)"), points0().string()), 3,
              "refuted: claims: stlc true with controllable false");
  // null takes "undetermined", and "undetermined" establishes no verdict.
  expect_code(check(mutate(qe_cert(), R"("stlc": true)", R"("stlc": null)"), sq), 3,
              "refuted: stlc: the claim stlc = null (undetermined) takes an \"undetermined\" witness, not "
              "\"opposite_force_pairs\"");
  expect_code(check(mutate(pq_cert(), R"("stlc": null)", R"("stlc": true)"), sq), 3,
              "refuted: stlc: an \"undetermined\" witness establishes nothing, not the claim stlc = true");
  expect_code(check(mutate(pq_cert(), R"("stlc": null)", R"("stlc": false)"), sq), 3,
              "an \"undetermined\" witness establishes nothing, not the claim stlc = false");
  // controllable false with stlc null is allowed (a certificate may leave STLC open even
  // where a one_line stlc witness exists): the frictionless points (1/2,-1) and (1/2,1)
  // push along one line, wrenches (0,1,1/2) and (0,-1,-1/2).
  const fs::path c = point_case("one_line", "0", "",
                                R"([{"id": "a", "type": "point", "at": ["1/2", -1]}, {"id": "b", "type": "point", "at": ["1/2", 1]}])");
  const Run r = check(point_cert(c, R"(["a", "b"])", "false", "null", R"({"kind": "one_line", "line": [["0", "2", "1"]]})",
                                 kUndetermined),
                      c.string());
  BOOST_TEST(r.code == 0, r.err);
  expect_code(check(point_cert(c, R"(["a", "b"])", "false", "false", R"({"kind": "one_line", "line": [["0", "2", "1"]]})",
                               R"({"kind": "one_sense", "sense": "ccw"})"),
                    c.string()),
              3, "refuted: stlc: the generator (0, -2, -1) of \"b\" has a negative moment (not one_sense ccw)");
}

BOOST_AUTO_TEST_CASE(MalformedPointCertificates) {
  const std::string sq = points().string();
  const std::string good = qe_cert();
  // The claims object is exactly {controllable, stlc}.
  expect_code(check(mutate(good, R"("claims": {)", R"("claims": {"accessible": true, )"), sq), 2,
              "claims.accessible: unknown field");
  expect_code(check(mutate(good, R"("controllable": true, )", ""), sq), 2, "claims.controllable: required field is missing");
  expect_code(check(mutate(good, R"("stlc": true})", R"("stlc": "maybe"})"), sq), 2,
              "claims.stlc: expected a boolean or null, got a string");
  expect_code(check(mutate(good, R"("controllable": true)", R"("controllable": null)"), sq), 2,
              "claims.controllable: expected a boolean");
  // Forces: two string numbers each, exactly {contact, at, force}.
  expect_code(check(mutate(good, kEUp + ", \"f2\"", R"({"contact": "e", "at": ["0", "-1", "0"], "force": ["0", "1"]}, "f2")"), sq),
              2, "controllability.f1.at: expected 2 numbers");
  expect_code(check(mutate(good, kEUp + ", \"f2\"", R"({"contact": "e", "at": ["0", "-1"], "force": [0, 1]}, "f2")"), sq), 2,
              "controllability.f1.force[0]: expected a string, got a number");
  expect_code(check(mutate(good, kEUp + ", \"f2\"", R"({"contact": "e", "force": ["0", "1"]}, "f2")"), sq), 2,
              "controllability.f1.at: required field is missing");
  expect_code(check(mutate(good, kEUp + ", \"f2\"", R"({"contact": "e", "at": ["0", "-1"], "force": ["0", "1"], "normal": ["0", "1"]}, "f2")"), sq),
              2, "controllability.f1.normal: unknown field");
  // Witness kinds: those of line certificates are unknown here, and the reverse.
  expect_code(check(mutate(good, R"("kind": "force_pair")", R"("kind": "pair")"), sq), 2,
              "controllability.kind: unknown witness kind \"pair\" for a point certificate");
  expect_code(check(mutate(good, R"("kind": "opposite_force_pairs")", R"("kind": "opposite_pairs")"), sq), 2,
              "stlc.kind: unknown witness kind \"opposite_pairs\"");
  expect_code(check(mutate(pq_cert(), R"("kind": "undetermined")", R"("kind": "undetermined", "why": "x")"), sq), 2,
              "stlc.why: unknown field");
  expect_code(check(point_cert(points(), R"(["p"])", "true", "null", force_pair(kP12, kPm12), R"({"kind": "one_line", "line": [["1", "2", "1"]]})"),
                    sq),
              3, "the claim stlc = null (undetermined) takes an \"undetermined\" witness, not \"one_line\"");
  expect_code(check(point_cert(points(), R"(["p"])", "true", "null", kUndetermined, kUndetermined), sq), 2,
              "controllability.kind: unknown witness kind \"undetermined\"");
  expect_code(check(point_cert(points(), R"(["p", "q"])", "true", "false", force_pair(kP12, kPm12),
                               R"({"kind": "one_sense", "sense": "up"})"),
                    sq),
              2, "stlc.sense: expected \"ccw\" or \"cw\"");
  expect_code(check(mutate(good, "]}}]}}", "]}}], \"spin\": [" + kEUp + "]}}"), sq), 2, "stlc.spin: expected 2 forces");
  expect_code(check(mutate(good, R"("pairs": [)", R"("pairs": [)" + pair_of(kEUp, kQDown) + ", "), sq), 2,
              "stlc.pairs: expected 2 pairs");
  expect_code(check(mutate(good, R"({"plus": )" + kEUp, R"({"plus": )" + kEUp + R"(, "also": 1)"), sq), 2,
              "stlc.pairs[0].also: unknown field");
  // A point certificate keeps the top-level fields of the format; "kind" is "line" or "point".
  expect_code(check(mutate(good, R"("kind": "point")", R"("kind": "points")"), sq), 2,
              "kind: expected \"line\", \"point\", \"refutation\" or \"certified_region\"");
  expect_code(check(mutate(good, R"("kind": "point")", R"("kind": 1)"), sq), 2, "kind: expected a string");
  expect_code(check(mutate(good, R"("kind": "point", )", R"("kind": "point", "note": "", )"), sq), 2, "note: unknown field");
  expect_code(check(mutate(good, R"(["q", "e"])", "[]"), sq), 2, "contacts: the contact set must not be empty");
  // A point certificate read as a line certificate is malformed (no such claims).
  expect_code(check(mutate(good, R"("kind": "point", )", ""), sq), 2, "claims.small_time_accessible: required field is missing");
}

BOOST_AUTO_TEST_CASE(PointContactSetsAreChecked) {
  const std::string sq = points().string();
  const std::string good = qe_cert();
  expect_code(check(mutate(good, R"(["q", "e"])", R"(["q", "e", "side"])"), sq), 3,
              "refuted: contacts[2]: \"side\" is a line contact; a point certificate's set holds point-type contacts only");
  expect_code(check(mutate(good, R"(["q", "e"])", R"(["q", "f"])"), sq), 3, "refuted: contacts[1]: the case has no contact \"f\"");
  expect_code(check(mutate(good, R"(["q", "e"])", R"(["q", "q"])"), sq), 3, "refuted: contacts[1]: \"q\" is listed twice");
  expect_code(check(mutate(good, R"(["q", "e"])", R"(["e", "q"])"), sq), 3, "refuted: contacts[1]: \"q\" is not in case order");
  expect_code(check(mutate(good, R"(["q", "e"])", R"(["e"])"), sq), 3,
              "refuted: stlc: pairs[0].minus: contact \"q\" is not in the certificate's set");
  // A line certificate refuses point-type contacts, of each form.
  for (const char* id : {"p", "e", "all"}) {
    const std::string line_cert =
        header("points", fingerprint_of(sq), R"(["side", ")" + std::string(id) + R"("])", false, false) +
        R"("controllability": {"kind": "translations_only", "reason": "empty", "bounds": []},
           "stlc": {"kind": "one_sense", "normals": [["0", "0", "1"]], "bounds": []}})";
    expect_code(check(line_cert, sq), 3, "refuted: contacts[1]: \"" + std::string(id) + "\" is a point contact");
  }
}

BOOST_AUTO_TEST_CASE(InvalidPointContactsAreRefutedWhenUsed) {
  // The checker validates a point contact when a point certificate uses it, as it
  // validates a line contact when a line certificate uses it (refuted, 3).
  const fs::path c = point_case("bad_points", "1/2", "", R"([
      {"id": "inside", "type": "point", "at": [0, 0]},
      {"id": "bare_vertex", "type": "point", "at": [1, -1]},
      {"id": "outward", "type": "point", "at": [1, -1], "normal": [1, 1]},
      {"id": "tilted", "type": "point", "at": [0, -1], "normal": [1, 1]},
      {"id": "backwards", "type": "point", "at": [0, -1], "normal": [0, -1]},
      {"id": "scaled", "type": "point", "at": [0, -1], "normal": ["0", "5"]},
      {"id": "corner", "type": "point", "at": [1, -1], "normal": [-1, 1]},
      {"id": "bottom", "type": "line", "edge": 0}])");
  auto cert = [&](const std::string& id) {
    return point_cert(c, R"([")" + id + R"("])", "false", "false", kPureOnly, kPureOnly);
  };
  expect_code(check(cert("inside"), c.string()), 3,
              "refuted: contact \"inside\": the point (0, 0) is not on the slider boundary (the case is invalid)");
  expect_code(check(cert("bare_vertex"), c.string()), 3,
              "refuted: contact \"bare_vertex\": a point contact at vertex 1 needs \"normal\"");
  expect_code(check(cert("outward"), c.string()), 3,
              "refuted: contact \"outward\": the normal (1, 1) is not between the inward normals (0, 2) and (-2, 0) of the "
              "edges meeting at vertex 1");
  expect_code(check(cert("tilted"), c.string()), 3,
              "refuted: contact \"tilted\": the normal (1, 1) is not a positive multiple of the inward normal (0, 2) of edge 0");
  expect_code(check(cert("backwards"), c.string()), 3, "the normal (0, -1) is not a positive multiple");
  // Valid ones: a normal on an edge may be any positive multiple; at a vertex any normal
  // between the edge normals, its friction cone FC((-1,1)) = cone((-1/2,3/2), (-3/2,1/2)).
  Run r = check(point_cert(c, R"(["scaled"])", "true", "null", force_pair(F("scaled", "0", "-1", "1", "2"), F("scaled", "0", "-1", "-1", "2")),
                           kUndetermined),
                c.string());
  BOOST_TEST(r.code == 0, r.err);
  const std::string corner = point_cert(c, R"(["corner"])", "true", "null",
                                        force_pair(F("corner", "1", "-1", "-1", "3"), F("corner", "1", "-1", "-3", "1")), kUndetermined);
  r = check(corner, c.string());
  BOOST_TEST(r.code == 0, r.err);
  expect_code(check(mutate(corner, F("corner", "1", "-1", "-1", "3"), F("corner", "1", "-1", "0", "1")), c.string()), 3,
              "the point (1, -1) allows cone((-1/2, 3/2), (-3/2, 1/2))");
  // A line certificate of the same case does not look at its point contacts: the
  // square's {bottom} certificate holds here as well (same slider, mu and support).
  const std::string line_cert = mutate(mutate(square_bottom_false(), kSquareFingerprint, fingerprint_of(c.string())),
                                       R"("case": "square")", R"("case": "bad_points")");
  r = check(line_cert, c.string());
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(r.out == "pushcert-check: all 4 claims established for bad_points {bottom}\n");
}

BOOST_AUTO_TEST_CASE(PointCertificatesNeedABoundedSupport) {
  // Prop. 5 assumes a bounded support distribution: legs (support points) are refused.
  const fs::path legs = point_case("point_legs", "1/2", R"(, "support": {"points": [[-1, -1], [1, -1], [1, 1], [-1, 1]]})");
  const std::string cert = point_cert(legs, R"(["p", "q"])", "true", "null", force_pair(kP12, kPm12), kUndetermined);
  expect_code(check(cert, legs.string()), 3,
              "refuted: the case's support region is a set of points: a point certificate rests on Prop. 5, which assumes a "
              "bounded support distribution");
  // A support polygon is fine.
  const fs::path poly = point_case("point_polygon", "1/2", R"(, "support": {"polygon": [[-1, -1], [1, -1], [1, 1], [-1, 1]]})");
  const Run r = check(point_cert(poly, R"(["p", "q"])", "true", "null", force_pair(kP12, kPm12), kUndetermined), poly.string());
  BOOST_TEST(r.code == 0, r.err);
}

BOOST_AUTO_TEST_CASE(APointCertificateForTheWrongCaseIsReportedFirst) {
  const std::string good = qe_cert();
  expect_code(check(good, points0().string()), 4, "the certificate's case_fingerprint");
  // Wrong case wins over malformed and refuted bodies.
  expect_code(check(mutate(good, R"("kind": "force_pair")", R"("kind": "pair")"), points0().string()), 4, "wrong case");
  expect_code(check(mutate(good, R"("kind": "point")", R"("kind": "points")"), points0().string()), 4, "wrong case");
  expect_code(check(mutate(good, R"("stlc": true)", R"("stlc": false)"), points0().string()), 4, "wrong case");
  expect_code(check(mutate(good, R"("case": "points")", R"("case": "point")"), points().string()), 4,
              "the certificate names case \"point\"");
}

BOOST_AUTO_TEST_CASE(ClockwiseAndNonconvexSliders) {
  // The square listed clockwise: edge 0 is the top, from (-1,1) to (1,1), its inward
  // normal -perp((2,0)) = (0,-2); FC = cone((-1,-2), (1,-2)); generators at (-1,1):
  // (-1,-2,3), (1,-2,1); at (1,1): (-1,-2,-1), (1,-2,-3).
  const fs::path cw = write_file("cw.json", R"({"name": "cw", "slider": {"vertices": [[-1, 1], [1, 1], [1, -1], [-1, -1]]},
      "mu": "1/2", "contacts": [{"id": "top", "type": "point", "edge": 0}]})");
  const Run g = checker("--generators " + cw.string());
  BOOST_TEST(g.out == "generator top -1 -2 3\ngenerator top 1 -2 1\ngenerator top -1 -2 -1\ngenerator top 1 -2 -3\n");
  const std::string cw_cert = point_cert(cw, R"(["top"])", "true", "null",
                                         force_pair(F("top", "0", "1", "0", "-1"), F("top", "1", "1", "1", "-2")), kUndetermined);
  Run r = check(cw_cert, cw.string());
  BOOST_TEST(r.code == 0, r.err);
  expect_code(check(mutate(cw_cert, F("top", "0", "1", "0", "-1"), F("top", "0", "1", "0", "1")), cw.string()), 3,
              "the force (0, 1) at (0, 1) is outside the cones there: edge 0 allows cone((-1, -2), (1, -2))");
  // The L's notch edge 2, (2,1)-(1,1), is a polygon edge off the hull: a point pusher may
  // use it. COF (5/6, 5/6), so the edge runs from (7/6, 1/6) to (1/6, 1/6), normal (0,-1),
  // FC = cone((-1/2,-1), (1/2,-1)); every moment x f.y - f.x/6 is negative there:
  // generators (-1/2,-1,-13/12), (1/2,-1,-5/4), (-1/2,-1,-1/12), (1/2,-1,-1/4).
  const fs::path l = write_file("notch_points.json", R"({"name": "notch_points",
      "slider": {"vertices": [[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]]}, "mu": "1/2",
      "contacts": [{"id": "notch", "type": "point", "edge": 2}]})");
  const Run lg = checker("--generators " + l.string());
  BOOST_TEST(lg.out == "generator notch -1/2 -1 -13/12\ngenerator notch 1/2 -1 -5/4\ngenerator notch -1/2 -1 -1/12\n"
                       "generator notch 1/2 -1 -1/4\n");
  const std::string notch = point_cert(l, R"(["notch"])", "true", "false",
                                       force_pair(F("notch", "2/3", "1/6", "0", "-1"), F("notch", "2/3", "1/6", "1", "-2")),
                                       R"({"kind": "one_sense", "sense": "cw"})");
  r = check(notch, l.string());
  BOOST_TEST(r.code == 0, r.err);
  expect_code(check(mutate(notch, R"("sense": "cw")", R"("sense": "ccw")"), l.string()), 3,
              "refuted: stlc: the generator (-1/2, -1, -13/12) of \"notch\" has a negative moment (not one_sense ccw)");
  // Points on the notch edge in the case frame are not the slider frame: (3/2, 1) is off it.
  expect_code(check(mutate(notch, F("notch", "2/3", "1/6", "0", "-1"), F("notch", "3/2", "1", "0", "-1")), l.string()), 3,
              "(3/2, 1) is not where the pusher may touch (edge 2 (7/6, 1/6)-(1/6, 1/6))");
}

// ---------------------------------------------------------------- disk sliders
//
// docs/certificates.md, "Disk sliders". The bundled disks have center (0,0) and radius 5:
// disk.json (mu 0, COF at the center: Theorem 3's exception, {rim} boundary and {east}
// the point (5,0)), disk_offset.json (mu 0, COF (1,0): slider-frame center c = (-1,0)),
// disk_friction.json (mu 1/10, COF at the center).
//
// disk_offset: at (-1,5) (case (0,5)) the force is along c - at = (0,-5), W = (0,-1,1)
// for the force (0,-1); at (-1,-5), (0,1) gives (0,1,-1). At (2,4) (case (3,4)),
// c - at = (-3,-4), the force (-3/5,-4/5) has moment 2(-4/5) - 4(-3/5) = 4/5; at (-4,-4)
// (case (-3,-4)), c - at = (3,4), (3/5,4/5) has moment -4/5. Both pairs rotate.
// disk_friction: FC(c - at) at (5,0) is cone((-5,1/2), (-5,-1/2)); the force
// (-2560/257,-160/257) (slope 1/16 < 1/10) at (5,0) has W = (-2560/257,-160/257,-800/257);
// its line of action meets the circle again at (-1275/257,-160/257)
// (1275^2 + 160^2 = 25 * 257^2), where FC((1275,160)/257) holds the opposite force
// (2560,160)/257, moment 160(2560 - 1275)/257^2 = 800/257. The second pair is the first
// turned by 90 degrees.

namespace {

// pushcert certify's fingerprints (its "case_fingerprint"), which equal SHA-256 of the
// canonical texts of CanonicalTextOfADisk (confirmed with Python's hashlib).
const std::string kDiskFingerprint = "e1bbbc44185a903aa3f834874dcef5885d4e9e555c180ae95771a6277c64b70f";
const std::string kDiskOffsetFingerprint = "d8d940a899809f5736ec8d85c5b9bf064a0e5952abdec14eb3ce476bb82dbfc8";
const std::string kDiskFrictionFingerprint = "2c8fc78e52f5466c6233643897119cbe3c88d7d45e08614f21ca0db5fc14da79";

const std::string kOffUp = F("rim", "-1", "5", "0", "-1"), kOffUpBack = F("rim", "-1", "-5", "0", "1");
const std::string kOffDiag = F("rim", "2", "4", "-3/5", "-4/5"), kOffDiagBack = F("rim", "-4", "-4", "3/5", "4/5");
std::string offset_cert() {
  return point_cert(bundled("disk_offset"), R"(["rim"])", "true", "true", force_pair(kOffUp, kOffDiag),
                    opposite(pair_of(kOffUp, kOffUpBack), pair_of(kOffDiag, kOffDiagBack)));
}

const std::string kFrE = F("rim", "5", "0", "-2560/257", "-160/257");
const std::string kFrEBack = F("rim", "-1275/257", "-160/257", "2560/257", "160/257");
const std::string kFrN = F("rim", "0", "5", "160/257", "-2560/257");
const std::string kFrNBack = F("rim", "160/257", "-1275/257", "-160/257", "2560/257");
std::string friction_cert() {
  return point_cert(bundled("disk_friction"), R"(["rim"])", "true", "true", force_pair(kFrE, kFrN),
                    opposite(pair_of(kFrE, kFrEBack), pair_of(kFrN, kFrNBack)));
}

std::string disk_cert(const std::string& contacts, const std::string& controllability = kPureOnly,
                      const std::string& stlc = kPureOnly) {
  return point_cert(bundled("disk"), contacts, "false", "false", controllability, stlc);
}

// A disk case in the scratch folder: slider fields, mu and contacts.
fs::path disk_case(const std::string& name, const std::string& slider, const std::string& mu, const std::string& contacts) {
  return write_file(name + ".json", R"({"name": ")" + name + R"(", "slider": )" + slider + R"(, "mu": ")" + mu +
                                        R"(", "contacts": )" + contacts + "}");
}
const std::string kDisk5 = R"({"circle": {"center": [0, 0], "radius": 5}})";

}  // namespace

BOOST_AUTO_TEST_CASE(CanonicalTextOfADisk) {
  Run r = checker("--canonical " + bundled("disk"));
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(r.out ==
             "pushcert-case-v1\n"
             "name 6469736b\n"
             "mu 0\n"
             "circle 0 0 5\n"
             "cof default\n"
             "support default\n"
             "contact 72696d boundary\n"
             "contact 65617374 point 5 0\n");
  r = checker("--canonical " + bundled("disk_offset"));
  BOOST_TEST(r.out ==
             "pushcert-case-v1\n"
             "name 6469736b5f6f6666736574\n"
             "mu 0\n"
             "circle 0 0 5\n"
             "cof 1 0\n"
             "support default\n"
             "contact 72696d boundary\n");
  BOOST_TEST(fingerprint_of(bundled("disk")) == kDiskFingerprint);
  BOOST_TEST(fingerprint_of(bundled("disk_offset")) == kDiskOffsetFingerprint);
  BOOST_TEST(fingerprint_of(bundled("disk_friction")) == kDiskFrictionFingerprint);
  // The same fingerprints as pushcert's (two independent canonicalizations).
  for (const char* name : {"disk", "disk_offset", "disk_friction"}) {
    const Run theirs = run_binary(PUSHCERT_BINARY, "certify " + bundled(name) + " --json");
    BOOST_REQUIRE_MESSAGE(theirs.code == 0, theirs.err);
    const pushcert::JsonNode doc = pushcert::parse_json_document(theirs.out);
    BOOST_TEST(doc.find("case_fingerprint")->text == fingerprint_of(bundled(name)), name);
  }
  // Values as given, in lowest terms; a given normal; a COF given at the center is not
  // the default.
  const fs::path p = disk_case("disk_values", R"({"circle": {"center": ["2/2", "0.0"], "radius": "10/2"},
                                                 "center_of_friction": [1, 0]})",
                               "0.10", R"([{"id": "n", "type": "point", "at": [4, "4.0"], "normal": ["-6", -8]},
                                           {"id": "b", "type": "boundary"}])");
  r = checker("--canonical " + p.string());
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(r.out ==
             "pushcert-case-v1\n"
             "name 6469736b5f76616c756573\n"
             "mu 1/10\n"
             "circle 1 0 5\n"
             "cof 1 0\n"
             "support default\n"
             "contact 6e point 4 4 normal -6 -8\n"
             "contact 62 boundary\n");
  // --generators: the point's two (one ray for mu = 0), none for the boundary.
  r = checker("--generators " + bundled("disk"));
  BOOST_TEST(r.out == "no_generators rim (a disk's boundary, pure only)\ngenerator east -5 0 0\ngenerator east -5 0 0\n");
  r = checker("--generators " + bundled("disk_offset"));
  BOOST_TEST(r.out == "no_generators rim (a disk's boundary)\n");
  // No line contacts, no half-spaces.
  r = checker("--halfspaces " + bundled("disk_friction"));
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(r.out.empty());
}

BOOST_AUTO_TEST_CASE(InvalidDiskCasesAreMalformed) {
  const std::string rim = R"([{"id": "rim", "type": "boundary"}])";
  auto read = [](const fs::path& p) { return checker("--canonical " + p.string()); };
  auto slider = [&](const std::string& s) { return read(disk_case("bad_disk", s, "0", rim)); };
  auto contacts = [&](const std::string& c) { return read(disk_case("bad_disk", kDisk5, "1/2", c)); };
  expect_code(slider(R"({"circle": {"center": [0, 0], "radius": 5}, "vertices": [[0, 0], [1, 0], [0, 1]]})"), 2,
              "slider: give exactly one of \"vertices\" or \"circle\"");
  expect_code(slider(R"({"center_of_friction": [0, 0]})"), 2, "slider: give exactly one of \"vertices\" or \"circle\"");
  expect_code(slider(R"({"circle": {"center": [0, 0], "radius": 5}, "support": {"points": [[0, 0]]}})"), 2,
              "slider.support: a disk slider has no \"support\"");
  expect_code(slider(R"({"circle": {"center": [0, 0], "radius": 0}})"), 2, "slider.circle.radius: the radius must be positive");
  expect_code(slider(R"({"circle": {"center": [0, 0], "radius": "-5"}})"), 2, "slider.circle.radius: the radius must be positive");
  expect_code(slider(R"({"circle": {"center": [0, 0]}})"), 2, "slider.circle.radius: required field is missing");
  expect_code(slider(R"({"circle": {"radius": 5}})"), 2, "slider.circle.center: required field is missing");
  expect_code(slider(R"({"circle": {"center": [0, 0], "radius": 5, "centre": [0, 0]}})"), 2, "slider.circle.centre: unknown field");
  expect_code(slider(R"({"circle": [0, 0, 5]})"), 2, "slider.circle: expected an object");
  expect_code(slider(R"({"circle": {"center": [0, 0], "radius": "x"}})"), 2, "slider.circle.radius: 'x' is not an exact rational");
  // The COF strictly inside: on the circle (3,4) and just outside are refused, just inside is fine.
  expect_code(slider(R"({"circle": {"center": [0, 0], "radius": 5}, "center_of_friction": [3, 4]})"), 2,
              "slider.center_of_friction: the center of friction (3, 4) is not strictly inside the disk");
  expect_code(slider(R"({"circle": {"center": [0, 0], "radius": 5}, "center_of_friction": ["3", "4001/1000"]})"), 2,
              "not strictly inside the disk");
  BOOST_TEST(slider(R"({"circle": {"center": [0, 0], "radius": 5}, "center_of_friction": ["3", "3999/1000"]})").code == 0);
  // Contacts: no line contacts, no edges; points exactly on the circle, normals towards the center.
  expect_code(contacts(R"([{"id": "l", "type": "line", "edge": 0}])"), 2,
              "contacts[0].type: a disk slider has no straight edges (no line contacts)");
  expect_code(contacts(R"([{"id": "l", "type": "line", "from": [5, 0], "to": [0, 5]}])"), 2, "no line contacts");
  expect_code(contacts(R"([{"id": "e", "type": "point", "edge": 0}])"), 2, "contacts[0].edge: a disk slider has no edges");
  expect_code(contacts(R"([{"id": "c", "type": "corner"}])"), 2, "contacts[0].type: expected \"point\" or \"boundary\"");
  expect_code(contacts(R"([{"id": "p", "type": "point", "at": ["5001/1000", 0]}])"), 2,
              "contacts[0].at: the point (5001/1000, 0) is not on the circle (|at - center|^2 = 25010001/1000000, r^2 = 25)");
  expect_code(contacts(R"([{"id": "p", "type": "point", "at": [0, 0]}])"), 2, "contacts[0].at: the point (0, 0) is not on the circle");
  expect_code(contacts(R"([{"id": "p", "type": "point", "at": [3, 4], "normal": [3, 4]}])"), 2,
              "contacts[0].normal: the normal (3, 4) is not a positive multiple of center - at = (-3, -4)");
  expect_code(contacts(R"([{"id": "p", "type": "point", "at": [3, 4], "normal": [-3, "-4001/1000"]}])"), 2,
              "contacts[0].normal: the normal (-3, -4001/1000) is not a positive multiple");
  expect_code(contacts(R"([{"id": "p", "type": "point", "at": [3, 4], "normal": [0, 0]}])"), 2, "not a positive multiple");
  expect_code(contacts(R"([{"id": "p", "type": "point", "at": [3, 4], "side": 1}])"), 2, "contacts[0].side: unknown field");
  expect_code(contacts(R"([{"id": "b", "type": "boundary", "at": [3, 4]}])"), 2, "contacts[0].at: unknown field");
  BOOST_TEST(contacts(R"([{"id": "p", "type": "point", "at": [-3, 4], "normal": ["3/7", "-4/7"]}])").code == 0);
  // The checker refuses a certificate of another set of a malformed disk case, too.
  const fs::path bad = disk_case("disk", kDisk5, "0", R"([{"id": "rim", "type": "boundary"}, {"id": "p", "type": "point", "at": [5, 1]}])");
  expect_code(check(disk_cert(R"(["rim"])"), bad.string()), 2, "contacts[1].at: the point (5, 1) is not on the circle");
}

BOOST_AUTO_TEST_CASE(DiskCertificatesAreEstablished) {
  // pushcert certify's certificates (the "certificate" objects of its --json point sets).
  int certificates = 0;
  for (const char* name : {"disk", "disk_offset", "disk_friction"}) {
    const Run theirs = run_binary(PUSHCERT_BINARY, "certify " + bundled(name) + " --json");
    BOOST_REQUIRE_MESSAGE(theirs.code == 0, theirs.err);
    const pushcert::JsonNode doc = pushcert::parse_json_document(theirs.out);
    const std::string text = theirs.out;
    const int sets = static_cast<int>(doc.find("point_sets")->items.size());
    certificates += sets;
    // Each certificate object's text, from its key to the matching brace (no string of
    // a certificate holds a brace).
    std::size_t from = 0;
    int found = 0;
    while ((from = text.find("\"certificate\": {", from)) != std::string::npos) {
      const std::size_t open = text.find('{', from);
      std::size_t i = open;
      int depth = 0;
      do {
        if (text[i] == '{') ++depth;
        if (text[i] == '}') --depth;
        ++i;
      } while (depth > 0 && i < text.size());
      const std::string cert = text.substr(open, i - open);
      const Run r = check(cert, bundled(name));
      BOOST_TEST(r.code == 0, name << ": " << r.err << "\n" << cert);
      ++found;
      from = i;
    }
    BOOST_TEST(found == sets, name);
  }
  BOOST_TEST(certificates == 5);

  // The same certificates written out here.
  Run r = check(disk_cert(R"(["rim"])"), bundled("disk"));
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(r.out == "pushcert-check: all 2 claims established for disk {rim} (point contacts)\n");
  r = check(disk_cert(R"(["rim", "east"])"), bundled("disk"));
  BOOST_TEST(r.code == 0, r.err);
  r = check(offset_cert(), bundled("disk_offset"));
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(r.out == "pushcert-check: all 2 claims established for disk_offset {rim} (point contacts)\n");
  r = check(friction_cert(), bundled("disk_friction"));
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(r.out == "pushcert-check: all 2 claims established for disk_friction {rim} (point contacts)\n");
  // The friction cone is closed: its edge (-5,1/2) at (5,0) (moment 5/2) is a force of the rim.
  r = check(mutate(friction_cert(), "\"f1\": " + kFrE, "\"f1\": " + F("rim", "5", "0", "-5", "1/2")), bundled("disk_friction"));
  BOOST_TEST(r.code == 0, r.err);
  // {east} alone, point contacts only: the generator rules apply (its two generators are
  // (-5,0,0)): one_line and one_sense hold as well as pure_only.
  for (const char* sense : {"ccw", "cw"}) {
    r = check(disk_cert(R"(["east"])", R"({"kind": "one_line", "line": [["1", "0", "0"]]})",
                        R"({"kind": "one_sense", "sense": ")" + std::string(sense) + R"("})"),
              bundled("disk"));
    BOOST_TEST(r.code == 0, sense << ": " << r.err);
  }
  // A COF given at the center is the center: pure_only holds.
  const fs::path given = disk_case("disk_given", R"({"circle": {"center": [1, 2], "radius": 5}, "center_of_friction": [1, 2]})", "0",
                                   R"([{"id": "rim", "type": "boundary"}])");
  r = check(point_cert(given, R"(["rim"])", "false", "false", kPureOnly, kPureOnly), given.string());
  BOOST_TEST(r.code == 0, r.err);
  // A point contact with a given normal, and with an offset COF: the disk of radius 5
  // about (1,0), COF (2,0), mu 1/2, the point (4,4) (slider frame (2,4), normal
  // (-6,-8) ~ c - at = (-3,-4)): FC = cone((-10,-5), (-2,-11)); the force (-3,-4) has
  // moment 2(-4) - 4(-3) = 4, (-2,-11) has 2(-11) - 4(-2) = -14.
  const fs::path normal = disk_case("disk_normal", R"({"circle": {"center": [1, 0], "radius": 5}, "center_of_friction": [2, 0]})",
                                    "1/2", R"([{"id": "n", "type": "point", "at": [4, 4], "normal": [-6, -8]}])");
  const std::string normal_cert = point_cert(normal, R"(["n"])", "true", "null",
                                             force_pair(F("n", "2", "4", "-3", "-4"), F("n", "2", "4", "-2", "-11")), kUndetermined);
  r = check(normal_cert, normal.string());
  BOOST_TEST(r.code == 0, r.err);
  expect_code(check(mutate(normal_cert, F("n", "2", "4", "-2", "-11"), F("n", "2", "4", "-1", "-11")), normal.string()), 3,
              "refuted: controllability: f2: the force (-1, -11) at (2, 4) is outside the cones there: the point (2, 4) allows "
              "cone((-10, -5), (-2, -11)) (contact \"n\")");
  expect_code(check(mutate(normal_cert, F("n", "2", "4", "-2", "-11"), F("n", "-3", "0", "1", "0")), normal.string()), 3,
              "refuted: controllability: f2: (-3, 0) is not where the pusher may touch (the point (2, 4))");
}

BOOST_AUTO_TEST_CASE(DiskCertificateMutantsAreRefuted) {
  const std::string off = offset_cert(), fr = friction_cert();
  const std::string off_case = bundled("disk_offset"), fr_case = bundled("disk_friction"), disk = bundled("disk");
  // A force nudged out of the friction cone, and a frictionless force off the normal.
  expect_code(check(mutate(fr, "\"f1\": " + kFrE, "\"f1\": " + F("rim", "5", "0", "-5", "501/1000")), fr_case), 3,
              "refuted: controllability: f1: the force (-5, 501/1000) at (5, 0) is outside the cones there: the circle "
              "|at - (0, 0)|^2 = 25 allows cone((-5, 1/2), (-5, -1/2)) at (5, 0) (contact \"rim\")");
  expect_code(check(mutate(off, "\"f1\": " + kOffUp, "\"f1\": " + F("rim", "-1", "5", "1/1000", "-1")), off_case), 3,
              "refuted: controllability: f1: the force (1/1000, -1) at (-1, 5) is outside the cones there: the circle "
              "|at - (-1, 0)|^2 = 25 allows cone((0, -5), (0, -5)) at (-1, 5)");
  // The pusher pulls: the force away from the center.
  expect_code(check(mutate(off, "\"f1\": " + kOffUp, "\"f1\": " + F("rim", "-1", "5", "0", "1")), off_case), 3,
              "f1: the force (0, 1) at (-1, 5) is outside the cones there");
  // at off the circle by 1/1000; at in the case frame ((0,5) is the slider frame's (-1,5)).
  expect_code(check(mutate(off, "\"f1\": " + kOffUp, "\"f1\": " + F("rim", "-1", "5001/1000", "0", "-1")), off_case), 3,
              "refuted: controllability: f1: (-1, 5001/1000) is not where the pusher may touch (the circle |at - (-1, 0)|^2 = 25)");
  expect_code(check(mutate(off, "\"f1\": " + kOffUp, "\"f1\": " + F("rim", "0", "5", "0", "-1")), off_case), 3,
              "refuted: controllability: f1: (0, 5) is not where the pusher may touch");
  expect_code(check(mutate(fr, kFrEBack, F("rim", "-1275/257", "-161/257", "2560/257", "160/257")), fr_case), 3,
              "refuted: stlc: pairs[0].minus: (-1275/257, -161/257) is not where the pusher may touch");
  // A minus force nudged within its cone: no longer opposite (moment
  // (-1275 * 161 + 160 * 2560) / 257^2).
  expect_code(check(mutate(fr, kFrEBack, F("rim", "-1275/257", "-160/257", "2560/257", "161/257")), fr_case), 3,
              "refuted: stlc: pairs[0]: W_minus = (2560/257, 161/257, 204325/66049) is not a negative multiple of W_plus = "
              "(-2560/257, -160/257, -800/257)");
  // Flipped claims.
  expect_code(check(mutate(off, R"("controllable": true)", R"("controllable": false)"), off_case), 3,
              "refuted: claims: stlc true with controllable false");
  expect_code(check(mutate(off, R"("stlc": true)", R"("stlc": false)"), off_case), 3,
              "refuted: stlc: a \"opposite_force_pairs\" witness proves the opposite of the claim stlc = false");
  expect_code(check(mutate(disk_cert(R"(["rim"])"), R"("controllable": false)", R"("controllable": true)"), disk), 3,
              "refuted: controllability: a \"pure_only\" witness proves the opposite of the claim controllable = true");
  // pure_only claimed where it fails: the COF off the center, friction.
  expect_code(check(point_cert(off_case, R"(["rim"])", "false", "false", kPureOnly, kPureOnly), off_case), 3,
              "refuted: controllability: the disk's boundary \"rim\" has forces with nonzero moment (not pure_only): the "
              "center (-1, 0) (slider frame) is not the COF");
  expect_code(check(point_cert(off_case, R"(["rim"])", "true", "false", force_pair(kOffUp, kOffDiag), kPureOnly), off_case), 3,
              "refuted: stlc: the disk's boundary \"rim\" has forces with nonzero moment (not pure_only): the center (-1, 0)");
  expect_code(check(point_cert(fr_case, R"(["rim"])", "false", "false", kPureOnly, kPureOnly), fr_case), 3,
              "refuted: controllability: the disk's boundary \"rim\" has forces with nonzero moment (not pure_only): mu = "
              "1/10 is not 0");
  // The frictionless disk about its center: no two pure forces make it controllable.
  expect_code(check(point_cert(disk, R"(["rim"])", "true", "false",
                               force_pair(F("rim", "5", "0", "-1", "0"), F("rim", "0", "5", "0", "-1")), kPureOnly),
                    disk),
              3, "refuted: controllability: both wrenches have moment 0 (pure forces)");
  // Other negative kinds cannot be verified for a disk's boundary, even where they hold
  // (the frictionless disk about its center turns neither way).
  const std::string unverifiable = "\"rim\" is a disk's boundary, which has no finite set of generators";
  expect_code(check(disk_cert(R"(["rim"])", R"({"kind": "one_line", "line": [["1", "0", "0"]]})"), disk), 3,
              "refuted: controllability: " + unverifiable + ": a \"one_line\" witness cannot be verified for it");
  expect_code(check(disk_cert(R"(["rim"])", kPureOnly, R"({"kind": "one_sense", "sense": "ccw"})"), disk), 3,
              "refuted: stlc: " + unverifiable + ": a \"one_sense\" witness cannot be verified for it");
  expect_code(check(disk_cert(R"(["rim", "east"])", kPureOnly, R"({"kind": "one_sense", "sense": "cw"})"), disk), 3,
              "refuted: stlc: " + unverifiable);
  expect_code(check(point_cert(fr_case, R"(["rim"])", "true", "false", force_pair(kFrE, kFrN), R"({"kind": "one_sense", "sense": "cw"})"),
                    fr_case),
              3, "refuted: stlc: " + unverifiable);
  // The point (5,0) of the disk has one piece: a force elsewhere on the circle is not its.
  expect_code(check(point_cert(disk, R"(["east"])", "true", "null",
                               force_pair(F("east", "5", "0", "-1", "0"), F("east", "0", "5", "0", "-1")), kUndetermined),
                    disk),
              3, "refuted: controllability: f2: (0, 5) is not where the pusher may touch (the point (5, 0)) (contact \"east\")");
  // A force of a contact outside the set.
  expect_code(check(point_cert(disk, R"(["east"])", "true", "false",
                               force_pair(F("rim", "5", "0", "-1", "0"), F("rim", "0", "5", "0", "-1")), kPureOnly),
                    disk),
              3, "refuted: controllability: f1: contact \"rim\" is not in the certificate's set");
  // A line certificate for a disk.
  const std::string line_cert = header("disk", kDiskFingerprint, R"(["rim"])", false, false) +
                                R"("controllability": {"kind": "translations_only", "reason": "empty", "bounds": []},
                                   "stlc": {"kind": "one_sense", "normals": [["0", "0", "1"]], "bounds": []}})";
  expect_code(check(line_cert, disk), 3, "refuted: contacts[0]: \"rim\" is a point contact");
}

BOOST_AUTO_TEST_CASE(ADiskCertificateForTheWrongCaseIsReportedFirst) {
  const std::string off = offset_cert();
  // Against another disk, and with another disk's fingerprint.
  expect_code(check(off, bundled("disk")), 4, "the certificate's case_fingerprint " + kDiskOffsetFingerprint);
  expect_code(check(off, bundled("disk_friction")), 4, "wrong case");
  expect_code(check(mutate(off, kDiskOffsetFingerprint, kDiskFingerprint), bundled("disk_offset")), 4,
              "the certificate's case_fingerprint " + kDiskFingerprint + " is not " + kDiskOffsetFingerprint);
  // A fingerprint with one digit changed; wrong case wins over a refuted body.
  const std::string flipped_digit = mutate(off, kDiskOffsetFingerprint, "e" + kDiskOffsetFingerprint.substr(1));
  expect_code(check(flipped_digit, bundled("disk_offset")), 4, "wrong case");
  expect_code(check(mutate(flipped_digit, R"("stlc": true)", R"("stlc": false)"), bundled("disk_offset")), 4, "wrong case");
  // The radius, the center or the COF changed in the case: another fingerprint.
  const std::string text = slurp(bundled("disk_offset"));
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {R"("radius": 5)", R"("radius": "5.001")"},
           {R"("center": [0, 0])", R"("center": ["1/1000", 0])"},
           {R"("center_of_friction": [1, 0])", R"("center_of_friction": ["1001/1000", 0])"}}) {
    const fs::path changed = write_file("disk_offset_changed.json", mutate(text, from, to));
    BOOST_TEST(checker("--canonical " + changed.string()).code == 0, to);
    expect_code(check(off, changed.string()), 4, "wrong case");
  }
  // The COF dropped (the default center): the canonical "cof default" is not "cof 1 0".
  const fs::path centered = write_file("disk_offset_centered.json", mutate(text, R"(, "center_of_friction": [1, 0])", ""));
  expect_code(check(off, centered.string()), 4, "wrong case");
}

BOOST_AUTO_TEST_CASE(OneLineStlcIsEstablishedOnlyWhenEveryForceLiesOnTheLine) {
  // Frictionless pushes (0,1) at (1/2,-1) and (0,-1) at (1/2,1) of the square: the
  // wrenches (0,1,1/2) and (0,-1,-1/2) span one line through (0,2,1).
  const fs::path c = write_file("one_line.json", R"({"name": "ol", "slider": {"vertices": [[-1,-1],[1,-1],[1,1],[-1,1]]},
      "mu": 0, "contacts": [{"id": "p", "type": "point", "at": ["1/2", -1]}, {"id": "q", "type": "point", "at": ["1/2", 1]}]})");
  auto cert = [&](const std::string& line) {
    return R"({"format": "pushcert-certificate-v1", "kind": "point", "case": "ol", "case_fingerprint": ")" +
           fingerprint_of(c.string()) + R"(", "contacts": ["p", "q"], "claims": {"controllable": false, "stlc": false},
        "controllability": {"kind": "one_line", "line": ["0", "2", "1"]}, "stlc": {"kind": "one_line", "line": )" +
           line + "}}";
  };
  BOOST_TEST(check(cert(R"(["0", "2", "1"])"), c.string()).code == 0);
  const Run nudged = check(cert(R"(["0", "2", "1001/1000"])"), c.string());
  BOOST_TEST(nudged.code == 3);
  BOOST_TEST(nudged.err.find("is not parallel to u") != std::string::npos, nudged.err);
}

// ---------------------------------------------------------------- adversary refutations
//
// docs/certificates.md, "Refutations": pushcert probe --json on a refuted direction is
// established by the checker; every way of breaking it is refused.

namespace {

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  BOOST_REQUIRE_MESSAGE(at != std::string::npos, "'" << from << "' not in the refutation");
  return text.replace(at, from.size(), to);
}

}  // namespace

BOOST_AUTO_TEST_CASE(ProbeRefutationsAreEstablished) {
  // Two-point and three-point witnesses, convex and non-convex support.
  const std::vector<std::pair<std::string, std::string>> probes = {
      {"square", "--contact bottom --translation 1,1"},
      {"square", "--contact bottom --cor=-3/2,0 --sense ccw"},
      {"offset_cof", "--contact bottom --cor 1,2 --sense cw"},
      {"l_shape", "--contact bottom --cor=-1,3 --sense ccw"}};
  for (const auto& [name, args] : probes) {
    BOOST_TEST_CONTEXT(name << " " << args) {
      const Run p = run_binary(PUSHCERT_BINARY, "probe " + bundled(name) + " " + args + " --json");
      BOOST_TEST_REQUIRE(p.code == 0, p.err);
      BOOST_TEST_REQUIRE(p.out.find("\"verdict\": \"refuted\"") != std::string::npos);
      const Run r = check(p.out, bundled(name));
      BOOST_TEST(r.code == 0, r.err);
      BOOST_TEST(r.out.find("refutation established") != std::string::npos);
    }
  }
}

BOOST_AUTO_TEST_CASE(BrokenRefutationsAreRefused) {
  // The square pushed along (1, 1) at its bottom edge: half the weight at (1, -1), half at
  // (-1, 1) demand the pure force (1, 1)/sqrt 2, outside F (facet (-2, 1, 0)).
  const Run p = run_binary(PUSHCERT_BINARY, "probe " + bundled("square") + " --contact bottom --translation 1,1 --json");
  BOOST_TEST_REQUIRE(p.code == 0, p.err);
  const std::string ok = p.out;
  BOOST_TEST_REQUIRE(ok.find("[\"1\", \"-1\"]") != std::string::npos);
  BOOST_TEST_REQUIRE(ok.find("[\"-2\", \"1\", \"0\"]") != std::string::npos);
  struct Mutant {
    const char* what;
    std::string text;
    int code;
  };
  const std::vector<Mutant> mutants = {
      {"weights shifted: COF off the origin", replaced(ok, "[\"1/2\", \"1/2\"]", "[\"1/3\", \"2/3\"]"), 3},
      {"weights not summing to 1", replaced(ok, "[\"1/2\", \"1/2\"]", "[\"1/4\", \"1/4\"]"), 3},
      {"negative weight", replaced(ok, "[\"1/2\", \"1/2\"]", "[\"3/2\", \"-1/2\"]"), 3},
      {"a point nudged", replaced(ok, "[\"1\", \"-1\"]", "[\"1\", \"-1001/1000\"]"), 3},
      {"points outside the support", replaced(replaced(ok, "[\"1\", \"-1\"]", "[\"2\", \"-2\"]"), "[\"-1\", \"1\"]",
                                              "[\"-2\", \"2\"]"),
       3},
      {"facet flipped: not a half-space of F", replaced(ok, "[\"-2\", \"1\", \"0\"]", "[\"2\", \"-1\", \"0\"]"), 3},
      {"facet zeroed", replaced(ok, "[\"-2\", \"1\", \"0\"]", "[\"0\", \"0\", \"0\"]"), 2},
      {"in_stable flipped", replaced(ok, "\"in_stable\": false", "\"in_stable\": true"), 3},
      {"a direction the witness does not break (pushing straight, in Stable)",
       replaced(replaced(ok, "\"direction\": [\"1\", \"1\", \"0\"]", "\"direction\": [\"0\", \"1\", \"0\"]"),
                "\"in_stable\": false", "\"in_stable\": true"),
       3},
      {"another contact", replaced(ok, "\"contact\": \"bottom\"", "\"contact\": \"top\""), 3},
      {"not a refutation", replaced(ok, "\"verdict\": \"refuted\"", "\"verdict\": \"not_refuted\""), 2},
      {"unknown field", replaced(ok, "\"samples\"", "\"sample_count\""), 2},
  };
  std::vector<CheckJob> jobs = {{"the refutation itself", ok, bundled("square"), 0}};
  for (const Mutant& m : mutants) jobs.push_back({m.what, m.text, bundled("square"), m.code});
  jobs.push_back({"the fingerprint of another case", ok, bundled("offset_cof"), 4});
  run_checks(jobs);  // one at a time and in one --batch run
}

// A support region with a hole (docs/case-format.md): a witness with mass strictly in
// the hole is no distribution of the part. The square's refutation along (1, 1) at the
// bottom holds as well with its two masses moved halfway in, to (1/2, -1/2) and
// (-1/2, 1/2): each mass still moves along (1, 1), the moments still cancel. Established
// for the plain square; refused for the square whose support has the hole
// [1/4, 3/4] x [-3/4, -1/4] around (1/2, -1/2).
BOOST_AUTO_TEST_CASE(AWitnessWithMassInAHoleOfTheSupportIsRefused) {
  const std::string holed = write_file("square_hole.json", R"({
  "name": "square_hole",
  "slider": {"vertices": [[-1, -1], [1, -1], [1, 1], [-1, 1]], "center_of_friction": [0, 0],
             "support": {"polygon": [[-1, -1], [1, -1], [1, 1], [-1, 1]],
                         "holes": [[["1/4", "-3/4"], ["3/4", "-3/4"], ["3/4", "-1/4"], ["1/4", "-1/4"]]]}},
  "mu": "1/2",
  "contacts": [{"id": "bottom", "type": "line", "edge": 0}]
})").string();
  auto moved_in = [](const std::string& cert) {
    return replaced(replaced(cert, "[\"1\", \"-1\"]", "[\"1/2\", \"-1/2\"]"), "[\"-1\", \"1\"]", "[\"-1/2\", \"1/2\"]");
  };
  const std::string args = " --contact bottom --translation 1,1 --json";
  const Run plain = run_binary(PUSHCERT_BINARY, "probe " + bundled("square") + args);
  BOOST_TEST_REQUIRE(plain.code == 0, plain.err);
  const Run established = check(moved_in(plain.out), bundled("square"));
  BOOST_TEST(established.code == 0, established.err);
  const Run with_hole = run_binary(PUSHCERT_BINARY, "probe " + holed + args);
  BOOST_TEST_REQUIRE(with_hole.code == 0, with_hole.err);
  const Run refused = check(moved_in(with_hole.out), holed);
  BOOST_TEST(refused.code == 3, refused.out << refused.err);
  BOOST_TEST((refused.out + refused.err).find("witness.points[0]: (1/2, -1/2) lies in a hole of the support region") !=
                 std::string::npos,
             refused.out << refused.err);
}

// ---------------------------------------------------------------- --batch
//
// `pushcert-check --batch LIST`: one verdict line "CODE MESSAGE" per line of LIST, in
// order, CODE and MESSAGE those of the one-at-a-time run; exit code the largest CODE.
// (run_checks above compares the two modes on every bundled certificate and mutant.)

namespace {

// Runs `pushcert-check --batch -` with `input` on its standard input.
Run batch_on_stdin(const std::string& input) {
  const fs::path in = write_file("stdin.txt", input), out = scratch() / "batch.out", err = scratch() / "batch.err";
  const std::string cmd = std::string(PUSHCERT_CHECK_BINARY) + " --batch - <" + in.string() + " >" + out.string() +
                          " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(BatchModeAnswersLineByLineAsSingleRunsDo) {
  const fs::path dir = scratch() / "batch_square";
  const Run certify = run_binary(PUSHCERT_BINARY, "certify " + bundled("square") + " --sets all -o " + dir.string());
  BOOST_REQUIRE_MESSAGE(certify.code == 0, certify.err);
  const fs::path good = dir / "bottom+top.cert.json";
  BOOST_REQUIRE(fs::exists(good));
  // A folder name with a space: the tab separates the two paths.
  fs::create_directories(scratch() / "with space");
  const fs::path spaced = scratch() / "with space" / "cert.json";
  fs::copy_file(good, spaced, fs::copy_options::overwrite_existing);
  const fs::path garbage = write_file("garbage.json", "{\"format\": ");
  const std::string sq = bundled("square");
  const fs::path same_bytes = write_file("square_copy.json", slurp(sq));
  std::string text = slurp(sq);
  const std::size_t mu = text.find("\"mu\": \"1/2\"");
  BOOST_REQUIRE(mu != std::string::npos);
  const fs::path changed = write_file("square_changed.json", text.replace(mu, 11, "\"mu\": \"1/3\""));
  struct Line {
    std::string request, single_args;  // the --batch line, and the same as arguments
  };
  const std::vector<Line> lines = {
      {good.string() + "\t" + sq, good.string() + " " + sq},
      {good.string() + " " + sq, good.string() + " " + sq},  // one space, no tab
      {good.string() + "\t" + bundled("offset_cof"), good.string() + " " + bundled("offset_cof")},  // wrong case
      {garbage.string() + "\t" + sq, garbage.string() + " " + sq},                                // malformed
      {(scratch() / "missing.json").string() + "\t" + sq, (scratch() / "missing.json").string() + " " + sq},
      {spaced.string() + "\t" + sq, "'" + spaced.string() + "' " + sq},
      // The batch checker keeps the last case read, for a case file of the same bytes
      // only: back to the square, the square's bytes under another name, then one
      // number of it changed.
      {good.string() + "\t" + sq, good.string() + " " + sq},
      {good.string() + "\t" + same_bytes.string(), good.string() + " " + same_bytes.string()},
      {good.string() + "\t" + changed.string(), good.string() + " " + changed.string()},
  };
  std::string input;
  for (const Line& l : lines) input += l.request + "\n";
  const Run batch = batch_on_stdin(input);
  const std::vector<std::string> got = lines_of(batch.out);
  BOOST_REQUIRE_EQUAL(got.size(), lines.size());
  std::vector<int> codes;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Run single = checker(lines[i].single_args);
    codes.push_back(single.code);
    BOOST_TEST(got[i] == std::to_string(single.code) + " " + verdict_line(single), "line " << i + 1);
  }
  BOOST_TEST((codes == std::vector<int>{0, 0, 4, 2, 2, 0, 0, 0, 4}));
  BOOST_TEST(batch.code == 4);  // the largest verdict code
  BOOST_TEST(batch.err.empty(), batch.err);

  // Established only: exit 0. The same list from a file as from standard input.
  const std::string all_good = lines[0].request + "\n" + lines[5].request + "\n";
  const Run ok = batch_on_stdin(all_good);
  BOOST_TEST(ok.code == 0);
  const Run from_file = checker("--batch " + write_file("list.txt", all_good).string());
  BOOST_TEST(from_file.code == 0);
  BOOST_TEST(from_file.out == ok.out);
  BOOST_TEST(lines_of(ok.out).size() == 2u);

  // A line that names no two paths is bad usage (code 1) and the next line is answered.
  const Run bad = batch_on_stdin("just-one-path\n" + all_good + "a b c\n\n");
  const std::vector<std::string> b = lines_of(bad.out);
  BOOST_REQUIRE_EQUAL(b.size(), 5u);
  BOOST_TEST(b[0].rfind("1 pushcert-check: bad usage: - line 1: expected CERTIFICATE and CASE", 0) == 0, b[0]);
  BOOST_TEST(b[1].rfind("0 ", 0) == 0);
  BOOST_TEST(b[2].rfind("0 ", 0) == 0);
  BOOST_TEST(b[3].rfind("1 pushcert-check: bad usage: - line 4:", 0) == 0, b[3]);  // two spaces, no tab
  BOOST_TEST(b[4].rfind("1 pushcert-check: bad usage: - line 5:", 0) == 0, b[4]);  // empty
  BOOST_TEST(bad.code == 1);

  // No lines: nothing to say, success. A list that cannot be opened: bad usage.
  const Run none = batch_on_stdin("");
  BOOST_TEST(none.code == 0);
  BOOST_TEST(none.out.empty());
  const Run missing = checker("--batch " + (scratch() / "no_such_list.txt").string());
  BOOST_TEST(missing.code == 1);
  BOOST_TEST(missing.out.empty());
  BOOST_TEST(missing.err.find("cannot open the list") != std::string::npos, missing.err);
  BOOST_TEST(checker("--batch").code == 1);
}

// A message holding a line break (a contact id may) stays one verdict line in --batch.
BOOST_AUTO_TEST_CASE(BatchVerdictsStayOneLineEach) {
  const std::string fingerprint = fingerprint_of(bundled("square"));
  const fs::path cert = write_file(
      "newline_id.json", header("square", fingerprint, R"(["bot\ntom"])", false, false) +
                             R"("controllability": {"kind": "translations_only", "reason": "empty", "bounds": []},)"
                             R"( "stlc": {"kind": "one_sense", "normals": [["0","0","1"]], "bounds": []}})");
  const Run single = checker(cert.string() + " " + bundled("square"));
  BOOST_TEST(single.code == 3);
  BOOST_REQUIRE(single.err.find("bot\ntom") != std::string::npos);  // the id, line break and all
  const Run batch = batch_on_stdin(cert.string() + "\t" + bundled("square") + "\n");
  std::string expected = verdict_line(single);
  std::replace(expected.begin(), expected.end(), '\n', ' ');
  BOOST_TEST(batch.out == "3 " + expected + "\n");
}
