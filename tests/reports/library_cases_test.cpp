#define BOOST_TEST_MODULE library_cases
#include <boost/test/unit_test.hpp>

// The bundled part library cases/library/: every part says what it shows ("comment")
// and carries verdicts derived by hand from the paper (Theorems 5-7, Props. 1, 4, 6)
// for chosen contact sets ("expected": {"contacts": {id: {"pure_force": ...}},
// "sets": [{"contacts": [...], "controllable": b, "stlc": b}]}). This test runs Stable
// and certify_set on each part and compares.

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/controllability/controllability.h"
#include "analysis/stable_analysis.h"
#include "geometry/composite_friction_cone.h"
#include "reports/case_reader.h"
#include "reports/json_document.h"
#include "tests/support/process.h"

using namespace pushcert;
namespace fs = std::filesystem;

namespace {

const fs::path kLibrary = fs::path(PUSHCERT_CASES_DIR) / "library";

std::vector<fs::path> library_files() { return pushcert::test::json_files(kLibrary); }
using pushcert::test::slurp;

// Index of the contact `id` in c.contacts, or c.contacts.size() if there is none.
std::size_t index_of(const Case& c, const std::string& id) {
  for (std::size_t i = 0; i < c.contacts.size(); ++i)
    if (c.contacts[i].id == id) return i;
  return c.contacts.size();
}

std::string set_text(const JsonNode& ids) {
  std::string s;
  for (const JsonNode& id : ids.items) s += (s.empty() ? "" : ",") + id.text;
  return "{" + s + "}";
}

struct Tally {
  std::size_t parts = 0;
  std::size_t stlc = 0;                  // expected sets that are STLC
  std::size_t controllable_only = 0;     // controllable, not STLC
  std::size_t not_controllable = 0;
};

// Checks one part and counts its expected verdicts.
void check_part(const fs::path& file, Tally& tally) {
  const JsonNode doc = parse_json_document(slurp(file));
  BOOST_REQUIRE(doc.type == JsonNode::Type::kObject);
  const JsonNode* comment = doc.find("comment");
  BOOST_TEST((comment && comment->type == JsonNode::Type::kString && !comment->text.empty()));

  std::optional<Case> read;
  try {
    read.emplace(read_case_file(file.string()));
  } catch (const CaseError& e) {
    BOOST_FAIL("read_case_file: " << e.what());
  }
  const Case& c = *read;
  BOOST_TEST(!c.comment.empty());
  const std::vector<ContactStable> results = analyze_stable(c);
  BOOST_REQUIRE_EQUAL(results.size(), c.contacts.size());

  const JsonNode* expected = doc.find("expected");
  BOOST_REQUIRE(expected);
  BOOST_REQUIRE(expected->type == JsonNode::Type::kObject);
  ++tally.parts;

  if (const JsonNode* contacts = expected->find("contacts")) {
    BOOST_REQUIRE(contacts->type == JsonNode::Type::kObject);
    for (const auto& [id, facts] : contacts->members) {
      BOOST_TEST_CONTEXT("contact " << id) {
        const std::size_t i = index_of(c, id);
        BOOST_REQUIRE(i < c.contacts.size());
        if (const JsonNode* pf = facts.find("pure_force"))
          BOOST_TEST(std::string(to_string(results[i].pure_force)) == pf->text);
      }
    }
  }

  const JsonNode* sets = expected->find("sets");
  BOOST_REQUIRE(sets);
  BOOST_REQUIRE(sets->type == JsonNode::Type::kArray);
  BOOST_TEST(!sets->items.empty());
  for (const JsonNode& set : sets->items) {
    const JsonNode* ids = set.find("contacts");
    const JsonNode* controllable = set.find("controllable");
    const JsonNode* stlc = set.find("stlc");
    BOOST_REQUIRE((ids && controllable && stlc));
    BOOST_REQUIRE(controllable->type == JsonNode::Type::kBool);
    BOOST_REQUIRE(stlc->type == JsonNode::Type::kBool);
    BOOST_TEST_CONTEXT("set " << set_text(*ids)) {
      std::vector<std::size_t> indices;
      for (const JsonNode& id : ids->items) {
        const std::size_t i = index_of(c, id.text);
        BOOST_REQUIRE(i < c.contacts.size());
        indices.push_back(i);
      }
      BOOST_REQUIRE(!indices.empty());
      const SetVerdicts v = certify_set(c, results, indices);
      BOOST_TEST(v.controllable == controllable->boolean);
      BOOST_TEST(v.stlc == stlc->boolean);
    }
    if (stlc->boolean)
      ++tally.stlc;
    else if (controllable->boolean)
      ++tally.controllable_only;
    else
      ++tally.not_controllable;
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(EveryLibraryPartGivesItsHandDerivedVerdicts) {
  const std::vector<fs::path> files = library_files();
  Tally tally;
  for (const fs::path& file : files) {
    BOOST_TEST_CONTEXT("part " << file.filename().string()) { check_part(file, tally); }
  }
  BOOST_TEST(files.size() >= 20u);
  BOOST_TEST(tally.parts == files.size());
  BOOST_TEST(tally.stlc >= 1u);
  BOOST_TEST(tally.controllable_only >= 1u);
  BOOST_TEST(tally.not_controllable >= 1u);
}

BOOST_AUTO_TEST_CASE(TheLibraryCoversEachKindOfVerdictInSomePart) {
  // At least one part each with an STLC set, a controllable-not-STLC set and a set
  // that is not controllable (counted per part, not per set).
  std::size_t with_stlc = 0, with_controllable_only = 0, with_not_controllable = 0;
  for (const fs::path& file : library_files()) {
    const JsonNode doc = parse_json_document(slurp(file));
    const JsonNode* expected = doc.find("expected");
    if (!expected || expected->type != JsonNode::Type::kObject) continue;
    const JsonNode* sets = expected->find("sets");
    if (!sets) continue;
    bool s = false, co = false, nc = false;
    for (const JsonNode& set : sets->items) {
      const JsonNode* controllable = set.find("controllable");
      const JsonNode* stlc = set.find("stlc");
      if (!controllable || !stlc) continue;
      if (stlc->boolean) s = true;
      else if (controllable->boolean) co = true;
      else nc = true;
    }
    with_stlc += s;
    with_controllable_only += co;
    with_not_controllable += nc;
  }
  BOOST_TEST(with_stlc >= 1u);
  BOOST_TEST(with_controllable_only >= 1u);
  BOOST_TEST(with_not_controllable >= 1u);
}
