// A minimal, strict JSON reader for pushcert-check (RFC 8259). Number literals are kept
// as text so that they can be read exactly as rationals; duplicate object keys, invalid
// UTF-8, lone surrogates and nesting deeper than a fixed limit are errors.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace check {

struct Json {
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };
  Type type = Type::kNull;
  bool boolean = false;
  std::string text;                                  // string value, or number literal
  std::vector<Json> items;                           // array elements
  std::vector<std::pair<std::string, Json>> members; // object members, in file order

  const Json* find(const std::string& key) const;
};

const char* describe(Json::Type t);  // "a string", "an array", ...

struct JsonError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Parses a whole document (one value, surrounding whitespace only). Throws JsonError.
Json parse_json(const std::string& text, int max_depth = 64);

}  // namespace check
