#define BOOST_TEST_MODULE format_json
#include <boost/test/unit_test.hpp>

#include <nlohmann/json.hpp>

#include <random>
#include <string>

#include "reports/stable_json.h"

// format_json's layout, against the rules written out plainly here: objects and arrays
// holding containers one member a line, indented by two; arrays of scalars on one line;
// every scalar, key and empty container exactly as nlohmann's dump() writes it.

namespace {

using nlohmann::ordered_json;

bool scalar_array(const ordered_json& j) {
  for (const auto& e : j)
    if (e.is_structured()) return false;
  return true;
}

std::string reference(const ordered_json& j, int indent) {
  const std::string pad(static_cast<std::size_t>(indent + 2), ' '), here(static_cast<std::size_t>(indent), ' ');
  std::string out;
  if (j.is_object() && !j.empty()) {
    out = "{\n";
    std::size_t k = 0;
    for (const auto& item : j.items())
      out += pad + ordered_json(item.key()).dump() + ": " + reference(item.value(), indent + 2) +
             (++k < j.size() ? ",\n" : "\n");
    return out + here + "}";
  }
  if (j.is_array() && !j.empty() && !scalar_array(j)) {
    out = "[\n";
    for (std::size_t k = 0; k < j.size(); ++k)
      out += pad + reference(j[k], indent + 2) + (k + 1 < j.size() ? ",\n" : "\n");
    return out + here + "]";
  }
  if (j.is_array()) {
    out = "[";
    for (std::size_t k = 0; k < j.size(); ++k) out += (k ? ", " : "") + j[k].dump();
    return out + "]";
  }
  return j.dump();
}

// Strings with the characters that need escapes or checks: quotes, backslashes, control
// characters, DEL, and multi-byte UTF-8.
std::string random_string(std::mt19937& rng) {
  static const char* pieces[] = {"a", "Z", "0", " ", "\"", "\\", "\n", "\t", "\x01", "\x1f", "\x7f",
                                 "\xc3\xa9", "\xe2\x82\xac", "/", "{", "1/3", "-0.5"};
  std::string s;
  const int n = static_cast<int>(rng() % 6);
  for (int i = 0; i < n; ++i) s += pieces[rng() % (sizeof pieces / sizeof *pieces)];
  return s;
}

ordered_json random_value(std::mt19937& rng, int depth) {
  switch (depth > 3 ? rng() % 6 : rng() % 8) {
    case 0: return nullptr;
    case 1: return rng() % 2 == 0;
    case 2: return static_cast<std::int64_t>(rng()) - (1ll << 31);
    case 3: return static_cast<std::uint64_t>(rng()) << 32 | rng();
    case 4: return std::ldexp(static_cast<double>(rng()), -static_cast<int>(rng() % 60)) - 1e6;
    case 5: return random_string(rng);
    case 6: {
      ordered_json a = ordered_json::array();
      for (int i = static_cast<int>(rng() % 4); i > 0; --i) a.push_back(random_value(rng, depth + 1));
      return a;
    }
    default: {
      ordered_json o = ordered_json::object();
      for (int i = static_cast<int>(rng() % 4); i > 0; --i) o[random_string(rng)] = random_value(rng, depth + 1);
      return o;
    }
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(KnownLayout) {
  const ordered_json doc = ordered_json::parse(R"({"a": [1, "x", null], "b": [{"c": true}, []], "d": {}, "e": -2})");
  BOOST_TEST(pushcert::format_json(doc) ==
             "{\n  \"a\": [1, \"x\", null],\n  \"b\": [\n    {\n      \"c\": true\n    },\n    []\n  ],\n"
             "  \"d\": {},\n  \"e\": -2\n}");
}

BOOST_AUTO_TEST_CASE(RandomDocumentsAsTheRulesSay) {
  std::mt19937 rng(2026);
  for (int i = 0; i < 20000; ++i) {
    const ordered_json doc = random_value(rng, 0);
    BOOST_TEST_REQUIRE(pushcert::format_json(doc) == reference(doc, 0), "document " << doc.dump());
  }
}
