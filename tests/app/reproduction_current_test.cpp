// docs/reproduction/ is the report `pushcert reproduce` writes from main: the test
// reruns every item and checks that the committed report has the same items, claims,
// sections and statuses. When it fails, regenerate the report:
//   build/pushcert reproduce -o docs/reproduction
#define BOOST_TEST_MODULE reproduction_current
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/process.h"

using namespace pushcert::test;

BOOST_AUTO_TEST_CASE(TheCommittedReportIsCurrent) {
  const std::filesystem::path docs = std::filesystem::path(PUSHCERT_SOURCE_DIR) / "docs" / "reproduction";
  const nlohmann::json committed = nlohmann::json::parse(slurp(docs / "report.json"));
  const auto dir = scratch("reproduction_current");
  const Run r = run(PUSHCERT_BINARY, "reproduce --json", dir);
  BOOST_TEST_REQUIRE((r.code == 0 || r.code == 1), r.err);
  const nlohmann::json now = nlohmann::json::parse(r.out);
  BOOST_TEST(committed["seed"] == now["seed"]);
  BOOST_TEST_REQUIRE(committed["items"].size() == now["items"].size());
  for (std::size_t i = 0; i < now["items"].size(); ++i) {
    const nlohmann::json& a = committed["items"][i];
    const nlohmann::json& b = now["items"][i];
    BOOST_TEST(a["id"] == b["id"]);
    BOOST_TEST(a["claim"] == b["claim"], b["id"]);
    BOOST_TEST(a["section"] == b["section"], b["id"]);
    BOOST_TEST(a["status"] == b["status"], b["id"] << ": now " << b["status"] << " (" << b["detail"] << ")");
  }
  // The three forms and the figures they link are all there.
  BOOST_TEST(slurp(docs / "report.html").find("<svg") != std::string::npos);
  const std::string md = slurp(docs / "report.md");
  for (const auto& item : now["items"])
    BOOST_TEST(md.find("## " + item["id"].get<std::string>() + "\n") != std::string::npos, item["id"]);
  std::size_t pos = 0;
  while ((pos = md.find("](figures/", pos)) != std::string::npos) {
    const std::size_t end = md.find(')', pos);
    const std::string file = md.substr(pos + 2, end - pos - 2);
    BOOST_TEST(std::filesystem::exists(docs / file), file);
    pos = end;
  }
}
