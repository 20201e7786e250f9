#define BOOST_TEST_MODULE bundled_cases
#include <boost/test/unit_test.hpp>

// Every case in cases/ carries what it shows ("comment") and its expected Stable
// results ("expected", derived by hand in each comment and in docs/stable.md). This
// test runs each case and compares.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "analysis/controllability/point_contact.h"
#include "analysis/stable_analysis.h"
#include "reports/case_reader.h"
#include "reports/json_document.h"
#include "reports/stable_json.h"
#include "tests/support/process.h"

using namespace pushcert;
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> case_files() { return pushcert::test::json_files(PUSHCERT_CASES_DIR); }
using pushcert::test::slurp;

using Ray = std::vector<std::string>;

std::set<Ray> expected_rays(const JsonNode& list) {
  std::set<Ray> rays;
  for (const JsonNode& r : list.items) {
    Ray ray;
    for (const JsonNode& x : r.items) ray.push_back(x.text);
    rays.insert(ray);
  }
  return rays;
}

Ray text(const Vec3& v) { return {to_string(v.x), to_string(v.y), to_string(v.z)}; }

}  // namespace

BOOST_AUTO_TEST_CASE(ThereAreAtLeastEightBundledCases) { BOOST_TEST(case_files().size() >= 8u); }

BOOST_AUTO_TEST_CASE(EveryBundledCaseGivesItsExpectedStableResults) {
  for (const fs::path& file : case_files()) {
    BOOST_TEST_CONTEXT("case " << file.filename().string()) {
      const JsonNode doc = parse_json_document(slurp(file));
      const JsonNode* comment = doc.find("comment");
      BOOST_TEST((comment && !comment->text.empty()));
      const JsonNode* expected = doc.find("expected");
      BOOST_REQUIRE(expected);
      const Case c = read_case_file(file.string());
      const std::vector<ContactStable> results = analyze_stable(c);
      for (std::size_t i = 0; i < c.contacts.size(); ++i) {
        BOOST_TEST_CONTEXT("contact " << c.contacts[i].id) {
          const JsonNode* e = expected->find(c.contacts[i].id);
          BOOST_REQUIRE(e);  // every contact has an expectation
          const ContactStable& r = results[i];
          BOOST_TEST(to_string(r.pure_force) == e->find("pure_force")->text);
          if (const JsonNode* rays = e->find("extremal_directions")) {
            std::set<Ray> got;
            for (const Vec3& v : r.region->cone.rays()) got.insert(text(v));
            BOOST_TEST((got == expected_rays(*rays)));
          }
          if (const JsonNode* rays = e->find("translations")) {
            std::set<Ray> got;
            for (const Vec3& v : r.region->cone.rays())
              if (sign(v.z) == 0) got.insert(text(v));
            BOOST_TEST((got == expected_rays(*rays)));
          }
          if (const JsonNode* empty = e->find("empty")) BOOST_TEST(r.region->empty() == empty->boolean);
          if (const JsonNode* point = e->find("point")) {  // point pushing, Section 3.2
            const PointSetVerdicts pv = certify_point_set(c, {i});
            BOOST_TEST(pv.controllable == point->find("controllable")->boolean);
            const JsonNode* stlc = point->find("stlc");
            if (stlc->type == JsonNode::Type::kNull)
              BOOST_TEST(!pv.stlc.has_value());
            else
              BOOST_TEST((pv.stlc == std::optional<bool>(stlc->boolean)));
          }
        }
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(TheJsonOutputIsByteIdenticalAcrossRuns) {
  for (const fs::path& file : case_files()) {
    const Case c1 = read_case_file(file.string());
    const Case c2 = read_case_file(file.string());
    BOOST_TEST(format_json(stable_json(c1, analyze_stable(c1))) ==
               format_json(stable_json(c2, analyze_stable(c2))));
  }
}
