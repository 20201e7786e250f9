#include "reports/json_document.h"

#include <nlohmann/json.hpp>

namespace pushcert {

const JsonNode* JsonNode::find(const std::string& key) const {
  for (const auto& m : members)
    if (m.first == key) return &m.second;
  return nullptr;
}

const char* describe(JsonNode::Type t) {
  switch (t) {
    case JsonNode::Type::kNull:
      return "null";
    case JsonNode::Type::kBool:
      return "a boolean";
    case JsonNode::Type::kNumber:
      return "a number";
    case JsonNode::Type::kString:
      return "a string";
    case JsonNode::Type::kArray:
      return "an array";
    case JsonNode::Type::kObject:
      return "an object";
  }
  return "unknown";
}

namespace {

// Builds a JsonNode tree from nlohmann's SAX events, keeping number literals.
class TreeBuilder : public nlohmann::json_sax<nlohmann::json> {
 public:
  JsonNode root;
  std::string error;

  bool null() override { return add(JsonNode{}); }
  bool boolean(bool val) override {
    JsonNode n;
    n.type = JsonNode::Type::kBool;
    n.boolean = val;
    return add(std::move(n));
  }
  bool number_integer(number_integer_t val) override { return number(std::to_string(val)); }
  bool number_unsigned(number_unsigned_t val) override { return number(std::to_string(val)); }
  bool number_float(number_float_t, const string_t& s) override { return number(s); }
  bool string(string_t& val) override {
    JsonNode n;
    n.type = JsonNode::Type::kString;
    n.text = val;
    return add(std::move(n));
  }
  bool binary(binary_t&) override { return fail("binary values are not JSON"); }
  bool start_object(std::size_t) override { return open(JsonNode::Type::kObject); }
  bool key(string_t& val) override {
    JsonNode& obj = *stack_.back();
    for (const auto& m : obj.members)
      if (m.first == val) return fail("duplicate key \"" + val + "\"");
    obj.members.emplace_back(val, JsonNode{});
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(JsonNode::Type::kArray); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& ex) override {
    return fail(ex.what());
  }

 private:
  std::vector<JsonNode*> stack_;
  bool started_ = false;

  bool fail(const std::string& why) {
    if (error.empty()) error = why;
    return false;
  }
  JsonNode* slot() {
    if (stack_.empty()) {
      started_ = true;
      return &root;
    }
    JsonNode& top = *stack_.back();
    if (top.type == JsonNode::Type::kArray) {
      top.items.emplace_back();
      return &top.items.back();
    }
    return &top.members.back().second;
  }
  bool add(JsonNode n) {
    *slot() = std::move(n);
    return true;
  }
  bool number(const std::string& s) {
    JsonNode n;
    n.type = JsonNode::Type::kNumber;
    n.text = s;
    return add(std::move(n));
  }
  bool open(JsonNode::Type t) {
    JsonNode* n = slot();
    n->type = t;
    stack_.push_back(n);
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }
};

}  // namespace

JsonNode parse_json_document(const std::string& text) {
  TreeBuilder builder;
  const bool ok = nlohmann::json::sax_parse(text, &builder);
  if (!ok) throw JsonSyntaxError(builder.error.empty() ? "malformed JSON" : builder.error);
  return std::move(builder.root);
}

}  // namespace pushcert
