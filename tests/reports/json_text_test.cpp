#define BOOST_TEST_MODULE json_text
#include <boost/test/unit_test.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <random>
#include <string>

#include "reports/json_text.h"
#include "reports/stable_json.h"

// JsonText must write what format_json writes for the same document: random documents
// (nested objects and arrays, empty ones, strings that need escapes) are written both
// ways and compared byte for byte.

namespace {

using nlohmann::ordered_json;
using pushcert::JsonText;

bool scalar_array(const ordered_json& j) {
  for (const auto& e : j)
    if (e.is_structured()) return false;
  return true;
}

// Drives the writer by the document, as a hand-written writer would.
void write(const ordered_json& j, JsonText& out) {
  if (j.is_object()) {
    out.begin_object();
    for (const auto& item : j.items()) {
      out.key(item.key());
      write(item.value(), out);
    }
    out.end_object();
  } else if (j.is_array() && scalar_array(j) && std::all_of(j.begin(), j.end(), [](const ordered_json& e) {
               return e.is_string();
             }) && !j.empty()) {
    std::vector<std::string> items;
    for (const auto& e : j) items.push_back(e.get<std::string>());
    out.strings(items);
  } else if (j.is_array()) {
    out.begin_array();
    for (const auto& e : j) {
      out.element();
      write(e, out);
    }
    out.end_array();
  } else if (j.is_string()) {
    out.string(j.get<std::string>());
  } else if (j.is_boolean()) {
    out.boolean(j.get<bool>());
  } else {
    out.null();
  }
}

std::string random_string(std::mt19937& rng) {
  const std::string alphabet = "ab/-0123\"\\\t\n\x01 \xc3\xa9";
  std::string s;
  const int n = static_cast<int>(rng() % 6);
  for (int i = 0; i < n; ++i) {
    const char ch = alphabet[rng() % alphabet.size()];
    if (static_cast<unsigned char>(ch) == 0xc3) {
      s += "\xc3\xa9";  // a whole UTF-8 character
      continue;
    }
    if (static_cast<unsigned char>(ch) == 0xa9) continue;
    s += ch;
  }
  return s;
}

ordered_json random_document(std::mt19937& rng, int depth) {
  const int kind = static_cast<int>(rng() % (depth > 3 ? 3 : 6));
  switch (kind) {
    case 0:
      return random_string(rng);
    case 1:
      return rng() % 2 == 0;
    case 2:
      return nullptr;
    case 3: {  // an array of strings (one line), possibly empty
      ordered_json a = ordered_json::array();
      for (int i = static_cast<int>(rng() % 4); i > 0; --i) a.push_back(random_string(rng));
      return a;
    }
    case 4: {
      ordered_json a = ordered_json::array();
      for (int i = static_cast<int>(rng() % 4); i > 0; --i) a.push_back(random_document(rng, depth + 1));
      if (!a.empty() && scalar_array(a)) a.push_back(ordered_json::object({{"k", "v"}}));
      return a;
    }
    default: {
      ordered_json o = ordered_json::object();
      for (int i = static_cast<int>(rng() % 4); i > 0; --i) o[random_string(rng) + std::to_string(i)] = random_document(rng, depth + 1);
      return o;
    }
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(KnownLayout) {
  JsonText out;
  out.begin_object();
  out.key("a");
  out.strings({"1", "-2/3"});
  out.key("b");
  out.begin_object();
  out.end_object();
  out.key("c");
  out.begin_array();
  out.element();
  out.boolean(true);
  out.element();
  out.string("q\"");
  out.end_array();
  out.end_object();
  BOOST_TEST(out.text() == "{\n  \"a\": [\"1\", \"-2/3\"],\n  \"b\": {},\n  \"c\": [\n    true,\n    \"q\\\"\"\n  ]\n}");
}

BOOST_AUTO_TEST_CASE(SameBytesAsFormatJsonOnRandomDocuments) {
  std::mt19937 rng(20261220);
  for (int trial = 0; trial < 3000; ++trial) {
    ordered_json doc = ordered_json::object();
    for (int i = static_cast<int>(rng() % 5); i > 0; --i) doc["m" + std::to_string(i)] = random_document(rng, 0);
    JsonText out;
    write(doc, out);
    BOOST_TEST_REQUIRE(out.text() == pushcert::format_json(doc), "trial " << trial << ": " << doc.dump());
  }
}

BOOST_AUTO_TEST_CASE(MisuseIsRefused) {
  JsonText out;
  BOOST_CHECK_THROW(out.key("x"), std::logic_error);  // no object open
  out.begin_array();
  BOOST_CHECK_THROW(out.key("x"), std::logic_error);  // an array takes elements
  BOOST_CHECK_THROW(out.end_object(), std::logic_error);
}
