#pragma once
// A JSON document tree that keeps numbers as their exact source text, so that case
// files are read into exact rationals without passing through a double.

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace pushcert {

/// One JSON value. Numbers keep their literal text ("0.1" stays "0.1").
struct JsonNode {
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };
  Type type = Type::kNull;
  bool boolean = false;
  std::string text;  ///< number literal or string value
  std::vector<JsonNode> items;                            ///< array elements
  std::vector<std::pair<std::string, JsonNode>> members;  ///< object members, in order

  /// The member named `key`, or nullptr. Precondition: type == kObject.
  const JsonNode* find(const std::string& key) const;
  JsonNode* find(const std::string& key);
};

/// "null", "a boolean", "a number", "a string", "an array" or "an object".
const char* describe(JsonNode::Type t);

/// Malformed JSON text: the message gives the position and what was expected.
class JsonSyntaxError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How deeply arrays and objects may nest in a document (a case file needs five
/// levels); deeper text is refused rather than risking the stack.
constexpr int kMaxJsonDepth = 512;

/// Parses JSON text (RFC 8259, strings in well-formed UTF-8; a leading byte order mark
/// is skipped). A duplicate key in one object and nesting beyond kMaxJsonDepth are
/// errors. Throws JsonSyntaxError with the line, column and reason. O(length); each
/// array and object is allocated once at its final size.
JsonNode parse_json_document(const std::string& text);

}  // namespace pushcert
