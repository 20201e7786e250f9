#define BOOST_TEST_MODULE json_document
#include <boost/test/unit_test.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <random>
#include <string>

#include "reports/json_document.h"
#include "reports/rational_literal.h"

using namespace pushcert;
using Type = JsonNode::Type;

namespace {

std::string error_of(const std::string& text) {
  try {
    parse_json_document(text);
  } catch (const JsonSyntaxError& e) {
    return e.what();
  }
  return "";
}

// Whether the reader's tree and nlohmann's value are the same document: same types,
// same strings and keys in the same order, numbers equal as exact rationals.
bool same(const JsonNode& a, const nlohmann::ordered_json& b) {
  switch (a.type) {
    case Type::kNull:
      return b.is_null();
    case Type::kBool:
      return b.is_boolean() && b.get<bool>() == a.boolean;
    case Type::kString:
      return b.is_string() && b.get<std::string>() == a.text;
    case Type::kNumber: {
      if (!b.is_number()) return false;
      if (b.is_number_float()) return std::strtod(a.text.c_str(), nullptr) == b.get<double>();
      const std::optional<Rational> q = parse_rational_literal(a.text, nullptr);
      return q && to_string(*q) == b.dump();
    }
    case Type::kArray:
      if (!b.is_array() || b.size() != a.items.size()) return false;
      for (std::size_t i = 0; i < a.items.size(); ++i)
        if (!same(a.items[i], b[i])) return false;
      return true;
    case Type::kObject: {
      if (!b.is_object() || b.size() != a.members.size()) return false;
      std::size_t i = 0;
      for (auto it = b.begin(); it != b.end(); ++it, ++i)
        if (it.key() != a.members[i].first || !same(a.members[i].second, it.value())) return false;
      return true;
    }
  }
  return false;
}

// Whether a tree holds a number beyond the double range: nlohmann refuses those, this
// reader keeps their text for the exact reader (which bounds exponents itself).
bool beyond_doubles(const JsonNode& n) {
  if (n.type == Type::kNumber) return std::isinf(std::strtod(n.text.c_str(), nullptr));
  for (const JsonNode& i : n.items)
    if (beyond_doubles(i)) return true;
  for (const auto& m : n.members)
    if (beyond_doubles(m.second)) return true;
  return false;
}

// A random JSON text of bounded depth with the constructs the grammar has: every
// escape, non-ASCII text, numbers of every shape, empty and nested containers.
std::string random_json(std::mt19937_64& rng, int depth) {
  const auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  const auto space = [&]() -> std::string { return std::string(static_cast<std::size_t>(pick(3)), " \n\t\r"[pick(4)]); };
  const int kind = depth >= 4 ? pick(4) : pick(6);
  switch (kind) {
    case 0: {
      static const char* words[] = {"null", "true", "false"};
      return words[pick(3)];
    }
    case 1: {
      static const char* numbers[] = {"0", "-0", "7", "-12", "3.25", "-0.001", "1e5", "2E-3", "6.02e+23",
                                      "123456789012345678901234567890", "-9999999.98", "0.5e0"};
      return numbers[pick(12)];
    }
    case 2:
    case 3: {
      static const char* pieces[] = {"a", "edge", " ", "\\\"", "\\\\", "\\/", "\\b", "\\f", "\\n", "\\r",
                                     "\\t", "\\u00e9", "\\u20AC", "\\ud83d\\ude00", "\xc3\xa9", "\xe2\x82\xac",
                                     "\xf0\x9f\x98\x80", "x1"};
      std::string s = "\"";
      for (int k = pick(5); k-- > 0;) s += pieces[pick(18)];
      return s + "\"";
    }
    case 4: {
      std::string s = "[" + space();
      for (int k = pick(4); k-- > 0;) s += random_json(rng, depth + 1) + space() + (k ? "," + space() : "");
      return s + "]";
    }
    default: {
      std::string s = "{" + space();
      const int n = pick(4);
      for (int k = 0; k < n; ++k)
        s += "\"k" + std::to_string(k) + "\"" + space() + ":" + space() + random_json(rng, depth + 1) +
             (k + 1 < n ? "," + space() : "");
      return s + space() + "}";
    }
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(ADocumentIsReadIntoItsTree) {
  const JsonNode d = parse_json_document(
      " {\"name\": \"sq\", \"mu\": \"1/2\", \"v\": [[0, -1.50], [2e3, 0.1]], \"ok\": true, \"n\": null} ");
  BOOST_TEST((d.type == Type::kObject));
  BOOST_TEST(d.members.size() == 5u);
  BOOST_TEST(d.members[0].first == "name");
  BOOST_TEST(d.find("name")->text == "sq");
  BOOST_TEST((d.find("mu")->type == Type::kString));
  const JsonNode& v = *d.find("v");
  BOOST_TEST(v.items.size() == 2u);
  BOOST_TEST((v.items[0].items[1].type == Type::kNumber));
  BOOST_TEST(v.items[0].items[1].text == "-1.50");  // the literal, not a double's digits
  BOOST_TEST(v.items[1].items[0].text == "2e3");
  BOOST_TEST(d.find("ok")->boolean);
  BOOST_TEST((d.find("n")->type == Type::kNull));
  BOOST_TEST(d.find("missing") == nullptr);
}

BOOST_AUTO_TEST_CASE(EscapesAndUnicodeAreDecodedToUtf8) {
  const JsonNode d = parse_json_document(R"(["a\"b\\c\/d\b\f\n\r\t", "\u00e9\u20ac", "\ud83d\ude00"])");
  BOOST_TEST(d.items[0].text == "a\"b\\c/d\b\f\n\r\t");
  BOOST_TEST(d.items[1].text == "\xc3\xa9\xe2\x82\xac");
  BOOST_TEST(d.items[2].text == "\xf0\x9f\x98\x80");
  BOOST_TEST(parse_json_document("\xef\xbb\xbf[1]").items.size() == 1u);  // byte order mark
}

BOOST_AUTO_TEST_CASE(MalformedTextIsRefusedWithItsPlaceAndReason) {
  BOOST_TEST(error_of("{\"name\": \"t\", ") == "line 1, column 15: unexpected end of input; expected a string (an object key)");
  BOOST_TEST(error_of("[1,\n 2,\n x]") == "line 3, column 2: unexpected 'x'; expected a JSON value");
  BOOST_TEST(error_of("{\"a\": 1, \"a\": 2}") == "line 1, column 10: duplicate key \"a\"");
  BOOST_TEST(error_of("[1] [2]") == "line 1, column 5: unexpected content after the JSON value");
  BOOST_TEST(error_of("\"\\ud800\"") == "line 1, column 8: a high surrogate \\u escape must be followed by a low surrogate");
  for (const char* bad :
       {"", " ", "[", "]", "[1,]", "{\"a\"}", "{\"a\":}", "{,}", "[01]", "[1.]", "[.5]", "[-]", "[1e]", "[+1]",
        "[NaN]", "[Infinity]", "[-Infinity]", "[tru]", "[nul]", "['a']", "[\"a]", "[\"\\x\"]", "[\"\\u12\"]",
        "[\"\\udc00\"]", "[\"\t\"]", "[\"\xc3\"]", "[\"\xc0\xaf\"]", "[\"\xed\xa0\x80\"]", "[\"\xf4\x90\x80\x80\"]",
        "[\xff]", "{\"a\":1,}", "[1 2]", "{\"a\" 1}", "{1:2}"}) {
    BOOST_TEST_CONTEXT("text '" << bad << "'") { BOOST_TEST(!error_of(bad).empty()); }
  }
}

BOOST_AUTO_TEST_CASE(NestingIsBoundedAndDeepTextIsRefusedNotOverflowed) {
  const std::string ok = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
  BOOST_TEST(error_of(ok).empty());
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  BOOST_TEST(error_of(deep).find("nested more than 512 levels deep") != std::string::npos);
  BOOST_TEST(!error_of(std::string(kMaxJsonDepth + 1, '[') + std::string(kMaxJsonDepth + 1, ']')).empty());
}

// The reader against nlohmann's on seeded random documents and on mutations of them
// (a byte dropped, duplicated or replaced): both accept the same texts, and the
// trees agree (numbers beyond 64-bit integers as the doubles of their text).
BOOST_AUTO_TEST_CASE(TheReaderAgreesWithAReferenceParserOnRandomDocuments) {
  std::mt19937_64 rng(20261217);
  int accepted = 0, refused = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::string text = random_json(rng, 0);
    if (trial % 2 == 1 && !text.empty()) {
      const std::size_t at = rng() % text.size();
      static const char bytes[] = "[]{}\",:\\ 0e.-tn\x80\xc3";
      switch (rng() % 3) {
        case 0:
          text.erase(at, 1);
          break;
        case 1:
          text.insert(at, 1, text[at]);
          break;
        default:
          text[at] = bytes[rng() % (sizeof bytes - 1)];
      }
    }
    const bool reference_ok = nlohmann::ordered_json::accept(text);
    std::string why;
    JsonNode mine;
    bool mine_ok = true;
    try {
      mine = parse_json_document(text);
    } catch (const JsonSyntaxError& e) {
      mine_ok = false;
      why = e.what();
    }
    // nlohmann accepts duplicate keys (the last wins); this reader refuses them.
    const bool duplicate = why.find("duplicate key") != std::string::npos;
    BOOST_TEST_CONTEXT("text '" << text << "': " << why) {
      if (!duplicate && !(mine_ok && beyond_doubles(mine))) BOOST_TEST(mine_ok == reference_ok);
      if (mine_ok && reference_ok) BOOST_TEST(same(mine, nlohmann::ordered_json::parse(text)));
    }
    (mine_ok ? accepted : refused)++;
  }
  BOOST_TEST(accepted > 5000);
  BOOST_TEST(refused > 3000);
}
