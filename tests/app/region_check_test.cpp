#define BOOST_TEST_MODULE region_check
#include <boost/test/unit_test.hpp>

// pushcert-check on certificates of kind "certified_region" (docs/certificates.md,
// "Certified regions"): known answers derived by hand or with an exact Python
// (fractions) computation, negative controls that each break one claim or one rule of
// the form, and a seeded property test of the leaf bounds' soundness against dense
// long-double sampling.
//
// The envelope certificates below were found once with a small Python script in exact
// rationals (fractions.Fraction): per facet of F, beta by a grid search (step 1/8 or
// 1/16) maximising the sampled minimum of n . g(x) - beta . x over the support, alpha = 0,
// and the quadtree by splitting every leaf that neither misses the support polygon nor
// passes one of the two bounds, the leaf tests written from the spec independently of
// the checker. The numbers are that script's output.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <string>
#include <vector>

#include "app/check/checker.h"
#include "tests/support/process.h"

namespace fs = std::filesystem;

namespace {

using pushcert::test::Run;

fs::path scratch() { return pushcert::test::scratch("pushcert_region_check_test"); }

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

Run checker(const std::string& args) { return pushcert::test::run(PUSHCERT_CHECK_BINARY, args, scratch()); }

std::string bundled(const std::string& name) { return std::string(PUSHCERT_CASES_DIR) + "/" + name + ".json"; }

std::string fingerprint_of(const std::string& case_file) {
  const Run r = checker("--fingerprint " + case_file);
  BOOST_REQUIRE_EQUAL(r.code, 0);
  BOOST_REQUIRE_EQUAL(r.out.size(), 65u);
  return r.out.substr(0, 64);
}

// A long slider on the x axis whose support polygon stops short of its right end, COF at
// the origin, mu = 1: a rotation center just left of it, (-11, 0), lies in a leaf that
// meets the support, where only the "anywhere" bound can hold.
const std::string kBarCase =
    R"({"name": "bar", "slider": {"vertices": [[-10, "-1/2"], [2, "-1/2"], [2, "1/2"], [-10, "1/2"]],)"
    R"( "center_of_friction": [0, 0], "support": {"polygon": [[-10, "-1/2"], [1, "-1/2"], [1, "1/2"], [-10, "1/2"]]}},)"
    R"( "mu": "1", "contacts": [{"id": "bottom", "type": "line", "edge": 0}]})";

std::string bar_case() { return write_file("bar_case.json", kBarCase).string(); }

std::string certificate(const std::string& case_name, const std::string& case_file, const std::string& contact,
                        const std::string& directions) {
  return R"({"format": "pushcert-certificate-v1", "kind": "certified_region", "case": ")" + case_name +
         R"(", "case_fingerprint": ")" + fingerprint_of(case_file) + R"(", "contact": ")" + contact +
         R"(", "directions": [)" + directions + R"(], "counts": {"stable": 4}, "grid": 200, "samples": 10145})";
}

Run run_cert(const std::string& cert, const std::string& case_file) {
  return checker(write_file("cert.json", cert).string() + " " + case_file);
}

// `text` with its only occurrence of `from` replaced by `to` (a mutant).
std::string mutate(const std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  BOOST_REQUIRE_MESSAGE(at != std::string::npos, "mutation target '" << from << "' not found");
  BOOST_REQUIRE_MESSAGE(text.find(from, at + 1) == std::string::npos, "mutation target '" << from << "' is not unique");
  return text.substr(0, at) + to + text.substr(at + from.size());
}

void expect(const Run& r, int code, const std::string& needle) {
  BOOST_CHECK_MESSAGE(r.code == code, "exit " << r.code << ", expected " << code << ": " << r.out << r.err);
  const std::string all = r.out + r.err;
  BOOST_CHECK_MESSAGE(all.find(needle) != std::string::npos, "'" << needle << "' not in: " << all);
}

// cases/square.json, contact "bottom": Stable's four extreme rays (the case's "expected").
const std::string kStableRays =
    R"({"v": ["-1","2","0"], "kind": "translation", "cor": null, "source": "stable"},
       {"v": ["1","2","0"], "kind": "translation", "cor": null, "source": "stable"},
       {"v": ["0","3","1"], "kind": "ccw", "cor": ["-3","0"], "source": "stable"},
       {"v": ["0","3","-1"], "kind": "cw", "cor": ["3","0"], "source": "stable"})";

// The square's bottom contact: a = (-1, -1), b = (1, -1), n = (0, 2), mu = 1/2, F's
// generators ((+-1, 2), p x d) at both ends; its inward facet normals, by hand:
// (-1, 1, 1), (-2, 1, 0), (2, 1, 0), (1, 1, -1).
//
// v = (1/2, 5/2, 1): ccw about c = (-5/2, 1/2), left of the square (Theorem 4's side for
// ccw: t . c < min t . x with t = b - a = (2, 0)); outside Stable (friction_right.low
// (-2, 1, -3) . v = -3/2), yet every facet's envelope is positive (the Python search:
// sampled margins 0.71, 0.27, 0.96, 0.54).
const std::string kCcw =
    R"({"v": ["1/2", "5/2", "1"], "kind": "ccw", "cor": ["-5/2", "1/2"], "source": "envelope", "envelope": {"root": ["-1", "-1", "2"], "facets": [)"
    R"({"normal": ["-1", "1", "1"], "alpha": "0", "beta": ["9/8", "1/4"], "tree": "1100001000100001000011000010000010000"}, )"
    R"({"normal": ["-2", "1", "0"], "alpha": "0", "beta": ["1/4", "3/4"], "tree": "111100000001000010000010000110000000110000100001000010000"}, )"
    R"({"normal": ["2", "1", "0"], "alpha": "0", "beta": ["-1/8", "-7/8"], "tree": "110000000"}, )"
    R"({"normal": ["1", "1", "-1"], "alpha": "0", "beta": ["-3/4", "-1/8"], "tree": "110000100001000010000"}]}})";

// Its mirror image: cw about (5/2, 1/2), right of the square.
const std::string kCw =
    R"({"v": ["-1/2", "5/2", "-1"], "kind": "cw", "cor": ["5/2", "1/2"], "source": "envelope", "envelope": {"root": ["-1", "-1", "2"], "facets": [)"
    R"({"normal": ["-1", "1", "1"], "alpha": "0", "beta": ["3/4", "-1/8"], "tree": "110000100001000010000"}, )"
    R"({"normal": ["-2", "1", "0"], "alpha": "0", "beta": ["-1/4", "-1/2"], "tree": "10000"}, )"
    R"({"normal": ["2", "1", "0"], "alpha": "0", "beta": ["-3/8", "5/8"], "tree": "11100001000010000100001100001010000000100001100001000010000010000"}, )"
    R"({"normal": ["1", "1", "-1"], "alpha": "0", "beta": ["-9/8", "1/4"], "tree": "1100100000100001100001000010000010000"}]}})";

// kCcw with a root square [-4, 2] x [-2, 4] that holds the rotation center: the leaves
// around c miss the support, the rest pass the bounds.
const std::string kCcwWideRoot =
    R"({"v": ["1/2", "5/2", "1"], "kind": "ccw", "cor": ["-5/2", "1/2"], "source": "envelope", "envelope": {"root": ["-4", "-2", "6"], "facets": [)"
    R"({"normal": ["-1", "1", "1"], "alpha": "0", "beta": ["9/8", "1/4"], "tree": "110001010000010000110001000010010000011000010000100001000011000001000000110100000011000000000"}, )"
    R"({"normal": ["-2", "1", "0"], "alpha": "0", "beta": ["1/4", "3/4"], "tree": "1101000101000100000101000001000001010100000100000100001100110000010000010000100100000111000000010000100001000011000001010000100001000001010100000000111000010000001110000100000000000"}, )"
    R"({"normal": ["2", "1", "0"], "alpha": "0", "beta": ["-1/8", "-7/8"], "tree": "1101000100000100010000110000100001000001010100000000110000000"}, )"
    R"({"normal": ["1", "1", "-1"], "alpha": "0", "beta": ["-3/4", "-1/8"], "tree": "11010001010000000101000001000011001000010000100100000100001001000001010101000000000011110000100000010000001110000100000000000"}]}})";

// cases/legs.json, bottom: ccw about (-5/4, 0), nearer than Stable's apex (-3/2, 0); the
// bound is checked at the four legs (+-1/2, +-1/2).
const std::string kLegs =
    R"({"v": ["0", "5/4", "1"], "kind": "ccw", "cor": ["-5/4", "0"], "source": "envelope", "envelope": {"root": ["-1/2", "-1/2", "1"], "facets": [)"
    R"({"normal": ["-1", "1", "1"], "alpha": "0", "beta": ["5/8", "9/8"], "tree": "0"}, )"
    R"({"normal": ["-2", "1", "0"], "alpha": "0", "beta": ["-1/4", "2"], "tree": "0"}, )"
    R"({"normal": ["2", "1", "0"], "alpha": "0", "beta": ["-1/4", "-2"], "tree": "0"}, )"
    R"({"normal": ["1", "1", "-1"], "alpha": "0", "beta": ["-7/8", "-9/8"], "tree": "0"}]}})";

// The bar, ccw about (-11, 0): F's facets (-1, 20, 2), (-1, 1, 0), (1, 1, 0), (1, 4, -2).
// The first three trees stop at a leaf [-11, -9] x [-1/2, 3/2] that holds c and meets the
// support (at x = -10): it passes the "anywhere" bound only (K - R_B P - |b| >= 0, with
// K = -beta . c = 11 beta_x, R_B = 5/2). The last splits around c instead.
const std::string kBar =
    R"({"v": ["0", "11", "1"], "kind": "ccw", "cor": ["-11", "0"], "source": "envelope", "envelope": {"root": ["-11", "-1/2", "16"], "facets": [)"
    R"({"normal": ["-1", "20", "2"], "alpha": "0", "beta": ["33/16", "1/16"], "tree": "11100000001000000"}, )"
    R"({"normal": ["-1", "1", "0"], "alpha": "0", "beta": ["3/16", "1/16"], "tree": "111000000010100000000"}, )"
    R"({"normal": ["1", "1", "0"], "alpha": "0", "beta": ["3/16", "-1/16"], "tree": "111000000010100000000"}, )"
    R"({"normal": ["1", "4", "-2"], "alpha": "0", "beta": ["-13/8", "-1/8"], "tree": "1111101010000000100010000110000010000010101000000001110000000100000011000001000010000001100000000011010000001100000000000"}]}})";

std::string square(const std::string& directions) { return certificate("square", bundled("square"), "bottom", directions); }

}  // namespace

BOOST_AUTO_TEST_CASE(StableExtremeRaysAreEstablished) {
  expect(run_cert(square(kStableRays), bundled("square")), 0,
         "pushcert-check: certified region established for square contact bottom: 4 directions (4 stable, 0 envelope)");
}

BOOST_AUTO_TEST_CASE(DirectionOutsideStableWithSourceStableIsRefuted) {
  // (1/2, 5/2, 1) violates friction_right.low (-2, 1, -3): -1 + 5/2 - 3 < 0.
  const std::string outside = R"({"v": ["1/2", "5/2", "1"], "kind": "ccw", "cor": ["-5/2", "1/2"], "source": "stable"})";
  expect(run_cert(square(kStableRays + ", " + outside), bundled("square")), 3, "directions[4]: source stable");
  expect(run_cert(square(outside), bundled("square")), 3, "friction_right.low");
}

BOOST_AUTO_TEST_CASE(EnvelopeCertificatesAreEstablished) {
  expect(run_cert(square(kCcw), bundled("square")), 0, "1 direction (0 stable, 1 envelope)");
  expect(run_cert(square(kCw), bundled("square")), 0, "1 direction (0 stable, 1 envelope)");
  expect(run_cert(square(kCcwWideRoot), bundled("square")), 0, "1 direction (0 stable, 1 envelope)");
  expect(run_cert(square(kStableRays + ", " + kCcw + ", " + kCw), bundled("square")), 0,
         "certified region established for square contact bottom: 6 directions (4 stable, 2 envelope)");
}

BOOST_AUTO_TEST_CASE(LegsAreCheckedAtTheirPoints) {
  const std::string legs = bundled("legs");
  expect(run_cert(certificate("legs", legs, "bottom", kLegs), legs), 0,
         "certified region established for legs contact bottom: 1 direction (0 stable, 1 envelope)");
  // Outside Stable(legs) (its ccw apex is (-3/2, 0)).
  const std::string as_stable =
      R"({"v": ["0", "5/4", "1"], "kind": "ccw", "cor": ["-5/4", "0"], "source": "stable"})";
  expect(run_cert(certificate("legs", legs, "bottom", as_stable), legs), 3, "source stable");
  // A bound that fails at a leg: beta of the first facet turned around.
  expect(run_cert(certificate("legs", legs, "bottom", mutate(kLegs, R"(["5/8", "9/8"])", R"(["-5/8", "-9/8"])")), legs), 3,
         "facets[0] (normal (-1, 1, 1)): the bound fails at the support point");
  // A tree other than "0" on a support of points is malformed.
  expect(run_cert(certificate("legs", legs, "bottom", mutate(kLegs, R"("beta": ["-1/4", "2"], "tree": "0")",
                                                           R"("beta": ["-1/4", "2"], "tree": "10000")")),
               legs),
         2, "takes the tree \"0\"");
  // A legs certificate against the square: wrong case.
  expect(run_cert(certificate("legs", legs, "bottom", kLegs), bundled("square")), 4, "wrong case");
}

BOOST_AUTO_TEST_CASE(TheAnywhereBoundHoldsTheLeafOfTheRotationCenter) {
  const std::string bar = bar_case();
  expect(run_cert(certificate("bar", bar, "bottom", kBar), bar), 0,
         "certified region established for bar contact bottom: 1 direction (0 stable, 1 envelope)");
  // beta_x 33/16 -> 1/2: with b = (n1 + n2 c_x, n2 c_y - n0) = (-2, 1), R_B = 5/2 (the
  // corner (-9, 3/2)) and P = |n2| + |beta_x| + |beta_y|, K - R_B P - |b| is
  // 363/16 - (5/2)(33/8) - sqrt(5) > 0 before, 11/2 - (5/2)(41/16) - sqrt(5) < 0 after;
  // that leaf comes first in the tree.
  expect(run_cert(certificate("bar", bar, "bottom", mutate(kBar, R"(["33/16", "1/16"])", R"(["1/2", "1/16"])")), bar), 3,
         "facets[0] (normal (-1, 20, 2)): leaf 0, the box [-11, -9] x [-1/2, 3/2], meets the support region");
}

BOOST_AUTO_TEST_CASE(BrokenClaimsAreRefuted) {
  const std::string sq = bundled("square");
  // alpha above the true margin of the facet (-2, 1, 0) (about 0.27).
  expect(run_cert(square(mutate(kCcw, R"("normal": ["-2", "1", "0"], "alpha": "0")", R"("normal": ["-2", "1", "0"], "alpha": "1/2")")), sq),
         3, "directions[0]: facets[1] (normal (-2, 1, 0)): leaf");
  // A negative alpha.
  expect(run_cert(square(mutate(kCcw, R"("normal": ["2", "1", "0"], "alpha": "0")", R"("normal": ["2", "1", "0"], "alpha": "-1")")), sq),
         3, "alpha = -1 is negative");
  // A tree coarsened: the facet (1, 1, -1)'s whole root as one leaf.
  expect(run_cert(square(mutate(kCcw, "\"110000100001000010000\"", "\"0\"")), sq), 3,
         "facets[3] (normal (1, 1, -1)): leaf 0, the box [-1, 1] x [-1, 1]");
  // beta changed.
  expect(run_cert(square(mutate(kCcw, R"(["9/8", "1/4"])", R"(["0", "0"])")), sq), 3, "facets[0] (normal (-1, 1, 1)): leaf");
  // A facet of F missing.
  expect(run_cert(square(mutate(kCcw, R"({"normal": ["2", "1", "0"], "alpha": "0", "beta": ["-1/8", "-7/8"], "tree": "110000000"}, )", "")), sq),
         3, "the facet (2, 1, 0) of F has no certificate");
  // A normal that is not a positive multiple of its facet: negated (its bound fails, but
  // the cover is checked first), then scaled by 3 (a positive multiple: accepted).
  expect(run_cert(square(mutate(kCcw, R"("normal": ["2", "1", "0"])", R"("normal": ["-2", "-1", "0"])")), sq), 3,
         "the facet (2, 1, 0) of F has no certificate");
  // Scaling n by 3 scales h's facet term, not beta: that facet's tree still holds
  // (h3 = 3 n . g - beta . x >= h >= 0 where n . g >= 0; else checked).
  const Run scaled = run_cert(square(mutate(kCcw, R"("normal": ["2", "1", "0"])", R"("normal": ["6", "3", "0"])")), sq);
  BOOST_CHECK_MESSAGE(scaled.err.find("has no certificate") == std::string::npos, scaled.err);
  // A center inside Theorem 4's strip: ccw about (-1/2, 0), v = (0, 1/2, 1).
  expect(run_cert(square(mutate(mutate(kCcw, R"("v": ["1/2", "5/2", "1"])", R"("v": ["0", "1/2", "1"])"),
                             R"("cor": ["-5/2", "1/2"])", R"("cor": ["-1/2", "0"])")),
               sq),
         3, "is not outside Theorem 4's strip on the ccw side");
  // The right side for the other sense: kCcw's center with cw.
  expect(run_cert(square(mutate(mutate(kCcw, R"("v": ["1/2", "5/2", "1"], "kind": "ccw")",
                                    R"("v": ["-1/2", "-5/2", "-1"], "kind": "cw")"),
                             R"("cor": ["-5/2", "1/2"])", R"("cor": ["-5/2", "1/2"])")),
               sq),
         3, "is not outside Theorem 4's strip on the cw side");
  // Wrong kind, wrong cor, null cor for a rotation, a cor for a translation.
  expect(run_cert(square(mutate(kCcw, R"("kind": "ccw")", R"("kind": "cw")")), sq), 3, "makes it ccw");
  expect(run_cert(square(mutate(kCcw, R"("cor": ["-5/2", "1/2"])", R"("cor": ["-5/2", "1"])")), sq), 3,
         "the rotation center (-vy/w, vx/w) is (-5/2, 1/2)");
  expect(run_cert(square(mutate(kCcw, R"("cor": ["-5/2", "1/2"])", R"("cor": null)")), sq), 3, "cor is null");
  expect(run_cert(square(R"({"v": ["-1","2","0"], "kind": "translation", "cor": ["0", "0"], "source": "stable"})"), sq), 3,
         "cor must be null for a translation");
  expect(run_cert(square(R"({"v": ["0","0","0"], "kind": "translation", "cor": null, "source": "stable"})"), sq), 3,
         "the direction is zero");
  // An envelope for a translation.
  expect(run_cert(square(mutate(mutate(kCcw, R"("v": ["1/2", "5/2", "1"], "kind": "ccw")", R"("v": ["1/2", "5/2", "0"], "kind": "translation")"),
                             R"("cor": ["-5/2", "1/2"])", R"("cor": null)")),
               sq),
         3, "not a translation");
  // The root square not containing the support.
  expect(run_cert(square(mutate(kCcw, R"("root": ["-1", "-1", "2"])", R"("root": ["-1", "-1", "3/2"])")), sq), 3,
         "does not contain the support point (1, -1)");
}

BOOST_AUTO_TEST_CASE(MalformedDocumentsAreRejected) {
  const std::string sq = bundled("square");
  // Tree strings: a leaf dropped (truncated), trailing characters, a bad character.
  expect(run_cert(square(mutate(kCcw, "\"110000000\"", "\"11000000\"")), sq), 2, "the tree ends early");
  expect(run_cert(square(mutate(kCcw, "\"110000000\"", "\"1100000000\"")), sq), 2, "characters after the end of the tree");
  expect(run_cert(square(mutate(kCcw, "\"110000000\"", "\"110000020\"")), sq), 2, "is not '0' or '1'");
  expect(run_cert(square(mutate(kCcw, "\"110000000\"", "\"\"")), sq), 2, "the tree ends early");
  // Depth: a chain of 40 splits into the (low x, low y) corner refines the facet
  // (2, 1, 0)'s passing tree "110000000" (each finer box passes the same bound), and is
  // established; 41 splits are malformed.
  std::string chain40 = std::string(40, '1') + "0";
  for (int i = 0; i < 40; ++i) chain40 += "000";
  expect(run_cert(square(mutate(kCcw, "\"110000000\"", "\"" + chain40 + "\"")), sq), 0, "established");
  std::string chain41 = std::string(41, '1') + "0";
  for (int i = 0; i < 41; ++i) chain41 += "000";
  expect(run_cert(square(mutate(kCcw, "\"110000000\"", "\"" + chain41 + "\"")), sq), 2, "deeper than 40 levels");
  // Unknown fields at each level.
  expect(run_cert(mutate(square(kCcw), R"("grid": 200)", R"("grid": 200, "extra": 1)"), sq), 2, "extra: unknown field");
  expect(run_cert(square(mutate(kCcw, R"("source": "envelope")", R"("source": "envelope", "note": "x")")), sq), 2,
         "directions[0].note: unknown field");
  expect(run_cert(square(mutate(kCcw, R"("root": ["-1", "-1", "2"])", R"("root": ["-1", "-1", "2"], "x": 1)")), sq), 2,
         "directions[0].envelope.x: unknown field");
  expect(run_cert(square(mutate(kCcw, R"("tree": "110000000")", R"("tree": "110000000", "margin": "1")")), sq), 2,
         "directions[0].envelope.facets[2].margin: unknown field");
  expect(run_cert(square(R"({"v": ["0","3","1"], "kind": "ccw", "cor": ["-3","0"], "source": "stable", "envelope": {}})"), sq),
         2, "directions[0].envelope: unknown field");
  // Sources, kinds, numbers, the root.
  expect(run_cert(square(mutate(kCcw, R"("source": "envelope")", R"("source": "adversary")")), sq), 2,
         "expected \"stable\" or \"envelope\"");
  expect(run_cert(square(mutate(kCcw, R"("kind": "ccw")", R"("kind": "rotation")")), sq), 2, "expected \"ccw\", \"cw\"");
  expect(run_cert(square(mutate(kCcw, R"("alpha": "0", "beta": ["9/8", "1/4"])", R"("alpha": 0, "beta": ["9/8", "1/4"])")), sq),
         2, "directions[0].envelope.facets[0].alpha: expected a string");
  expect(run_cert(square(mutate(kCcw, R"(["9/8", "1/4"])", R"(["9/8", "1/4", "0"])")), sq), 2, "expected 2 numbers");
  expect(run_cert(square(mutate(kCcw, R"("root": ["-1", "-1", "2"])", R"("root": ["-1", "-1", "0"])")), sq), 2,
         "the side of the root square must be positive");
  expect(run_cert(square(mutate(kCcw, R"("source": "envelope", "envelope": {)", R"("source": "envelope", "envelopes": {)")), sq),
         2, "unknown field");
  expect(run_cert(mutate(square(kCcw), R"("contact": "bottom")", R"("contact": "side")"), sq), 2,
         "contact: \"side\" is not a contact of the case");
}

BOOST_AUTO_TEST_CASE(TheLeafLimitIsPerCertificate) {
  // A complete quadtree of depth 10 has 4^10 = 1,048,576 leaves: two of them are more
  // than 2,000,000 leaves (malformed, found while reading). Facet (2, 1, 0) of kCcw.
  std::string full = "0";
  for (int d = 0; d < 10; ++d) full = "1" + full + full + full + full;
  const std::string two = mutate(mutate(kCcw, "\"110000000\"", "\"" + full + "\""), "\"110000100001000010000\"",
                                 "\"" + full + "\"");
  expect(run_cert(square(two), bundled("square")), 2, "more than 2000000 leaves in the certificate");
  // One is within the limit (and refines a passing tree: established).
  expect(run_cert(square(mutate(kCcw, "\"110000000\"", "\"" + full + "\"")), bundled("square")), 0, "established");
}

// ---------------------------------------------------------------- soundness, sampled

namespace {

struct Box {
  long double x0, x1, y0, y1;
};

// The leaves of a preorder tree string over the root square, in order.
void leaves_of(const std::string& tree, std::size_t* pos, long double x0, long double y0, long double w,
               std::vector<Box>* out) {
  if (tree[(*pos)++] == '0') {
    out->push_back({x0, x0 + w, y0, y0 + w});
    return;
  }
  const long double h = w / 2;
  leaves_of(tree, pos, x0, y0, h, out);
  leaves_of(tree, pos, x0 + h, y0, h, out);
  leaves_of(tree, pos, x0, y0 + h, h, out);
  leaves_of(tree, pos, x0 + h, y0 + h, h, out);
}

std::string random_tree(std::mt19937_64& rng, int depth, int max_depth) {
  const bool split = depth < max_depth && rng() % 100 < static_cast<unsigned>(depth == 0 ? 95 : 60 - 8 * depth);
  if (!split) return "0";
  std::string t = "1";
  for (int k = 0; k < 4; ++k) t += random_tree(rng, depth + 1, max_depth);
  return t;
}

std::string q(long n, long d) { return "\"" + std::to_string(n) + (d == 1 ? "" : "/" + std::to_string(d)) + "\""; }

}  // namespace

// Random directions (both senses, centers outside Theorem 4's strip), a random facet
// (a facet of F scaled, or any normal: further facets only add claims), random alpha,
// beta and trees over random roots, as facets[0] of a certificate for the square; F's
// facets follow with bounds that may fail, so the checker's verdict on facets[0] is
// read from its message: every leaf before the first failing one (all, if the failure
// is in a later facet) was accepted. On every accepted leaf, h sampled densely in long
// double on the part of the leaf in the support square must be >= -1e-12.
BOOST_AUTO_TEST_CASE(AcceptedLeavesAreSoundBySampling) {
  const std::string case_text = pushcert::test::slurp(bundled("square"));
  const std::string fp = fingerprint_of(bundled("square"));
  std::mt19937_64 rng(20240601);
  const std::regex failed_leaf(R"(facets\[0\] \(normal \([^)]*\)\): leaf ([0-9]+),)");
  const long facets_of_f[4][3] = {{-1, 1, 1}, {-2, 1, 0}, {2, 1, 0}, {1, 1, -1}};
  std::size_t accepted_meeting = 0, rejected = 0, samples = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int s = rng() % 2 ? 1 : -1;
    // c: |c_x| = 1 + k/8 on the side of the sense, c_y in [-3, 3] (eighths).
    const long cxn = s * -(8 + 1 + static_cast<long>(rng() % 32)), cyn = static_cast<long>(rng() % 49) - 24;
    long n[3];
    if (rng() % 2) {
      const long k = 1 + static_cast<long>(rng() % 3);
      for (int i = 0; i < 3; ++i) n[i] = k * facets_of_f[trial % 4][i];
    } else {
      for (long& x : n) x = static_cast<long>(rng() % 7) - 3;
    }
    const long alpha = static_cast<long>(rng() % 5);  // sixteenths
    const long bxn = static_cast<long>(rng() % 25) - 12, byn = static_cast<long>(rng() % 25) - 12;  // eighths
    // Root: the support's square, or a larger one (quarters) that may hold c.
    long rx = -4, ry = -4, rs = 8;  // quarters
    if (rng() % 2) {
      rx = -4 - static_cast<long>(rng() % 16);
      ry = -4 - static_cast<long>(rng() % 8);
      rs = std::max(4 - rx, 4 - ry) + static_cast<long>(rng() % 8);
    }
    const std::string tree = random_tree(rng, 0, 6);
    // v = (c_y w, -c_x w, w) with w = s; c = (cxn/8, cyn/8).
    const std::string v = "[" + q(cyn * s, 8) + ", " + q(-cxn * s, 8) + ", " + q(s, 1) + "]";
    std::string facets = R"({"normal": [)" + q(n[0], 1) + ", " + q(n[1], 1) + ", " + q(n[2], 1) + R"(], "alpha": )" +
                         q(alpha, 16) + R"(, "beta": [)" + q(bxn, 8) + ", " + q(byn, 8) + R"(], "tree": ")" + tree + "\"}";
    for (const auto& f : facets_of_f)
      facets += R"(, {"normal": [)" + q(f[0], 1) + ", " + q(f[1], 1) + ", " + q(f[2], 1) +
                R"(], "alpha": "0", "beta": ["0", "0"], "tree": "0"})";
    const std::string cert =
        R"({"format": "pushcert-certificate-v1", "kind": "certified_region", "case": "square", "case_fingerprint": ")" +
        fp + R"(", "contact": "bottom", "directions": [{"v": )" + v + R"(, "kind": ")" + (s > 0 ? "ccw" : "cw") +
        R"(", "cor": [)" + q(cxn, 8) + ", " + q(cyn, 8) + R"(], "source": "envelope", "envelope": {"root": [)" +
        q(rx, 4) + ", " + q(ry, 4) + ", " + q(rs, 4) + R"(], "facets": [)" + facets + "]}}]}";
    std::string line;
    const int code = check::verdict_of_texts("cert.json", cert, "square.json", case_text, &line);
    BOOST_REQUIRE_MESSAGE(code == 0 || code == 3, "trial " << trial << ": exit " << code << ": " << line);
    std::vector<Box> leaves;
    std::size_t pos = 0;
    leaves_of(tree, &pos, rx / 4.0L, ry / 4.0L, rs / 4.0L, &leaves);
    std::size_t accepted = leaves.size();
    std::smatch m;
    if (std::regex_search(line, m, failed_leaf)) {
      accepted = std::stoul(m[1]);
      ++rejected;
    } else {
      BOOST_REQUIRE_MESSAGE(code == 0 || line.find("facets[0]") == std::string::npos,
                            "trial " << trial << ": facets[0] failed otherwise: " << line);
      BOOST_REQUIRE_MESSAGE(code == 0 || line.find(": facets[") != std::string::npos,
                            "trial " << trial << ": unexpected refutation: " << line);
    }
    const long double cx = cxn / 8.0L, cy = cyn / 8.0L, a = alpha / 16.0L, bx = bxn / 8.0L, by = byn / 8.0L;
    for (std::size_t k = 0; k < accepted; ++k) {
      const Box& b = leaves[k];
      if (b.x1 < -1 || b.x0 > 1 || b.y1 < -1 || b.y0 > 1) continue;  // misses the support square
      ++accepted_meeting;
      const int grid = 24;
      for (int i = 0; i <= grid; ++i)
        for (int j = 0; j <= grid; ++j) {
          const long double x = std::clamp(b.x0 + (b.x1 - b.x0) * i / grid, -1.0L, 1.0L);
          const long double y = std::clamp(b.y0 + (b.y1 - b.y0) * j / grid, -1.0L, 1.0L);
          const long double dx = x - cx, dy = y - cy, rho = std::sqrt(dx * dx + dy * dy);
          // g(x) = (s perp(e), s x . e), e = (x - c) / rho.
          const long double ex = dx / rho, ey = dy / rho;
          const long double ng = s * (n[0] * -ey + n[1] * ex) + s * n[2] * (x * ex + y * ey);
          const long double h = ng - a - bx * x - by * y;
          ++samples;
          BOOST_REQUIRE_MESSAGE(h >= -1e-12L, "trial " << trial << ": leaf " << k << " [" << b.x0 << ", " << b.x1
                                                        << "] x [" << b.y0 << ", " << b.y1 << "] accepted, but h("
                                                        << x << ", " << y << ") = " << h << "; " << line);
        }
    }
  }
  BOOST_TEST_MESSAGE(accepted_meeting << " accepted leaves meeting the support, " << samples << " samples, " << rejected
                                      << " trials with a rejected leaf of facets[0]");
  BOOST_CHECK_GT(accepted_meeting, 300u);
  BOOST_CHECK_GT(rejected, 50u);
}
