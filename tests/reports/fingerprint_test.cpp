#define BOOST_TEST_MODULE fingerprint
#include <boost/test/unit_test.hpp>

#include "reports/case_reader.h"
#include "reports/sha256.h"

#include <random>
#include <string>
#include <vector>

using namespace pushcert;

BOOST_AUTO_TEST_CASE(Sha256MatchesTheFips180VectorsOnEveryEngine) {
  const std::vector<Sha256Engine> engines = sha256_engines();
  BOOST_TEST_MESSAGE("SHA-256 engines here: " << engines.size() << (engines.size() > 1 ? " (SHA extensions)" : ""));
  for (Sha256Engine e : engines) {
    BOOST_TEST(sha256_hex("abc", e) == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    BOOST_TEST(sha256_hex("", e) == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    BOOST_TEST(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq", e) ==
               "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    BOOST_TEST(sha256_hex(std::string(1000000, 'a'), e) ==
               "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  }
  BOOST_TEST(sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

// Seeded random texts of every length around the block size and the padding's limits,
// and longer: every engine gives the portable engine's digest.
BOOST_AUTO_TEST_CASE(EveryEngineGivesThePortableDigest) {
  std::mt19937 rng(20261222);
  std::vector<std::size_t> lengths;
  for (std::size_t n = 0; n <= 200; ++n) lengths.push_back(n);
  for (int k = 0; k < 40; ++k) lengths.push_back(std::uniform_int_distribution<std::size_t>(200, 100000)(rng));
  for (std::size_t n : lengths) {
    std::string text(n, '\0');
    for (char& ch : text) ch = static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng));
    const std::string portable = sha256_hex(text, Sha256Engine::kPortable);
    for (Sha256Engine e : sha256_engines()) BOOST_TEST(sha256_hex(text, e) == portable, n << " bytes");
  }
}

BOOST_AUTO_TEST_CASE(TheCanonicalCaseFollowsDocsCertificatesMd) {
  const Case c = read_case(R"({"name": "square", "comment": "ignored", "slider": {"vertices": [[-1,-1],[1,-1],[1,1],[-1,1]]},
      "mu": "0.5", "contacts": [{"id": "bottom", "type": "line", "edge": 0}, {"id": "top", "type": "line", "edge": 2}]})");
  BOOST_TEST(c.canonical ==
             "pushcert-case-v1\nname 737175617265\nmu 1/2\nvertices 4 -1 -1 1 -1 1 1 -1 1\ncof default\n"
             "support default\ncontact 626f74746f6d line edge 0\ncontact 746f70 line edge 2\n");
  // sha256sum of that text, computed outside pushcert.
  BOOST_TEST(c.fingerprint == "dfe494f526dae55e4accd9a8734d139129001e92057513931ae90d8bfc2d590e");
}

BOOST_AUTO_TEST_CASE(EquivalentSpellingsShareAFingerprintAndChangesDoNot) {
  const std::string base = R"({"name": "t", "slider": {"vertices": [[0,0],[2,0],[2,1],[0,1]], "center_of_friction": [1, "0.5"],
      "support": {"points": [["1/2","1/4"], ["3/2", "1/4"], [1, "0.75"]]}}, "mu": 1,
      "contacts": [{"id": "b", "type": "line", "from": [0, 0], "to": [2, 0]}, {"id": "p", "type": "point", "at": [2, "1/2"]}]})";
  const Case a = read_case(base);
  BOOST_TEST(a.canonical.find("cof 1 1/2\n") != std::string::npos);
  BOOST_TEST(a.canonical.find("support points 3 1/2 1/4 3/2 1/4 1 3/4\n") != std::string::npos);
  BOOST_TEST(a.canonical.find("contact 62 line segment 0 0 2 0\n") != std::string::npos);
  BOOST_TEST(a.canonical.find("contact 70 point 2 1/2\n") != std::string::npos);
  std::string respelled = base;
  respelled.replace(respelled.find("\"0.5\""), 5, "\"2/4\"");
  BOOST_TEST(read_case(respelled).fingerprint == a.fingerprint);
  std::string changed = base;
  changed.replace(changed.find("\"mu\": 1"), 7, "\"mu\": 2");
  BOOST_TEST(read_case(changed).fingerprint != a.fingerprint);
}
