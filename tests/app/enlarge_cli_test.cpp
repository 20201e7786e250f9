#define BOOST_TEST_MODULE enlarge_cli
#include <boost/test/unit_test.hpp>

// The certified region as a user gets it: pushcert enlarge's summary, --json and files,
// its certificate re-checked by pushcert-check, mutants of real certificates rejected
// (a direction the adversary refutes given a certificate it does not have, a raised
// alpha, a changed beta, a facet dropped, a coarsened cover), bad input, and
// --directions certified for certify (its certificates carry the regions and the
// checker rejects tampered ones), plan and design.

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/process.h"

namespace fs = std::filesystem;

namespace {

using pushcert::test::Run;

fs::path scratch() { return pushcert::test::scratch("pushcert_enlarge_cli_test"); }
Run run(const std::string& args) { return pushcert::test::run(PUSHCERT_BINARY, args, scratch()); }
Run check(const fs::path& cert, const std::string& case_file) {
  return pushcert::test::run(PUSHCERT_CHECK_BINARY, cert.string() + " " + case_file, scratch());
}
const std::string kCases = PUSHCERT_CASES_DIR;
const std::string kSquare = kCases + "/square.json";
const std::string kSmallRegion = " --grid 40 --samples 2000";
const std::string kSmall = kSmallRegion + " --translations 36";

nlohmann::ordered_json read(const fs::path& p) { return nlohmann::ordered_json::parse(pushcert::test::slurp(p)); }
fs::path write(const std::string& name, const nlohmann::ordered_json& doc) {
  const fs::path p = scratch() / name;
  std::ofstream(p) << doc.dump(1) << "\n";
  return p;
}

// The region of the square's bottom contact, written once.
const fs::path& square_region() {
  static const fs::path dir = [] {
    const fs::path d = scratch() / "square";
    const Run r = run("enlarge " + kSquare + " --contact bottom" + kSmall + " -o " + d.string());
    BOOST_REQUIRE_MESSAGE(r.code == 0, r.err);
    return d;
  }();
  return dir;
}

// The index of the first envelope direction of a region certificate.
std::size_t first_envelope(const nlohmann::ordered_json& cert) {
  for (std::size_t i = 0; i < cert["directions"].size(); ++i)
    if (cert["directions"][i]["source"] == "envelope") return i;
  BOOST_FAIL("no envelope direction");
  return 0;
}

}  // namespace

BOOST_AUTO_TEST_CASE(JsonListsTheExtremeDirectionsAndTheCounts) {
  const Run r = run("enlarge " + kSquare + " --contact bottom" + kSmall + " --json");
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  BOOST_TEST(doc["contact"] == "bottom");
  const nlohmann::json& counts = doc["counts"];
  for (const char* k : {"stable", "certified", "refuted", "undecided"}) BOOST_TEST(counts.contains(k));
  // Stable's cone is inside the region, which is strictly larger on the square.
  BOOST_TEST(counts["certified"].get<long>() > counts["stable"].get<long>());
  BOOST_TEST(counts["certified"].get<long>() + counts["strip"].get<long>() + counts["undecided"].get<long>() +
                 counts["refuted"].get<long>() ==
             counts["directions"].get<long>());
  BOOST_TEST(doc["share_certified"].get<double>() >= 0.95);
  bool stable_translation = false, envelope = false;
  for (const auto& d : doc["directions"]) {
    BOOST_TEST(d["v"].size() == 3u);
    BOOST_TEST(d["v"][0].is_string());
    if (d["kind"] == "translation") {
      BOOST_TEST(d["cor"].is_null());
      stable_translation = stable_translation || d["source"] == "stable";
    } else {
      BOOST_TEST(d["cor"].size() == 2u);
    }
    envelope = envelope || d["source"] == "envelope";
  }
  // The friction-cone edges (-1, 2, 0) and (1, 2, 0) stay extreme; rotations beyond
  // Stable's apexes carry envelope certificates.
  BOOST_TEST(stable_translation);
  BOOST_TEST(envelope);
  BOOST_TEST(!doc.contains("ccw_rows"));
}

BOOST_AUTO_TEST_CASE(FilesAreWrittenAndTheCheckerEstablishesTheRegion) {
  const fs::path& d = square_region();
  for (const char* f : {"region.json", "enlarge.json", "enlarge.svg"}) BOOST_TEST(fs::exists(d / f), f);
  const Run c = check(d / "region.json", kSquare);
  BOOST_TEST(c.code == 0, c.err);
  BOOST_TEST(c.out.find("certified region established") != std::string::npos);
  const nlohmann::ordered_json summary = read(d / "enlarge.json");
  BOOST_TEST(summary["ccw_rows"].size() == 40u);
  const std::string svg = pushcert::test::slurp(d / "enlarge.svg");
  BOOST_TEST(svg.find("<svg") == 0u);
  BOOST_TEST(svg.find("Certified region: square, contact bottom") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(MutantsOfARealCertificateAreRejected) {
  const nlohmann::ordered_json cert = read(square_region() / "region.json");
  const std::size_t e = first_envelope(cert);
  auto expect = [&](const std::string& name, const nlohmann::ordered_json& mutant, int code) {
    const Run r = check(write(name + ".json", mutant), kSquare);
    BOOST_TEST(r.code == code, name << ": exit " << r.code << ": " << r.err << r.out);
  };
  {
    // A direction the adversary refutes (the ccw rotation about (-3/2, 0), docs/adversary.md)
    // given another direction's certificate: no certificate holds there.
    nlohmann::ordered_json m = cert;
    m["directions"][e]["v"] = {"0", "3/2", "1"};
    m["directions"][e]["kind"] = "ccw";
    m["directions"][e]["cor"] = {"-3/2", "0"};
    expect("refuted_direction", m, 3);
  }
  {
    nlohmann::ordered_json m = cert;
    m["directions"][e]["envelope"]["facets"][0]["alpha"] = "1000";
    expect("alpha_raised", m, 3);
  }
  {
    nlohmann::ordered_json m = cert;
    m["directions"][e]["envelope"]["facets"][1]["beta"] = {"1000", "-1000"};
    expect("beta_changed", m, 3);
  }
  {
    nlohmann::ordered_json m = cert;
    m["directions"][e]["envelope"]["facets"].erase(0);
    expect("facet_dropped", m, 3);
  }
  {
    // The whole cover one leaf: the bound over the root square fails.
    nlohmann::ordered_json m = cert;
    for (auto& f : m["directions"][e]["envelope"]["facets"]) f["tree"] = "0";
    expect("cover_coarsened", m, 3);
  }
  {
    nlohmann::ordered_json m = cert;
    std::string t = m["directions"][e]["envelope"]["facets"][0]["tree"];
    t.pop_back();
    m["directions"][e]["envelope"]["facets"][0]["tree"] = t;
    expect("tree_truncated", m, 2);
  }
  expect("unchanged", cert, 0);
}

BOOST_AUTO_TEST_CASE(BadInputIsRejectedWithNothingWritten) {
  const fs::path out = scratch() / "bad";
  Run r = run("enlarge " + kSquare + " --contact nowhere -o " + out.string());
  BOOST_TEST(r.code == 2);
  BOOST_TEST(r.err.find("nowhere") != std::string::npos, r.err);
  r = run("enlarge " + kSquare + " --contact bottom --grid 0 -o " + out.string());
  BOOST_TEST(r.code == 2);
  BOOST_TEST(r.err.find("--grid") != std::string::npos, r.err);
  r = run("enlarge " + kSquare + " -o " + out.string());
  BOOST_TEST(r.code == 2);
  BOOST_TEST(r.err.find("--contact") != std::string::npos, r.err);
  BOOST_TEST(!fs::exists(out));
}

BOOST_AUTO_TEST_CASE(CertifyOverCertifiedRegionsWritesCertificatesTheCheckerAccepts) {
  const fs::path out = scratch() / "certify";
  const Run r = run("certify " + kSquare + " --directions certified" + kSmallRegion + " -o " + out.string());
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  BOOST_TEST(r.out.find("over certified regions") != std::string::npos);
  const nlohmann::ordered_json cert = read(out / "bottom+top.cert.json");
  BOOST_TEST(cert["direction_set"] == "certified");
  BOOST_TEST(cert["claims"]["stlc"] == true);
  BOOST_TEST(cert["regions"].contains("bottom"));
  BOOST_TEST(cert["regions"].contains("top"));
  BOOST_TEST(check(out / "bottom+top.cert.json", kSquare).code == 0);
  const nlohmann::ordered_json single = read(out / "bottom.cert.json");
  BOOST_TEST(single["claims"]["stlc"] == false);
  BOOST_TEST(check(out / "bottom.cert.json", kSquare).code == 0);
  // Tampered: a region dropped, a direction not of the region, a bound that a region
  // direction violates.
  {
    nlohmann::ordered_json m = cert;
    m["regions"].erase("top");
    BOOST_TEST(check(write("no_region.json", m), kSquare).code == 3);
  }
  {
    nlohmann::ordered_json m = cert;
    m["controllability"]["v1"]["v"] = {"0", "1", "1"};
    BOOST_TEST(check(write("not_a_region_direction.json", m), kSquare).code == 3);
  }
  {
    nlohmann::ordered_json m = single;
    BOOST_TEST_REQUIRE(m["stlc"].contains("bounds"));
    m["stlc"]["bounds"][0]["normal"] = {"1", "0", "0"};
    m["stlc"]["normals"][0] = {"1", "0", "0"};
    BOOST_TEST(check(write("bad_bound.json", m), kSquare).code == 3);
  }
  {
    // A Stable certificate's multipliers are not allowed over certified regions.
    nlohmann::ordered_json m = single;
    m["stlc"]["bounds"][0]["multipliers"] = nlohmann::ordered_json::object();
    BOOST_TEST(check(write("multipliers.json", m), kSquare).code == 2);
  }
  const Run j = run("certify " + kSquare + " --directions certified" + kSmallRegion + " --json");
  BOOST_TEST_REQUIRE(j.code == 0, j.err);
  const nlohmann::json doc = nlohmann::json::parse(j.out);
  BOOST_TEST(doc["directions"] == "certified");
  BOOST_TEST(doc["regions"]["bottom"]["counts"]["certified"].get<long>() >
             doc["regions"]["bottom"]["counts"]["stable"].get<long>());
}

BOOST_AUTO_TEST_CASE(PlanAndDesignOverCertifiedRegions) {
  for (const char* scene : {"fig13", "fig15"}) {
    const Run r = run("plan " + kCases + "/scenes/" + scene + ".json --json --directions certified" + kSmallRegion);
    BOOST_TEST_REQUIRE(r.code == 0, r.err);
    const nlohmann::json doc = nlohmann::json::parse(r.out);
    BOOST_TEST(doc["directions"] == "certified");
    BOOST_TEST(doc["status"] == "found");
    BOOST_TEST(doc["verified"] == true);
  }
  const Run d = run("design " + kSquare + " --json --bits 4 --directions certified" + kSmallRegion);
  BOOST_TEST_REQUIRE(d.code == 0, d.err);
  const nlohmann::json doc = nlohmann::json::parse(d.out);
  BOOST_TEST(doc["directions"] == "certified");
  BOOST_TEST(doc["stlc_size"] == 2);
  // The COF margin is computed over the certified regions (Stable's COF-robust
  // directions and the certified ones whose certificates hold that far): never below
  // Stable's own, which it contains.
  BOOST_TEST_REQUIRE(doc["stlc"][0]["cof_margin"].is_string());
  const Run s = run("design " + kSquare + " --json --bits 4");
  BOOST_TEST_REQUIRE(s.code == 0, s.err);
  const nlohmann::json stable_doc = nlohmann::json::parse(s.out);
  auto value = [](const nlohmann::json& v) {
    const std::string t = v.get<std::string>();
    const auto slash = t.find('/');
    return slash == std::string::npos ? std::stod(t) : std::stod(t.substr(0, slash)) / std::stod(t.substr(slash + 1));
  };
  BOOST_TEST(value(doc["stlc"][0]["cof_margin"]) >= value(stable_doc["stlc"][0]["cof_margin"]));
  // The default (boundary) regions too.
  const Run b = run("design " + kSquare + " --json --bits 4 --directions certified");
  BOOST_TEST_REQUIRE(b.code == 0, b.err);
  BOOST_TEST(nlohmann::json::parse(b.out)["stlc"][0]["cof_margin"].is_string());
  BOOST_TEST(run("design " + kSquare + " --directions sideways").code == 2);
  BOOST_TEST(run("plan " + kCases + "/scenes/fig13.json --directions sideways").code == 2);
  BOOST_TEST(run("certify " + kSquare + " --directions sideways").code == 2);
}

BOOST_AUTO_TEST_CASE(TheDefaultRegionIsTheBoundaryMethodsWithAtMostTwelveDirections) {
  const fs::path dir = scratch() / "boundary";
  const Run r = run("enlarge " + kSquare + " --contact bottom --json -o " + dir.string());
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  BOOST_TEST(doc["method"] == "boundary");
  BOOST_TEST(doc["directions"].size() <= 12u);
  BOOST_TEST(doc["extreme_found"].get<long>() >= static_cast<long>(doc["directions"].size()));
  BOOST_TEST(doc["area_kept"].get<double>() >= 0.95);
  // The chosen envelope directions carry alpha > 0 where the cover allows: on the
  // square, at least one facet of some direction.
  const nlohmann::ordered_json cert = read(dir / "region.json");
  BOOST_TEST(cert["grid"] == 0);
  bool positive_alpha = false;
  for (const auto& d : cert["directions"])
    if (d.contains("envelope"))
      for (const auto& f : d["envelope"]["facets"]) positive_alpha = positive_alpha || f["alpha"] != "0";
  BOOST_TEST(positive_alpha);
  BOOST_TEST(check(dir / "region.json", kSquare).code == 0);
  // Negative control: a facet's alpha raised far beyond its margin is refuted (exit 3).
  nlohmann::ordered_json raised = cert;
  const std::size_t e = first_envelope(raised);
  raised["directions"][e]["envelope"]["facets"][0]["alpha"] = "1000";
  BOOST_TEST(check(write("boundary_raised_alpha.json", raised), kSquare).code == 3);
  // --max-directions, and --reference-map's comparison.
  const Run few = run("enlarge " + kSquare + " --contact bottom --json --max-directions 5");
  BOOST_TEST_REQUIRE(few.code == 0, few.err);
  BOOST_TEST(nlohmann::json::parse(few.out)["directions"].size() <= 5u);
  const Run ref = run("enlarge " + kSquare + " --contact bottom --json --reference-map --grid 40 --samples 2000");
  BOOST_TEST_REQUIRE(ref.code == 0, ref.err);
  const nlohmann::json rd = nlohmann::json::parse(ref.out);
  BOOST_TEST(rd["method"] == "boundary");
  BOOST_TEST(rd["reference_map"]["region_found"]["share"].get<double>() >= 0.9);
  BOOST_TEST(rd["reference_map"]["region"]["refuted_inside"] == 0);
  // Bad input: an unknown method, --reference-map with --method map.
  BOOST_TEST(run("enlarge " + kSquare + " --contact bottom --method grid").code == 2);
  BOOST_TEST(run("enlarge " + kSquare + " --contact bottom --method map --reference-map").code == 2);
}
